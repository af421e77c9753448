"""Footprint collision: the compiled exact test (:mod:`rpnn.geometry.footprint`) against the
plain reference (``tests/reference/footprint_slow.py``), the C-space fast path
(:mod:`rpnn.planning.cspace`) against the exact test, and the footprints and car problems
of :mod:`rpnn.maps.poses`."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest

try:  # pytest puts tests/ on sys.path (no tests/__init__.py)
    from reference import footprint_slow
except ImportError:  # pragma: no cover - run from the repository root as a package
    from tests.reference import footprint_slow

from rpnn.errors import ConfigError, InvalidProblemError
from rpnn.geometry.footprint import (
    KIND_DISC,
    KIND_RECTANGLE,
    pose_is_free_exact,
    poses_are_free_exact,
    straight_is_free_exact,
)
from rpnn.maps import GridMap
from rpnn.maps.families import generate_map
from rpnn.maps.poses import CarProblem, CarRobot, Footprint
from rpnn.planning.cspace import (
    CHECK,
    FREE,
    HIT,
    _kernels,
    build_cspace,
    clear_cspace_cache,
    footprint_reach,
    pose_is_free,
    poses_are_free,
)

FOOTPRINTS = {
    "rect-4x2": Footprint.rectangle(4.0, 2.0),
    "rect-car": Footprint.rectangle(3.0, 1.5, 0.75),
    "rect-thin": Footprint.rectangle(7.0, 0.4, -1.5),  # long and thin, mostly behind
    "rect-ahead": Footprint.rectangle(2.5, 1.2, 2.0),  # wholly ahead of the reference
    "disc": Footprint.disc(1.3),
    "disc-offset": Footprint.disc(0.6, 1.8),
    "disc-small": Footprint.disc(0.35),
}
BINS = (1, 8, 32, 64, 128)
POSES_PER_CASE = 500  # 6 maps x 7 footprints x 500 = 21 000 poses


@functools.cache
def maps() -> dict[str, np.ndarray]:
    rng = np.random.default_rng(20)
    out = {
        "random-sparse": rng.random((48, 40)) < 0.06,
        "random-dense": rng.random((40, 48)) < 0.2,
    }
    for i, family in enumerate(("forest", "maze", "city", "rooms")):
        out[family] = generate_map(family, (64, 64), np.random.default_rng(i)).occupancy
    return out


def random_poses(occ: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
    """Half uniform over (a margin around) the map, half near obstacle corners."""
    h, w = occ.shape
    k = n // 2
    uniform = np.column_stack(
        [rng.uniform(-1.0, w + 1.0, k), rng.uniform(-1.0, h + 1.0, k), rng.uniform(-7, 7, k)]
    )
    cells = np.argwhere(occ)
    pick = cells[rng.integers(0, len(cells), n - k)]
    # A corner or an edge point of an occupied cell, pushed out by up to 2.5 cells.
    corner = pick[:, ::-1] + rng.integers(0, 2, (n - k, 2))  # (x, y) of a cell corner
    near = corner + rng.normal(0.0, 1.2, (n - k, 2))
    near = np.column_stack([near, rng.uniform(-math.pi, math.pi, n - k)])
    return np.ascontiguousarray(np.concatenate([uniform, near]))


@functools.cache
def cases() -> list[tuple[str, str, np.ndarray, np.ndarray, np.ndarray]]:
    """``(map, footprint, occ, fp, poses)`` for every map and footprint."""
    rng = np.random.default_rng(7)
    out = []
    for mname, occ in maps().items():
        for fname, fp in FOOTPRINTS.items():
            out.append(
                (mname, fname, occ, fp.kernel_params(), random_poses(occ, POSES_PER_CASE, rng))
            )
    return out


@functools.cache
def exact_answers(i: int) -> np.ndarray:
    _, _, occ, fp, poses = cases()[i]
    return np.array([pose_is_free_exact(occ, fp, *p) for p in poses])


# --- the exact kernel against the reference ---------------------------------------------


def test_exact_matches_the_reference_on_random_poses():
    total = free = 0
    for i, (mname, fname, occ, fp, poses) in enumerate(cases()):
        got = exact_answers(i)
        want = np.array([footprint_slow.pose_is_free_slow(occ, fp, p) for p in poses])
        bad = np.flatnonzero(got != want)
        assert bad.size == 0, (mname, fname, poses[bad[:5]].tolist(), got[bad[:5]].tolist())
        total += len(poses)
        free += int(got.sum())
    assert total >= 20_000
    assert 0.2 < free / total < 0.8  # both answers are well represented


def test_batch_exact_and_reference_paths():
    rng = np.random.default_rng(3)
    occ = maps()["forest"]
    for fp in FOOTPRINTS.values():
        params = fp.kernel_params()
        for _ in range(30):
            start = rng.uniform(2, 62, 3)
            path = start + np.cumsum(rng.normal(0, 0.3, (12, 3)), axis=0)
            want = footprint_slow.path_is_free_slow(occ, params, path)
            assert footprint_slow.path_is_free_slow(GridMap(occ), fp, path) == want
            assert poses_are_free_exact(occ, params, path) == want
            assert all(pose_is_free_exact(occ, params, *p) for p in path) == want
    assert poses_are_free_exact(occ, FOOTPRINTS["disc"].kernel_params(), np.empty((0, 3)))
    assert footprint_slow.path_is_free_slow(occ, FOOTPRINTS["disc"].kernel_params(), [])


def test_kinds_and_non_finite_poses():
    assert (KIND_DISC, KIND_RECTANGLE) == (0, 1)
    occ = np.zeros((10, 10), bool)
    fp = FOOTPRINTS["rect-4x2"].kernel_params()
    assert pose_is_free_exact(occ, fp, 5.0, 5.0, 0.3)
    for bad in ((math.nan, 5.0, 0.0), (5.0, math.inf, 0.0), (5.0, 5.0, math.nan)):
        assert not pose_is_free_exact(occ, fp, *bad)
        assert not footprint_slow.pose_is_free_slow(occ, fp, bad)
    cs = build_cspace(occ, fp, 8)
    for bad in ((math.nan, 5.0, 0.0), (5.0, 5.0, math.inf), (5.0, 5.0, -math.nan)):
        assert not pose_is_free(occ, cs.fp, cs.state, *bad)


# --- poses placed at contact by construction ----------------------------------------------


def one_cell(h=20, w=20, r=9, c=10) -> np.ndarray:
    occ = np.zeros((h, w), bool)
    occ[r, c] = True
    return occ


def contact_cases():
    """``(occ, fp, pose, free)`` placed exactly at contact or just clear of it."""
    out = []
    occ = one_cell()  # cell (9, 10): the square [10, 11] x [9, 10]
    rect = Footprint.rectangle(4.0, 2.0).kernel_params()  # front = back = 2, half width 1
    # Heading 0: every coordinate below is exact in binary floating point.
    out += [
        (occ, rect, (8.0, 9.5, 0.0), False),  # front edge on the cell's left edge
        (occ, rect, (8.0 - 2**-30, 9.5, 0.0), True),  # just clear of it
        (occ, rect, (13.0, 9.5, 0.0), False),  # back edge on the cell's right edge
        (occ, rect, (13.0 + 2**-30, 9.5, 0.0), True),
        (occ, rect, (8.0, 8.0, 0.0), False),  # corner (10, 9) on corner (10, 9)
        (occ, rect, (8.0, 8.0 - 2**-30, 0.0), True),
        (occ, rect, (8.0 - 2**-30, 8.0, 0.0), True),
        (occ, rect, (12.0, 11.0, 0.0), False),  # the rectangle's top edge on the bottom edge
        (occ, rect, (12.0, 11.0 + 2**-30, 0.0), True),
    ]
    empty = np.zeros((12, 16), bool)  # the map's border
    out += [
        (empty, rect, (2.0, 6.0, 0.0), False),  # back edge on x = 0
        (empty, rect, (2.0 + 2**-30, 6.0, 0.0), True),
        (empty, rect, (14.0, 6.0, 0.0), False),  # front edge on x = W
        (empty, rect, (8.0, 11.0, 0.0), False),  # side on y = H
        (empty, rect, (8.0, 11.0 - 2**-30, 0.0), True),
    ]
    disc = Footprint.disc(1.25).kernel_params()
    out += [
        (occ, disc, (8.75, 9.5, 0.0), False),  # touches the left edge
        (occ, disc, (8.75 - 2**-30, 9.5, 0.0), True),
        (occ, disc, (9.25, 8.0, 0.0), False),  # 3-4-5: touches corner (10, 9) exactly
        (occ, disc, (9.25 - 2**-30, 8.0, 0.0), True),
        (empty, disc, (1.25, 6.0, 0.0), False),  # touches x = 0
        (empty, disc, (1.25 + 2**-30, 6.0, 0.0), True),
    ]
    ahead = Footprint.disc(1.25, 2.0).kernel_params()  # centre 2 cells ahead
    out += [
        (occ, ahead, (6.75, 9.5, 0.0), False),
        (occ, ahead, (6.75 - 2**-30, 9.5, 0.0), True),
    ]
    return out


def rotated_contact_cases(rng: np.random.Generator, n: int = 400):
    """At random headings: a rectangle's vertex or a cell's corner ``1e-7`` off contact."""
    out = []
    occ = one_cell(30, 30, 14, 15)
    r0, c0 = 14, 15
    for i in range(n):
        fp = FOOTPRINTS[["rect-4x2", "rect-car", "rect-thin", "rect-ahead"][i % 4]]
        _, front, back, hw = fp.kernel_params()
        th = rng.uniform(-math.pi, math.pi)
        c, s = math.cos(th), math.sin(th)
        gap = 1e-7 if (i // 8) % 2 else -1e-7  # > 0: clear; < 0: overlapping
        if (i // 4) % 2:
            # The rectangle's vertex of largest x (relative to the reference) just left of,
            # or just inside, the cell's left edge x = c0, at a height inside the cell.
            verts = [(u * c - v * s, u * s + v * c) for u, v in
                     ((front, -hw), (front, hw), (-back, hw), (-back, -hw))]  # fmt: skip
            vx, vy = max(verts)
            x = c0 - gap - vx
            y = rng.uniform(r0 + 0.1, r0 + 0.9) - vy
        else:
            # The cell's corner farthest along -u (u: the heading) just beyond, or just
            # inside, the rectangle's front edge, at a point inside that edge.
            corners = [(c0, r0), (c0 + 1, r0), (c0 + 1, r0 + 1), (c0, r0 + 1)]
            qx, qy = min(corners, key=lambda q: q[0] * c + q[1] * s)
            t = rng.uniform(-0.9, 0.9) * hw
            x = qx - (front + gap) * c + t * s
            y = qy - (front + gap) * s - t * c
        out.append((occ, fp.kernel_params(), (x, y, th), gap > 0))
    return out


def test_contact_by_construction():
    rng = np.random.default_rng(11)
    built = {}  # more maps and footprints than the C-space cache keeps
    cases = contact_cases() + rotated_contact_cases(rng)
    assert sum(free for *_, free in cases) == len(cases) // 2  # half clear, half contact
    for occ, fp, pose, free in cases:
        assert footprint_slow.pose_is_free_slow(occ, fp, pose) == free, (fp.tolist(), pose)
        assert pose_is_free_exact(occ, fp, *pose) == free, (fp.tolist(), pose)
        for bins in BINS:
            key = (id(occ), tuple(fp), bins)
            if key not in built:
                built[key] = build_cspace(occ, fp, bins)
            cs = built[key]
            assert pose_is_free(occ, cs.fp, cs.state, *pose) == free, (fp.tolist(), pose, bins)


# --- the fast path ------------------------------------------------------------------------


@pytest.mark.parametrize("bins", BINS)
def test_fast_path_equals_exact_on_every_pose(bins):
    checked = 0
    for i, (mname, fname, occ, fp, poses) in enumerate(cases()):
        cs = build_cspace(occ, fp, bins)
        want = exact_answers(i)
        got = np.array([pose_is_free(occ, cs.fp, cs.state, *p) for p in poses])
        bad = np.flatnonzero(got != want)
        assert bad.size == 0, (mname, fname, bins, poses[bad[:5]].tolist())
        assert cs.poses_are_free(poses[want]) and (want.all() or not cs.poses_are_free(poses))
        checked += len(poses)
    assert checked >= 20_000


def test_fast_path_outside_the_map_and_odd_headings():
    # A disc well ahead of a reference point that lies outside the map: free all the same.
    occ = np.zeros((10, 10), bool)
    fp = Footprint.disc(1.0, 4.0).kernel_params()
    cs = build_cspace(occ, fp, 16)
    assert pose_is_free_exact(occ, fp, -1.0, 5.0, 0.0)
    assert pose_is_free(occ, cs.fp, cs.state, -1.0, 5.0, 0.0)
    assert not pose_is_free(occ, cs.fp, cs.state, -1.0, 5.0, math.pi)
    rng = np.random.default_rng(5)
    occ = maps()["random-dense"]
    fp = FOOTPRINTS["rect-car"].kernel_params()
    h, w = occ.shape
    thetas = np.concatenate(
        [
            np.arange(-64, 65) * (math.pi / 32),  # bin edges of 64 bins (and of 1, 8, 32)
            np.nextafter(np.arange(-64, 65) * (math.pi / 32), -np.inf),
            [2 * math.pi, -2 * math.pi, -1e-300, 1e-300, 5e3, -5e3, 2e4, -3e6, 1e12],
        ]
    )
    for bins in (8, 64):
        cs = build_cspace(occ, fp, bins)
        for th in thetas:
            for x, y in rng.uniform(0, 1, (6, 2)) * (w, h):
                assert pose_is_free(occ, cs.fp, cs.state, x, y, th) == pose_is_free_exact(
                    occ, fp, x, y, th
                ), (x, y, th, bins)
        # On cell edges and corners: x or y (or both) an exact integer.
        for _ in range(100):
            th = rng.uniform(-4, 4)
            ix, iy = float(rng.integers(0, w)), float(rng.integers(0, h))
            fx, fy = rng.uniform(0, w), rng.uniform(0, h)
            for px, py in ((ix, fy), (fx, iy), (ix, iy)):
                assert pose_is_free(occ, cs.fp, cs.state, px, py, th) == pose_is_free_exact(
                    occ, fp, px, py, th
                )


def test_batch_fast_path():
    occ = maps()["maze"]
    rng = np.random.default_rng(9)
    for fp in FOOTPRINTS.values():
        cs = build_cspace(occ, fp, 32)
        for _ in range(20):
            path = rng.uniform(1, 63, 3) + np.cumsum(rng.normal(0, 0.25, (15, 3)), axis=0)
            want = poses_are_free_exact(occ, cs.fp, path)
            assert poses_are_free(occ, cs.fp, cs.state, path) == want
            assert cs.poses_are_free(path) == want
        assert poses_are_free(occ, cs.fp, cs.state, np.empty((0, 3)))


# --- the C-space maps -----------------------------------------------------------------------


def holds_reference(fp: Footprint) -> bool:
    """Whether the footprint holds its reference point."""
    _, front, back, hw = fp.kernel_params()
    return abs(front) <= hw if fp.kind == "disc" else min(front, back) >= 0


def cell_bin_poses(r: int, c: int, k: int, bins: int) -> np.ndarray:
    """Poses on a grid over cell (r, c) and heading bin k, edges and corners included."""
    below = 1.0 - 1e-12
    frac = np.array([0.0, 0.25, 0.5, 0.75, below])
    width = 2 * math.pi / bins
    ths = (k + np.array([0.0, 0.2, 0.5, 0.8, below])) * width
    xs, ys, ts = np.meshgrid(c + frac, r + frac, ths, indexing="ij")
    return np.column_stack([xs.ravel(), ys.ravel(), ts.ravel()])


@pytest.mark.parametrize("fname", list(FOOTPRINTS))
def test_cspace_states_hold_for_every_pose_of_cell_and_bin(fname):
    rng = np.random.default_rng(13)
    fp = FOOTPRINTS[fname]
    for mname in ("forest", "random-dense"):
        occ = maps()[mname]
        for bins in (8, 32):
            cs = build_cspace(occ, fp, bins)
            assert cs.state.shape == (bins, *occ.shape) and cs.state.dtype == np.int8
            assert set(np.unique(cs.state)) <= {FREE, HIT, CHECK}
            for value, free in ((FREE, True), (HIT, False)):
                where = np.argwhere(cs.state == value)
                if len(where) == 0:
                    continue
                for k, r, c in where[rng.integers(0, len(where), 25)]:
                    for p in cell_bin_poses(r, c, k, bins):
                        assert pose_is_free_exact(occ, cs.fp, *p) == free, (value, k, r, c, p)
            # A footprint that holds its reference point collides wherever that point
            # lies in an occupied cell.
            if holds_reference(fp):
                assert (cs.state[:, occ] != FREE).all()


def test_cspace_is_informative_and_builders_agree():
    occ = maps()["rooms"]  # at 64 x 64 (the share of CHECK falls on larger maps)
    shares = build_cspace(occ, FOOTPRINTS["rect-4x2"], 64).shares()
    assert shares["check"] < 0.4 and shares["free"] > 0.15 and shares["hit"] > 0.15
    assert abs(sum(shares.values()) - 1.0) < 1e-12
    # A centred disc turns onto itself: the bin count cannot matter.
    one = build_cspace(occ, FOOTPRINTS["disc"], 1).state
    assert (build_cspace(occ, FOOTPRINTS["disc"], 8).state == one[0]).all()
    for mname in ("forest", "random-sparse"):
        for fp in FOOTPRINTS.values():
            for bins in (1, 8, 64):
                runs = build_cspace(maps()[mname], fp, bins).state
                fft = build_cspace(maps()[mname], fp, bins, method="fft")  # cached: "runs"
                assert fft.state is runs
                clear_cspace_cache()
                fft = build_cspace(maps()[mname], fp, bins, method="fft").state
                np.testing.assert_array_equal(fft, runs, err_msg=f"{mname} {fp} {bins}")


def test_kernels_fit_their_radius_and_nest():
    for fp in FOOTPRINTS.values():
        for bins in (1, 8, 64):
            half, sups, subs, _ = _kernels(fp.kernel_params(), bins)
            assert sups.shape == subs.shape == (bins, 2 * half + 1, 2 * half + 1)
            for ring in (sups[:, 0], sups[:, -1], sups[:, :, 0], sups[:, :, -1]):
                assert not ring.any()  # nothing beyond the reach was cut off
            assert not (subs & ~sups).any()  # a sure hit is within the superset
            if holds_reference(fp):
                assert sups[:, half, half].all()  # its own cell is always near


def test_cspace_cache_and_errors():
    clear_cspace_cache()
    occ = maps()["city"]
    fp = FOOTPRINTS["rect-car"]
    a = build_cspace(occ, fp, 16)
    assert build_cspace(occ.copy(), fp.kernel_params(), 16) is a  # same content, same map
    assert build_cspace(GridMap(occ), fp, 16) is a
    assert build_cspace(occ, fp, 17) is not a
    assert not a.state.flags.writeable and not a.occ.flags.writeable
    assert a.bins == 16 and a.fp.tolist() == fp.kernel_params().tolist()
    other = occ.copy()
    other[0, 0] = not other[0, 0]
    assert build_cspace(other, fp, 16) is not a
    clear_cspace_cache()
    assert build_cspace(occ, fp, 16) is not a
    for bad in (0, -3, 2.5, True):
        with pytest.raises(ConfigError, match="bins must be an integer >= 1"):
            build_cspace(occ, fp, bad)
    with pytest.raises(ConfigError, match="unknown C-space builder"):
        build_cspace(occ, fp, 8, method="magic")
    with pytest.raises(ConfigError, match="footprint"):
        build_cspace(occ, [1.0, 2.0], 8)
    with pytest.raises(ConfigError, match="2-D"):
        build_cspace(np.zeros(5, bool), fp, 8)


def test_footprint_reach_matches_poses():
    for fp in FOOTPRINTS.values():
        assert footprint_reach(fp) == pytest.approx(fp.reach)
        assert footprint_reach(fp.kernel_params()) == pytest.approx(fp.reach)


# --- rpnn.maps.poses: footprints ---------------------------------------------------------------


def test_footprint_kernel_params_and_polygon():
    fp = Footprint.rectangle(4.0, 2.0, 1.0)
    assert fp.kernel_params().tolist() == [KIND_RECTANGLE, 3.0, 1.0, 1.0]
    assert Footprint.disc(1.5, -0.5).kernel_params().tolist() == [KIND_DISC, -0.5, 0.0, 1.5]
    assert fp.polygon((0.0, 0.0, 0.0)).tolist() == [[3.0, -1.0], [3.0, 1.0], [-1.0, 1.0],
                                                    [-1.0, -1.0]]  # fmt: skip
    pose = (5.0, 7.0, 0.7)
    poly = fp.polygon(pose)
    np.testing.assert_allclose(poly, footprint_slow.rectangle_corners(fp.kernel_params(), pose))
    x, y = poly[:, 0], poly[:, 1]
    assert 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) == pytest.approx(8.0)  # CCW
    # Turned a quarter: the front points along +y.
    np.testing.assert_allclose(fp.polygon((0, 0, math.pi / 2))[0], [1.0, 3.0], atol=1e-12)
    disc = Footprint.disc(2.0, 1.0)
    ring = disc.polygon((1.0, 1.0, math.pi))
    assert ring.shape == (32, 2)
    np.testing.assert_allclose(np.hypot(ring[:, 0], ring[:, 1] - 1.0), 2.0)


def test_footprint_reach_inscribed_radius_and_check_step():
    rng = np.random.default_rng(1)
    for fp in list(FOOTPRINTS.values()) + [Footprint.rectangle(2, 1, -3)]:
        if fp.kind == "rectangle":
            for th in rng.uniform(-4, 4, 5):
                corners = fp.polygon((0.0, 0.0, th))
                assert fp.reach == pytest.approx(np.hypot(*corners.T).max())
            assert fp.inscribed_radius == 0.5 * min(fp.length, fp.width)
        else:
            assert fp.reach == abs(fp.offset) + fp.radius
            assert fp.inscribed_radius == fp.radius
    fp = Footprint.rectangle(4.0, 2.0)  # reach sqrt(5)
    assert fp.reach == pytest.approx(math.sqrt(5.0))
    assert fp.check_step(4.0) == pytest.approx(0.5 / (1.0 + math.sqrt(5.0) / 4.0))
    assert Footprint.disc(1.0).check_step(1.0) == 0.25
    assert CarRobot(2.0, Footprint.disc(1.0)).check_step == 0.5 / 1.5


def test_footprint_parse():
    assert Footprint.parse("4,2") == Footprint.rectangle(4.0, 2.0)
    assert Footprint.parse(" 3, 1.5, 0.75 ") == Footprint.rectangle(3.0, 1.5, 0.75)
    assert Footprint.parse("DISC:1.5") == Footprint.disc(1.5)
    assert Footprint.parse("disc:1,0.5") == Footprint.disc(1.0, 0.5)
    for bad in ("abc", "4", "1,2,3,4", "disc:", "disc:1,2,3", "disc:x", "4;2", ""):
        with pytest.raises(ConfigError, match=r"cannot read footprint .*LENGTH,WIDTH\[,OFFSET\]"):
            Footprint.parse(bad)
    with pytest.raises(ConfigError, match="length must be > 0"):
        Footprint.parse("-1,2")
    with pytest.raises(ConfigError, match="radius > 0"):
        Footprint.parse("disc:0")


def test_footprint_validation():
    with pytest.raises(ConfigError, match="'disc' or a 'rectangle'"):
        Footprint("square", 1.0, 1.0)
    with pytest.raises(ConfigError, match="width must be > 0"):
        Footprint.rectangle(1.0, math.nan)
    with pytest.raises(ConfigError, match="length == width"):
        Footprint("disc", 1.0, 2.0)
    with pytest.raises(ConfigError, match="offset must be finite"):
        Footprint.rectangle(1.0, 1.0, math.inf)


# --- rpnn.maps.poses: car problems -------------------------------------------------------------


def test_car_problem_validation():
    occ = np.zeros((20, 30), bool)
    occ[8:12, 14:16] = True
    robot = CarRobot(3.0, Footprint.rectangle(3.0, 1.5, 0.75))
    ok = CarProblem(GridMap(occ), (4.0, 4.0, 0.0), (25.0, 15.0, 7.0), robot)
    assert ok.goal[2] == pytest.approx(7.0 - 2 * math.pi) and ok.start_xy == (4.0, 4.0)
    assert CarProblem(occ, (4.0, 4.0, 0.0), (25.0, 15.0, 7.0), robot) == ok
    with pytest.raises(InvalidProblemError, match="footprint at start .* overlaps an obstacle"):
        CarProblem(occ, (12.5, 10.0, 0.0), (25.0, 15.0, 0.0), robot)  # nose in the block
    with pytest.raises(InvalidProblemError, match="footprint at goal .* leaves the map"):
        CarProblem(occ, (4.0, 4.0, 0.0), (29.5, 15.0, 0.0), robot)  # nose out of the map
    with pytest.raises(InvalidProblemError, match="outside the map"):
        CarProblem(occ, (-1.0, 4.0, 0.0), (25.0, 15.0, 0.0), robot)
    with pytest.raises(InvalidProblemError, match="same pose"):
        CarProblem(occ, (4.0, 4.0, 0.0), (4.0, 4.0, 0.0), robot)
    with pytest.raises(InvalidProblemError, match="three finite numbers"):
        CarProblem(occ, (4.0, 4.0), (25.0, 15.0, 0.0), robot)
    with pytest.raises(ConfigError, match="larger than the map"):
        CarProblem(occ, (4.0, 4.0, 0.0), (25.0, 15.0, 0.0), CarRobot(31.0))
    with pytest.raises(ConfigError, match="needs a CarRobot"):
        CarProblem(occ, (4.0, 4.0, 0.0), (25.0, 15.0, 0.0), "car")
    for radius in (0.0, -1.0, math.nan, math.inf):
        with pytest.raises(ConfigError, match="turning radius must be > 0"):
            CarRobot(radius)
    with pytest.raises(ConfigError, match="footprint must be a Footprint"):
        CarRobot(2.0, footprint=(3.0, 1.5))


@pytest.mark.parametrize("name", ["rect-car", "disc-offset"])
def test_straight_drive_matches_the_plain_test_at_every_step(name):
    # the plain reference at the same evenly spaced poses, the end included
    fp = FOOTPRINTS[name]
    rng = np.random.default_rng(7)
    occ = maps()["city"]
    step = fp.check_step(3.0)
    agree = {True: 0, False: 0}
    for x, y, th in random_poses(occ, 300, rng):
        length = float(rng.uniform(-6.0, 6.0))
        n = max(math.ceil(abs(length) / step), 1)
        steps = [(x, y, th)] + [
            (x + length * i / n * math.cos(th), y + length * i / n * math.sin(th), th)
            for i in range(1, n + 1)
        ]
        want = all(footprint_slow.pose_is_free_slow(occ, fp, q) for q in steps)
        got = straight_is_free_exact(occ, fp.kernel_params(), x, y, th, length, step)
        assert got == want, (x, y, th, length)
        agree[want] += 1
    assert min(agree.values()) > 10  # both answers occur
