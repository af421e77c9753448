"""Independent references vs each other, vs the collision kernel and vs the oracle.

* Known answers for :mod:`reference.visgraph_slow` (exact, pure Python) and
  :mod:`reference.lattice` (approximate upper bound, conservative collision test).
* Fast kernel vs plain reference: :func:`rpnn.geometry.segment_is_free` against the
  exact rational rule of ``visgraph_slow`` on thousands of random segments.
* The oracle against both references (equal cost to ``visgraph_slow``; never longer than
  the lattice's valid path).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

try:  # pytest puts tests/ on sys.path (no tests/__init__.py)
    from reference import lattice, visgraph_slow
except ImportError:  # pragma: no cover - run from the repository root as a package
    from tests.reference import lattice, visgraph_slow

from rpnn import oracle
from rpnn.errors import UnreachableGoalError
from rpnn.geometry import path_is_free, segment_is_free
from rpnn.maps import GridMap, PlanningProblem, families


def grid(text: str) -> np.ndarray:
    """ASCII map: ``#`` obstacle, ``.`` free; one row per line."""
    rows = [line.strip() for line in text.strip().splitlines()]
    return np.array([[ch == "#" for ch in row] for row in rows], dtype=bool)


def slow(occ, s, g):
    return visgraph_slow.shortest_path(occ, s, g)


def lat2(occ, s, g):
    return lattice.shortest_path(occ, s, g, k=2)


def lat3(occ, s, g):
    return lattice.shortest_path(occ, s, g, k=3)


PLANNERS = {"slow": slow, "lattice-k2": lat2, "lattice-k3": lat3}


def check_answer(name, occ, s, g, expected, lattice_tol=0.06):
    """Exact for the slow reference; an upper bound within ``lattice_tol`` for the lattice."""
    cost, path = PLANNERS[name](occ, s, g)
    if math.isinf(expected):
        assert math.isinf(cost) and path is None
        return
    assert path is not None
    assert path[0].tolist() == list(map(float, s)) and path[-1].tolist() == list(map(float, g))
    assert cost == pytest.approx(visgraph_slow.path_length(path), abs=1e-12)
    assert visgraph_slow.ExactRule(occ).path_is_free(path)
    if name == "slow":
        assert cost == pytest.approx(expected, abs=1e-12)
    else:
        assert expected - 1e-9 <= cost <= expected * (1 + lattice_tol)
    return path


# ------------------------------------------------------------------------ known answers


@pytest.mark.parametrize("name", PLANNERS)
def test_empty_map_is_a_straight_line(name):
    occ = np.zeros((8, 10), dtype=bool)
    cost, path = PLANNERS[name](occ, (0.5, 0.5), (9.5, 7.5))
    assert cost == pytest.approx(math.hypot(9, 7), abs=1e-12)
    assert path.tolist() == [[0.5, 0.5], [9.5, 7.5]]


@pytest.mark.parametrize("name", PLANNERS)
def test_around_a_block_two_segments(name):
    occ = np.zeros((10, 10), dtype=bool)
    occ[2:6, 2:6] = True  # the square [2, 6] x [2, 6]
    path = check_answer(name, occ, (0.5, 0.5), (7.5, 7.5), 2 * math.sqrt(5.5**2 + 1.5**2))
    if name == "slow":
        assert path[1].tolist() in ([6.0, 2.0], [2.0, 6.0])


@pytest.mark.parametrize("name", PLANNERS)
def test_wall_with_gap(name):
    occ = np.zeros((10, 10), dtype=bool)
    occ[0:7, 4] = True  # wall in column 4, gap in rows 7-9
    expected = math.hypot(2.5, 5.5) + 1.0 + math.hypot(3.5, 5.5)
    path = check_answer(name, occ, (1.5, 1.5), (8.5, 1.5), expected)
    if name == "slow":
        assert path.tolist() == [[1.5, 1.5], [4.0, 7.0], [5.0, 7.0], [8.5, 1.5]]


@pytest.mark.parametrize("name", PLANNERS)
def test_touching_a_corner_is_allowed(name):
    occ = np.zeros((6, 6), dtype=bool)
    occ[2, 2] = True  # the line y = x + 1 touches its corner (2, 3)
    check_answer(name, occ, (0.5, 1.5), (3.5, 4.5), 3 * math.sqrt(2), lattice_tol=0.1)
    if name == "slow":
        assert slow(occ, (0.5, 1.5), (3.5, 4.5))[1].shape == (2, 2)


@pytest.mark.parametrize("name", PLANNERS)
def test_pinch_point_is_not_crossed(name):
    occ = np.zeros((10, 10), dtype=bool)
    occ[4, 4] = occ[5, 5] = True  # pinch at (5, 5); the straight line x + y = 10 crosses it
    assert not visgraph_slow.ExactRule(occ).segment_is_free(3.5, 6.5, 6.5, 3.5)
    check_answer(name, occ, (3.5, 6.5), (6.5, 3.5), 2 * math.sqrt(6.5), lattice_tol=0.12)


@pytest.mark.parametrize("name", PLANNERS)
def test_wall_of_pinch_points_is_impassable(name):
    occ = np.zeros((6, 6), dtype=bool)
    for r in range(6):
        occ[r, 5 - r] = True  # anti-diagonal: cells meet only at pinch points
    check_answer(name, occ, (0.5, 0.5), (5.5, 5.5), math.inf)


@pytest.mark.parametrize("name", PLANNERS)
def test_zero_width_corridor_is_not_used(name):
    occ = np.zeros((10, 10), dtype=bool)
    occ[2:8, 4:6] = True  # the line x = 5 between columns 4 and 5 is a zero-width corridor
    assert not visgraph_slow.ExactRule(occ).segment_is_free(5, 1, 5, 9)
    path = check_answer(name, occ, (5.0, 1.0), (5.0, 9.0), 6 + 2 * math.sqrt(2))
    if name == "slow":
        assert path[1:-1].tolist() in ([[4, 2], [4, 8]], [[6, 2], [6, 8]])


def test_slow_reference_handles_grid_line_endpoints():
    occ = np.zeros((4, 6), dtype=bool)
    occ[0, 1:5] = True
    cost, path = slow(occ, (0.5, 0.5), (5.5, 0.5))  # runs along the wall's bottom edge
    assert cost == pytest.approx(4 + 2 * math.sqrt(0.5), abs=1e-12)
    assert path.tolist() == [[0.5, 0.5], [1.0, 1.0], [5.0, 1.0], [5.5, 0.5]]


# A small map for the segment table: pinch at (2, 2), zero-width edge at x = 4, y in (4, 5).
SEG_MAP = """
.....
.#...
..#..
.....
...##
"""

SEGMENTS = [
    # (x0, y0, x1, y1, free, why)
    (0.5, 0.5, 4.5, 0.5, True, "open row"),
    (0.5, 0.5, 4.5, 4.5, False, "diagonal through the occupied cells"),
    (1.5, 2.5, 2.5, 1.5, False, "through the pinch point between free quadrants"),
    (1.5, 2.5, 2.0, 2.0, True, "ends at the pinch point"),
    (2.0, 2.0, 2.5, 1.5, True, "starts at the pinch point"),
    (0.5, 2.0, 3.5, 2.0, False, "slides along y = 2 through the pinch point"),
    (0.5, 2.0, 2.0, 2.0, True, "slides along y = 2 up to the pinch point"),
    (1.0, 0.5, 1.0, 2.5, True, "along a wall (obstacle on one side)"),
    (1.0, 1.0, 2.0, 1.0, True, "along the top edge of a cell, corner to corner"),
    (1.0, 1.0, 2.0, 2.0, False, "the diagonal of an occupied cell"),
    (2.0, 1.0, 3.0, 2.0, True, "the diagonal of a free cell, corner to corner"),
    (2.0, 2.0, 3.0, 3.0, False, "from the pinch point through an occupied cell"),
    (0.5, 1.5, 1.5, 0.5, True, "touches a convex corner"),
    (1.2, 1.2, 1.8, 1.8, False, "inside an occupied cell"),
    (4.0, 3.5, 4.0, 5.0, False, "zero-width corridor between two occupied cells"),
    (3.0, 3.5, 3.0, 5.0, True, "along the left side of the pair"),
    (0.5, 5.0, 2.5, 5.0, True, "along the map border next to free cells"),
    (2.5, 5.0, 3.5, 5.0, False, "along the map border next to an occupied cell"),
    (0.0, 0.5, 0.0, 4.5, True, "along the left map border"),
    (-0.5, 0.5, 0.5, 0.5, False, "starts outside the map"),
    (0.5, 0.5, 0.5, 0.5, True, "a free point"),
    (1.5, 1.5, 1.5, 1.5, False, "a point inside an obstacle"),
    (1.0, 1.0, 1.0, 1.0, True, "a point at a convex corner"),
    (0.0, 0.0, 5.0, 5.0, False, "corner to corner of the map"),
]


@pytest.mark.parametrize(("x0", "y0", "x1", "y1", "free", "why"), SEGMENTS)
def test_segment_known_answers(x0, y0, x1, y1, free, why):
    occ = grid(SEG_MAP)
    assert visgraph_slow.ExactRule(occ).segment_is_free(x0, y0, x1, y1) is free, why
    assert visgraph_slow.ExactRule(occ).segment_is_free(x1, y1, x0, y0) is free, why
    assert bool(segment_is_free(occ, x0, y0, x1, y1)) is free, f"rpnn kernel: {why}"
    assert bool(segment_is_free(occ, x1, y1, x0, y0)) is free, f"rpnn kernel: {why}"
    if lattice.closed_segment_clear(occ, x0, y0, x1, y1):
        assert free, f"conservative test accepted an invalid segment: {why}"


def test_convex_corners_and_pinches_of_the_table_map():
    rule = visgraph_slow.ExactRule(grid(SEG_MAP))
    assert rule.pinch_points == [(2, 2)]
    corners = set(rule.convex_corners())
    assert {(1, 1), (2, 1), (1, 2), (3, 2), (2, 3), (3, 3), (3, 4)} == corners


def test_lattice_neighbourhood():
    assert [len(lattice.neighbourhood(r)) for r in (1, 2, 3, 4)] == [8, 16, 32, 48]


# ------------------------------------------------------------------------- random maps


def random_map(rng: np.random.Generator, lo: int = 5, hi: int = 18) -> np.ndarray:
    """Blocks of 1-5 cells plus salt noise (many corners and pinch points)."""
    h, w = (int(v) for v in rng.integers(lo, hi + 1, size=2))
    occ = rng.random((h, w)) < rng.uniform(0.0, 0.3)
    for _ in range(int(rng.integers(0, 8))):
        r, c = int(rng.integers(0, h)), int(rng.integers(0, w))
        occ[r : r + int(rng.integers(1, 6)), c : c + int(rng.integers(1, 6))] = True
    return occ


def random_free_point(rng: np.random.Generator, rule: visgraph_slow.ExactRule):
    """A point strictly inside free space: a cell centre, a random point, or on grid lines."""
    free = np.argwhere(~rule.occ)
    for _ in range(50):
        r, c = free[int(rng.integers(0, len(free)))]
        kind = int(rng.integers(0, 4))
        if kind == 0:
            x, y = c + 0.5, r + 0.5
        elif kind == 1:
            x, y = c + rng.uniform(0.01, 0.99), r + rng.uniform(0.01, 0.99)
        else:  # on a cell edge or a grid point, when it is strictly free
            x = float(c + int(rng.integers(0, 2))) if kind == 3 else c + rng.uniform(0.01, 0.99)
            y = float(r + int(rng.integers(0, 2)))
        if rule.point_is_free(x, y):
            return float(x), float(y)
    r, c = free[0]
    return c + 0.5, r + 0.5


def random_problems(seed: int, count: int, lo: int = 5, hi: int = 18):
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < count:
        occ = random_map(rng, lo, hi)
        if np.count_nonzero(~occ) < 2:
            continue
        rule = visgraph_slow.ExactRule(occ)
        s = random_free_point(rng, rule)
        g = random_free_point(rng, rule)
        if s != g:
            out.append((occ, rule, s, g))
    return out


def test_lattice_agrees_with_slow_reference_on_random_maps():
    """Lattice >= exact, and within a per-bend envelope plus a few % in the median.

    The lattice path cannot touch an obstacle: near each corner the exact path bends at, it
    passes a sub-cell centre at most ``sqrt(2) / (2 k)`` away, which costs at most about
    ``sqrt(2) / k`` per bend. Small maps with short paths make the relative gap large, so
    the envelope is absolute and the relative check is on the median.
    """
    rel = {2: [], 3: []}
    for occ, rule, s, g in random_problems(seed=1, count=20, lo=8, hi=20):
        exact, exact_path = visgraph_slow.shortest_path(occ, s, g, rule=rule)
        for k in (2, 3):
            cost, path = lattice.shortest_path(occ, s, g, k=k)
            if math.isinf(exact):
                assert math.isinf(cost) and path is None
                continue
            assert rule.path_is_free(path)
            assert cost >= exact - 1e-9
            bends = len(exact_path) - 2
            assert cost <= exact + (bends + 1) * math.sqrt(2) / k, (k, cost, exact, bends)
            rel[k].append((cost - exact) / exact)
    assert len(rel[2]) >= 12
    assert np.median(rel[2]) < 0.04 and np.median(rel[3]) < 0.03, rel


def random_point(rng: np.random.Generator, h: int, w: int):
    kind = int(rng.integers(0, 4))
    if kind == 0:  # anywhere, a little outside the map too
        return float(rng.uniform(-0.5, w + 0.5)), float(rng.uniform(-0.5, h + 0.5))
    if kind == 1:  # a grid point
        return float(rng.integers(0, w + 1)), float(rng.integers(0, h + 1))
    if kind == 2:  # a cell centre
        return rng.integers(0, w) + 0.5, rng.integers(0, h) + 0.5
    return float(rng.uniform(0, w)), float(rng.integers(0, h + 1))  # on a horizontal grid line


def random_segment(rng: np.random.Generator, h: int, w: int):
    mode = int(rng.integers(0, 6))
    p0 = random_point(rng, h, w)
    if mode == 0:
        return (*p0, *random_point(rng, h, w))
    if mode == 1:  # along a grid line, grid point to grid point
        if rng.random() < 0.5:
            x = float(rng.integers(0, w + 1))
            return x, float(rng.integers(0, h + 1)), x, float(rng.integers(0, h + 1))
        y = float(rng.integers(0, h + 1))
        return float(rng.integers(0, w + 1)), y, float(rng.integers(0, w + 1)), y
    if mode == 2:  # through grid points: half-integer steps along a small lattice direction
        gx, gy = float(rng.integers(0, w + 1)), float(rng.integers(0, h + 1))
        d = rng.integers(-3, 4, size=2)
        a, b = int(rng.integers(0, 4)), int(rng.integers(1, 4))
        return gx - 0.5 * a * d[0], gy - 0.5 * a * d[1], gx + 0.5 * b * d[0], gy + 0.5 * b * d[1]
    if mode == 3:
        return (*p0, *p0)
    if mode == 4:  # axis-aligned from a random point
        q = random_point(rng, h, w)
        return (*p0, p0[0], q[1]) if rng.random() < 0.5 else (*p0, q[0], p0[1])
    q = random_point(rng, h, w)
    return float(round(p0[0])), float(round(p0[1])), float(round(q[0])), float(round(q[1]))


def test_collision_kernel_matches_plain_reference():
    """Fast kernel vs plain reference: ``rpnn.geometry.segment_is_free`` == exact rule."""
    rng = np.random.default_rng(2024)
    n_free = n_total = 0
    mismatches = []
    for _ in range(80):
        h, w = (int(v) for v in rng.integers(2, 11, size=2))
        occ = rng.random((h, w)) < rng.uniform(0.1, 0.5)
        rule = visgraph_slow.ExactRule(occ)
        for _ in range(125):
            seg = random_segment(rng, h, w)
            seg = tuple(float(v) for v in seg)
            want = rule.segment_is_free(*seg)
            got = bool(segment_is_free(occ, *seg))
            n_total += 1
            n_free += want
            if got != want:
                mismatches.append((occ.astype(int).tolist(), seg, want, got))
            if lattice.closed_segment_clear(occ, *seg):
                assert want, (occ.astype(int).tolist(), seg)
    assert not mismatches, mismatches[:3]
    assert n_total == 10_000 and 0.25 * n_total < n_free < 0.75 * n_total


def test_lattice_paths_pass_the_kernel():
    for occ, _, s, g in random_problems(seed=3, count=10, lo=8, hi=20):
        _, path = lattice.shortest_path(occ, s, g, k=2)
        if path is not None:
            assert path_is_free(occ, path)


# ------------------------------------------------------------------------------ oracle


def oracle_cost(occ, s, g):
    """``(cost, path)`` of ``rpnn.oracle.shortest_path``; ``(inf, None)`` if unreachable."""
    try:
        res = oracle.shortest_path(PlanningProblem(GridMap(occ), s, g))
    except UnreachableGoalError:
        return math.inf, None
    return res.cost, res.path_xy


def test_oracle_matches_slow_reference_on_random_maps():
    compared = 0
    for occ, rule, s, g in random_problems(seed=4, count=200, lo=4, hi=24):
        exact, _ = visgraph_slow.shortest_path(occ, s, g, rule=rule)
        cost, path = oracle_cost(occ, s, g)
        if math.isinf(exact):
            assert math.isinf(cost), (occ.astype(int).tolist(), s, g)
            continue
        assert abs(cost - exact) <= 1e-9, (occ.astype(int).tolist(), s, g, cost, exact)
        assert path[0].tolist() == list(s) and path[-1].tolist() == list(g)
        assert rule.path_is_free(path), (occ.astype(int).tolist(), s, g, path.tolist())
        assert visgraph_slow.path_length(path) == pytest.approx(cost, abs=1e-9)
        compared += 1
    assert compared >= 150


@pytest.mark.parametrize(
    ("occ", "s", "g", "expected"),
    [
        (np.zeros((8, 10), dtype=bool), (0.5, 0.5), (9.5, 7.5), math.hypot(9, 7)),
        (grid(SEG_MAP), (1.5, 2.5), (2.5, 1.5), None),
        (grid(SEG_MAP), (0.5, 4.5), (4.5, 3.5), None),
    ],
)
def test_oracle_known_answers(occ, s, g, expected):
    cost, path = oracle_cost(occ, s, g)
    exact, _ = slow(occ, s, g)
    assert cost == pytest.approx(exact if expected is None else expected, abs=1e-9)
    assert visgraph_slow.ExactRule(occ).path_is_free(path)


def test_oracle_never_longer_than_lattice():
    for occ, _, s, g in random_problems(seed=5, count=15, lo=10, hi=24):
        cost, _ = oracle_cost(occ, s, g)
        lat, _ = lattice.shortest_path(occ, s, g, k=2)
        assert math.isinf(cost) == math.isinf(lat)
        if math.isfinite(cost):
            assert cost <= lat + 1e-9


def test_oracle_never_longer_than_lattice_on_families():
    rng = np.random.default_rng(6)
    for name in sorted(families.CEMP_FAMILIES):
        grid_map = families.generate_map(name, (40, 40), rng)
        problem = families.sample_problem(grid_map, rng)
        cost, path = oracle_cost(grid_map.occupancy, problem.start_xy, problem.goal_xy)
        lat, lpath = lattice.solve(problem, k=2)
        assert cost <= lat + 1e-9, name
        assert lat <= cost + (len(path) - 1) * math.sqrt(2) / 2, name  # per-bend envelope, k=2
        assert path_is_free(grid_map.occupancy, lpath)
