"""``rpnn bench``: any planners of the registry on any maps, with the exact ``c*``.

One concern per module:

* :mod:`~rpnn.evaluation.bench.config` -- :class:`BenchConfig`: planners, seeds, budget,
  stop rule (or anytime), sources.
* :mod:`~rpnn.evaluation.bench.sources` -- Moving AI ``.map``/``.scen`` files, folders
  (``problems.csv``, ``.scen`` files, rpnn datasets) and ``FAMILY:COUNT`` as problems;
  invalid problems skipped and counted.
* :mod:`~rpnn.evaluation.bench.runner` -- :func:`run_bench`: oracle, one task per run on
  an executor (:mod:`rpnn.executors`: here or on Dask), resumable ``records.jsonl``.
* :mod:`~rpnn.evaluation.bench.anytime` -- first solution, time to 1.01/1.03/1.10 c*,
  cost at checkpoints, cost-over-time curves.
* :mod:`~rpnn.evaluation.bench.summary` -- ``summary.json`` from the records.
* :mod:`~rpnn.evaluation.bench.figures` / :mod:`~rpnn.evaluation.bench.report` -- plots and
  ``report.md``.
* :mod:`~rpnn.evaluation.bench.ompl_log` -- OMPL benchmark logs and the Planner Arena
  database.
"""

from rpnn.evaluation.bench.config import BenchConfig
from rpnn.evaluation.bench.runner import BenchResult, run_bench
from rpnn.evaluation.bench.sources import BenchProblem, resolve_sources

__all__ = ["BenchConfig", "BenchProblem", "BenchResult", "resolve_sources", "run_bench"]
