"""Experiment configs: ``rpnn/configs/reproduce/<scale>/<experiment>.yaml`` -> dataclasses.

Each experiment reads one YAML mapping. Its keys are fields of :class:`ExperimentConfig`;
which ones an experiment accepts is listed in :data:`EXPERIMENT_KEYS`, and any other key
raises :class:`~rpnn.errors.ConfigError` naming it. ``dataset`` is a mapping with the
fields of :class:`DatasetConfig`, ``models`` maps a model name (``rpnn``, ``unet``,
``need``, ``mpt``) to a checkpoint source (:class:`ModelSource`), ``rows`` (Tables 1 and 2)
is a list of :class:`TrainRow` mappings.

Examples
--------
>>> cfg = ExperimentConfig.from_dict("table4", {"runs": 3, "planners": ["rrt-star"]})
>>> cfg.runs, cfg.planners, cfg.dataset.dir, cfg.models["rpnn"].checkpoint
(3, ('rrt-star',), 'data/cemp', 'bundled')
>>> ExperimentConfig.from_dict("table4", {"runz": 3})
Traceback (most recent call last):
...
rpnn.errors.ConfigError: table4 config: unknown key 'runz'; valid: ...
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING

from rpnn.config import check_keys, from_mapping, read_yaml_mapping, shipped_config
from rpnn.errors import ConfigError

if TYPE_CHECKING:
    from importlib.resources.abc import Traversable

__all__ = [
    "EXPERIMENTS",
    "EXPERIMENT_KEYS",
    "SCALES",
    "DatasetConfig",
    "ExperimentConfig",
    "ModelSource",
    "TrainRow",
    "config_path",
    "load_config",
]

#: The folder of the experiment configs among the shipped configs
#: (``rpnn/configs/reproduce/<scale>/<experiment>.yaml``).
_REPRODUCE = "reproduce"

#: Experiments in the order ``rpnn reproduce all`` runs them.
EXPERIMENTS: tuple[str, ...] = (
    "table1",
    "table2",
    "table3",
    "table4",
    "fig1",
    "fig6",
    "fig7",
    "fig8",
)
SCALES: tuple[str, ...] = ("cpu", "paper")

_COMMON = {"dataset", "models", "seed", "train_preset", "train_overrides", "runs_dir"}
_PLAN = {"planners", "epsilon", "max_samples", "bias", "warmup"}
#: The keys each experiment accepts (besides ``experiment`` and ``scale``).
EXPERIMENT_KEYS: dict[str, frozenset[str]] = {
    "table1": frozenset(_COMMON | {"rows", "split", "batch", "limit", "threshold"}),
    "table2": frozenset(_COMMON | {"rows", "split", "batch", "limit", "threshold"}),
    "table3": frozenset(_COMMON | {"split", "batch", "limit", "threshold"}),
    "table4": frozenset(
        _COMMON
        | _PLAN
        | {"runs", "split_problems_per_family", "sweep_planner", "sweep_biases", "sweep_runs"}
    ),
    "fig1": frozenset(_COMMON | _PLAN | {"scenario", "run"}),
    "fig6": frozenset(_COMMON | {"threshold"}),
    "fig7": frozenset(_COMMON | _PLAN | {"run"}),
    "fig8": frozenset({"table4_config", "table4_out", "planners"}),
}


@dataclass(frozen=True)
class DatasetConfig:
    """Where the CEMP dataset lives and how it is generated when it is missing.

    Parameters
    ----------
    dir : str
        Dataset directory. Generated there only when it has no ``manifest.json``.
    count : int
        Number of maps (paper: 16 000).
    size : int
        Map side in cells (paper: 256).
    seed : int
        Generation seed.
    workers : int
        Generation processes (does not change the data).
    shard_size : int
        Maps per shard file.
    split : tuple of float
        Train/val/test shares (stratified by family).
    """

    dir: str = "data/cemp"
    count: int = 16000
    size: int = 256
    seed: int = 0
    workers: int = 2
    shard_size: int = 500
    split: tuple[float, float, float] = (0.8, 0.1, 0.1)

    def __post_init__(self) -> None:
        object.__setattr__(self, "split", tuple(float(x) for x in self.split))

    def generation(self):
        """The :class:`rpnn.data.GenerationConfig` these values describe."""
        from rpnn.data.layout import GenerationConfig

        return GenerationConfig(
            count=self.count, size=(self.size, self.size), seed=self.seed,
            shard_size=self.shard_size, split=self.split,
        )  # fmt: skip

    def command(self) -> str:
        """The ``rpnn generate`` command that makes this dataset."""
        cmd = f"rpnn generate --out {self.dir} --count {self.count} --workers {self.workers}"
        cmd += f" --seed {self.seed}"
        if self.size != 256:
            cmd += f" --size {self.size}"
        if self.shard_size != 500:
            cmd += f" --shard-size {self.shard_size}"
        return cmd


@dataclass(frozen=True)
class ModelSource:
    """Where a model's checkpoint comes from.

    Parameters
    ----------
    checkpoint : str
        ``"bundled"`` (the weights shipped in :mod:`rpnn.weights`), ``"train"`` (train it
        with the experiment's ``train_preset`` into ``runs_dir/<model>``, reusing a
        finished run), or the path of a ``.safetensors`` file or run directory.
    loss : str or None
        The loss preset (:data:`rpnn.training.losses.LOSS_PRESETS`) the model's row is
        trained with: what ``"train"`` trains with, and what the report checks a bundled
        or given checkpoint's recorded loss against. ``None``: the model's default
        (:func:`rpnn.training.config.default_loss`).
    """

    checkpoint: str = "bundled"
    loss: str | None = None


@dataclass(frozen=True)
class TrainRow:
    """One row of Table 1 or Table 2: a model trained with a variant and a loss.

    Parameters
    ----------
    name : str
        Row name.
    variant : str
        RPNN variant (:data:`rpnn.models.rpnn.RECIPES`).
    loss : str
        Loss preset (:data:`rpnn.training.losses.LOSS_PRESETS`).
    checkpoint : str
        ``"train"``, ``"bundled"`` (reuse the bundled RPNN, only where it was trained with
        this variant and loss) or a checkpoint path.
    run : str or None
        Run directory under ``runs_dir`` that ``"train"`` trains into (default
        ``<experiment>-<name>``). Rows of Tables 1 and 2 that name the same run (with the
        same variant, loss and training preset) share one training: the paper's Table 1
        row 5 and Table 2 row 1 are one model (``rpnn-bce+dice`` in the shipped configs).
    """

    name: str
    variant: str = "default"
    loss: str = "hybrid"
    checkpoint: str = "train"
    run: str | None = None

    def run_name(self, experiment: str) -> str:
        """The run directory name of this row under ``runs_dir``.

        Examples
        --------
        >>> TrainRow("conv-down").run_name("table1")
        'table1-conv-down'
        >>> TrainRow("bce+dice", run="rpnn-bce+dice").run_name("table2")
        'rpnn-bce+dice'
        """
        return self.run or f"{experiment}-{self.name}"


def _models(value) -> Mapping[str, ModelSource]:
    """``models``: model name -> checkpoint source (a string or a :class:`ModelSource` mapping)."""
    out = {}
    for name, src in check_keys(value or {}, {"rpnn", "unet", "need", "mpt"}, "models").items():
        if isinstance(src, str):
            src = {"checkpoint": src}
        if not isinstance(src, ModelSource):
            src = from_mapping(ModelSource, src, f"models.{name}")
        out[name] = src
    return MappingProxyType(out)


def _dataset(value) -> DatasetConfig:
    return from_mapping(DatasetConfig, value or {}, "dataset")


def _rows(value) -> tuple[TrainRow, ...]:
    return tuple(from_mapping(TrainRow, r, f"rows[{i}]") for i, r in enumerate(value or []))


#: How :meth:`ExperimentConfig.from_dict` turns nested YAML values into field values.
_CONVERT = {
    "dataset": _dataset,
    "models": _models,
    "rows": _rows,
    "train_overrides": lambda v: v or {},
}


_DEFAULT_MODELS = {"rpnn": "bundled", "unet": "bundled", "need": "bundled", "mpt": "bundled"}


@dataclass(frozen=True)
class ExperimentConfig:
    """Everything one experiment needs (unused fields keep their defaults).

    Parameters
    ----------
    experiment : str
        One of :data:`EXPERIMENTS`.
    scale : str
        ``"cpu"``, ``"paper"`` or any label of a custom config (used in output paths).
    dataset : DatasetConfig
    models : mapping of str to ModelSource
        Checkpoint of each model (default: all bundled).
    seed : int
        Master seed; run seeds are ``SeedSequence(seed)`` children.
    train_preset : str
        Training preset (a name shipped in ``rpnn/configs/train`` or a ``.yaml`` path) for
        ``checkpoint: train``.
    train_overrides : mapping
        :class:`~rpnn.training.TrainConfig` fields replaced on top of the preset.
    runs_dir : str or None
        Where models are trained; ``None`` = ``runs/reproduce-<scale>``.
    planners : tuple of str
        Planner names (:mod:`rpnn.evaluation.methods`).
    epsilon, max_samples : float, int
        Stop rule (paper: 0.03 and 5 000).
    bias : float or None
        Region sampling probability ``b_h``; ``None`` = the planners' default.
    warmup : bool
        One unrecorded run per planner first (numba compilation, torch start-up).
    runs : int
        Independent runs per scenario and planner (paper: 50).
    split_problems_per_family : int
        Table 4's second part: this many test problems per family, one run each.
    sweep_planner, sweep_biases, sweep_runs : str, tuple of float, int
        Table 4's ``b_h`` sweep.
    scenario : int
        Scenario shown by Fig. 1.
    run : int
        Run index whose seed the figures use.
    rows : tuple of TrainRow
        Table 1/2 rows.
    split, batch, limit, threshold : str, int, int or None, float
        Region evaluation: split, batch size, sample limit, probability threshold.
    table4_config, table4_out : str or None
        Fig. 8: the Table 4 config and output it reads (default: same scale's).
    """

    experiment: str
    scale: str = "cpu"
    dataset: DatasetConfig = field(default_factory=DatasetConfig)
    models: Mapping[str, ModelSource] = field(default_factory=lambda: _models(_DEFAULT_MODELS))
    seed: int = 0
    train_preset: str = "cpu"
    train_overrides: Mapping = field(default_factory=lambda: MappingProxyType({}))
    runs_dir: str | None = None
    planners: tuple[str, ...] = ()
    epsilon: float = 0.03
    max_samples: int = 5000
    bias: float | None = None
    warmup: bool = True
    runs: int = 50
    split_problems_per_family: int = 0
    sweep_planner: str = "rpnn-rrt-star-paper"
    sweep_biases: tuple[float, ...] = ()
    sweep_runs: int = 20
    scenario: int = 1
    run: int = 0
    rows: tuple[TrainRow, ...] = ()
    split: str = "test"
    batch: int = 16
    limit: int | None = None
    threshold: float = 0.5
    table4_config: str | None = None
    table4_out: str | None = None

    def __post_init__(self) -> None:
        if self.experiment not in EXPERIMENTS:
            raise ConfigError(
                f"unknown experiment {self.experiment!r}; valid: {', '.join(EXPERIMENTS)}"
            )
        set_ = object.__setattr__
        set_(self, "planners", tuple(self.planners))
        set_(self, "sweep_biases", tuple(float(b) for b in self.sweep_biases))
        set_(self, "train_overrides", MappingProxyType(dict(self.train_overrides)))
        for name in ("runs", "max_samples", "batch", "sweep_runs", "scenario"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ConfigError(f"{self.experiment} config: {name} must be >= 1, got {v!r}")
        for name in ("split_problems_per_family", "run", "seed"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 0:
                raise ConfigError(f"{self.experiment} config: {name} must be >= 0, got {v!r}")
        if self.limit is not None and (not isinstance(self.limit, int) or self.limit < 1):
            raise ConfigError(f"{self.experiment} config: limit must be >= 1 or null")
        for b in self.sweep_biases + ((self.bias,) if self.bias is not None else ()):
            if not 0.0 <= b <= 1.0:
                raise ConfigError(f"{self.experiment} config: a bias must lie in [0, 1], got {b}")
        if not self.epsilon >= 0:
            raise ConfigError(f"{self.experiment} config: epsilon must be >= 0")
        if self.planners or self.sweep_biases:
            from rpnn.planners import planner_entry  # the registry, loaded only when asked

            for name in (*self.planners, *((self.sweep_planner,) if self.sweep_biases else ())):
                try:
                    planner_entry(name)
                except ConfigError as err:
                    raise ConfigError(f"{self.experiment} config: {err}") from None

    @classmethod
    def from_dict(cls, experiment: str, d: Mapping | None, *, scale: str = "cpu"):
        """Build from a YAML mapping, checking every key.

        Raises
        ------
        ConfigError
            On an unknown experiment, a key the experiment does not accept (named in the
            message), or a bad value.
        """
        if experiment not in EXPERIMENTS:
            raise ConfigError(f"unknown experiment {experiment!r}; valid: {', '.join(EXPERIMENTS)}")
        where = f"{experiment} config"
        valid = EXPERIMENT_KEYS[experiment] | {"experiment", "scale"}
        d = check_keys(d or {}, valid, where)
        said = d.pop("experiment", experiment)
        if said != experiment:
            raise ConfigError(f"{where}: it says experiment {said!r}")
        if not isinstance(d.get("train_overrides") or {}, Mapping):
            raise ConfigError(f"{where}: train_overrides must be a mapping")
        d = {"experiment": experiment, "scale": scale, **d}
        return from_mapping(cls, d, where, valid=valid, convert=_CONVERT)

    def to_dict(self) -> dict:
        """JSON/YAML-ready fields (for the report)."""
        d = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if f.name == "dataset":
                v = {**dataclasses.asdict(v), "split": list(v.split)}
            elif f.name == "models":
                v = {k: s.checkpoint if s.loss is None else dataclasses.asdict(s)
                     for k, s in v.items()}  # fmt: skip
            elif f.name == "rows":
                v = [dataclasses.asdict(r) for r in v]
            elif isinstance(v, Mapping):
                v = dict(v)
            elif isinstance(v, tuple):
                v = list(v)
            d[f.name] = v
        return d

    @property
    def runs_root(self) -> Path:
        """Directory of the models this experiment trains."""
        return Path(self.runs_dir or f"runs/reproduce-{self.scale}")


def config_path(experiment: str, scale: str) -> Traversable:
    """The shipped ``rpnn/configs/reproduce/<scale>/<experiment>.yaml``.

    It may not exist (an unknown scale); read it with :func:`load_config`.
    """
    return shipped_config(_REPRODUCE, scale, f"{experiment}.yaml")


def load_config(experiment: str, *, scale: str = "cpu", path: str | Path | None = None):
    """Read an experiment's config.

    Parameters
    ----------
    experiment : str
    scale : str
        Picks the shipped ``rpnn/configs/reproduce/<scale>/<experiment>.yaml`` and labels
        the outputs.
    path : path, optional
        A YAML file whose keys *override* the scale's config (``dataset`` key by key);
        the scale's file is then optional.

    Returns
    -------
    ExperimentConfig
    """
    base_path = config_path(experiment, scale)
    if path is None and not base_path.is_file():
        raise ConfigError(
            f"no shipped config for {experiment} at scale {scale!r} "
            f"(valid scales: {', '.join(SCALES)}; or give a config file)"
        )
    data = read_yaml_mapping(base_path) if base_path.is_file() else {}
    where = base_path
    if path is not None:
        p = Path(path)
        if not p.is_file():
            raise ConfigError(f"config file {p} does not exist")
        extra = read_yaml_mapping(p)
        if isinstance(data.get("dataset"), Mapping) and isinstance(extra.get("dataset"), Mapping):
            extra["dataset"] = {**data["dataset"], **extra["dataset"]}
        data.update(extra)
        where = p
    try:
        return ExperimentConfig.from_dict(experiment, data, scale=scale)
    except ConfigError as exc:
        raise ConfigError(f"{where}: {exc}") from None
