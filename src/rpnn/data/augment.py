"""Training-time augmentation of dataset samples (issue #12): grid symmetries and fresh
start/goal pairs.

:class:`Augmentation` says what to do; :meth:`Augmentation.apply` turns one
:class:`~rpnn.data.Sample` into another with an explicit generator, so a run is
reproducible and a resumed run draws what an uninterrupted one would
(:func:`item_rng` seeds each draw from ``(seed, epoch, index)``).

* **Symmetries**: one of the eight rotations/flips of :mod:`rpnn.maps.transforms`, applied
  to the map, start, goal, optimal path and region alike. The optimal cost, the path (up
  to ties between equally short paths) and the region are invariant, so the transformed
  label is the label of the transformed problem; a test recomputes it with the oracle.
* **Fresh pairs**: with probability ``fresh_pairs``, a new start/goal pair on the same map
  (:func:`rpnn.maps.families.sample_problem` with the dataset's distance rule), its exact
  optimal path (:func:`rpnn.oracle.shortest_path`, about a millisecond at 256 x 256) and
  region (the dataset's label radius), before the symmetry.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from rpnn.data.reader import Sample
from rpnn.errors import ConfigError, InvalidMapError
from rpnn.maps.families import sample_problem
from rpnn.maps.grid import GridMap
from rpnn.maps.transforms import DIHEDRAL, transform_grid, transform_headings, transform_points
from rpnn.oracle import region_mask, shortest_path

__all__ = ["Augmentation", "item_rng", "symmetric"]

_PAIR_ATTEMPTS = 5


def item_rng(seed: int, epoch: int, index: int) -> np.random.Generator:
    """The generator of one item's augmentation: a function of ``(seed, epoch, index)``
    only, so neither worker count nor an interruption changes what is drawn."""
    return np.random.default_rng(np.random.SeedSequence([int(seed), int(epoch), int(index)]))


@dataclass(frozen=True)
class Augmentation:
    """What augmentation a training split gets.

    Attributes
    ----------
    symmetries : bool
        Draw one of the eight grid symmetries per item (uniformly; one of the four that
        keep the shape on a non-square map).
    fresh_pairs : float
        Probability, in ``[0, 1]``, of replacing the stored start/goal pair by a fresh
        one on the same map (oracle recomputed).
    min_distance_fraction : float
        Start-goal distance rule of fresh pairs (:func:`rpnn.maps.families.sample_problem`).
    """

    symmetries: bool = True
    fresh_pairs: float = 0.0
    min_distance_fraction: float = 0.5

    def __post_init__(self) -> None:
        if not 0.0 <= float(self.fresh_pairs) <= 1.0:
            raise ConfigError(f"fresh_pairs must be in [0, 1], got {self.fresh_pairs!r}")
        if not 0.0 < float(self.min_distance_fraction) < 1.0:
            raise ConfigError(
                f"min_distance_fraction must be in (0, 1), got {self.min_distance_fraction!r}"
            )

    @property
    def active(self) -> bool:
        """Whether :meth:`apply` can change a sample."""
        return self.symmetries or self.fresh_pairs > 0

    def apply(self, sample: Sample, rng: np.random.Generator, region_radius: float) -> Sample:
        """An augmented copy of ``sample``.

        Parameters
        ----------
        sample : Sample
        rng : numpy.random.Generator
            The only source of randomness (:func:`item_rng`).
        region_radius : float
            The dataset's label radius (cells), for the labels of fresh pairs.

        Returns
        -------
        Sample
            ``occupancy`` and ``region`` of shape ``(H, W)`` or ``(W, H)``.
        """
        if self.fresh_pairs > 0 and sample.is_car:
            raise ConfigError(
                "fresh_pairs draws point-robot pairs and labels: set fresh_pairs: 0 for a car "
                "dataset (its labels come from Hybrid A* at generation)"
            )
        if self.fresh_pairs > 0 and rng.random() < self.fresh_pairs:
            sample = self._fresh_pair(sample, rng, region_radius)
        if self.symmetries:
            h, w = sample.occupancy.shape
            # A transpose would change a non-square map's shape, and a batch needs one.
            sample = symmetric(sample, int(rng.choice(DIHEDRAL if h == w else DIHEDRAL[:4])))
        return sample

    def _fresh_pair(self, sample: Sample, rng: np.random.Generator, radius: float) -> Sample:
        grid = GridMap(sample.occupancy)
        for _ in range(_PAIR_ATTEMPTS):
            try:
                problem = sample_problem(
                    grid, rng, min_distance_fraction=self.min_distance_fraction
                )
            except InvalidMapError:
                continue
            result = shortest_path(problem)
            return dataclasses.replace(
                sample,
                start_xy=np.asarray(problem.start, dtype=np.float64),
                goal_xy=np.asarray(problem.goal, dtype=np.float64),
                cost=float(result.cost),
                path_xy=result.path_xy,
                region=region_mask(sample.occupancy, result.path_xy, radius),
            )
        return sample  # a map too cramped for the distance rule keeps its stored pair


def symmetric(sample: Sample, k: int) -> Sample:
    """``sample`` under grid symmetry ``k`` (:mod:`rpnn.maps.transforms`)."""
    if k == 0:
        return sample
    shape = sample.occupancy.shape
    car = {}
    if sample.is_car:  # headings turn with the map
        car = {
            "start_theta": float(transform_headings(sample.start_theta, k)),
            "goal_theta": float(transform_headings(sample.goal_theta, k)),
            "path_theta": transform_headings(sample.path_theta, k),
        }
    return dataclasses.replace(
        sample,
        occupancy=transform_grid(sample.occupancy, k),
        region=transform_grid(sample.region, k),
        start_xy=transform_points(sample.start_xy, shape, k),
        goal_xy=transform_points(sample.goal_xy, shape, k),
        path_xy=transform_points(sample.path_xy, shape, k),
        **car,
    )
