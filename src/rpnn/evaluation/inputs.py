"""What an experiment reads: the dataset, each model's checkpoint source, the rows to train.

The nested parts of an experiment config (:mod:`rpnn.evaluation.config`): ``dataset`` is a
:class:`DatasetConfig` mapping, ``models`` maps a model name (``rpnn``, ``unet``, ``need``,
``mpt``) to a :class:`ModelSource` (or just its checkpoint), ``rows`` (Tables 1 and 2) is a
list of :class:`TrainRow` mappings.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

from rpnn.config import check_keys, from_mapping

__all__ = [
    "DatasetConfig",
    "ModelSource",
    "TrainRow",
    "dataset_config",
    "model_sources",
    "train_rows",
]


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
    """One row of Tables 1-3: a model trained with a variant and a loss.

    Parameters
    ----------
    name : str
        Row name.
    model : str
        Model name (:data:`rpnn.models.MODELS`): ``rpnn`` for every row of Tables 1 and 2;
        Table 3's seeded rows also train ``need`` and ``mpt``.
    variant : str
        RPNN variant (:data:`rpnn.models.rpnn.RECIPES`).
    loss : str
        Loss preset (:data:`rpnn.training.losses.LOSS_PRESETS`).
    checkpoint : str
        ``"train"``, ``"bundled"`` (reuse the bundled RPNN, only where it was trained with
        this variant and loss) or a checkpoint path.
    run : str or None
        Run directory under ``runs_dir`` that ``"train"`` trains into (default
        ``<experiment>-<name>``; with the experiment's ``seeds``, ``<run>-s<seed>`` per
        seed). Rows of Tables 1-3 that name the same run (with the same model, variant,
        loss and training preset) share one training: the paper's Table 1 row 5 and
        Table 2 row 1 are one model (``rpnn-bce+dice`` in the shipped configs).
    """

    name: str
    model: str = "rpnn"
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


def model_sources(value) -> Mapping[str, ModelSource]:
    """``models``: model name -> checkpoint source (a string or a :class:`ModelSource` mapping)."""
    out = {}
    for name, src in check_keys(value or {}, {"rpnn", "unet", "need", "mpt"}, "models").items():
        if isinstance(src, str):
            src = {"checkpoint": src}
        if not isinstance(src, ModelSource):
            src = from_mapping(ModelSource, src, f"models.{name}")
        out[name] = src
    return MappingProxyType(out)


def dataset_config(value) -> DatasetConfig:
    return from_mapping(DatasetConfig, value or {}, "dataset")


def train_rows(value) -> tuple[TrainRow, ...]:
    return tuple(from_mapping(TrainRow, r, f"rows[{i}]") for i, r in enumerate(value or []))
