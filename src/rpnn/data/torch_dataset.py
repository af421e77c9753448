"""A PyTorch view of a CEMP dataset at any model resolution: :class:`RegionDataset`.

Each item is a dict of tensors that :func:`torch.utils.data.default_collate` batches
as-is (no custom ``collate_fn``):

=============  ===================================  ==========================================
key            item                                 batch of ``B``
=============  ===================================  ==========================================
``"input"``    float32 tensor (3, H', W'), [0, 1]   (B, 3, H', W')
``"label"``    float32 tensor (1, H', W'), [0, 1]   (B, 1, H', W')
``"index"``    int (global sample index)            int64 tensor (B,)
=============  ===================================  ==========================================

The map-resolution label is not part of an item (it would make every batch carry an
``(H, W)`` array); read it with :meth:`RegionDataset.sample`.

Resolution, input encodings and label resampling are the model-input contract of
:mod:`rpnn.maps.encoding` (:func:`~rpnn.maps.encoding.target_shape`,
:data:`~rpnn.maps.encoding.ENCODINGS`, :data:`~rpnn.maps.encoding.LABEL_RULES`); its
docstring states the rules. A training split may be augmented (:mod:`rpnn.data.augment`):
call :meth:`RegionDataset.set_epoch` at the start of every epoch so each epoch draws anew.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch.utils.data import Dataset

from rpnn.data.augment import Augmentation, item_rng
from rpnn.data.reader import CempDataset, Sample
from rpnn.errors import ConfigError
from rpnn.maps.encoding import (
    CAR_ENCODINGS,
    check_encoding,
    check_label_rule,
    encode_input,
    label_at,
    resolve_mark_radius,
    target_shape,
)

__all__ = ["RegionDataset"]


class RegionDataset(Dataset):
    """Model inputs and region labels of one split of a CEMP dataset, at any resolution.

    Parameters
    ----------
    root_or_dataset : path or CempDataset
        A finished dataset directory, or an open :class:`~rpnn.data.CempDataset`.
    split : {"train", "val", "test"} or None
        Which samples; ``None`` = all of them, in index order.
    resolution : None, int or (int, int)
        Model-side shape (see :func:`~rpnn.maps.encoding.target_shape`): ``None`` = map
        shape, an int ``R`` gives ``(R, R)`` for square maps (longer side ``R`` otherwise),
        a pair is ``(H', W')``.
    encoding : {"rgb", "channels", "car"}
        Input encoding (see :mod:`rpnn.maps.encoding`); ``"car"`` for a car dataset
        (its items' inputs are ``(9, H', W')``), one of the others for a point dataset.
    in_memory : bool
        Passed to :class:`~rpnn.data.CempDataset` when ``root_or_dataset`` is a path;
        ignored for an already open dataset.
    transform : callable, optional
        ``transform(item) -> item`` applied to each item dict (e.g. augmentation); it
        must keep the keys and shapes that batching needs.
    label : {"soft", "max"}
        How the map-resolution region becomes the label at the model's shape
        (:data:`rpnn.maps.encoding.LABEL_RULES`).
    augment : Augmentation, optional
        Augmentation of every item (:mod:`rpnn.data.augment`); ``None`` = none.
    seed : int
        Seed of the augmentation draws (with the epoch and the sample index).
    mark_radius : float or None
        Start/goal disk radius in pixels of the input (a run's ``mark_radius_px``);
        ``None`` = :func:`~rpnn.maps.encoding.default_mark_radius` of ``shape``.

    Attributes
    ----------
    dataset : CempDataset
    indices : ndarray of shape (n,), int64
        Global indices of this split; item ``i`` is sample ``indices[i]``.
    map_shape : (int, int)
        ``(H, W)``.
    shape : (int, int)
        ``(H', W')``.
    mark_radius : float
        The disk radius the inputs are drawn with, in pixels.

    Raises
    ------
    ValueError
        Unknown ``encoding``, bad ``resolution`` or ``mark_radius``.
    DatasetError
        Not a finished dataset, or unknown ``split``.

    Notes
    -----
    Each item is a dict ``{"input": (3, H', W') float32, "label": (1, H', W') float32,
    "index": int}``; the default collate batches it to ``(B, 3, H', W')``,
    ``(B, 1, H', W')`` and ``(B,)``. It pickles (for DataLoader workers started with
    ``spawn``): the dataset is reopened from its directory.

    Examples
    --------
    >>> ds = RegionDataset("data/cemp", split="train", resolution=128)  # doctest: +SKIP
    >>> ds[0]["input"].shape, ds[0]["label"].shape  # doctest: +SKIP
    (torch.Size([3, 128, 128]), torch.Size([1, 128, 128]))
    """

    def __init__(
        self,
        root_or_dataset: str | Path | CempDataset,
        split: str | None = "train",
        resolution=None,
        encoding: str = "rgb",
        in_memory: bool = False,
        transform: Callable[[dict], dict] | None = None,
        label: str = "soft",
        augment: Augmentation | None = None,
        seed: int = 0,
        mark_radius: float | None = None,
    ):
        check_encoding(encoding)
        self.label = check_label_rule(label)
        self.augment = augment if augment is not None and augment.active else None
        self.seed = int(seed)
        self.epoch = 0
        if isinstance(root_or_dataset, CempDataset):
            self.dataset = root_or_dataset
        else:
            self.dataset = CempDataset(root_or_dataset, in_memory=in_memory)
        self.in_memory = in_memory
        self.split = split
        self.encoding = encoding
        self.transform = transform
        self.map_shape: tuple[int, int] = tuple(self.dataset.shape)  # type: ignore[assignment]
        self.shape = target_shape(self.map_shape, resolution)
        self.mark_radius = resolve_mark_radius(self.shape, mark_radius)
        self._radius = float(self.dataset.manifest.get("params", {}).get("region_radius") or 0)
        car_data = self.dataset.car is not None
        if car_data != (encoding in CAR_ENCODINGS):
            raise ConfigError(
                f"{self.dataset.root} is a {'car' if car_data else 'point-robot'} dataset but "
                f"encoding {encoding!r} is for {'car' if not car_data else 'point'} problems; "
                f"use encoding: {'car' if car_data else 'rgb'}"
            )
        if split is None:
            self.indices = np.arange(len(self.dataset), dtype=np.int64)
        else:
            self.indices = self.dataset.split_indices(split)

    def __len__(self) -> int:
        return len(self.indices)

    def __repr__(self) -> str:
        return (
            f"RegionDataset({str(self.dataset.root)!r}, split={self.split!r}, n={len(self)}, "
            f"shape={self.shape}, encoding={self.encoding!r})"
        )

    def _global(self, i: int) -> int:
        n = len(self)
        i = int(i)
        if not -n <= i < n:
            raise IndexError(f"item {i} out of range; split {self.split!r} has {n} samples")
        return int(self.indices[i])

    def sample(self, i: int) -> Sample:
        """The full-resolution :class:`~rpnn.data.Sample` behind item ``i``."""
        return self.dataset[self._global(i)]

    def set_epoch(self, epoch: int) -> None:
        """Choose the epoch whose augmentation draws :meth:`__getitem__` returns."""
        self.epoch = int(epoch)

    def augmented(self, i: int) -> Sample:
        """The map-resolution :class:`~rpnn.data.Sample` item ``i`` is encoded from: the
        stored sample, augmented when this dataset has an :class:`Augmentation`."""
        s = self.sample(i)
        if self.augment is None:
            return s
        return self.augment.apply(s, item_rng(self.seed, self.epoch, s.index), self._radius)

    def __getitem__(self, i: int) -> dict[str, Any]:
        s = self.augmented(i)
        if s.is_car:
            x = encode_input(
                s.occupancy, s.start_pose, s.goal_pose, self.shape, self.encoding,
                self.mark_radius, turning_radius=s.turning_radius, reverse=s.reverse,
            )  # fmt: skip
        else:
            x = encode_input(
                s.occupancy, s.start_xy, s.goal_xy, self.shape, self.encoding, self.mark_radius
            )
        y = label_at(s.region, self.shape, self.label)
        item = {
            "input": torch.from_numpy(x),
            "label": torch.from_numpy(y)[None],
            "index": s.index,
        }
        if self.transform is not None:
            item = self.transform(item)
        return item
