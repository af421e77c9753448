"""Guided sampling: a probability map as a sampler, and a guide mixed with a base sampler.

=========================  ===========================================================
sampler                    what it draws
=========================  ===========================================================
``ProbabilitySampler``     density ``p^gamma`` of a probability map, informed once solved
``GuidedSampler``          a guide and a base sampler, the guide's share by a schedule
                           (:class:`FixedShare`, :class:`AdaptiveShare`)
=========================  ===========================================================

The robust neural planners (:mod:`rpnn.guided`) sample with
``GuidedSampler(ProbabilitySampler(p), InformedSampler(), AdaptiveShare(b_h))``: every
batch of samples comes from the probability map with the schedule's share, else from
the informed sampler; the share falls when guided batches stop paying and rises when
they pay again (:class:`AdaptiveShare`). Why that keeps RRT*'s guarantees: docs/theory.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from rpnn.errors import ConfigError, InvalidProblemError
from rpnn.maps.grid import PlanningProblem
from rpnn.planning.samplers import (
    DEFAULT_BIAS,
    BoundSampler,
    InformedSampler,
    Sampler,
    _BoundInformed,
    _rejection,
)

__all__ = ["AdaptiveShare", "FixedShare", "GuidedSampler", "ProbabilitySampler"]


def _weights(problem: PlanningProblem, prob, gamma: float) -> tuple[np.ndarray, np.ndarray]:
    """Free cells with positive weight ``p^gamma`` and the cumulative weights."""
    p = np.asarray(prob)
    if p.shape != problem.map.shape:
        raise InvalidProblemError(
            f"probability map has shape {p.shape} but the map is {problem.map.shape}; "
            "upsample the prediction to the map resolution first"
        )
    if not (np.all(np.isfinite(p)) and p.min(initial=0.0) >= 0.0 and p.max(initial=0.0) <= 1.0):
        raise InvalidProblemError("probabilities must lie in [0, 1] (a sigmoid output)")
    free = problem.map.free_cells()  # row-major, as argwhere over the grid would give them
    flat = free[:, 0] * p.shape[1] + free[:, 1]
    w = np.ravel(p).take(flat).astype(np.float64)
    w = w * w if gamma == 2.0 else w**gamma  # the robust planner's p^2, without pow
    keep = w > 0
    return free[keep], np.cumsum(w[keep])


@dataclass
class _BoundProbability:
    cells_rc: np.ndarray
    cum: np.ndarray
    informed: _BoundInformed
    #: proposal cells for the informed set of ``proposal_cost`` (a superset of the cells
    #: meeting every smaller ellipse); narrowed when the last batch accepted less than
    #: :data:`_MIN_ACCEPTANCE` of its proposals and the ellipse has shrunk since
    proposal_cost: float = math.inf
    proposal_rc: np.ndarray | None = None
    proposal_cum: np.ndarray | None = None
    acceptance: float = 1.0

    def _weighted(self, rng, cells_rc, cum, n):
        pick = cells_rc[np.searchsorted(cum, rng.random(n) * cum[-1], side="right")]
        u = rng.random((n, 2))
        return np.stack([pick[:, 1] + u[:, 0], pick[:, 0] + u[:, 1]], axis=1)

    def _refresh(self, c_best: float) -> None:
        if self.proposal_rc is None:
            self.proposal_rc, self.proposal_cum = self.cells_rc, self.cum
        if self.acceptance >= _MIN_ACCEPTANCE or c_best >= self.proposal_cost:
            return  # the guide's mass lies mostly inside: narrowing would cost more than it saves
        # a point of a cell lies within sqrt(1/2) of its centre, which moves the sum of the
        # distances to the foci by at most sqrt(2); a smaller ellipse's cells are among the
        # last proposal's
        keep = self.informed.ellipse.cells_within(self.proposal_rc, c_best + math.sqrt(2.0))
        weights = np.diff(self.proposal_cum, prepend=0.0)[keep]
        self.proposal_cost = c_best
        self.proposal_rc = self.proposal_rc[keep]
        self.proposal_cum = np.cumsum(weights)
        self.acceptance = 1.0

    def draw(self, rng, n, c_best):
        if len(self.cells_rc) == 0:
            return self.informed.draw(rng, n, c_best)
        if not np.isfinite(c_best):
            return self._weighted(rng, self.cells_rc, self.cum, n)
        self._refresh(c_best)
        if len(self.proposal_rc) == 0:
            return self.informed.draw(rng, n, c_best)
        e = self.informed.ellipse
        tally = [0, 0]  # proposed, inside

        def propose(g, m):
            tally[0] += m
            return self._weighted(g, self.proposal_rc, self.proposal_cum, m)

        def accept(pts):
            inside = e.contains(pts, c_best)
            tally[1] += int(inside.sum())
            return inside

        out = _rejection(rng, n, propose, accept, lambda g, m: self.informed.draw(g, m, c_best))
        self.acceptance = tally[1] / max(tally[0], 1)
        return out


#: Below this share of proposals inside the informed set, the proposal cells are narrowed
#: to the set's (a full pass over them); above it rejection alone is cheaper.
_MIN_ACCEPTANCE = 0.5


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
