"""A region guiding a car: the robust wrapper every region source goes through, and headings.

A car planner samples a region as the robust point planner does (:mod:`rpnn.guided`,
``rpnn-rrt-star``), whatever the region's source: the learned one (``car-rpnn-rrt-star``,
the network's probabilities) or the corridor (``car-corridor-rrt-star``, the point robot's
optimal path widened). The one code path:

1. **repair** the region on the reference point's problem
   (:class:`~rpnn.planning.repair.RegionRepair`; a corridor is connected already, the
   check is all it costs);
2. **sample** it with :func:`car_region_sampler`: batches from ``p^2`` (restricted to the
   informed ellipse once solved) with a share that starts at ``b_h`` and falls while they
   stop paying (:class:`~rpnn.planning.guided_sampling.AdaptiveShare`), else the informed
   sampler, the floor that keeps RRT*'s guarantees whatever the region (docs/theory.md);
3. give the region's samples their **headings** by a :class:`HeadingRule`: uniform, or
   the region's local direction (:func:`structure_directions` of the probabilities, or
   :func:`path_directions` of the corridor's path), both senses equally likely
   (``"region"``) or the path's own sense where the source knows one (``"forward"``),
   with Gaussian noise and a share of uniform headings. The floor's samples keep uniform
   headings.

A position sampler here may return poses: a guide wrapped by :class:`AlongRegion` draws
``(n, 3)`` arrays, which :class:`~rpnn.planning.car.CarRRTStar` takes as they are; every
other sampler draws ``(n, 2)`` positions and the car planner adds uniform headings.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

from rpnn.errors import ConfigError
from rpnn.maps.grid import PlanningProblem
from rpnn.planning.guided_sampling import AdaptiveShare, GuidedSampler, ProbabilitySampler
from rpnn.planning.samplers import BoundSampler, InformedSampler, Sampler

__all__ = [
    "HEADING_RULES",
    "ROBUST_GAMMA",
    "AlongRegion",
    "HeadingRule",
    "UntilSolved",
    "car_region_sampler",
    "path_directions",
    "structure_directions",
]

#: Sharpening exponent of the robust planners' probability map (density ``p^gamma``).
ROBUST_GAMMA = 2.0
#: The heading rules by name (the ``heading`` setting of the guided car planners).
HEADING_RULES: tuple[str, ...] = ("uniform", "region", "forward")
#: Below this coherence of the structure tensor a cell has no direction (uniform headings).
MIN_COHERENCE = 0.2
#: Gaussian smoothing (cells) before the structure tensor's differences.
DERIVATIVE_SCALE = 1.0
#: Squared distances (cells^2) closer than this count as equally near (path_directions).
_TIE = 1e-9


@dataclass(frozen=True)
class HeadingRule:
    """How the heading of a sample is drawn.

    ``"uniform"``: uniform in ``[-pi, pi)``. ``"region"`` (for samples drawn from a region,
    :class:`AlongRegion`): the region's local direction at the sample, either sense with
    probability 1/2, plus Gaussian noise; with probability ``uniform_share``, and where
    the region has no direction, uniform. ``"forward"``: as ``"region"``, but where the
    direction has a sense (a corridor's path runs from start to goal,
    :func:`path_directions`) that sense alone; a direction without one (the structure
    tensor's) still takes either.

    Parameters
    ----------
    name : {"uniform", "region", "forward"}
    uniform_share : float
        Share of a region's samples with uniform headings, in ``[0, 1]``.
    noise : float
        Standard deviation of the noise around the direction, radians (>= 0).
    scale : float
        Integration scale of the structure tensor, cells (> 0): about the region's
        half-width, so that a cell in the middle of a band sees both its edges.
    """

    name: str = "uniform"
    uniform_share: float = 0.2
    noise: float = 0.25
    scale: float = 3.0

    def __post_init__(self) -> None:
        if self.name not in HEADING_RULES:
            raise ConfigError(
                f"heading rule must be one of {', '.join(HEADING_RULES)}, got {self.name!r}"
            )
        if not 0.0 <= self.uniform_share <= 1.0:
            raise ConfigError(f"uniform_share must be in [0, 1], got {self.uniform_share}")
        if not self.noise >= 0.0:
            raise ConfigError(f"heading noise must be >= 0 radians, got {self.noise}")
        if not self.scale > 0.0:
            raise ConfigError(f"structure scale must be > 0 cells, got {self.scale}")

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``n`` uniform headings, ndarray of shape (n,), float64."""
        return rng.uniform(-math.pi, math.pi, n)

    def draw_along(self, rng: np.random.Generator, directions: np.ndarray,
                   sensed: bool = False) -> np.ndarray:  # fmt: skip
        """Headings about ``directions`` (ndarray (n,), radians; NaN: none there); the
        uniform rule's ignore them. ``sensed``: the directions have a sense (the
        ``"forward"`` rule keeps it).

        Returns
        -------
        ndarray of shape (n,), float64
            In ``[-pi, pi)``.
        """
        n = len(directions)
        if self.name == "uniform":
            return self.draw(rng, n)
        flip = rng.random(n) < 0.5
        if sensed and self.name == "forward":
            flip[:] = False
        noise = rng.normal(0.0, self.noise, n) if self.noise > 0 else np.zeros(n)
        uniform = rng.random(n) < self.uniform_share
        out = self.draw(rng, n)
        along = ~uniform & np.isfinite(directions)
        th = directions[along] + np.where(flip[along], math.pi, 0.0) + noise[along]
        out[along] = np.mod(th + math.pi, 2.0 * math.pi) - math.pi
        return out


def structure_directions(prob: np.ndarray, scale: float) -> np.ndarray:
    """The local direction of a region's structure at every cell (structure tensor).

    The tensor ``J = G_scale * (grad p grad p^T)`` (``np.gradient`` of ``p`` smoothed by a
    Gaussian of :data:`DERIVATIVE_SCALE` cells, then a Gaussian of ``scale`` cells; the
    edges repeated) has its principal axis across the region's
    edges; the region runs perpendicular to it. Along a band of probabilities the
    direction is the band's.

    Parameters
    ----------
    prob : ndarray of shape (H, W), float in [0, 1] (or bool)
    scale : float
        Gaussian standard deviation in cells.

    Returns
    -------
    ndarray of shape (H, W), float64
        Radians in ``[-pi/2, pi/2)`` from ``+x`` towards ``+y`` (a direction has no sense);
        NaN where the tensor is flat or its coherence is below :data:`MIN_COHERENCE`.
    """
    p = np.asarray(prob, dtype=np.float64)
    # differences of a smoothed map: of a raw mask's staircase edges they lean towards
    # the axes (5 degrees off a 30-degree band)
    gy, gx = np.gradient(ndimage.gaussian_filter(p, DERIVATIVE_SCALE, mode="nearest"))
    smooth = lambda a: ndimage.gaussian_filter(a, scale, mode="nearest")  # noqa: E731
    jxx, jxy, jyy = smooth(gx * gx), smooth(gx * gy), smooth(gy * gy)
    trace = jxx + jyy
    spread = np.hypot(jxx - jyy, 2.0 * jxy)
    across = 0.5 * np.arctan2(2.0 * jxy, jxx - jyy)
    along = np.mod(across + math.pi, math.pi) - math.pi / 2.0  # across + pi/2, wrapped
    with np.errstate(invalid="ignore", divide="ignore"):
        flat = ~(trace > 1e-12) | ~(spread >= MIN_COHERENCE * trace)
    along[flat] = np.nan
    return along


def path_directions(mask: np.ndarray, path_xy: np.ndarray) -> np.ndarray:
    """The direction of the nearest segment of a polyline, at the cells of ``mask``.

    Parameters
    ----------
    mask : ndarray of shape (H, W), bool
        Where to compute it (the corridor around the path).
    path_xy : ndarray of shape (N, 2), float64
        The polyline, ``(x, y)`` cell units, from start to goal.

    Returns
    -------
    ndarray of shape (H, W), float64
        Radians in ``[-pi, pi)`` (the sense from start to goal) at the cells of ``mask``:
        the direction of the segment (of positive length) nearest to the cell's centre,
        the first of those within 1e-9 cells^2 of the nearest; NaN elsewhere.
    """
    out = np.full(mask.shape, np.nan)
    path = np.asarray(path_xy, dtype=np.float64)
    seg = np.diff(path, axis=0)
    length2 = np.einsum("ij,ij->i", seg, seg)
    keep = length2 > 0
    a, seg, length2 = path[:-1][keep], seg[keep], length2[keep]
    cells = np.argwhere(mask)
    if len(seg) == 0 or len(cells) == 0:
        return out
    centres = cells[:, ::-1] + 0.5  # (M, 2) as (x, y)
    rel = centres[:, None, :] - a[None, :, :]  # (M, S, 2)
    t = np.clip(np.einsum("msk,sk->ms", rel, seg) / length2, 0.0, 1.0)
    d2 = ((rel - t[..., None] * seg[None]) ** 2).sum(axis=2)
    # the first of the nearly nearest: at a vertex both segments are as near, up to round-off
    nearest = np.argmax(d2 <= d2.min(axis=1, keepdims=True) + _TIE, axis=1)
    out[cells[:, 0], cells[:, 1]] = np.arctan2(seg[nearest, 1], seg[nearest, 0])
    return out


def _lookup(field_rc: np.ndarray, pts: np.ndarray) -> np.ndarray:
    h, w = field_rc.shape
    r = np.clip(pts[:, 1].astype(np.int64), 0, h - 1)
    c = np.clip(pts[:, 0].astype(np.int64), 0, w - 1)
    return field_rc[r, c]


@dataclass(frozen=True, eq=False)
class _BoundAlong:
    inner: BoundSampler
    rule: HeadingRule
    directions: np.ndarray

    sensed: bool

    def draw(self, rng, n, c_best):
        pts = self.inner.draw(rng, n, c_best)
        th = self.rule.draw_along(rng, _lookup(self.directions, pts), self.sensed)
        return np.column_stack([pts, th])


@dataclass(frozen=True, eq=False)
class AlongRegion:
    """A region's positions with headings along the region: draws poses ``(n, 3)``.

    Parameters
    ----------
    inner : Sampler
        Where the positions come from (e.g. :class:`ProbabilitySampler` of the region).
    rule : HeadingRule
        Its ``draw_along`` gives the headings.
    directions : ndarray of shape (H, W), float64, or None
        The direction field, with a sense (:func:`path_directions`); ``None``: the
        structure tensor's of ``prob`` (:func:`structure_directions`, without one),
        computed when bound (in the planner's clock, or in the guidance thread).
    prob : ndarray of shape (H, W), optional
        The region, for ``directions=None``.
    """

    inner: Sampler
    rule: HeadingRule
    directions: np.ndarray | None = None
    prob: np.ndarray | None = None
    name: str = field(default="along-region", init=False)

    def __post_init__(self) -> None:
        if (self.directions is None) == (self.prob is None):
            raise ConfigError("give AlongRegion either a direction field or the region's prob")

    def bind(self, problem: PlanningProblem) -> _BoundAlong:
        sensed = self.directions is not None
        directions = self.directions if sensed else structure_directions(self.prob, self.rule.scale)
        if directions.shape != problem.map.shape:
            raise ConfigError(
                f"direction field has shape {directions.shape} but the map is "
                f"{problem.map.shape}; compute it from the region at map resolution"
            )
        return _BoundAlong(self.inner.bind(problem), self.rule, directions, sensed)


@dataclass(frozen=True, eq=False)
class _BoundUntil:
    first: BoundSampler
    then: BoundSampler

    def draw(self, rng, n, c_best):
        return (self.then if np.isfinite(c_best) else self.first).draw(rng, n, c_best)


@dataclass(frozen=True, eq=False)
class UntilSolved:
    """``first`` until a solution exists, ``then`` (e.g. the informed ellipse) after."""

    first: Sampler
    then: Sampler = field(default_factory=InformedSampler)
    name: str = field(default="until-solved", init=False)

    def bind(self, problem: PlanningProblem) -> _BoundUntil:
        return _BoundUntil(self.first.bind(problem), self.then.bind(problem))


def car_region_sampler(
    prob: np.ndarray,
    bias: float,
    heading: HeadingRule | None = None,
    directions: np.ndarray | None = None,
    *,
    informed: bool = False,
) -> Sampler:
    """The robust sampler of a (repaired) region for a car's positions and headings.

    Parameters
    ----------
    prob : ndarray of shape (H, W), float in [0, 1] (or bool)
        The region at map resolution (after the repair).
    bias : float
        ``b_h``: the region's share of the batches while it pays, in ``[0, 1)``.
    heading : HeadingRule, optional
        The region samples' heading rule (default uniform).
    directions : ndarray of shape (H, W), optional
        The direction field of a rule other than uniform, with a sense (a path's,
        :func:`path_directions`); default: the structure tensor's of ``prob``, without.
    informed : bool
        The informed variant: the region until the first solution, then the informed
        ellipse alone (Informed RRT*'s refinement).

    Returns
    -------
    Sampler
        Bound to the reference point's problem by the car planner.
    """
    heading = heading or HeadingRule()
    guide: Sampler = ProbabilitySampler(prob, ROBUST_GAMMA)
    if heading.name != "uniform":
        guide = AlongRegion(guide, heading, directions, None if directions is not None else prob)
    sampler: Sampler = GuidedSampler(guide, InformedSampler(), AdaptiveShare(high=bias))
    return UntilSolved(sampler, InformedSampler()) if informed else sampler
