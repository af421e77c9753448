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
``ProbabilitySampler``     density ``p^gamma`` of a probability map, informed once solved
``GuidedSampler``          a guide and a base sampler, the guide's share by a schedule
                           (:class:`FixedShare`, :class:`AdaptiveShare`)
=========================  ===========================================================

The robust neural planners (:mod:`rpnn.guided`) sample with
``GuidedSampler(ProbabilitySampler(p), InformedSampler(), AdaptiveShare(b_h))``: every
batch of samples comes from the probability map with the schedule's share, else from
the informed sampler; the share falls when guided batches stop paying and rises when
they pay again (:class:`AdaptiveShare`).
"""

from __future__ import annotations

import math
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
        free = np.argwhere(~problem.map.occupancy)
        return _BoundUniform(free, problem.goal, self.goal_bias)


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
        free = np.argwhere(~problem.map.occupancy)
        return _BoundRegion(free, _region_cells(problem, self.mask), self.bias)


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
        return _BoundInformed(occ, np.argwhere(~occ), _Ellipse(problem.start, problem.goal))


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


# ----------------------------------------------------------------- probability map


def _weights(problem: PlanningProblem, prob, gamma: float) -> tuple[np.ndarray, np.ndarray]:
    """Free cells with positive weight ``p^gamma`` and the cumulative weights."""
    p = np.asarray(prob, dtype=np.float64)
    if p.shape != problem.map.shape:
        raise InvalidProblemError(
            f"probability map has shape {p.shape} but the map is {problem.map.shape}; "
            "upsample the prediction to the map resolution first"
        )
    if not (np.all(np.isfinite(p)) and p.min(initial=0.0) >= 0.0 and p.max(initial=0.0) <= 1.0):
        raise InvalidProblemError("probabilities must lie in [0, 1] (a sigmoid output)")
    w = np.where(problem.map.occupancy, 0.0, p**gamma)
    cells = np.argwhere(w > 0)
    return cells, np.cumsum(w[cells[:, 0], cells[:, 1]])


@dataclass
class _BoundProbability:
    cells_rc: np.ndarray
    cum: np.ndarray
    informed: _BoundInformed
    #: proposal cells for the informed set of ``proposal_cost`` (a superset of the cells
    #: meeting every smaller ellipse), refreshed when the ellipse has halved
    proposal_cost: float = math.inf
    proposal_rc: np.ndarray | None = None
    proposal_cum: np.ndarray | None = None

    def _weighted(self, rng, cells_rc, cum, n):
        pick = cells_rc[np.searchsorted(cum, rng.random(n) * cum[-1], side="right")]
        u = rng.random((n, 2))
        return np.stack([pick[:, 1] + u[:, 0], pick[:, 0] + u[:, 1]], axis=1)

    def _refresh(self, c_best: float) -> None:
        e = self.informed.ellipse
        if self.proposal_rc is None:
            self.proposal_rc, self.proposal_cum = self.cells_rc, self.cum
        elif e.area(c_best) > 0.5 * e.area(self.proposal_cost):
            return
        # a point of a cell lies within sqrt(1/2) of its centre, which moves the sum of the
        # distances to the foci by at most sqrt(2); a smaller ellipse's cells are among the
        # last proposal's
        centres = self.proposal_rc[:, ::-1] + 0.5
        keep = e.contains(centres, c_best + math.sqrt(2.0))
        weights = np.diff(self.proposal_cum, prepend=0.0)[keep]
        self.proposal_cost = c_best
        self.proposal_rc = self.proposal_rc[keep]
        self.proposal_cum = np.cumsum(weights)

    def draw(self, rng, n, c_best):
        if len(self.cells_rc) == 0:
            return self.informed.draw(rng, n, c_best)
        if not np.isfinite(c_best):
            return self._weighted(rng, self.cells_rc, self.cum, n)
        self._refresh(c_best)
        if len(self.proposal_rc) == 0:
            return self.informed.draw(rng, n, c_best)
        e = self.informed.ellipse
        return _rejection(
            rng,
            n,
            lambda g, m: self._weighted(g, self.proposal_rc, self.proposal_cum, m),
            lambda pts: e.contains(pts, c_best),
            lambda g, m: self.informed.draw(g, m, c_best),
        )


@dataclass(frozen=True, eq=False)
class ProbabilitySampler:
    """Samples whose density follows a probability map: a free cell is chosen with
    probability proportional to ``p^gamma``, the point uniformly inside it. Once a
    solution of cost ``c_best`` exists, the same density restricted to the informed set
    (points that can improve it); where that holds no weight, informed samples.

    Parameters
    ----------
    prob : ndarray of shape (H, W), float in [0, 1] (or bool)
        Region probability at map resolution (e.g. :meth:`rpnn.inference.RegionPredictor.
        probabilities`); a bool mask samples its cells uniformly.
    gamma : float
        Sharpening exponent (> 0): larger concentrates on the confident cells.
    """

    prob: np.ndarray
    gamma: float = 2.0
    name: str = field(default="probability", init=False)

    def __post_init__(self) -> None:
        if not self.gamma > 0:
            raise ConfigError(f"gamma must be > 0, got {self.gamma}")

    def bind(self, problem: PlanningProblem) -> _BoundProbability:
        cells, cum = _weights(problem, self.prob, self.gamma)
        return _BoundProbability(cells, cum, InformedSampler().bind(problem))


# ------------------------------------------------------------- guide and base, scheduled


@dataclass(frozen=True)
class FixedShare:
    """The guide's share of the batches is ``share`` throughout (the paper's ``b_h``)."""

    share: float = DEFAULT_BIAS

    def __post_init__(self) -> None:
        if not 0.0 <= self.share <= 1.0:
            raise ConfigError(f"share must be in [0, 1], got {self.share}")

    def start(self) -> _FixedState:
        return _FixedState(self.share)


@dataclass
class _FixedState:
    value: float

    def share(self) -> float:
        return self.value

    def update(self, guided: bool, before: float, after: float, n: int) -> None:
        pass


@dataclass(frozen=True)
class AdaptiveShare:
    """A guide's share that falls when guidance stops paying and rises when it pays.

    Guidance *pays* when a batch drawn from the guide finds the first solution or lowers
    the best cost by at least the fraction ``gain`` (refining a solution in the wrong
    place lowers it by less and less, and then no longer counts). With ``s`` the samples
    drawn since it last paid (since the start, at first) and ``n`` the samples drawn in
    all, the share of the next batch is::

        min(max(high * 2^(-max(s - patience, 0) / half_life), low),
            high * horizon / max(n, horizon))

    It stays at ``high`` for ``patience`` samples, halves every ``half_life`` samples
    after that down to ``low`` (the guide keeps a chance to pay again, and then the share
    is back at ``high``), and beyond ``horizon`` samples never exceeds ``high horizon / n``
    whatever happens: at most ``O(log n)`` of the first ``n`` samples are guided, so the
    planner's samples become those of its base sampler as ``n`` grows
    (docs/theory.md, "the floor").

    The defaults were chosen on CEMP validation problems, off-distribution maps and wrong
    regions (``benchmarks/robust_guidance.py``; BENCHMARKS.md, "Robust guidance").

    Parameters
    ----------
    high : float
        Share while guidance pays (the paper's ``b_h``), in ``[0, 1)``.
    low : float
        Floor of the share while it does not, in ``[0, high]``.
    patience, half_life, horizon : int
        In samples (>= 1).
    gain : float
        Smallest relative cost decrease that counts as paying, in ``[0, 1)``.
    """

    high: float = DEFAULT_BIAS
    low: float = 0.2
    patience: int = 1500
    half_life: int = 500
    horizon: int = 5000
    gain: float = 0.01

    def __post_init__(self) -> None:
        if not 0.0 <= self.high < 1.0:
            raise ConfigError(f"high share must be in [0, 1) (keep base samples), got {self.high}")
        if not 0.0 <= self.low <= self.high:
            raise ConfigError(f"low share must be in [0, high = {self.high}], got {self.low}")
        for name in ("patience", "half_life", "horizon"):
            if getattr(self, name) < 1:
                raise ConfigError(f"{name} must be at least 1 sample, got {getattr(self, name)}")
        if not 0.0 <= self.gain < 1.0:
            raise ConfigError(f"gain must be in [0, 1), got {self.gain}")

    def start(self) -> _AdaptiveState:
        return _AdaptiveState(self)

    def share_at(self, since_paid: int, drawn: int) -> float:
        """The share after ``since_paid`` samples without pay, ``drawn`` in all."""
        over = max(since_paid - self.patience, 0) / self.half_life
        decayed = max(self.high * 2.0**-over, self.low)
        return min(decayed, self.high * self.horizon / max(drawn, self.horizon))


@dataclass
class _AdaptiveState:
    schedule: AdaptiveShare
    since_paid: int = 0
    drawn: int = 0

    def share(self) -> float:
        return self.schedule.share_at(self.since_paid, self.drawn)

    def update(self, guided: bool, before: float, after: float, n: int) -> None:
        self.drawn += n
        paid = guided and after < before * (1.0 - self.schedule.gain)  # inf: a first solution
        self.since_paid = 0 if paid else self.since_paid + n


@dataclass
class _BoundGuided:
    guide: BoundSampler
    base: BoundSampler
    state: _FixedState | _AdaptiveState
    last: tuple[bool, int, float] | None = None  # (guided, n, c_best before) of the last batch

    def draw(self, rng, n, c_best):
        if self.last is not None:
            guided, m, before = self.last
            self.state.update(guided, before, c_best, m)
        share = self.state.share()
        guided = bool(rng.random() < share)
        self.last = (guided, n, c_best)
        return (self.guide if guided else self.base).draw(rng, n, c_best)


@dataclass(frozen=True, eq=False)
class GuidedSampler:
    """Each batch from ``guide`` with the schedule's share, else from ``base``.

    Whole batches, not single samples, go to one source, so the cost change during a
    batch (the ``c_best`` the next draw sees) is credited to the source that drew it.

    Parameters
    ----------
    guide : Sampler
        The learned guidance (e.g. :class:`ProbabilitySampler`).
    base : Sampler
        What the planner samples without guidance (e.g. :class:`InformedSampler`).
    schedule : FixedShare or AdaptiveShare
        The guide's share of the batches.
    """

    guide: Sampler
    base: Sampler = field(default_factory=lambda: InformedSampler())
    schedule: FixedShare | AdaptiveShare = field(default_factory=AdaptiveShare)
    name: str = field(default="guided", init=False)

    def bind(self, problem: PlanningProblem) -> _BoundGuided:
        return _BoundGuided(
            self.guide.bind(problem), self.base.bind(problem), self.schedule.start()
        )
