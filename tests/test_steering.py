"""Dubins and Reeds–Shepp steering (rpnn.geometry.steering): against OMPL's state spaces,
against the plain reference (tests/reference/steering_slow.py), and the properties every
path must have."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from rpnn.errors import ConfigError, InvalidProblemError
from rpnn.geometry import steering as st

try:  # pytest puts tests/ on sys.path (no tests/__init__.py)
    from reference.steering_slow import end_pose_slow, shortest_slow
except ImportError:  # pragma: no cover - run from the repository root as a package
    from tests.reference.steering_slow import end_pose_slow, shortest_slow

KINDS = [("dubins", st.DUBINS), ("reeds-shepp", st.REEDS_SHEPP)]


def _pairs(seed: int, n: int, close: float = 0.0) -> np.ndarray:
    """``(n, 7)``: ``x0, y0, t0, x1, y1, t1, radius``; positions in ``[-20, 20]^2``, radii
    in ``[0.5, 10]``; a share ``close`` of the goals within three radii of the start (where
    the CCC, CCCC and CCSCC words win)."""
    rng = np.random.default_rng(seed)
    out = np.empty((n, 7))
    out[:, [0, 1, 3, 4]] = rng.uniform(-20.0, 20.0, (n, 4))
    out[:, [2, 5]] = rng.uniform(-math.pi, math.pi, (n, 2))
    out[:, 6] = rng.uniform(0.5, 10.0, n)
    k = int(round(close * n))
    out[:k, 3:5] = out[:k, 0:2] + rng.uniform(-3.0, 3.0, (k, 2)) * out[:k, 6:7]
    return out


def _path(kind: int, row):
    types = np.empty(st.MAX_SEGMENTS, dtype=np.int64)
    lengths = np.empty(st.MAX_SEGMENTS)
    total = st.shortest(kind, *row[:6], row[6], types, lengths)
    return total, types, lengths


def _angle_gap(a: float, b: float) -> float:
    return abs((a - b + math.pi) % (2.0 * math.pi) - math.pi)


def _end_error(row, types, lengths) -> tuple[float, float]:
    """Position error relative to ``max(radius, |goal - start|)``, and angle error, of the
    path's end against the goal."""
    x, y, t = st.pose_at(*row[:3], types, lengths, row[6], math.inf)
    scale = max(row[6], math.hypot(row[3] - row[0], row[4] - row[1]))
    return math.hypot(x - row[3], y - row[4]) / scale, _angle_gap(t, row[5])


def _disagreements(ours, theirs, valid, what: str) -> int:
    """Pairs whose lengths differ by more than 1e-9 relative; each must be a valid curve
    of ours that is not longer than the other's."""
    ours, theirs = np.asarray(ours), np.asarray(theirs)
    off = np.abs(ours - theirs) > 1e-9 * np.maximum(theirs, 1e-12)
    for i in np.flatnonzero(off):
        assert valid[i], f"{what}: pair {i} disagrees and our curve misses the goal"
        assert ours[i] <= theirs[i] * (1.0 + 1e-9), (
            f"{what}: pair {i}: ours {ours[i]!r} is longer than {theirs[i]!r}"
        )
    return int(off.sum())


# ---------------------------------------------------------------------------------------
# OMPL


def _ompl_distances(kind: str, pairs: np.ndarray) -> np.ndarray:
    ob = pytest.importorskip("ompl.base")
    out = np.empty(len(pairs))
    spaces = {}
    for i, row in enumerate(pairs):
        r = float(row[6])
        if r not in spaces:
            if kind == "dubins":
                space = ob.DubinsStateSpace(r)  # isSymmetric=False: from start to goal
                assert not space.hasSymmetricDistance()
            else:
                space = ob.ReedsSheppStateSpace(r)
            spaces = {r: (space, space.allocState(), space.allocState())}
        space, a, b = spaces[r]
        a.setX(row[0]), a.setY(row[1]), a.setYaw(row[2])
        b.setX(row[3]), b.setY(row[4]), b.setYaw(row[5])
        out[i] = space.distance(a, b)
    return out


@pytest.mark.parametrize("name, kind", KINDS)
def test_lengths_match_ompl(name, kind):
    pairs = _pairs(11 + kind, 10_000, close=0.2)
    theirs = _ompl_distances(name, pairs)
    ours, valid = [], []
    for row in pairs:
        total, types, lengths = _path(kind, row)
        pos, ang = _end_error(row, types, lengths)
        ours.append(total)
        valid.append(pos <= 1e-8 and ang <= 1e-8)
    n = _disagreements(ours, theirs, valid, f"{name} vs OMPL")
    assert n <= 0.005 * len(pairs), f"{n} of {len(pairs)} pairs disagree with OMPL"


# ---------------------------------------------------------------------------------------
# The plain reference


@pytest.mark.parametrize("name, kind", KINDS)
def test_lengths_match_the_reference(name, kind):
    pairs = _pairs(21 + kind, 2_000, close=0.4)
    ours, theirs, valid = [], [], []
    for row in pairs:
        total, types, lengths = _path(kind, row)
        pos, ang = _end_error(row, types, lengths)
        ref, word = shortest_slow(name, row[:3], row[3:6], row[6])
        ex, ey, et = end_pose_slow(row[:3], word, row[6])
        scale = max(row[6], math.hypot(row[3] - row[0], row[4] - row[1]))
        assert math.hypot(ex - row[3], ey - row[4]) <= 1e-8 * scale
        assert _angle_gap(et, row[5]) <= 1e-8
        assert ref == pytest.approx(sum(abs(v) for _, v in word), rel=1e-12)
        ours.append(total)
        theirs.append(ref)
        valid.append(pos <= 1e-8 and ang <= 1e-8)
    n = _disagreements(ours, theirs, valid, f"{name} vs the reference")
    assert n <= 0.005 * len(pairs)


# ---------------------------------------------------------------------------------------
# Properties of every path

PROPERTY_PAIRS = _pairs(31, 3_000, close=0.4)


@pytest.mark.parametrize("name, kind", KINDS)
def test_every_path_reaches_the_goal_and_is_well_formed(name, kind):
    for row in PROPERTY_PAIRS:
        total, types, lengths = _path(kind, row)
        assert total == st.distance(kind, *row[:6], row[6])  # bit for bit
        n = int(np.count_nonzero(types != st.SEG_NONE))
        assert (types[:n] != st.SEG_NONE).all() and (types[n:] == st.SEG_NONE).all()
        assert set(types[:n].tolist()) <= {st.SEG_LEFT, st.SEG_STRAIGHT, st.SEG_RIGHT}
        assert (lengths[:n] != 0.0).all() and (lengths[n:] == 0.0).all()
        assert total == np.abs(lengths).sum()
        if kind == st.DUBINS:
            assert (lengths >= 0.0).all()
        pos, ang = _end_error(row, types, lengths)
        assert pos <= 1e-8 and ang <= 1e-8, (row, types, lengths)
        assert total >= math.hypot(row[3] - row[0], row[4] - row[1]) * (1.0 - 1e-12)


def test_reeds_shepp_is_never_longer_than_dubins():
    for row in PROPERTY_PAIRS:
        rs = st.distance(st.REEDS_SHEPP, *row[:6], row[6])
        assert rs <= st.distance(st.DUBINS, *row[:6], row[6]) * (1.0 + 1e-12)


def test_reeds_shepp_is_symmetric_and_dubins_is_not():
    asymmetric = 0
    for row in PROPERTY_PAIRS:
        back = (*row[3:6], *row[0:3], row[6])
        ab = st.distance(st.REEDS_SHEPP, *row[:6], row[6])
        assert st.distance(st.REEDS_SHEPP, *back) == pytest.approx(ab, rel=1e-9)
        dab = st.distance(st.DUBINS, *row[:6], row[6])
        asymmetric += abs(st.distance(st.DUBINS, *back) - dab) > 1e-6 * dab
    assert asymmetric > len(PROPERTY_PAIRS) // 2


@pytest.mark.parametrize("name, kind", KINDS)
def test_lengths_scale_with_the_radius(name, kind):
    rng = np.random.default_rng(41)
    for row in PROPERTY_PAIRS[:500]:
        r = rng.uniform(0.5, 10.0)
        unit = st.distance(kind, *row[:6], 1.0)
        scaled = st.distance(kind, row[0] * r, row[1] * r, row[2], row[3] * r, row[4] * r,
                             row[5], r)  # fmt: skip
        assert scaled == pytest.approx(r * unit, rel=1e-9)


@pytest.mark.parametrize("name, kind", KINDS)
def test_headings_are_taken_modulo_a_turn(name, kind):
    for row in PROPERTY_PAIRS[:300]:
        d = st.distance(kind, *row[:6], row[6])
        turned = (row[0], row[1], row[2] + 6 * math.pi, row[3], row[4], row[5] - 4 * math.pi)
        assert st.distance(kind, *turned, row[6]) == pytest.approx(d, rel=1e-9, abs=1e-9)


@pytest.mark.parametrize("name, kind", KINDS)
def test_interpolate_spacing_ends_and_length(name, kind):
    for row in PROPERTY_PAIRS[:300]:
        total, types, lengths = _path(kind, row)
        ds = 0.37
        poses = st.interpolate(*row[:3], types, lengths, row[6], ds)
        steps = max(math.ceil(total / ds), 1)
        assert poses.shape == (steps + 1, 3)
        assert poses[0].tolist() == pytest.approx([row[0], row[1], row[2]], abs=1e-12)
        assert tuple(poses[-1]) == st.pose_at(*row[:3], types, lengths, row[6], total)
        assert np.all((poses[:, 2] >= -math.pi) & (poses[:, 2] < math.pi))
        chords = np.hypot(*np.diff(poses[:, :2], axis=0).T)
        assert chords.max() <= total / steps * (1 + 1e-9) <= ds * (1 + 1e-9)
        # Each pose is the pose at its arc length.
        for i in (1, steps // 2, steps - 1):
            at = st.pose_at(*row[:3], types, lengths, row[6], i * total / steps)
            assert poses[i, :2] == pytest.approx(at[:2], abs=1e-9)
            assert _angle_gap(poses[i, 2], at[2]) <= 1e-9


@pytest.mark.parametrize("name, kind", KINDS)
def test_length_is_the_integral_of_a_fine_polyline(name, kind):
    for row in PROPERTY_PAIRS[:150]:
        total, types, lengths = _path(kind, row)
        n = int(np.count_nonzero(types != st.SEG_NONE))
        h = total / 2000
        poly = st.interpolate(*row[:3], types, lengths, row[6], h * (1 + 1e-12))
        chord = np.hypot(*np.diff(poly[:, :2], axis=0).T).sum()
        # A chord is shorter than its arc by about h^3 / (24 r^2); a chord over a cusp by
        # up to 2 h.
        cusps = int(np.count_nonzero(np.diff(np.sign(lengths[:n])) != 0))
        slack = total * h * h / (12.0 * row[6] ** 2) + 2.0 * h * cusps + 1e-9 * total
        assert total - slack <= chord <= total * (1 + 1e-12)


def test_pose_at_clamps_and_wraps():
    row = (1.0, 2.0, 3.0, -4.0, 5.0, -2.0, 1.5)
    total, types, lengths = _path(st.REEDS_SHEPP, row)
    start = st.pose_at(*row[:3], types, lengths, row[6], -1.0)
    assert start == pytest.approx((1.0, 2.0, 3.0))
    assert st.pose_at(*row[:3], types, lengths, row[6], total + 5.0) == st.pose_at(
        *row[:3], types, lengths, row[6], total
    )
    wrapped = st.pose_at(0.0, 0.0, 7.0, types, lengths, 1.0, 0.0)
    assert wrapped[2] == pytest.approx(7.0 - 2 * math.pi)


# ---------------------------------------------------------------------------------------
# Known answers


PI = math.pi
D, RS = st.DUBINS, st.REEDS_SHEPP
LEFT, STRAIGHT, RIGHT = st.SEG_LEFT, st.SEG_STRAIGHT, st.SEG_RIGHT


@pytest.mark.parametrize(
    "kind, goal, radius, length, word",
    [
        (D, (5.0, 0.0, 0.0), 1.0, 5.0, [(STRAIGHT, 5.0)]),
        (RS, (-3.0, 0.0, 0.0), 2.0, 3.0, [(STRAIGHT, -3.0)]),
        # A quarter turn to the left, one to the right.
        (D, (2.0, 2.0, PI / 2), 2.0, PI, [(LEFT, PI)]),
        (D, (2.0, -2.0, -PI / 2), 2.0, PI, [(RIGHT, PI)]),
        # Backwards along a circle.
        (RS, (-1.0, 1.0, -PI / 2), 1.0, PI / 2, [(LEFT, -PI / 2)]),
        # Straight behind: a half turn, the straight, a half turn (Dubins).
        (D, (-1.0, 0.0, 0.0), 1.0, 2 * PI + 1.0, None),
        # Turning on the spot: 7 pi / 3 forward only, pi with reversing.
        (D, (0.0, 0.0, PI), 1.0, 7 * PI / 3, None),
        (RS, (0.0, 0.0, PI), 1.0, PI, None),
        (D, (0.0, 0.0, 0.0), 1.0, 0.0, []),
        (RS, (0.0, 0.0, 0.0), 3.0, 0.0, []),
    ],
)
def test_known_answers(kind, goal, radius, length, word):
    row = (0.0, 0.0, 0.0, *goal, radius)
    total, types, lengths = _path(kind, row)
    assert total == pytest.approx(length, rel=1e-12, abs=1e-12)
    if word is not None:
        n = len(word)
        assert types[:n].tolist() == [t for t, _ in word]
        assert lengths[:n].tolist() == pytest.approx([v for _, v in word], rel=1e-12)
        assert (types[n:] == st.SEG_NONE).all()
    pos, ang = _end_error(row, types, lengths)
    assert pos <= 1e-12 and ang <= 1e-12


def test_the_reference_is_slow_but_right_on_known_answers():
    assert shortest_slow("dubins", (0, 0, 0), (0, 0, math.pi), 1.0)[0] == pytest.approx(
        7 * math.pi / 3
    )
    assert shortest_slow("reeds-shepp", (0, 0, 0), (-3, 0, 0), 2.0) == (3.0, [("S", -3.0)])


def test_unknown_kind_in_a_kernel_raises():
    with pytest.raises(ValueError, match="steering kind"):
        st.distance(7, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0)
    types = np.array([st.SEG_STRAIGHT, -1, -1, -1, -1])
    with pytest.raises(ValueError, match="ds"):
        st.interpolate(0.0, 0.0, 0.0, types, np.array([1.0, 0, 0, 0, 0]), 1.0, 0.0)


# ---------------------------------------------------------------------------------------
# The Python layer


def test_constants():
    assert st.STEERING_KINDS == {"dubins": st.DUBINS, "reeds-shepp": st.REEDS_SHEPP}
    assert (st.SEG_LEFT, st.SEG_STRAIGHT, st.SEG_RIGHT, st.SEG_NONE) == (0, 1, 2, -1)
    assert st.MAX_SEGMENTS == 5


def test_steering_path_fields_word_end_and_poses():
    p = st.steering_path("dubins", (0, 0, 0), (6, -3, 0), 1.0)
    assert p.kind == "dubins" and p.start == (0.0, 0.0, 0.0) and p.radius == 1.0
    assert p.word == "RSL" and p.types == (st.SEG_RIGHT, st.SEG_STRAIGHT, st.SEG_LEFT)
    assert p.length == sum(p.lengths)
    assert p.end == pytest.approx((6.0, -3.0, 0.0), abs=1e-12)
    poses = p.poses(0.5)
    assert poses.shape == (math.ceil(p.length / 0.5) + 1, 3)
    assert tuple(poses[-1]) == p.end
    assert p.directions(0.5).tolist() == [1] * len(poses)
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.length = 0.0


def test_reeds_shepp_words_and_directions():
    p = st.steering_path("reeds-shepp", (1, 2, 0.3), (-3, 2.5, 2.0), 1.5)
    assert p.word == "L-S-R-L+"
    assert [v < 0 for v in p.lengths] == [True, True, True, False]
    ds = 0.25
    poses, dirs = p.poses(ds), p.directions(ds)
    assert dirs.dtype == np.int8 and dirs.shape == (len(poses),)
    # Each pose's direction is its segment's: the segment holding its arc length.
    ends = np.cumsum(np.abs(p.lengths))
    steps = len(poses) - 1
    for i, d in enumerate(dirs.tolist()):
        s = i * p.length / steps
        k = min(int(np.searchsorted(ends, s, side="right")), len(ends) - 1)
        assert d == (1 if p.lengths[k] > 0 else -1)
    assert dirs[0] == -1 and dirs[-1] == 1
    assert st.steering_path("reeds-shepp", (0, 0, 0), (-4, 0, 0), 2.0).word == "S-"


def test_a_path_of_length_zero():
    p = st.steering_path("reeds-shepp", (1, 1, 0.5), (1, 1, 0.5), 1.0)
    assert p.length == 0.0 and p.word == "" and p.types == () and p.lengths == ()
    assert p.poses(1.0).tolist() == [[1.0, 1.0, 0.5], [1.0, 1.0, 0.5]]
    assert p.directions(1.0).tolist() == [1, 1]


def test_unknown_kind_lists_the_valid_ones():
    with pytest.raises(ConfigError, match="dubins, reeds-shepp"):
        st.steering_path("reeds_shepp", (0, 0, 0), (1, 0, 0), 1.0)


@pytest.mark.parametrize("radius", [0.0, -1.0, math.nan, math.inf, "wide", None])
def test_bad_radius(radius):
    with pytest.raises(ConfigError, match="turning radius"):
        st.steering_path("dubins", (0, 0, 0), (1, 0, 0), radius)


@pytest.mark.parametrize(
    "pose", [(0, 0), (0, 0, 0, 0), (0, math.nan, 0), (0, 0, math.inf), "abc", None, {}]
)
def test_bad_pose(pose):
    with pytest.raises(InvalidProblemError, match="start must be three finite numbers"):
        st.steering_path("dubins", pose, (1, 0, 0), 1.0)
    with pytest.raises(InvalidProblemError, match="goal"):
        st.steering_path("dubins", (0, 0, 0), pose, 1.0)


@pytest.mark.parametrize("ds", [0.0, -1.0, math.nan, math.inf])
def test_bad_spacing(ds):
    p = st.steering_path("dubins", (0, 0, 0), (3, 0, 0), 1.0)
    with pytest.raises(ConfigError, match="ds"):
        p.poses(ds)
    with pytest.raises(ConfigError, match="ds"):
        p.directions(ds)


@pytest.mark.parametrize("kind", [st.DUBINS, st.REEDS_SHEPP])
def test_distance_within_is_distance_below_the_limit(kind):
    rng = np.random.default_rng(11)
    below = 0
    for _ in range(3000):
        a = (*rng.uniform(-10, 10, 2), rng.uniform(-np.pi, np.pi))
        b = (*rng.uniform(-10, 10, 2), rng.uniform(-np.pi, np.pi))
        r = rng.uniform(0.5, 5.0)
        d = st.distance(kind, *a, *b, r)
        limit = d * rng.choice([0.5, 0.99, 1.0, 1.01, 2.0])
        w = st.distance_within(kind, *a, *b, r, limit)
        if d <= limit:
            assert w == d  # bit for bit
            below += 1
        else:
            assert w > limit
    assert 1000 < below < 2900
