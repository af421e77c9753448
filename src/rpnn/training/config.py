"""Training configuration: :class:`TrainConfig` and its YAML presets.

A preset is a YAML file whose keys are the fields of :class:`TrainConfig`; ``model`` is a
mapping with the fields of :class:`~rpnn.models.base.ModelConfig`. The named presets
(``cpu``, ``paper``) ship inside the package, in ``rpnn/configs/train/``.
:func:`load_preset` reads one by name (or from a path); :meth:`TrainConfig.override`
applies command-line values on top of it.

Examples
--------
>>> cfg = load_preset("cpu").override(model="unet", epochs=2)
>>> cfg.model.name, cfg.epochs, cfg.loss
('unet', 2, 'hybrid')
>>> TrainConfig(model=ModelConfig(name="mpt")).loss
'mpt'
>>> TrainConfig.from_dict(cfg.to_dict()) == cfg
True
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from rpnn.config import check_keys, from_mapping, read_yaml_mapping, shipped_config, shipped_names
from rpnn.errors import ConfigError
from rpnn.maps.encoding import ENCODING_CHANNELS, LABEL_RULES, resolve_mark_radius
from rpnn.models.base import ModelConfig

__all__ = [
    "TrainConfig",
    "default_loss",
    "list_presets",
    "load_preset",
]

#: The folder of the named presets among the shipped configs (``rpnn/configs/train``).
_PRESETS = "train"

#: Fields that may change between an interrupted run and its ``--resume`` without
#: changing the result (``epochs`` may grow to extend a run).
#: ``amp`` and ``channels_last`` are checked through the run's recorded numeric mode
#: instead (:func:`rpnn.training.precision.check_resume`).
RESUMABLE_FIELDS = frozenset(
    {"epochs", "num_workers", "log_every", "device", "in_memory", "amp", "channels_last"}
)

DEVICES = ("auto", "cpu", "cuda")


def default_loss(model_name: str) -> str:
    """The loss preset a model trains with when none is given.

    MPT learns patch labels (its own paper's loss, preset ``"mpt"``); every other model
    uses the paper's hybrid loss (Eq. 9, preset ``"hybrid"``).
    """
    return "mpt" if model_name == "mpt" else "hybrid"


@dataclass(frozen=True)
class TrainConfig:
    """Everything that decides a training run's result (plus a few logistics).

    Parameters
    ----------
    model : ModelConfig
        Which network, its width and variant.
    loss : str or None
        A key of :data:`rpnn.training.losses.LOSS_PRESETS`; ``None`` picks
        :func:`default_loss` for the model (``"mpt"`` for MPT, else ``"hybrid"``).
    resolution : int or None
        Model-side image size (longer side, pixels; see
        :func:`rpnn.maps.encoding.target_shape`); both sides must be divisible by 16.
        ``None`` = map resolution.
    encoding : {"rgb", "channels", "car"}
        Input encoding (:data:`rpnn.maps.encoding.ENCODINGS`); ``model.in_channels`` must
        match it (:data:`~rpnn.maps.encoding.ENCODING_CHANNELS`: 9 for ``"car"``, the
        encoding of a car dataset).
    label : {"soft", "max"}
        How the map-resolution region becomes the label at ``resolution``
        (:data:`rpnn.maps.encoding.LABEL_RULES`): ``"soft"`` (area share, the default)
        or ``"max"`` (any region cell in the pixel: what runs before issue #15 used; a
        ``config.json`` without the field reads as ``"max"``). Deep supervision pools the
        label to each side output by the same rule (mean or max).
    mark_radius_px : float or None
        Start/goal disk radius in pixels of the model input (part of the model-input
        contract: inference encodes with the radius its checkpoint records). ``None``
        (the default, and what a ``config.json`` without the field means) is
        :func:`rpnn.maps.encoding.default_mark_radius`: 1.5 % of the input's longer side,
        about 1.9 px at 128 px.
    symmetries : bool
        Augment training maps with a random one of the eight grid rotations/flips per
        item and epoch (:mod:`rpnn.data.augment`).
    fresh_pairs : float
        Probability per training item and epoch of a fresh start/goal pair on its map,
        with the optimal path and label recomputed by the oracle.
    epochs : int
        Number of passes over the training split.
    batch_size : int
        Samples per optimiser step, per process (the global batch under ``torchrun`` is
        ``batch_size * world_size``).
    lr : float
        Adam's initial (maximum) learning rate.
    weight_decay : float
        Adam's L2 penalty.
    t_0 : int
        Epochs until the first warm restart of
        :class:`torch.optim.lr_scheduler.CosineAnnealingWarmRestarts` (stepped every
        iteration with a fractional epoch).
    t_mult : int
        Factor by which each cosine cycle is longer than the previous one (>= 1).
    eta_min : float
        Learning rate at the bottom of each cycle.
    seed : int
        Seeds the initial weights, the per-epoch data order and dropout.
    num_workers : int
        :class:`~torch.utils.data.DataLoader` worker processes (0 = in the main process).
    in_memory : bool
        Keep every dataset shard in memory (about 16 kB per 256 x 256 sample).
    amp : bool
        Mixed precision: float16 autocast + gradient scaling on CUDA, bfloat16 autocast
        on a CPU with bfloat16 instructions (float32 on one without); losses and metrics
        stay float32 (:mod:`rpnn.training.precision`).
    channels_last : bool
        Keep weights and batches in the channels-last memory format (faster convolutions
        on CPU and CUDA).
    grad_clip : float or None
        Clip the global gradient norm to this value; ``None`` = no clipping.
    log_every : int
        Iterations between rows of ``log.csv``.
    val_every : int
        Epochs between validations (the last epoch is always validated).
    device : {"auto", "cpu", "cuda"}
        ``"auto"`` = CUDA when available.
    """

    model: ModelConfig = field(default_factory=ModelConfig)
    loss: str | None = None
    resolution: int | None = 128
    encoding: str = "rgb"
    label: str = "soft"
    mark_radius_px: float | None = None
    symmetries: bool = False
    fresh_pairs: float = 0.0
    epochs: int = 30
    batch_size: int = 16
    lr: float = 1e-3
    weight_decay: float = 0.0
    t_0: int = 10
    t_mult: int = 2
    eta_min: float = 1e-6
    seed: int = 0
    num_workers: int = 0
    in_memory: bool = True
    amp: bool = True
    channels_last: bool = True
    grad_clip: float | None = None
    log_every: int = 50
    val_every: int = 1
    device: str = "auto"

    def __post_init__(self) -> None:
        if isinstance(self.model, dict):
            object.__setattr__(self, "model", ModelConfig.from_dict(self.model))
        if not isinstance(self.model, ModelConfig):
            raise ConfigError(f"model must be a ModelConfig, got {type(self.model).__name__}")
        if self.loss is None:
            object.__setattr__(self, "loss", default_loss(self.model.name))
        for name in ("epochs", "batch_size", "t_0", "t_mult", "log_every", "val_every"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ConfigError(f"{name} must be a positive integer, got {value!r}")
        if self.resolution is not None and (
            isinstance(self.resolution, bool)
            or not isinstance(self.resolution, int)
            or self.resolution < 16
            or self.resolution % 16
        ):
            raise ConfigError(
                f"resolution must be a multiple of 16 (e.g. 64, 128, 256), got {self.resolution!r}"
            )
        if self.encoding not in ENCODING_CHANNELS:
            raise ConfigError(
                f"unknown encoding {self.encoding!r}; valid: {', '.join(ENCODING_CHANNELS)}"
            )
        channels = ENCODING_CHANNELS[self.encoding]
        if self.model.in_channels != channels:
            raise ConfigError(
                f"encoding {self.encoding!r} has {channels} input channels but the model takes "
                f"{self.model.in_channels}: set model.in_channels: {channels}"
            )
        if self.label not in LABEL_RULES:
            raise ConfigError(f"unknown label rule {self.label!r}; valid: {', '.join(LABEL_RULES)}")
        if self.mark_radius_px is not None:
            try:
                radius = resolve_mark_radius((1, 1), self.mark_radius_px)
            except (TypeError, ValueError):
                raise ConfigError(
                    f"mark_radius_px must be a positive number of pixels or null (the "
                    f"default rule), got {self.mark_radius_px!r}"
                ) from None
            object.__setattr__(self, "mark_radius_px", radius)
        if isinstance(self.fresh_pairs, bool) or not 0.0 <= float(self.fresh_pairs) <= 1.0:
            raise ConfigError(f"fresh_pairs must be in [0, 1], got {self.fresh_pairs!r}")
        object.__setattr__(self, "fresh_pairs", float(self.fresh_pairs))
        if not isinstance(self.num_workers, int) or self.num_workers < 0:
            raise ConfigError(f"num_workers must be >= 0, got {self.num_workers!r}")
        if not self.lr > 0:
            raise ConfigError(f"lr must be positive, got {self.lr!r}")
        if self.weight_decay < 0 or self.eta_min < 0:
            raise ConfigError("weight_decay and eta_min must be >= 0")
        if self.eta_min >= self.lr:
            raise ConfigError(f"eta_min ({self.eta_min}) must be below lr ({self.lr})")
        if self.grad_clip is not None and not self.grad_clip > 0:
            raise ConfigError(f"grad_clip must be positive or null, got {self.grad_clip!r}")
        if self.device not in DEVICES:
            raise ConfigError(f"unknown device {self.device!r}; valid: {', '.join(DEVICES)}")
        for name in ("lr", "weight_decay", "eta_min"):
            object.__setattr__(self, name, float(getattr(self, name)))
        if self.grad_clip is not None:
            object.__setattr__(self, "grad_clip", float(self.grad_clip))

    # ------------------------------------------------------------------ conversion

    def to_dict(self) -> dict:
        """JSON/YAML-ready fields (``model`` as a nested dict)."""
        d = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
        d["model"] = self.model.to_dict()
        return d

    @classmethod
    def from_dict(cls, d: dict) -> TrainConfig:
        """Inverse of :meth:`to_dict`; missing keys take their defaults.

        Raises
        ------
        ConfigError
            On an unknown key (the message lists the valid ones) or a bad value.
        """
        if isinstance(d, Mapping):
            d = {"model": {}, **d}  # a missing model is the default ModelConfig
        return from_mapping(cls, d, "training config", convert={"model": _model_config})

    def override(
        self,
        *,
        model: str | None = None,
        width: int | None = None,
        variant: str | None = None,
        **fields,
    ) -> TrainConfig:
        """A copy with the given (non-``None``) values replaced.

        ``model``, ``width`` and ``variant`` change the :class:`ModelConfig`; the other
        keywords are :class:`TrainConfig` fields. When the model name changes and no
        ``loss`` is given, the loss follows the model's default only if this config used
        the old model's default.
        """
        d = self.to_dict()
        m = d["model"]
        if model is not None and model != m["name"]:
            if "loss" not in fields or fields["loss"] is None:
                if d["loss"] == default_loss(m["name"]):
                    fields["loss"] = default_loss(model)
            m["name"] = model
        if width is not None:
            m["width"] = width
        if variant is not None:
            m["variant"] = variant
        for key, value in fields.items():
            if key not in d:
                raise ConfigError(f"unknown training config key {key!r}")
            if value is not None:
                d[key] = value
        return TrainConfig.from_dict(d)

    def differences(self, other: TrainConfig, ignore=()) -> list[str]:
        """Names of the fields (``model.*`` for the model) that differ from ``other``."""
        a, b = _flat(self.to_dict()), _flat(other.to_dict())
        return sorted(k for k in set(a) | set(b) if k not in ignore and a.get(k) != b.get(k))


def _flat(d: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        if isinstance(v, dict) and k == "model":
            out.update(_flat(v, f"{k}."))
        else:
            out[prefix + k] = v
    return out


def _model_config(value) -> ModelConfig:
    """The ``model`` entry of a training config: a mapping of :class:`ModelConfig` fields."""
    if not isinstance(value, Mapping):
        return value  # a ModelConfig already, or a bad value TrainConfig rejects
    fields = [f.name for f in dataclasses.fields(ModelConfig)]
    model = check_keys(value, fields, "model config")
    return ModelConfig.from_dict({"name": "rpnn", "width": 64, **model})


def list_presets() -> list[str]:
    """Names of the presets shipped in ``rpnn/configs/train``."""
    return shipped_names(_PRESETS)


def load_preset(name_or_path: str | Path) -> TrainConfig:
    """Read a training preset.

    Parameters
    ----------
    name_or_path : str or path
        A preset name (``"cpu"``, ``"paper"``; see :func:`list_presets`) or the path of a
        YAML file with :class:`TrainConfig` keys.

    Returns
    -------
    TrainConfig

    Raises
    ------
    ConfigError
        Unknown preset (the message lists the valid ones), unreadable YAML or bad keys.
    """
    text = str(name_or_path)
    source = Path(text)
    if not (text.endswith((".yaml", ".yml")) or source.is_file()):
        source = shipped_config(_PRESETS, f"{text}.yaml")
        if not source.is_file():
            valid = ", ".join(list_presets()) or "none shipped"
            raise ConfigError(f"unknown training preset {text!r}; valid: {valid} (or a .yaml path)")
    elif not source.is_file():
        raise ConfigError(f"training preset file {source} does not exist")
    data = read_yaml_mapping(source)
    try:
        return TrainConfig.from_dict(data)
    except ConfigError as exc:
        raise ConfigError(f"{source}: {exc}") from None
