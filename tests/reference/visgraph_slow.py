"""A deliberately simple, slow, exact shortest-path reference for small maps.

Written independently of :mod:`rpnn.geometry.collision` and :mod:`rpnn.oracle`, in plain
Python with exact rational arithmetic (:class:`fractions.Fraction`; every float is a dyadic
rational, so the conversion is exact). Use it on maps up to about 40 x 40 cells.

The collision rule (docs/architecture.md, convention 2) is implemented straight from its geometric
statement. Obstacles ``O`` are the occupied closed unit squares plus everything outside the
map. A segment with endpoints ``p0 != p1`` is free iff its *open* part (endpoints excluded)

(a) stays inside the closed map rectangle ``[0, W] x [0, H]``;
(b) meets no occupied cell's *open* square;
(c) does not run along an open cell edge that has occupied cells (or the outside) on both
    sides (only possible for a segment lying on a grid line; a transversal crossing of such
    an edge is already caught by (b));
(d) contains no *pinch point*: a grid point where exactly two diagonally opposite cells of
    the four around it are occupied (cells outside the map count as occupied).

Together, (a)-(c) say the open segment avoids the interior of ``O``; (d) forbids crossing
between the two free quadrants of a pinch point. Endpoints may lie anywhere on the boundary
of free space (at a corner, on a wall, at a pinch point). A degenerate segment ``p0 == p1``
is free iff the point touches at least one free cell.

The planner is a full visibility graph (no tangent or taut-path pruning) over the start, the
goal and every *convex corner* (a grid point where exactly one of the four surrounding cells
is occupied, outside counting as occupied), searched with Dijkstra (:mod:`heapq`). Edges are
tested lazily, and only when they would improve a tentative distance, which changes nothing
but the run time.
"""

from __future__ import annotations

import heapq
import math
from fractions import Fraction

import numpy as np

_SQRT_HALF = math.sqrt(0.5)


def _frac(v) -> Fraction:
    """Exact rational value of a float or int."""
    if isinstance(v, Fraction):
        return v
    if isinstance(v, (int, np.integer)):
        return Fraction(int(v))
    return Fraction(float(v))


class ExactRule:
    """The collision rule on one occupancy grid, evaluated exactly.

    Parameters
    ----------
    occupancy : array_like of shape (H, W), bool
        ``True`` = obstacle.
    """

    def __init__(self, occupancy) -> None:
        occ = np.asarray(occupancy, dtype=bool)
        if occ.ndim != 2:
            raise ValueError(f"occupancy must be 2-D, got shape {occ.shape}")
        self.occ = occ
        self.height, self.width = (int(s) for s in occ.shape)
        rows, cols = np.nonzero(occ)
        self._rows = rows.astype(np.float64)
        self._cols = cols.astype(np.float64)
        self._rc = list(zip(rows.tolist(), cols.tolist(), strict=True))
        pinches = [
            (gx, gy)
            for gy in range(self.height + 1)
            for gx in range(self.width + 1)
            if self.is_pinch(gx, gy)
        ]
        self.pinch_points = pinches
        self._px = np.array([p[0] for p in pinches], dtype=np.float64)
        self._py = np.array([p[1] for p in pinches], dtype=np.float64)

    # ------------------------------------------------------------------ cells and points
    def occupied(self, r: int, c: int) -> bool:
        """Whether cell ``(r, c)`` is an obstacle; cells outside the map are."""
        if r < 0 or c < 0 or r >= self.height or c >= self.width:
            return True
        return bool(self.occ[r, c])

    def around(self, gx: int, gy: int) -> tuple[bool, bool, bool, bool]:
        """Occupancy of the cells (up-left, up-right, down-left, down-right) of grid point."""
        return (
            self.occupied(gy - 1, gx - 1),
            self.occupied(gy - 1, gx),
            self.occupied(gy, gx - 1),
            self.occupied(gy, gx),
        )

    def is_pinch(self, gx: int, gy: int) -> bool:
        ul, ur, dl, dr = self.around(gx, gy)
        return (ul and dr and not ur and not dl) or (ur and dl and not ul and not dr)

    def is_convex_corner(self, gx: int, gy: int) -> bool:
        return sum(self.around(gx, gy)) == 1

    def convex_corners(self) -> list[tuple[int, int]]:
        """Every grid point ``(x, y)`` with exactly one occupied cell around it."""
        return [
            (gx, gy)
            for gy in range(self.height + 1)
            for gx in range(self.width + 1)
            if self.is_convex_corner(gx, gy)
        ]

    def _cells_touching_point(self, x: Fraction, y: Fraction):
        cs = [x.numerator // x.denominator]
        if x.denominator == 1:
            cs.append(cs[0] - 1)
        rs = [y.numerator // y.denominator]
        if y.denominator == 1:
            rs.append(rs[0] - 1)
        return [(r, c) for r in rs for c in cs]

    def point_touches_free(self, x, y) -> bool:
        """Whether some free cell's closed square contains ``(x, y)``."""
        x, y = _frac(x), _frac(y)
        return any(not self.occupied(r, c) for r, c in self._cells_touching_point(x, y))

    def point_is_free(self, x, y) -> bool:
        """Whether ``(x, y)`` is strictly inside free space (every touching cell is free)."""
        x, y = _frac(x), _frac(y)
        return not any(self.occupied(r, c) for r, c in self._cells_touching_point(x, y))

    # ------------------------------------------------------------------------ segments
    def segment_is_free(self, x0, y0, x1, y1) -> bool:
        """Whether the segment ``(x0, y0) -> (x1, y1)`` is valid under the rule."""
        x0, y0, x1, y1 = _frac(x0), _frac(y0), _frac(x1), _frac(y1)
        if x0 == x1 and y0 == y1:
            return self.point_touches_free(x0, y0)
        w, h = self.width, self.height
        # (a) inside the closed map rectangle (it is convex: test the endpoints).
        for x, y in ((x0, y0), (x1, y1)):
            if not (0 <= x <= w and 0 <= y <= h):
                return False
        dx, dy = x1 - x0, y1 - y0
        # (c) along a grid line with obstacles on both sides.
        if dx == 0 and x0.denominator == 1:
            gx = int(x0)
            lo, hi = min(y0, y1), max(y0, y1)
            for r in range(math.floor(lo), math.ceil(hi)):
                if self.occupied(r, gx - 1) and self.occupied(r, gx):
                    return False
        if dy == 0 and y0.denominator == 1:
            gy = int(y0)
            lo, hi = min(x0, x1), max(x0, x1)
            for c in range(math.floor(lo), math.ceil(hi)):
                if self.occupied(gy - 1, c) and self.occupied(gy, c):
                    return False
        fx0, fy0, fx1, fy1 = float(x0), float(y0), float(x1), float(y1)
        fdx, fdy = fx1 - fx0, fy1 - fy0
        length = math.hypot(fdx, fdy)
        xmin, xmax = min(fx0, fx1) - 1e-9, max(fx0, fx1) + 1e-9
        ymin, ymax = min(fy0, fy1) - 1e-9, max(fy0, fy1) + 1e-9
        # (b) open squares: a cheap, generous float prefilter, then an exact test.
        if self._rc:
            cols, rows = self._cols, self._rows
            near = (cols < xmax) & (cols + 1.0 > xmin) & (rows < ymax) & (rows + 1.0 > ymin)
            cross = np.abs((cols + 0.5 - fx0) * fdy - (rows + 0.5 - fy0) * fdx)
            near &= cross <= (_SQRT_HALF + 1e-6) * length + 1e-9
            for i in np.flatnonzero(near).tolist():
                r, c = self._rc[i]
                if _open_square_hit(x0, y0, dx, dy, r, c):
                    return False
        # (d) pinch points strictly inside the segment.
        if self.pinch_points:
            px, py = self._px, self._py
            near = (px >= xmin) & (px <= xmax) & (py >= ymin) & (py <= ymax)
            near &= np.abs((px - fx0) * fdy - (py - fy0) * fdx) <= 1e-6 * length + 1e-9
            for i in np.flatnonzero(near).tolist():
                gx, gy = self.pinch_points[i]
                ex, ey = gx - x0, gy - y0
                if ex * dy - ey * dx != 0:
                    continue
                t = (ex * dx + ey * dy) / (dx * dx + dy * dy)
                if 0 < t < 1:
                    return False
        return True

    def path_is_free(self, path_xy) -> bool:
        """Whether every segment of a polyline ``(N, 2)`` is valid."""
        pts = np.asarray(path_xy, dtype=np.float64)
        return all(
            self.segment_is_free(pts[i, 0], pts[i, 1], pts[i + 1, 0], pts[i + 1, 1])
            for i in range(len(pts) - 1)
        )


def _open_square_hit(x0, y0, dx, dy, r: int, c: int) -> bool:
    """Whether the open segment ``x0 + t dx, 0 < t < 1`` meets the open square of cell (r, c).

    Liang-Barsky clipping with strict inequalities: the admissible ``t`` form an
    intersection of open intervals, which is non-empty iff its lower end is below its upper.
    """
    lo: Fraction | int = 0
    hi: Fraction | int = 1
    for p0, d, k in ((x0, dx, c), (y0, dy, r)):
        if d == 0:
            if not (k < p0 < k + 1):
                return False
            continue
        a = (k - p0) / d
        b = (k + 1 - p0) / d
        if a > b:
            a, b = b, a
        if a > lo:
            lo = a
        if b < hi:
            hi = b
        if lo >= hi:
            return False
    return lo < hi


def segment_is_free(occupancy, x0, y0, x1, y1) -> bool:
    """One-off exact segment test (builds an :class:`ExactRule`; reuse one for many tests)."""
    return ExactRule(occupancy).segment_is_free(x0, y0, x1, y1)


def path_length(path_xy) -> float:
    """Euclidean length of a polyline ``(N, 2)``."""
    pts = np.asarray(path_xy, dtype=np.float64)
    return float(sum(math.dist(pts[i], pts[i + 1]) for i in range(len(pts) - 1)))


def shortest_path(occupancy, start_xy, goal_xy, rule: ExactRule | None = None):
    """Exact Euclidean shortest path by a full visibility graph and Dijkstra.

    Parameters
    ----------
    occupancy : array_like of shape (H, W), bool
        ``True`` = obstacle. Keep ``H, W <= ~40``: the graph is complete and tested lazily
        in pure Python.
    start_xy, goal_xy : array_like of shape (2,), float
        Points ``(x, y)`` in cell units, strictly inside free space.
    rule : ExactRule, optional
        A prebuilt rule for ``occupancy`` (saves rebuilding it).

    Returns
    -------
    cost : float
        Path length in cell units; ``inf`` when the goal cannot be reached.
    path_xy : ndarray of shape (N, 2), float64, or None
        Vertices from start to goal (intermediate ones are convex corners); ``None`` when
        unreachable.
    """
    rule = rule if rule is not None else ExactRule(occupancy)
    start = (float(start_xy[0]), float(start_xy[1]))
    goal = (float(goal_xy[0]), float(goal_xy[1]))
    nodes: list[tuple[float, float]] = [start, goal] + [
        (float(gx), float(gy)) for gx, gy in rule.convex_corners()
    ]
    n = len(nodes)
    dist = [math.inf] * n
    parent = [-1] * n
    done = [False] * n
    dist[0] = 0.0
    heap = [(0.0, 0)]
    while heap:
        d, u = heapq.heappop(heap)
        if done[u]:
            continue
        done[u] = True
        if u == 1:
            break
        ux, uy = nodes[u]
        for v in range(1, n):
            if done[v]:
                continue
            vx, vy = nodes[v]
            nd = d + math.hypot(vx - ux, vy - uy)
            if nd < dist[v] and rule.segment_is_free(ux, uy, vx, vy):
                dist[v] = nd
                parent[v] = u
                heapq.heappush(heap, (nd, v))
    if not done[1]:
        return math.inf, None
    chain = [1]
    while chain[-1] != 0:
        chain.append(parent[chain[-1]])
    path = np.array([nodes[i] for i in reversed(chain)], dtype=np.float64)
    return path_length(path), path


def solve(problem):
    """:func:`shortest_path` for an object with ``.map.occupancy``, ``.start_xy``, ``.goal_xy``."""
    return shortest_path(problem.map.occupancy, problem.start_xy, problem.goal_xy)
