"""Reproducing the paper's tables and figures: ``rpnn reproduce EXPERIMENT``.

One concern per module:

* :mod:`~rpnn.evaluation.config` -- frozen experiment configs read from
  ``rpnn/configs/reproduce/<scale>/<experiment>.yaml`` into the class each experiment owns
  (unknown keys raise ``ConfigError``); :mod:`~rpnn.evaluation.inputs` -- their nested
  parts (dataset, model sources, rows to train).
* :mod:`~rpnn.evaluation.records` -- the append-only, resumable ``records.jsonl`` store.
* :mod:`~rpnn.evaluation.stats` -- medians, quartiles (IQR) and success rates of runs.
* :mod:`~rpnn.evaluation.scenarios` -- the deterministic choice of scenario problems.
* :mod:`~rpnn.evaluation.resources` -- the dataset and the checkpoints an experiment
  needs: generated, trained or reused, with provenance.
* :mod:`~rpnn.evaluation.runs` -- one planning run -> one tidy record.
* :mod:`~rpnn.evaluation.paper` -- the paper's own numbers (Tables 1-4, Fig. 1).
* :mod:`~rpnn.evaluation.report` -- provenance, markdown helpers, atomic writes.
* :mod:`~rpnn.evaluation.figures` -- PNG figures drawn from stored records/arrays only.
* :mod:`~rpnn.evaluation.experiments` -- one module per experiment (``table1`` ...
  ``fig8``), each with ``collect`` (records), ``summarise`` and ``write_report``.
* :mod:`~rpnn.evaluation.bench` -- ``rpnn bench``: any planners on any map set, with
  anytime figures, OMPL benchmark logs and the Planner Arena database; its harness
  (:mod:`~rpnn.evaluation.bench.harness`: job lists, run tasks, executor, resume) also
  runs the experiments that plan.
"""

from rpnn.evaluation.config import EXPERIMENTS, ExperimentConfig, load_config
from rpnn.evaluation.records import RecordStore, read_records
from rpnn.evaluation.stats import quartiles, summarise_runs

__all__ = [
    "EXPERIMENTS",
    "ExperimentConfig",
    "RecordStore",
    "load_config",
    "quartiles",
    "read_records",
    "summarise_runs",
]
