"""What one ``rpnn bench`` runs: :class:`BenchConfig`."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

from rpnn.errors import ConfigError
from rpnn.planning import DEFAULT_BIAS, RRTStarConfig, Termination

__all__ = [
    "CHECKPOINT_FRACTIONS",
    "DEFAULT_MAX_SAMPLES",
    "RATIOS",
    "TIME_BUDGET_SAMPLE_CAP",
    "BenchConfig",
]

#: Sample budget when neither a sample nor a time budget is given (paper §4.3).
DEFAULT_MAX_SAMPLES = 5000
#: Sample cap of a time budget given alone (the tree's arrays are sized by it).
TIME_BUDGET_SAMPLE_CAP = 1_000_000
#: Anytime checkpoints, as fractions of the budget (samples, or seconds with a time budget).
CHECKPOINT_FRACTIONS = (0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0)
#: Cost ratios ``cost / c*`` whose first time and sample count a run records.
RATIOS = (1.01, 1.03, 1.10)
#: Time budgets (seconds) at which the report counts the runs that reached their target
#: ``(1 + epsilon) c*`` in total time (inference included): what a user with a deadline
#: gets from each planner.
BUDGETS_S = (0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0)


@dataclass(frozen=True)
class BenchConfig:
    """One benchmark: sources, planners, seeds, budget and stop rule.

    Parameters
    ----------
    sources : tuple of str
        Map sources (:func:`rpnn.evaluation.bench.sources.resolve_sources`).
    planners : tuple of str
        Registry names (:data:`rpnn.planners.PLANNERS`), in report order.
    seeds : int
        Runs per planner and problem; run ``r`` has the same seed for every planner.
    max_samples : int, optional
        Sample budget (default :data:`DEFAULT_MAX_SAMPLES`, or
        :data:`TIME_BUDGET_SAMPLE_CAP` with a time budget alone).
    time_limit_s : float, optional
        Time budget per run: planning time (a neural planner's synchronous inference
        comes on top; asynchronous inference runs inside it).
    epsilon : float
        A run succeeds at ``cost <= (1 + epsilon) c*``; without ``anytime`` it stops there.
    anytime : bool
        Run every planner to its budget (no early stop) and record its best cost over
        time and samples.
    seed : int
        Master seed: run seeds, and the maps of family sources.
    problems_per_map : int, optional
        At most this many problems per map (scenario files: evenly spaced over the file;
        family maps: this many sampled problems, default 1).
    max_maps : int, optional
        At most this many maps per source (the first ones).
    size : (int, int)
        ``(H, W)`` of the maps of family sources.
    split : str
        Split of dataset sources.
    bias : float
        ``b_h`` of the region planners.
    checkpoints : tuple of (str, str)
        ``(model, checkpoint)`` pairs for the neural planners (default: bundled weights).
    rrt : RRTStarConfig
        Step, rewire factor and goal radius of every planner.
    guidance : {"auto", "sync", "async"}
        The neural planners' guidance mode (:attr:`rpnn.guided.Guidance.mode`).
    """

    sources: tuple[str, ...]
    planners: tuple[str, ...]
    seeds: int = 1
    max_samples: int | None = None
    time_limit_s: float | None = None
    epsilon: float = 0.03
    anytime: bool = False
    seed: int = 0
    problems_per_map: int | None = None
    max_maps: int | None = None
    size: tuple[int, int] = (256, 256)
    split: str = "test"
    bias: float = DEFAULT_BIAS
    checkpoints: tuple[tuple[str, str], ...] = ()
    rrt: RRTStarConfig = field(default_factory=RRTStarConfig)
    guidance: str = "auto"

    def __post_init__(self) -> None:
        from rpnn.guided import Guidance
        from rpnn.planners import PLANNERS

        Guidance(mode=self.guidance)  # the one check of the mode (ConfigError naming them)
        if not self.sources:
            raise ConfigError("give at least one map source (--maps SOURCE ...)")
        if not self.planners:
            raise ConfigError(f"give at least one planner; valid: {', '.join(PLANNERS)}")
        unknown = [p for p in self.planners if p not in PLANNERS]
        if unknown:
            raise ConfigError(f"unknown planner {unknown[0]!r}; valid: {', '.join(PLANNERS)}")
        if len(set(self.planners)) < len(self.planners):
            raise ConfigError(f"a planner is named twice in {','.join(self.planners)}")
        from rpnn.evaluation.bench.sources import check_spaces

        check_spaces(self.planners)  # point and car planners never share a bench
        for name in ("seeds", "max_samples", "problems_per_map", "max_maps"):
            value = getattr(self, name)
            if value is not None and value < 1:
                raise ConfigError(f"{name.replace('_', '-')} must be at least 1, got {value}")
        if min(self.size) < 32:
            raise ConfigError(f"family maps need sides >= 32, got {self.size}")
        models = {e.model for e in PLANNERS.values() if e.needs_model}
        for model, _ in self.checkpoints:
            if model not in models:
                raise ConfigError(
                    f"--checkpoint {model}=...: no neural planner uses a model {model!r}; "
                    f"models: {', '.join(sorted(models))}"
                )
        self.termination()  # checks epsilon and the time limit

    @property
    def sample_budget(self) -> int:
        """Samples a run may draw."""
        if self.max_samples is not None:
            return self.max_samples
        return TIME_BUDGET_SAMPLE_CAP if self.time_limit_s is not None else DEFAULT_MAX_SAMPLES

    def termination(self) -> Termination:
        return Termination(
            epsilon=self.epsilon, max_samples=self.sample_budget, time_limit_s=self.time_limit_s
        )

    @property
    def checkpoint_unit(self) -> str:
        """``"time_s"`` with a time budget, else ``"samples"``."""
        return "time_s" if self.time_limit_s is not None else "samples"

    def checkpoint_values(self) -> list[float]:
        """The anytime checkpoints in :attr:`checkpoint_unit`."""
        if self.time_limit_s is not None:
            return [f * self.time_limit_s for f in CHECKPOINT_FRACTIONS]
        return [max(1, round(f * self.sample_budget)) for f in CHECKPOINT_FRACTIONS]

    def claim(self) -> dict:
        """What a resumed bench must share with the one that made the folder.

        Planners and seeds may grow between runs (a new planner gets the same seeds);
        everything else makes other records.
        """
        d = asdict(self)
        for k in ("planners", "seeds"):
            d.pop(k)
        d["sources"] = list(self.sources)
        d["size"] = list(self.size)
        d["checkpoints"] = [list(c) for c in self.checkpoints]
        d["sample_budget"] = self.sample_budget
        return d

    def to_dict(self) -> dict:
        """JSON-ready form (for the provenance)."""
        d = self.claim()
        d["planners"] = list(self.planners)
        d["seeds"] = self.seeds
        return d
