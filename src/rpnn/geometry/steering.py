"""Analytic Dubins and Reeds–Shepp steering: the shortest curve of bounded curvature
between two poses (compiled).

A pose is ``(x, y, theta)``: a point in cell units and a heading in radians from ``+x``
towards ``+y`` (the counter-clockwise angle in ``(x, y)``, as in OMPL's SE(2); a *left*
turn makes ``theta`` grow). ``radius > 0`` is the turning radius in cells.

A path is at most :data:`MAX_SEGMENTS` segments, held in two arrays of that length:

* ``types`` (int64): :data:`SEG_LEFT`, :data:`SEG_STRAIGHT` or :data:`SEG_RIGHT`; unused
  slots :data:`SEG_NONE`;
* ``lengths`` (float64): the *signed* arc length of each segment in cells, negative when
  the car drives it in reverse (Dubins: all ``>= 0``); unused slots ``0``.

A left arc of signed length ``l`` turns the heading by ``+l / radius``, a right arc by
``-l / radius``, whichever way the car drives. Segments of length exactly zero are left
out, so a straight path is the single segment ``S``.

Kernels (``@njit``, callable from compiled code): :func:`shortest` (the path),
:func:`distance` (its length alone: the planners' metric, equal to :func:`shortest`'s
return value bit for bit), :func:`pose_at` and :func:`interpolate`. The Python layer is
:func:`steering_path`, which checks its input and returns a :class:`SteeringPath`.

**Dubins** (forward only): the six words LSL, LSR, RSL, RSR, RLR, LRL (the closed forms
of Shkel & Lumelsky, written in the world's frame from the centres of the two poses'
turning circles; lengths in radii). The distance is the one from the start to the goal
(Dubins is not symmetric), as OMPL's ``DubinsStateSpace`` with its default
``isSymmetric=False``.

**Reeds–Shepp** (forward and reverse): the formulas 8.1–8.11 of Reeds & Shepp (1990) for
the families CSC, CCC, CCCC, CCSC and CCSCC, each applied to the goal as it is, time-flipped
(``(x, y, phi) -> (-x, y, -phi)``: every segment driven the other way), reflected
(``(x, -y, -phi)``: left and right swapped) and both, and, for the families whose word is
not its own reverse (CCC, CCSC), to the path read backwards: 44 candidates covering the
paper's 48 words, as OMPL's ``ReedsSheppStateSpace``. Unlike OMPL we keep a candidate
whatever the signs of its pieces: each formula solves the end-pose equations exactly for
any signs (the signs only say which of the paper's words it is), so every candidate is a
valid path and the minimum over them is still the optimum, while no optimal word is lost
to a rounding test near zero. Candidates whose lower bound (straight, fixed arcs and the
turn left to make) cannot beat the best so far are skipped before their angles are
computed.

Rounding: an arc within ``1e-10`` rad below a full turn is no arc (not a loop); two turning
circles within ``1e-10`` radii are one (the path is the arc alone); a tangency missed by
``1e-12`` squared radii still counts. Each moves a path's end by at most about ``1e-10``
radii; otherwise the end is the goal up to rounding (``~1e-14`` relative).

Examples
--------
>>> import numpy as np
>>> from rpnn.geometry import steering as st
>>> types = np.empty(st.MAX_SEGMENTS, dtype=np.int64)
>>> lengths = np.empty(st.MAX_SEGMENTS)
>>> st.shortest(st.DUBINS, 0.0, 0.0, 0.0, 5.0, 0.0, 0.0, 1.0, types, lengths)
5.0
>>> types.tolist(), lengths.tolist()
([1, -1, -1, -1, -1], [5.0, 0.0, 0.0, 0.0, 0.0])
>>> round(st.distance(st.REEDS_SHEPP, 0.0, 0.0, 0.0, -3.0, 0.0, 0.0, 2.0), 12)
3.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from rpnn.errors import ConfigError, InvalidProblemError

__all__ = [
    "DUBINS",
    "MAX_SEGMENTS",
    "REEDS_SHEPP",
    "SEG_LEFT",
    "SEG_NONE",
    "SEG_RIGHT",
    "SEG_STRAIGHT",
    "STEERING_KINDS",
    "SteeringPath",
    "distance",
    "interpolate",
    "pose_at",
    "shortest",
    "steering_path",
]

#: Forward-only steering (Dubins curves).
DUBINS = 0
#: Forward and reverse steering (Reeds–Shepp curves).
REEDS_SHEPP = 1
#: The steering kinds by name.
STEERING_KINDS = {"dubins": DUBINS, "reeds-shepp": REEDS_SHEPP}

#: Segment types.
SEG_LEFT = 0
SEG_STRAIGHT = 1
SEG_RIGHT = 2
#: An unused slot of ``types``.
SEG_NONE = -1
#: The most segments of a path (Reeds–Shepp CCSCC).
MAX_SEGMENTS = 5

_PI = math.pi
_TWO_PI = 2.0 * math.pi
_HALF_PI = 0.5 * math.pi
#: An angle this close below ``2 pi`` (radians) is ``0``: rounding must not add a loop.
_LOOP_EPS = 1e-10
#: How far (in squared radii) a tangency test may fail by rounding and still count. A
#: squared distance off by ``e`` moves the path's end by about ``e / 4`` radii.
_TANGENT_EPS = 1e-12
#: Two turning circles whose centres are closer than ``1e-10`` radii (squared here) are one:
#: the path is the arc alone (its end off by at most that), not a loop around a noisy
#: direction between them.
_SAME_EPS2 = 1e-20
#: Margin (radii) of the Reeds–Shepp lower bounds, for rounding.
_SLACK = 1e-12

_LETTERS = {SEG_LEFT: "L", SEG_STRAIGHT: "S", SEG_RIGHT: "R"}


# ---------------------------------------------------------------------------------------
# Angles


@njit(cache=True)
def _mod2pi(a):
    """``a`` in ``[0, 2 pi)``; within :data:`_LOOP_EPS` below ``2 pi`` it is ``0``."""
    v = a - _TWO_PI * math.floor(a / _TWO_PI)
    if v >= _TWO_PI - _LOOP_EPS:
        v = 0.0
    return v


@njit(cache=True)
def _modpi(a):
    """``a`` (a few turns at most) in ``[-pi, pi]``."""
    while a > _PI:
        a -= _TWO_PI
    while a < -_PI:
        a += _TWO_PI
    return a


@njit(cache=True)
def _wrap(a):
    """``a`` (any angle) in ``[-pi, pi)``."""
    v = a - _TWO_PI * math.floor((a + _PI) / _TWO_PI)
    if v >= _PI:
        v -= _TWO_PI
    elif v < -_PI:
        v += _TWO_PI
    return v


# ---------------------------------------------------------------------------------------
# Dubins: the six words, lengths in radii. In the world's frame: ``c*`` are the differences
# between the goal's and the start's turning circles (left ``L``, right ``R``), and an
# angle is a heading.

_LSL, _LSR, _RSL, _RSR, _RLR, _LRL = 0, 1, 2, 3, 4, 5


@njit(cache=True)
def _dubins_core(x0, y0, t0, x1, y1, t1, radius):
    """``(length, word, t, p, q)`` of the shortest Dubins path, in radii."""
    dx = (x1 - x0) / radius
    dy = (y1 - y0) / radius
    s0 = math.sin(t0)
    c0 = math.cos(t0)
    s1 = math.sin(t1)
    c1 = math.cos(t1)
    best = math.inf
    word = -1
    bt = 0.0
    bp = 0.0
    bq = 0.0
    # LSL: the straight joins the two left circles; on one circle, the arc alone.
    lx = dx - s1 + s0
    ly = dy + c1 - c0
    ll = lx * lx + ly * ly
    if ll > _SAME_EPS2:
        psi_l = math.atan2(ly, lx)
        p = math.sqrt(ll)
    else:
        psi_l = t0
        p = 0.0
    t = _mod2pi(psi_l - t0)
    q = _mod2pi(t1 - psi_l)
    length = t + p + q
    if length < best:
        best, word, bt, bp, bq = length, _LSL, t, p, q
    # RSR
    rx = dx + s1 - s0
    ry = dy - c1 + c0
    rr = rx * rx + ry * ry
    if rr > _SAME_EPS2:
        psi_r = math.atan2(ry, rx)
        p = math.sqrt(rr)
    else:
        psi_r = t0
        p = 0.0
    t = _mod2pi(t0 - psi_r)
    q = _mod2pi(psi_r - t1)
    length = t + p + q
    if length < best:
        best, word, bt, bp, bq = length, _RSR, t, p, q
    # LSR: the inner tangent from the left circle to the right one, two radii apart or more:
    # the centres differ by p (along the straight) + 2 (to its right).
    mx = dx + s1 + s0
    my = dy - c1 - c0
    p2 = mx * mx + my * my - 4.0
    if p2 >= -_TANGENT_EPS:
        p = math.sqrt(max(p2, 0.0))
        if p < best:
            # atan2(my, mx) + atan2(2, p), as the angle of one product.
            psi = math.atan2(my * p + 2.0 * mx, mx * p - 2.0 * my)
            t = _mod2pi(psi - t0)
            q = _mod2pi(psi - t1)
            length = t + p + q
            if length < best:
                best, word, bt, bp, bq = length, _LSR, t, p, q
    # RSL
    nx = dx - s1 - s0
    ny = dy + c1 + c0
    p2 = nx * nx + ny * ny - 4.0
    if p2 >= -_TANGENT_EPS:
        p = math.sqrt(max(p2, 0.0))
        if p < best:
            psi = math.atan2(ny * p - 2.0 * nx, nx * p + 2.0 * ny)  # atan2(ny, nx) - atan2(2, p)
            t = _mod2pi(t0 - psi)
            q = _mod2pi(t1 - psi)
            length = t + p + q
            if length < best:
                best, word, bt, bp, bq = length, _RSL, t, p, q
    # RLR: a left circle touching both right ones (centres at most four radii apart); its
    # arc is the longer one, p in [pi, 2 pi].
    c = 1.0 - 0.125 * rr
    if c >= -1.0 - _TANGENT_EPS and _PI < best:
        p = _TWO_PI - math.acos(max(c, -1.0))
        t = _mod2pi(t0 - psi_r + 0.5 * p)
        q = _mod2pi(t0 - t1 - t + p)
        length = t + p + q
        if length < best:
            best, word, bt, bp, bq = length, _RLR, t, p, q
    # LRL
    c = 1.0 - 0.125 * ll
    if c >= -1.0 - _TANGENT_EPS and _PI < best:
        p = _TWO_PI - math.acos(max(c, -1.0))
        t = _mod2pi(psi_l - t0 + 0.5 * p)
        q = _mod2pi(t1 - t0 - t + p)
        length = t + p + q
        if length < best:
            best, word, bt, bp, bq = length, _LRL, t, p, q
    return best, word, bt, bp, bq


@njit(cache=True)
def _dubins_pieces(word, t, p, q):
    """``(n, types..., lengths...)`` (5 + 5 slots) of a Dubins word, in radii."""
    if word == _LSL:
        a, b, c = SEG_LEFT, SEG_STRAIGHT, SEG_LEFT
    elif word == _LSR:
        a, b, c = SEG_LEFT, SEG_STRAIGHT, SEG_RIGHT
    elif word == _RSL:
        a, b, c = SEG_RIGHT, SEG_STRAIGHT, SEG_LEFT
    elif word == _RSR:
        a, b, c = SEG_RIGHT, SEG_STRAIGHT, SEG_RIGHT
    elif word == _RLR:
        a, b, c = SEG_RIGHT, SEG_LEFT, SEG_RIGHT
    else:
        a, b, c = SEG_LEFT, SEG_RIGHT, SEG_LEFT
    return 3, a, b, c, SEG_NONE, SEG_NONE, t, p, q, 0.0, 0.0


# ---------------------------------------------------------------------------------------
# Reeds–Shepp: formulas 8.1-8.11 of the paper, in the start's frame, lengths in radii.
# The base words (before time-flip, reflection and reading backwards):
_F_LSL = 0  # 8.1   L+ S+ L+                  (t, u, v)
_F_LSR = 1  # 8.2   L+ S+ R+                  (t, u, v)
_F_LRL = 2  # 8.3/4 L+ R- L                   (t, u, v)
_F_LRLR_A = 3  # 8.7   L+ R+u L-u R-          (t, u, -u, v)
_F_LRLR_B = 4  # 8.8   L+ R-u L-u R+          (t, u, u, v)
_F_LRSL = 5  # 8.9   L+ R-pi/2 S- L-          (t, -pi/2, u, v)
_F_LRSR = 6  # 8.10  L+ R-pi/2 S- R-          (t, -pi/2, u, v)
_F_LRSLR = 7  # 8.11  L+ R-pi/2 S- L-pi/2 R+  (t, -pi/2, u, -pi/2, v)
# Transform bits of a candidate: 1 time-flip, 2 reflect, 4 read backwards.
_TIMEFLIP = 1
_REFLECT = 2
_BACKWARDS = 4


@njit(cache=True)
def _tau_omega(u, v, xi, eta, phi):
    """The first and last arcs of the CCCC words given the middle ones (paper, 8.7)."""
    delta = _modpi(u - v)
    a = math.sin(u) - math.sin(delta)
    b = math.cos(u) - math.cos(delta) - 1.0
    t1 = math.atan2(eta * a - xi * b, xi * a + eta * b)
    t2 = 2.0 * (math.cos(delta) - math.cos(v) - math.cos(u)) + 3.0
    tau = _modpi(t1 + _PI) if t2 < 0.0 else t1
    omega = _modpi(tau - u + v - phi)
    return tau, omega


@njit(cache=True)
def _transformed(k, x, y, xb, yb, sphi, phi):
    """The goal ``(x, y, sin phi, phi)`` as candidate transform ``k`` sees it."""
    px = xb if k & _BACKWARDS else x
    py = yb if k & _BACKWARDS else y
    if k & _TIMEFLIP:
        px = -px
    if k & _REFLECT:
        py = -py
    # Either of time-flip and reflection negates phi; both keep it.
    if ((k & _TIMEFLIP) != 0) != ((k & _REFLECT) != 0):
        return px, py, -sphi, -phi
    return px, py, sphi, phi


@njit(cache=True)
def _rs_core(x, y, phi, cutoff):
    """``(length, formula, transform, t, u, v)`` of the shortest Reeds–Shepp path to the
    pose ``(x, y, phi)`` in the start's frame, in radii; formula ``-1`` when no path is
    shorter than ``cutoff`` (``inf``: always a path).

    A candidate's length is at least its straight part, plus its fixed arcs, plus the
    turn its other arcs must make (``|t| + |v| >= |t + v|`` up to whole turns), so a
    candidate whose bound, less :data:`_SLACK`, is not below the best so far is skipped
    before its angles are computed: the result is the full enumeration's.
    """
    sphi = math.sin(phi)
    cphi = math.cos(phi)
    xb = x * cphi + y * sphi
    yb = x * sphi - y * cphi
    best = cutoff
    bf = -1
    bk = 0
    bt = 0.0
    bu = 0.0
    bv = 0.0
    # CSC (8.1, 8.2): the usual winners far away, so first, for a tight bound early.
    for k in range(4):
        px, py, s, f = _transformed(k, x, y, xb, yb, sphi, phi)
        # The goal's left circle seen from the start's left circle, and its right circle.
        ximn = px - s
        etmn = py - 1.0 + cphi
        xipl = px + s
        etpl = py - 1.0 - cphi
        rmn2 = ximn * ximn + etmn * etmn
        same = rmn2 <= _SAME_EPS2  # one circle: the arc alone
        u = 0.0 if same else math.sqrt(rmn2)
        turn = abs(f) - _SLACK  # both words turn by phi in all
        if u + turn < best:  # 8.1 L+S+L+
            t = 0.0 if same else math.atan2(etmn, ximn)
            v = _modpi(f - t)
            length = abs(t) + u + abs(v)
            if length < best:
                best, bf, bk, bt, bu, bv = length, _F_LSL, k, t, u, v
        rpl2 = xipl * xipl + etpl * etpl
        if rpl2 >= 4.0 - _TANGENT_EPS:  # 8.2 L+S+R+
            u = math.sqrt(max(rpl2 - 4.0, 0.0))
            if u + turn < best:
                # atan2(etpl, xipl) + atan2(2, u), as the angle of one product.
                t = math.atan2(etpl * u + 2.0 * xipl, xipl * u - 2.0 * etpl)
                v = _modpi(t - f)
                length = abs(t) + u + abs(v)
                if length < best:
                    best, bf, bk, bt, bu, bv = length, _F_LSR, k, t, u, v
    # CCC (8.3/8.4) and CCSC (8.9, 8.10), also read backwards.
    for k in range(8):
        px, py, s, f = _transformed(k, x, y, xb, yb, sphi, phi)
        ximn = px - s
        etmn = py - 1.0 + cphi
        xipl = px + s
        etpl = py - 1.0 - cphi
        rmn2 = ximn * ximn + etmn * etmn
        rpl2 = xipl * xipl + etpl * etpl
        # The CCSC words turn by phi - pi/2 outside their fixed arc.
        turn = abs(_modpi(f - _HALF_PI)) - _SLACK + _HALF_PI
        if rmn2 <= 16.0:  # 8.3/8.4 L+R-L
            rmn = math.sqrt(rmn2)
            u = -2.0 * math.asin(0.25 * rmn)
            if -u + abs(_modpi(f + u)) - _SLACK < best:
                t = _modpi(math.atan2(etmn, ximn) + 0.5 * u + _PI)
                v = _modpi(f - t + u)
                length = abs(t) - u + abs(v)
                if length < best:
                    best, bf, bk, bt, bu, bv = length, _F_LRL, k, t, u, v
        if rmn2 >= 4.0:  # 8.9 L+R-pi/2 S- L-
            w = math.sqrt(rmn2 - 4.0)
            u = 2.0 - w
            if abs(u) + turn < best:
                # atan2(etmn, ximn) + atan2(w, -2), as the angle of one product.
                t = math.atan2(ximn * w - 2.0 * etmn, -2.0 * ximn - etmn * w)
                v = _modpi(f - _HALF_PI - t)
                length = abs(t) + abs(u) + abs(v) + _HALF_PI
                if length < best:
                    best, bf, bk, bt, bu, bv = length, _F_LRSL, k, t, u, v
        if rpl2 >= 4.0:  # 8.10 L+R-pi/2 S- R-
            u = 2.0 - math.sqrt(rpl2)
            if abs(u) + turn < best:
                t = math.atan2(xipl, -etpl)
                v = _modpi(t + _HALF_PI - f)
                length = abs(t) + abs(u) + abs(v) + _HALF_PI
                if length < best:
                    best, bf, bk, bt, bu, bv = length, _F_LRSR, k, t, u, v
    # CCCC (8.7, 8.8) and CCSCC (8.11).
    for k in range(4):
        px, py, s, f = _transformed(k, x, y, xb, yb, sphi, phi)
        xipl = px + s
        etpl = py - 1.0 - cphi
        rpl2 = xipl * xipl + etpl * etpl
        if rpl2 <= 20.0:
            rho = 0.25 * (2.0 + math.sqrt(rpl2))
            if rho <= 1.0:  # 8.7 L+R+L-R-
                u = math.acos(rho)
                if 2.0 * u + abs(_modpi(f + 2.0 * u)) - _SLACK < best:
                    t, v = _tau_omega(u, -u, xipl, etpl, f)
                    length = abs(t) + 2.0 * u + abs(v)
                    if length < best:
                        best, bf, bk, bt, bu, bv = length, _F_LRLR_A, k, t, u, v
            rho = (20.0 - rpl2) / 16.0
            if rho <= 1.0:  # 8.8 L+R-L-R+
                u = -math.acos(rho)
                if u >= -_HALF_PI and -2.0 * u + abs(f) - _SLACK < best:
                    t, v = _tau_omega(u, u, xipl, etpl, f)
                    length = abs(t) - 2.0 * u + abs(v)
                    if length < best:
                        best, bf, bk, bt, bu, bv = length, _F_LRLR_B, k, t, u, v
        if rpl2 >= 4.0:  # 8.11 L+R-pi/2 S- L-pi/2 R+
            w = math.sqrt(rpl2 - 4.0)
            u = 4.0 - w
            if abs(u) + _PI + abs(f) - _SLACK < best:
                t = _modpi(math.atan2(w * xipl - 2.0 * etpl, -2.0 * xipl - w * etpl))
                v = _modpi(t - f)
                length = abs(t) + abs(u) + abs(v) + _PI
                if length < best:
                    best, bf, bk, bt, bu, bv = length, _F_LRSLR, k, t, u, v
    return best, bf, bk, bt, bu, bv


@njit(cache=True)
def _rs_pieces(formula, k, t, u, v):
    """``(n, types..., lengths...)`` (5 + 5 slots) of a Reeds–Shepp candidate, in radii."""
    L, S, R, N = SEG_LEFT, SEG_STRAIGHT, SEG_RIGHT, SEG_NONE
    if formula == _F_LSL:
        n, a0, a1, a2, a3, a4, l0, l1, l2, l3, l4 = 3, L, S, L, N, N, t, u, v, 0.0, 0.0
    elif formula == _F_LSR:
        n, a0, a1, a2, a3, a4, l0, l1, l2, l3, l4 = 3, L, S, R, N, N, t, u, v, 0.0, 0.0
    elif formula == _F_LRL:
        n, a0, a1, a2, a3, a4, l0, l1, l2, l3, l4 = 3, L, R, L, N, N, t, u, v, 0.0, 0.0
    elif formula == _F_LRLR_A:
        n, a0, a1, a2, a3, a4, l0, l1, l2, l3, l4 = 4, L, R, L, R, N, t, u, -u, v, 0.0
    elif formula == _F_LRLR_B:
        n, a0, a1, a2, a3, a4, l0, l1, l2, l3, l4 = 4, L, R, L, R, N, t, u, u, v, 0.0
    elif formula == _F_LRSL:
        n, a0, a1, a2, a3, a4, l0, l1, l2, l3, l4 = 4, L, R, S, L, N, t, -_HALF_PI, u, v, 0.0
    elif formula == _F_LRSR:
        n, a0, a1, a2, a3, a4, l0, l1, l2, l3, l4 = 4, L, R, S, R, N, t, -_HALF_PI, u, v, 0.0
    else:
        n, a0, a1, a2, a3, a4 = 5, L, R, S, L, R
        l0, l1, l2, l3, l4 = t, -_HALF_PI, u, -_HALF_PI, v
    if k & _TIMEFLIP:
        l0, l1, l2, l3, l4 = -l0, -l1, -l2, -l3, -l4
    if k & _REFLECT:
        a0 = 2 - a0 if a0 != N else N
        a1 = 2 - a1 if a1 != N else N
        a2 = 2 - a2 if a2 != N else N
        a3 = 2 - a3 if a3 != N else N
        a4 = 2 - a4 if a4 != N else N
    if k & _BACKWARDS:  # only 3- and 4-segment words are read backwards
        if n == 3:
            a0, a2 = a2, a0
            l0, l2 = l2, l0
        else:
            a0, a1, a2, a3 = a3, a2, a1, a0
            l0, l1, l2, l3 = l3, l2, l1, l0
    return n, a0, a1, a2, a3, a4, l0, l1, l2, l3, l4


@njit(cache=True)
def _pieces(kind, x0, y0, t0, x1, y1, t1, radius):
    """The shortest path's ``(n, types..., lengths...)``, lengths in radii."""
    if kind == DUBINS:
        _, word, t, p, q = _dubins_core(x0, y0, t0, x1, y1, t1, radius)
        return _dubins_pieces(word, t, p, q)
    if kind == REEDS_SHEPP:
        dx = (x1 - x0) / radius
        dy = (y1 - y0) / radius
        c = math.cos(t0)
        s = math.sin(t0)
        _, formula, k, t, u, v = _rs_core(
            c * dx + s * dy, c * dy - s * dx, _wrap(t1 - t0), math.inf
        )
        return _rs_pieces(formula, k, t, u, v)
    raise ValueError("unknown steering kind: use DUBINS (0) or REEDS_SHEPP (1)")


# ---------------------------------------------------------------------------------------
# Public kernels


@njit(cache=True)
def shortest(kind, x0, y0, t0, x1, y1, t1, radius, types, lengths):
    """The shortest Dubins or Reeds–Shepp path from pose 0 to pose 1.

    Parameters
    ----------
    kind : int
        :data:`DUBINS` or :data:`REEDS_SHEPP`.
    x0, y0, t0, x1, y1, t1 : float
        The start and goal poses: cells, cells, radians.
    radius : float
        Turning radius in cells, ``> 0``.
    types : ndarray of shape (MAX_SEGMENTS,), int64
        Written: the segment types (``SEG_*``), unused slots :data:`SEG_NONE`.
    lengths : ndarray of shape (MAX_SEGMENTS,), float64
        Written: the signed arc lengths in cells (negative: in reverse), unused slots 0.
        Segments of length exactly 0 are left out.

    Returns
    -------
    float
        The path's length in cells, ``sum(abs(lengths))`` (summed in segment order), equal
        to :func:`distance` bit for bit.

    Examples
    --------
    >>> import numpy as np
    >>> types, lengths = np.empty(MAX_SEGMENTS, np.int64), np.empty(MAX_SEGMENTS)
    >>> total = shortest(REEDS_SHEPP, 0.0, 0.0, 0.0, -2.0, 0.0, 0.0, 1.0, types, lengths)
    >>> total, types.tolist(), lengths.tolist()
    (2.0, [1, -1, -1, -1, -1], [-2.0, 0.0, 0.0, 0.0, 0.0])
    """
    n, a0, a1, a2, a3, a4, l0, l1, l2, l3, l4 = _pieces(kind, x0, y0, t0, x1, y1, t1, radius)
    for i in range(MAX_SEGMENTS):
        types[i] = SEG_NONE
        lengths[i] = 0.0
    j = 0
    for i in range(n):
        if i == 0:
            a, v = a0, l0
        elif i == 1:
            a, v = a1, l1
        elif i == 2:
            a, v = a2, l2
        elif i == 3:
            a, v = a3, l3
        else:
            a, v = a4, l4
        if v != 0.0:
            types[j] = a
            lengths[j] = radius * v
            j += 1
    return (
        abs(radius * l0) + abs(radius * l1) + abs(radius * l2) + abs(radius * l3)
        + abs(radius * l4)
    )  # fmt: skip


@njit(cache=True)
def distance(kind, x0, y0, t0, x1, y1, t1, radius):
    """Length in cells of the shortest Dubins or Reeds–Shepp path from pose 0 to pose 1.

    The value :func:`shortest` returns, bit for bit, without writing the path; nothing is
    allocated. Parameters as :func:`shortest`'s.

    Examples
    --------
    >>> round(distance(DUBINS, 0.0, 0.0, 0.0, 0.0, 0.0, math.pi, 1.0), 9)  # 7 pi / 3
    7.330382858
    >>> round(distance(REEDS_SHEPP, 0.0, 0.0, 0.0, 0.0, 0.0, math.pi, 1.0), 9)  # pi
    3.141592654
    >>> distance(DUBINS, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 1.0) > 2 * math.pi  # a loop
    True
    """
    _, _, _, _, _, _, l0, l1, l2, l3, l4 = _pieces(kind, x0, y0, t0, x1, y1, t1, radius)
    return (
        abs(radius * l0) + abs(radius * l1) + abs(radius * l2) + abs(radius * l3)
        + abs(radius * l4)
    )  # fmt: skip


@njit(cache=True)
def distance_within(kind, x0, y0, t0, x1, y1, t1, radius, limit):
    """:func:`distance` when it is at most ``limit``, else some value above ``limit``.

    A planner's neighbour query needs the length only below its current threshold: the
    Reeds–Shepp enumeration then skips every word whose bound is not below ``limit`` (and
    returns ``inf`` when none is), which is most of them for a far pose. Below the limit
    the value is :func:`distance`'s, bit for bit (the same word wins).

    Examples
    --------
    >>> a = (0.0, 0.0, 0.0, 3.0, 2.0, 1.0, 1.5)
    >>> distance_within(REEDS_SHEPP, *a, 100.0) == distance(REEDS_SHEPP, *a)
    True
    >>> distance_within(REEDS_SHEPP, *a, 1.0) > 1.0
    True
    """
    if kind != REEDS_SHEPP:
        return distance(kind, x0, y0, t0, x1, y1, t1, radius)
    dx = (x1 - x0) / radius
    dy = (y1 - y0) / radius
    c = math.cos(t0)
    s = math.sin(t0)
    cutoff = limit / radius * (1.0 + 1e-9) + 1e-12
    _, formula, k, t, u, v = _rs_core(c * dx + s * dy, c * dy - s * dx, _wrap(t1 - t0), cutoff)
    if formula < 0:
        return math.inf
    _, _, _, _, _, _, l0, l1, l2, l3, l4 = _rs_pieces(formula, k, t, u, v)
    return (
        abs(radius * l0) + abs(radius * l1) + abs(radius * l2) + abs(radius * l3)
        + abs(radius * l4)
    )  # fmt: skip


@njit(cache=True)
def _advance(x, y, th, seg, v, radius):
    """The pose after driving ``v`` cells (signed) of a segment of type ``seg``."""
    if seg == SEG_STRAIGHT:
        return x + v * math.cos(th), y + v * math.sin(th), th
    dth = v / radius if seg == SEG_LEFT else -v / radius
    # Chord of the arc: 2 r sin(|v| / 2r) long (signed with v), at the mean heading.
    chord = 2.0 * radius * math.sin(0.5 * v / radius)
    mid = th + 0.5 * dth
    return x + chord * math.cos(mid), y + chord * math.sin(mid), th + dth


@njit(cache=True)
def _count(types):
    n = 0
    while n < types.shape[0] and types[n] != SEG_NONE:
        n += 1
    return n


@njit(cache=True)
def pose_at(x0, y0, t0, types, lengths, radius, s):
    """The pose at arc length ``s`` along a path from the start pose.

    Parameters
    ----------
    x0, y0, t0 : float
        Start pose.
    types, lengths : ndarray of shape (MAX_SEGMENTS,)
        The path, as :func:`shortest` writes it (lengths in cells, signed).
    radius : float
        Turning radius in cells.
    s : float
        Arc length in cells, clamped to ``[0, total]`` with ``total = sum(abs(lengths))``.

    Returns
    -------
    (float, float, float)
        ``(x, y, theta)``, ``theta`` wrapped to ``[-pi, pi)``. At ``s >= total`` the path's
        end, the same pose as :func:`interpolate`'s last.

    Examples
    --------
    >>> import numpy as np
    >>> types = np.array([0, 1, -1, -1, -1]); lengths = np.array([math.pi, 2.0, 0, 0, 0])
    >>> [round(v, 9) for v in pose_at(0.0, 0.0, 0.0, types, lengths, 1.0, math.pi + 1.0)]
    [-1.0, 2.0, -3.141592654]
    """
    n = _count(types)
    total = 0.0
    for i in range(n):
        total += abs(lengths[i])
    x = x0
    y = y0
    th = t0
    rest = max(s, 0.0)
    for i in range(n):
        v = lengths[i]
        a = abs(v)
        if rest < a and s < total:
            x, y, th = _advance(x, y, th, types[i], rest if v > 0.0 else -rest, radius)
            return x, y, _wrap(th)
        x, y, th = _advance(x, y, th, types[i], v, radius)
        rest -= a
    return x, y, _wrap(th)


@njit(cache=True)
def interpolate(x0, y0, t0, types, lengths, radius, ds):
    """Poses at evenly spaced arc lengths along a path, both ends included.

    Parameters
    ----------
    x0, y0, t0 : float
        Start pose.
    types, lengths : ndarray of shape (MAX_SEGMENTS,)
        The path, as :func:`shortest` writes it.
    radius : float
        Turning radius in cells.
    ds : float
        Largest spacing in cells, ``> 0``.

    Returns
    -------
    ndarray of shape (N, 3), float64
        ``(x, y, theta)`` at arc lengths ``0, h, 2h, ..., total`` with
        ``h = total / ceil(total / ds) <= ds``, ``theta`` in ``[-pi, pi)``; ``N >= 2``
        (a path of length 0 gives two copies of the start). The last row is the path's end.

    Examples
    --------
    >>> import numpy as np
    >>> types = np.array([1, -1, -1, -1, -1]); lengths = np.array([-3.0, 0, 0, 0, 0])
    >>> interpolate(0.0, 0.0, 0.0, types, lengths, 1.0, 1.5).tolist()
    [[0.0, 0.0, 0.0], [-1.5, 0.0, 0.0], [-3.0, 0.0, 0.0]]
    """
    if not ds > 0.0:
        raise ValueError("ds must be > 0")
    n = _count(types)
    total = 0.0
    for i in range(n):
        total += abs(lengths[i])
    steps = max(int(math.ceil(total / ds)), 1)
    h = total / steps
    out = np.empty((steps + 1, 3))
    # Walk the segments once: (x, y, th) is the current segment's start, at arc s_seg.
    x = x0
    y = y0
    th = t0
    seg = 0
    s_seg = 0.0
    for i in range(steps):
        s = i * h
        while seg < n and s - s_seg >= abs(lengths[seg]):
            x, y, th = _advance(x, y, th, types[seg], lengths[seg], radius)
            s_seg += abs(lengths[seg])
            seg += 1
        if seg < n:
            rest = s - s_seg
            v = rest if lengths[seg] > 0.0 else -rest
            px, py, pt = _advance(x, y, th, types[seg], v, radius)
        else:
            px, py, pt = x, y, th
        out[i, 0] = px
        out[i, 1] = py
        out[i, 2] = _wrap(pt)
    ex, ey, et = pose_at(x0, y0, t0, types, lengths, radius, math.inf)
    out[steps, 0] = ex
    out[steps, 1] = ey
    out[steps, 2] = et
    return out


# ---------------------------------------------------------------------------------------
# Python layer


def _as_pose(pose, name: str) -> tuple[float, float, float]:
    try:
        arr = np.asarray(pose, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        arr = np.empty(0)
    if arr.shape != (3,) or not np.all(np.isfinite(arr)):
        raise InvalidProblemError(
            f"{name} must be three finite numbers (x, y, theta) in cells and radians, got {pose!r}"
        )
    return float(arr[0]), float(arr[1]), float(arr[2])


@dataclass(frozen=True)
class SteeringPath:
    """One steering curve: a start pose and at most five signed segments.

    Build one with :func:`steering_path`.

    Attributes
    ----------
    kind : str
        ``"dubins"`` or ``"reeds-shepp"``.
    start : (float, float, float)
        Start pose ``(x, y, theta)``: cells, cells, radians.
    radius : float
        Turning radius in cells.
    types : tuple of int
        Segment types (``SEG_LEFT``, ``SEG_STRAIGHT``, ``SEG_RIGHT``), no unused slots.
    lengths : tuple of float
        Signed arc lengths in cells, one per type (negative: driven in reverse).
    length : float
        Total length in cells, ``sum(abs(lengths))``.
    """

    kind: str
    start: tuple[float, float, float]
    radius: float
    types: tuple[int, ...]
    lengths: tuple[float, ...]
    length: float

    def _arrays(self) -> tuple[np.ndarray, np.ndarray]:
        types = np.full(MAX_SEGMENTS, SEG_NONE, dtype=np.int64)
        lengths = np.zeros(MAX_SEGMENTS)
        types[: len(self.types)] = self.types
        lengths[: len(self.lengths)] = self.lengths
        return types, lengths

    @property
    def word(self) -> str:
        """The segments as letters ``L`` (left arc), ``S`` (straight), ``R`` (right arc).

        Dubins: the letters alone (``"LSR"``). Reeds–Shepp: each letter followed by its
        direction, ``+`` forward or ``-`` reverse (``"L+S-R+"``). Zero-length segments are
        left out, so a straight path is ``"S"`` (``"S+"``) and a path of length 0 is ``""``.
        """
        letters = [_LETTERS[t] for t in self.types]
        if self.kind == "dubins":
            return "".join(letters)
        return "".join(c + ("+" if v > 0 else "-") for c, v in zip(letters, self.lengths))

    @property
    def end(self) -> tuple[float, float, float]:
        """The pose at the path's end (the goal, up to rounding), ``theta`` in
        ``[-pi, pi)``."""
        types, lengths = self._arrays()
        x, y, t = pose_at(*self.start, types, lengths, self.radius, math.inf)
        return float(x), float(y), float(t)

    def _steps(self, ds: float) -> int:
        try:
            ok = math.isfinite(ds) and ds > 0
        except TypeError:
            ok = False
        if not ok:
            raise ConfigError(f"ds must be a positive finite spacing in cells, got {ds!r}")
        return max(math.ceil(self.length / ds), 1)

    def poses(self, ds: float) -> np.ndarray:
        """Poses at evenly spaced arc lengths, at most ``ds`` cells apart.

        Parameters
        ----------
        ds : float
            Largest spacing in cells, ``> 0``.

        Returns
        -------
        ndarray of shape (N, 3), float64
            ``(x, y, theta)`` at ``0, h, ..., length`` with ``h = length / ceil(length /
            ds)``; both ends included, ``N >= 2`` (:func:`interpolate`).
        """
        self._steps(ds)
        types, lengths = self._arrays()
        return interpolate(*self.start, types, lengths, self.radius, float(ds))

    def directions(self, ds: float) -> np.ndarray:
        """The driving direction at each pose of :meth:`poses` ``(ds)``.

        Returns
        -------
        ndarray of shape (N,), int8
            ``+1`` forward, ``-1`` reverse: the direction of the segment the pose lies on.
            A pose where two segments meet takes the one that starts there (the direction
            the car leaves it in), the last pose the last segment's; a path of length 0 is
            all ``+1``.
        """
        steps = self._steps(ds)
        if not self.lengths:
            return np.ones(2, dtype=np.int8)
        h = self.length / steps
        s = np.arange(steps + 1) * h
        ends = np.cumsum(np.abs(self.lengths))
        idx = np.minimum(np.searchsorted(ends, s, side="right"), len(self.lengths) - 1)
        idx[-1] = len(self.lengths) - 1
        return np.where(np.asarray(self.lengths)[idx] < 0, -1, 1).astype(np.int8)


def steering_path(kind: str, start, goal, radius: float) -> SteeringPath:
    """The shortest steering curve from ``start`` to ``goal``.

    Parameters
    ----------
    kind : str
        ``"dubins"`` (forward only) or ``"reeds-shepp"`` (forward and reverse).
    start, goal : sequence of 3 float
        Poses ``(x, y, theta)``: cells, cells, radians.
    radius : float
        Turning radius in cells, ``> 0``.

    Returns
    -------
    SteeringPath

    Raises
    ------
    ConfigError
        Unknown ``kind`` (the message lists the valid ones), or ``radius`` not a positive
        finite number.
    InvalidProblemError
        A pose that is not three finite numbers.

    Examples
    --------
    >>> p = steering_path("reeds-shepp", (0, 0, 0), (-4, 0, 0), 2.0)
    >>> p.word, p.length, p.directions(1.5).tolist()
    ('S-', 4.0, [-1, -1, -1, -1])
    >>> q = steering_path("dubins", (0, 0, 0), (0, 4, math.pi), 2.0)
    >>> q.word, round(q.length, 9), [round(v, 9) for v in q.end]
    ('L', 6.283185307, [0.0, 4.0, -3.141592654])
    >>> q.poses(4.0).round(6).tolist()
    [[0.0, 0.0, 0.0], [2.0, 2.0, 1.570796], [0.0, 4.0, -3.141593]]
    >>> r = steering_path("dubins", (0, 0, 0), (6, -3, 0), 1.0)
    >>> r.word, [round(v, 6) for v in r.lengths]
    ('RSL', [0.500179, 5.744563, 0.500179])
    >>> steering_path("dubins", (0, 0, 0), (1, 0, 0), 0.0)
    Traceback (most recent call last):
    ...
    rpnn.errors.ConfigError: the turning radius must be a positive finite number of cells, got 0.0
    """
    if kind not in STEERING_KINDS:
        raise ConfigError(
            f"unknown steering {kind!r}: choose one of {', '.join(sorted(STEERING_KINDS))}"
        )
    try:
        r = float(radius)
    except (TypeError, ValueError):
        r = math.nan
    if not (math.isfinite(r) and r > 0.0):
        raise ConfigError(f"the turning radius must be a positive finite number of cells, "
                          f"got {radius!r}")  # fmt: skip
    a = _as_pose(start, "start")
    b = _as_pose(goal, "goal")
    types = np.empty(MAX_SEGMENTS, dtype=np.int64)
    lengths = np.empty(MAX_SEGMENTS)
    total = shortest(STEERING_KINDS[kind], *a, *b, r, types, lengths)
    n = int(np.count_nonzero(types != SEG_NONE))
    return SteeringPath(
        kind=kind,
        start=a,
        radius=r,
        types=tuple(int(t) for t in types[:n]),
        lengths=tuple(float(v) for v in lengths[:n]),
        length=float(total),
    )
