"""Samplers: the only thing that tells the RRT* variants apart.

A sampler is a small frozen object; :meth:`Sampler.bind` prepares it for one problem and
returns a :class:`BoundSampler` whose ``draw(rng, n, c_best)`` returns ``n`` points in free
space, given the cost ``c_best`` of the best solution so far (``inf`` before the first).
All sampling is vectorised NumPy with the ``rng`` passed in.

=========================  ===========================================================
sampler                    planner
=========================  ===========================================================
``UniformSampler``         RRT* (optional goal bias)
``RegionSampler``          the paper's RPNN-RRT*, NEED-RRT*, MPT-RRT* (§3.3, bias ``b_h``)
``InformedSampler``        Informed RRT* (Gammell et al. 2014)
``RegionInformedSampler``  region samples restricted to the informed set (new here)
=========================  ===========================================================

The samplers that mix a guide with a base sampler (``ProbabilitySampler``,
``GuidedSampler`` and its share schedules) are :mod:`rpnn.planning.guided_sampling`.

"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from rpnn.errors import ConfigError, InvalidProblemError
from rpnn.maps.grid import PlanningProblem

#: Default probability of a region sample (``b_h``); swept in benchmarks/sweep_bias.py.
DEFAULT_BIAS = 0.9
#: Probability at or above which a cell is in the region (as the inference layer thresholds).
REGION_THRESHOLD = 0.5
_MAX_REJECTION_ROUNDS = 64


class BoundSampler(Protocol):
    def draw(self, rng: np.random.Generator, n: int, c_best: float) -> np.ndarray:
        """``n`` free points, ndarray of shape (n, 2), float64."""


class Sampler(Protocol):
    name: str

    def bind(self, problem: PlanningProblem) -> BoundSampler: ...


def _points_in_cells(rng: np.random.Generator, cells_rc: np.ndarray, n: int) -> np.ndarray:
    """Uniform points inside uniformly chosen cells: uniform over their union."""
    pick = cells_rc[rng.integers(0, len(cells_rc), size=n)]
    u = rng.random((n, 2))
    return np.stack([pick[:, 1] + u[:, 0], pick[:, 0] + u[:, 1]], axis=1)


def _is_free(occ: np.ndarray, pts: np.ndarray) -> np.ndarray:
    h, w = occ.shape
    x, y = pts[:, 0], pts[:, 1]
    inside = (x > 0) & (x < w) & (y > 0) & (y < h)
    r = np.clip(y.astype(np.int64), 0, h - 1)
    c = np.clip(x.astype(np.int64), 0, w - 1)
    return inside & ~occ[r, c]


@dataclass(frozen=True)
class _Ellipse:
    """The informed set {x : |x - start| + |x - goal| <= c} (a 2-D prolate spheroid)."""

    start: np.ndarray
    goal: np.ndarray

    def axes(self, c: float) -> tuple[float, float]:
        d = float(np.hypot(*(self.goal - self.start)))
        return c / 2.0, float(np.sqrt(max(c * c - d * d, 0.0))) / 2.0

    def area(self, c: float) -> float:
        a, b = self.axes(c)
        return float(np.pi * a * b)

    def sample(self, rng: np.random.Generator, n: int, c: float) -> np.ndarray:
        a, b = self.axes(c)
        r = np.sqrt(rng.random(n))
        t = rng.random(n) * 2.0 * np.pi
        ex, ey = a * r * np.cos(t), b * r * np.sin(t)
        u = (self.goal - self.start) / np.hypot(*(self.goal - self.start))
        centre = 0.5 * (self.start + self.goal)
        return np.stack(
            [centre[0] + u[0] * ex - u[1] * ey, centre[1] + u[1] * ex + u[0] * ey], axis=1
        )

    def contains(self, pts: np.ndarray, c: float) -> np.ndarray:
        return np.hypot(*(pts - self.start).T) + np.hypot(*(pts - self.goal).T) <= c

    def half_extent(self, c: float) -> tuple[float, float]:
        """Half width and half height of the set's axis-aligned bounding box."""
        a, b = self.axes(c)
        d = self.goal - self.start
        n = float(np.hypot(*d))
        cos, sin = (d / n) if n > 0 else (1.0, 0.0)
        return (
            float(np.sqrt((a * cos) ** 2 + (b * sin) ** 2)),
            float(np.sqrt((a * sin) ** 2 + (b * cos) ** 2)),
        )

    def cells_within(self, cells_rc: np.ndarray, c: float) -> np.ndarray:
        """Which of ``cells_rc`` (row-major sorted, ``(N, 2)``) have their centre in the
        set of cost ``c``: a bool mask, the exact test run only inside the bounding box
        (the rows by bisection, the sort makes them one slice)."""
        hx, hy = self.half_extent(c)
        cx, cy = 0.5 * (self.start + self.goal)
        rows = cells_rc[:, 0]
        lo = int(np.searchsorted(rows, cy - hy - 0.5, side="left"))
        hi = int(np.searchsorted(rows, cy + hy - 0.5, side="right"))
        keep = np.zeros(len(cells_rc), dtype=bool)
        part = cells_rc[lo:hi]
        near = np.abs(part[:, 1] + 0.5 - cx) <= hx
        idx = np.flatnonzero(near)
        centres = part[idx][:, ::-1] + 0.5
        keep[lo + idx[self.contains(centres, c)]] = True
        return keep


def _rejection(rng, n: int, propose, accept, fallback) -> np.ndarray:
    """Draw ``n`` points by proposing and accepting; top up from ``fallback`` if stuck."""
    out = []
    have = 0
    for _ in range(_MAX_REJECTION_ROUNDS):
        pts = propose(rng, max(2 * (n - have), 8))
        pts = pts[accept(pts)]
        out.append(pts[: n - have])
        have += len(out[-1])
        if have == n:
            return np.concatenate(out)
    out.append(fallback(rng, n - have))
    return np.concatenate(out)


@dataclass(frozen=True)
class _BoundUniform:
    free_rc: np.ndarray
    goal: np.ndarray
    goal_bias: float

    def draw(self, rng, n, c_best):
        pts = _points_in_cells(rng, self.free_rc, n)
        if self.goal_bias > 0:
            pts[rng.random(n) < self.goal_bias] = self.goal
        return pts


@dataclass(frozen=True)
class UniformSampler:
    """Uniform over free space, with probability ``goal_bias`` the goal itself.

    Parameters
    ----------
    goal_bias : float
        In ``[0, 1)``.
    """

    goal_bias: float = 0.0
    name: str = field(default="uniform", init=False)

    def __post_init__(self) -> None:
        if not 0.0 <= self.goal_bias < 1.0:
            raise ConfigError(f"goal_bias must be in [0, 1), got {self.goal_bias}")

    def bind(self, problem: PlanningProblem) -> _BoundUniform:
        return _BoundUniform(problem.map.free_cells(), problem.goal, self.goal_bias)


def as_mask(region) -> np.ndarray:
    """A region as a bool mask: a mask as it is, probabilities ``>= REGION_THRESHOLD``."""
    region = np.asarray(region)
    return region if region.dtype == bool else region >= REGION_THRESHOLD


def _region_cells(problem: PlanningProblem, mask) -> np.ndarray:
    mask = as_mask(mask)
    if mask.shape != problem.map.shape:
        raise InvalidProblemError(
            f"region mask has shape {mask.shape} but the map is {problem.map.shape}; "
            "upsample the prediction to the map resolution first"
        )
    cells = np.argwhere(mask & ~problem.map.occupancy)
    if len(cells) == 0:
        raise InvalidProblemError(
            "the region mask holds no free cell; use a uniform planner or a better region"
        )
    return cells


@dataclass(frozen=True)
class _BoundRegion:
    free_rc: np.ndarray
    region_rc: np.ndarray
    bias: float

    def draw(self, rng, n, c_best):
        pts = _points_in_cells(rng, self.free_rc, n)
        in_region = rng.random(n) < self.bias
        k = int(in_region.sum())
        if k:
            pts[in_region] = _points_in_cells(rng, self.region_rc, k)
        return pts


@dataclass(frozen=True, eq=False)
class RegionSampler:
    """With probability ``bias`` (``b_h``) a uniform point in a uniformly chosen region
    cell, else a uniform free-space sample (paper §3.3).

    Parameters
    ----------
    mask : ndarray of shape (H, W), bool
        Promising region at map resolution (probabilities are thresholded at
        :data:`REGION_THRESHOLD`).
    bias : float
        ``b_h`` in ``[0, 1]``.
    """

    mask: np.ndarray
    bias: float = DEFAULT_BIAS
    name: str = field(default="region", init=False)

    def __post_init__(self) -> None:
        if not 0.0 <= self.bias <= 1.0:
            raise ConfigError(f"region bias b_h must be in [0, 1], got {self.bias}")

    def bind(self, problem: PlanningProblem) -> _BoundRegion:
        return _BoundRegion(problem.map.free_cells(), _region_cells(problem, self.mask), self.bias)


@dataclass(frozen=True)
class _BoundInformed:
    occ: np.ndarray
    free_rc: np.ndarray
    ellipse: _Ellipse

    def uniform(self, rng, n):
        return _points_in_cells(rng, self.free_rc, n)

    def draw(self, rng, n, c_best):
        if not np.isfinite(c_best):
            return self.uniform(rng, n)
        e = self.ellipse
        if e.area(c_best) <= len(self.free_rc):  # free area in cells
            return _rejection(
                rng,
                n,
                lambda g, m: e.sample(g, m, c_best),
                lambda p: _is_free(self.occ, p),
                self.uniform,
            )
        return _rejection(rng, n, self.uniform, lambda p: e.contains(p, c_best), self.uniform)


@dataclass(frozen=True)
class InformedSampler:
    """Informed sampling (Gammell et al. 2014): uniform over free space until a solution
    of cost ``c_best`` exists, then uniform over the free part of the ellipse with foci
    start and goal and transverse diameter ``c_best`` (the only points that can improve
    it). Draws from whichever of the ellipse and free space is smaller and rejects."""

    name: str = field(default="informed", init=False)

    def bind(self, problem: PlanningProblem) -> _BoundInformed:
        occ = problem.map.occupancy
        return _BoundInformed(occ, problem.map.free_cells(), _Ellipse(problem.start, problem.goal))


@dataclass(frozen=True)
class _BoundRegionInformed:
    informed: _BoundInformed
    region_rc: np.ndarray
    bias: float

    def draw(self, rng, n, c_best):
        pts = self.informed.draw(rng, n, c_best)
        in_region = rng.random(n) < self.bias
        k = int(in_region.sum())
        if not k:
            return pts
        if np.isfinite(c_best):
            e = self.informed.ellipse
            pts[in_region] = _rejection(
                rng,
                k,
                lambda g, m: _points_in_cells(g, self.region_rc, m),
                lambda p: e.contains(p, c_best),
                lambda g, m: self.informed.draw(g, m, c_best),
            )
        else:
            pts[in_region] = _points_in_cells(rng, self.region_rc, k)
        return pts


@dataclass(frozen=True, eq=False)
class RegionInformedSampler:
    """Region samples restricted to the informed set once a solution exists.

    With probability ``bias`` a uniform point of ``region ∩ ellipse`` (the whole region
    before the first solution), else an informed sample. A combination none of the
    published planners offers.

    Parameters
    ----------
    mask : ndarray of shape (H, W), bool
    bias : float
        ``b_h`` in ``[0, 1]``.
    """

    mask: np.ndarray
    bias: float = DEFAULT_BIAS
    name: str = field(default="region-informed", init=False)

    def __post_init__(self) -> None:
        if not 0.0 <= self.bias <= 1.0:
            raise ConfigError(f"region bias b_h must be in [0, 1], got {self.bias}")

    def bind(self, problem: PlanningProblem) -> _BoundRegionInformed:
        return _BoundRegionInformed(
            InformedSampler().bind(problem), _region_cells(problem, self.mask), self.bias
        )
