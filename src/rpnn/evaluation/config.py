"""Experiment configs: ``rpnn/configs/reproduce/<scale>/<experiment>.yaml`` -> dataclasses.

Each experiment reads one YAML mapping into the config class it owns (``Config`` of its
module in :mod:`rpnn.evaluation.experiments`, found by :func:`config_class`): its keys are
that class's fields, and any other key raises :class:`~rpnn.errors.ConfigError` naming it.
The classes share bases defined here: :class:`ExperimentConfig` (``experiment``,
``scale``), :class:`CommonConfig` (dataset, models, seed, training), :class:`PlanningConfig`
(planners checked against the registry, stop rule, ``b_h``) and :class:`RegionConfig`
(region scoring). The nested parts (``dataset``, ``models``, ``rows``) are the classes of
:mod:`rpnn.evaluation.inputs`.

Examples
--------
>>> cfg = ExperimentConfig.from_dict("table4", {"runs": 3, "planners": ["rrt-star"]})
>>> type(cfg).__name__, cfg.runs, cfg.planners, cfg.dataset.dir, cfg.models["rpnn"].checkpoint
('Table4Config', 3, ('rrt-star',), 'data/cemp', 'bundled')
>>> ExperimentConfig.from_dict("table4", {"runz": 3})
Traceback (most recent call last):
...
rpnn.errors.ConfigError: table4 config: unknown key 'runz'; valid: ...
"""

from __future__ import annotations

import dataclasses
import importlib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING

from rpnn.config import check_keys, from_mapping, read_yaml_mapping, shipped_config
from rpnn.errors import ConfigError
from rpnn.evaluation.inputs import (
    DatasetConfig,
    ModelSource,
    TrainRow,
    dataset_config,
    model_sources,
    train_rows,
)

if TYPE_CHECKING:
    from importlib.resources.abc import Traversable

__all__ = [
    "EXPERIMENTS",
    "SCALES",
    "CommonConfig",
    "DatasetConfig",
    "ExperimentConfig",
    "ModelSource",
    "PlanningConfig",
    "RegionConfig",
    "TrainRow",
    "config_class",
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

#: How :meth:`ExperimentConfig.from_dict` turns nested YAML values into field values.
_CONVERT = {
    "dataset": dataset_config,
    "models": model_sources,
    "rows": train_rows,
    "train_overrides": lambda v: v or {},
}


_DEFAULTS = {"rpnn": "bundled", "unet": "bundled", "need": "bundled", "mpt": "bundled"}


def config_class(experiment: str) -> type[ExperimentConfig]:
    """The config class an experiment owns: ``Config`` of its module.

    Raises
    ------
    ConfigError
        On an unknown experiment.
    """
    if experiment not in EXPERIMENTS:
        raise ConfigError(f"unknown experiment {experiment!r}; valid: {', '.join(EXPERIMENTS)}")
    # By name, as rpnn.evaluation.experiments.module does: the experiments import this module.
    return importlib.import_module(f"rpnn.evaluation.experiments.{experiment}").Config


@dataclass(frozen=True)
class ExperimentConfig:
    """The base of every experiment's config: which experiment, at which scale.

    Each experiment module defines ``Config``, a subclass whose fields are the keys its
    YAML file accepts (besides ``experiment`` and ``scale``); :meth:`from_dict` on this
    base class builds the experiment's own class.

    Parameters
    ----------
    experiment : str
        One of :data:`EXPERIMENTS`.
    scale : str
        ``"cpu"``, ``"paper"`` or any label of a custom config (used in output paths).
    """

    experiment: str
    scale: str = "cpu"

    def __post_init__(self) -> None:
        if self.experiment not in EXPERIMENTS:
            raise ConfigError(
                f"unknown experiment {self.experiment!r}; valid: {', '.join(EXPERIMENTS)}"
            )

    def _fail(self, message: str) -> None:
        raise ConfigError(f"{self.experiment} config: {message}")

    def _check_ints(self, names, low: int) -> None:
        """Each field of ``names`` is an int ``>= low``."""
        for name in names:
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < low:
                self._fail(f"{name} must be >= {low}, got {v!r}")

    def _check_planners(self, names) -> None:
        """Every name is a row of the planner registry."""
        if names:
            from rpnn.planners import planner_entry  # the registry, loaded only when asked

            for name in names:
                try:
                    planner_entry(name)
                except ConfigError as err:
                    self._fail(str(err))

    @classmethod
    def keys(cls) -> frozenset[str]:
        """The keys a YAML file of this config may hold."""
        return frozenset(f.name for f in dataclasses.fields(cls))

    @classmethod
    def from_dict(cls, experiment: str, d: Mapping | None, *, scale: str = "cpu"):
        """Build from a YAML mapping, checking every key.

        On :class:`ExperimentConfig` itself, builds the experiment's own ``Config``.

        Raises
        ------
        ConfigError
            On an unknown experiment, a key the experiment does not accept (named in the
            message), or a bad value.
        """
        if cls is ExperimentConfig:
            return config_class(experiment).from_dict(experiment, d, scale=scale)
        where = f"{experiment} config"
        valid = cls.keys()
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


@dataclass(frozen=True)
class CommonConfig(ExperimentConfig):
    """What the experiments on the dataset share: data, models, seed, training.

    Parameters
    ----------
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
    """

    dataset: DatasetConfig = field(default_factory=DatasetConfig)
    models: Mapping[str, ModelSource] = field(default_factory=lambda: model_sources(_DEFAULTS))
    seed: int = 0
    train_preset: str = "cpu"
    train_overrides: Mapping = field(default_factory=lambda: MappingProxyType({}))
    runs_dir: str | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        object.__setattr__(self, "train_overrides", MappingProxyType(dict(self.train_overrides)))
        self._check_ints(("seed",), 0)

    @property
    def runs_root(self) -> Path:
        """Directory of the models this experiment trains."""
        return Path(self.runs_dir or f"runs/reproduce-{self.scale}")


@dataclass(frozen=True)
class PlanningConfig(CommonConfig):
    """An experiment that plans: planners, stop rule, ``b_h``, warm-up.

    Parameters
    ----------
    planners : tuple of str
        Registry names (:data:`rpnn.planners.PLANNERS`), checked against the registry.
    epsilon, max_samples : float, int
        Stop rule (paper: 0.03 and 5 000).
    bias : float or None
        Region sampling probability ``b_h``; ``None`` = the planners' default.
    warmup : bool
        One unrecorded run per planner first (numba compilation, torch start-up).
    """

    planners: tuple[str, ...] = ()
    epsilon: float = 0.03
    max_samples: int = 5000
    bias: float | None = None
    warmup: bool = True

    def __post_init__(self) -> None:
        super().__post_init__()
        object.__setattr__(self, "planners", tuple(self.planners))
        self._check_ints(("max_samples",), 1)
        if self.bias is not None and not 0.0 <= self.bias <= 1.0:
            self._fail(f"a bias must lie in [0, 1], got {self.bias}")
        if not self.epsilon >= 0:
            self._fail("epsilon must be >= 0")
        self._check_planners(self.planners)

    def termination(self):
        """The configured stop rule (paper: 1.03 c* or 5 000 samples)."""
        from rpnn.planning import Termination

        return Termination(epsilon=self.epsilon, max_samples=self.max_samples)


@dataclass(frozen=True)
class RegionConfig(CommonConfig):
    """An experiment that scores predicted regions on a split (Tables 1-3).

    Parameters
    ----------
    split, batch, limit, threshold : str, int, int or None, float
        Split, batch size, sample limit, probability threshold.
    """

    split: str = "test"
    batch: int = 16
    limit: int | None = None
    threshold: float = 0.5

    def __post_init__(self) -> None:
        super().__post_init__()
        self._check_ints(("batch",), 1)
        if self.limit is not None and (not isinstance(self.limit, int) or self.limit < 1):
            self._fail("limit must be >= 1 or null")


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
        The experiment's own ``Config`` (a subclass).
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
