"""A deliberately simple, slow reference for Dubins and Reeds–Shepp shortest paths.

Written independently of :mod:`rpnn.geometry.steering`, in plain Python (:mod:`math`
only), and from a different formulation: the *turning circles* of the two poses, in the
world's frame, instead of the paper's normalised formulas with time-flip, reflection and
reading backwards.

Units are radii inside (positions divided by the radius). A pose ``(x, y, h)`` has a left
circle (steering ``s = +1``) and a right one (``s = -1``), centre ``c = p - s n(h)`` with
``n(h) = (sin h, -cos h)`` the unit normal to the right of the heading; on a circle of
steering ``s`` the point of heading ``h`` is ``c + s n(h)``. An arc of signed length
``l`` (negative in reverse) turns the heading by ``s l``.

Candidates, built from the circles' centres alone:

* ``C [C_pi/2] S [C_pi/2] C``: a straight tangent to two circles, with or without a
  quarter arc on a circle touching the first (last) one: the CSC, CC|SC, CS|CC and
  CC|SC|C words. With ``u(h)`` the heading's unit vector and ``h`` the straight's heading,
  the last circle's centre minus the first one's is
  ``(d_s b + 2 e) u(h) + (s_a - s_b) n(h)``, ``b >= 0`` the straight's length, ``d_s`` its
  direction, ``e`` the sum of the quarter arcs' directions, ``s_a`` (``s_b``) the steering
  of the circle just before (after) the straight: one equation for ``h`` and ``b``.
* ``CCC``: a middle circle touching both (its centre two radii from each), on either
  side of the line between them.
* ``CCCC`` with two equal middle arcs: the centres form a symmetric trapezoid (a cusp
  between the middle arcs) or a "Z" (the last centre step equals the first).

Reeds–Shepp takes every direction of the straight and the quarter arcs, and each free arc
at its shortest (``|l| <= pi``: an arc and its complement in the other direction end at the
same pose, so the longer one never wins). Dubins takes the forward words alone, arcs in
``[0, 2 pi)``. Each candidate is driven from the start and kept only if it ends at the goal
(within ``1e-9`` radii and radians), so a slip in a construction can lose a candidate but
never return a wrong path. The answer is the shortest kept one: a superset of the
Reeds–Shepp (Dubins) words, hence the optimum.
"""

from __future__ import annotations

import math

TAU = 2.0 * math.pi
TOL = 1e-9


def wrap(a: float) -> float:
    """``a`` in ``[-pi, pi)``."""
    return (a + math.pi) % TAU - math.pi


def mod_tau(a: float) -> float:
    """``a`` in ``[0, 2 pi)``."""
    v = a % TAU
    return 0.0 if v >= TAU - 1e-12 else v


def normal(h: float) -> tuple[float, float]:
    return math.sin(h), -math.cos(h)


def centre(x: float, y: float, h: float, s: int) -> tuple[float, float]:
    nx, ny = normal(h)
    return x - s * nx, y - s * ny


def heading_at(c, p, s: int) -> float:
    """The heading at point ``p`` of the circle of centre ``c`` and steering ``s``."""
    nx = s * (p[0] - c[0])
    ny = s * (p[1] - c[1])
    return math.atan2(nx, -ny)  # n(h) = (sin h, -cos h)


def drive(pose, word):
    """The pose after the word ``[(letter, signed length), ...]`` (radii) from ``pose``."""
    x, y, h = pose
    for letter, v in word:
        if letter == "S":
            x += v * math.cos(h)
            y += v * math.sin(h)
        else:
            s = 1 if letter == "L" else -1
            cx, cy = centre(x, y, h, s)
            h += s * v
            nx, ny = normal(h)
            x, y = cx + s * nx, cy + s * ny
    return x, y, h


def _letter(s: int) -> str:
    return "L" if s > 0 else "R"


def _arc(s: int, h_from: float, h_to: float, forward_only: bool) -> float:
    """The signed length of an arc of steering ``s`` turning from ``h_from`` to ``h_to``."""
    if forward_only:
        return mod_tau(s * (h_to - h_from))
    return s * wrap(h_to - h_from)


def _tangent_words(a, b, forward_only):
    """The ``C [C_pi/2] S [C_pi/2] C`` candidates from pose ``a`` to pose ``b``."""
    out = []
    dirs = (1,) if forward_only else (1, -1)
    quarters = ((False, False),) if forward_only else (
        (False, False), (True, False), (False, True), (True, True)
    )  # fmt: skip
    for s_first in (1, -1):
        for s_last in (1, -1):
            c0 = centre(*a, s_first)
            c1 = centre(*b, s_last)
            dx, dy = c1[0] - c0[0], c1[1] - c0[1]
            dd = math.hypot(dx, dy)
            for pre, post in quarters:
                s_a = -s_first if pre else s_first
                s_b = -s_last if post else s_last
                for d_s in dirs:
                    for d_pre in dirs if pre else (0,):
                        for d_post in dirs if post else (0,):
                            e = d_pre + d_post
                            sols = []  # (heading of the straight, A = d_s b + 2 e)
                            if s_a == s_b:
                                if dd < 1e-12:
                                    sols.append((a[2], 0.0))
                                else:
                                    g = math.atan2(dy, dx)
                                    sols += [(g, dd), (g + math.pi, -dd)]
                            elif dd * dd >= 4.0:
                                r = math.sqrt(dd * dd - 4.0)
                                for big_a in (r, -r):
                                    h = math.atan2(dy, dx) - math.atan2(-2.0 * s_a, big_a)
                                    sols.append((h, big_a))
                            for h, big_a in sols:
                                blen = d_s * (big_a - 2.0 * e)
                                if blen < -1e-12:
                                    continue
                                h_in = h - (-s_first) * d_pre * (math.pi / 2) if pre else h
                                h_out = h + (-s_last) * d_post * (math.pi / 2) if post else h
                                word = [(_letter(s_first), _arc(s_first, a[2], h_in, forward_only))]
                                if pre:
                                    word.append((_letter(-s_first), d_pre * math.pi / 2))
                                word.append(("S", d_s * max(blen, 0.0)))
                                if post:
                                    word.append((_letter(-s_last), d_post * math.pi / 2))
                                word.append(
                                    (_letter(s_last), _arc(s_last, h_out, b[2], forward_only))
                                )
                                out.append(word)
    return out


def _ccc_words(a, b, forward_only):
    out = []
    for s in (1, -1):
        c0 = centre(*a, s)
        c1 = centre(*b, s)
        dx, dy = c1[0] - c0[0], c1[1] - c0[1]
        dd = math.hypot(dx, dy)
        if dd > 4.0 or dd < 1e-12:
            continue
        hh = math.sqrt(max(4.0 - dd * dd / 4.0, 0.0))
        for side in (1, -1):
            cm = (
                c0[0] + dx / 2 - side * hh * dy / dd,
                c0[1] + dy / 2 + side * hh * dx / dd,
            )
            pa = ((c0[0] + cm[0]) / 2, (c0[1] + cm[1]) / 2)
            pb = ((c1[0] + cm[0]) / 2, (c1[1] + cm[1]) / 2)
            ha = heading_at(c0, pa, s)
            hb = heading_at(c1, pb, s)
            out.append([
                (_letter(s), _arc(s, a[2], ha, forward_only)),
                (_letter(-s), _arc(-s, ha, hb, forward_only)),
                (_letter(s), _arc(s, hb, b[2], forward_only)),
            ])  # fmt: skip
    return out


def _rot(v, a):
    c, s = math.cos(a), math.sin(a)
    return c * v[0] - s * v[1], s * v[0] + c * v[1]


def _cccc_words(a, b):
    """Four arcs on a chain of touching circles, the middle two turning alike."""
    out = []
    for s in (1, -1):
        c0 = centre(*a, s)
        c3 = centre(*b, -s)
        dx, dy = c3[0] - c0[0], c3[1] - c0[1]
        dd = math.hypot(dx, dy)
        if dd < 1e-12:
            continue
        steps = []  # unit steps (w1, w2, w3) between the centres, two radii each
        for sigma in (1, -1):  # trapezoid: D = 2 (1 + 2 cos delta) w2, w2 along D
            cd = (sigma * dd / 2 - 1.0) / 2.0
            if -1.0 <= cd <= 1.0:
                w2 = (sigma * dx / dd, sigma * dy / dd)
                for delta in (math.acos(cd), -math.acos(cd)):
                    steps.append((_rot(w2, -delta), w2, _rot(w2, delta)))
        # Z: D / 2 = 2 w1 + w2, so 2 w1 lies on both circles |q| = 2 and |D / 2 - q| = 1.
        hx, hy = dx / 2, dy / 2
        m = dd / 2
        if 1.0 <= m <= 3.0:
            along = (4.0 - 1.0 + m * m) / (2.0 * m)
            across = math.sqrt(max(4.0 - along * along, 0.0))
            for side in (1, -1):
                qx = along * hx / m - side * across * hy / m
                qy = along * hy / m + side * across * hx / m
                w1 = (qx / 2, qy / 2)
                steps.append((w1, (hx - qx, hy - qy), w1))
        for w1, w2, _w3 in steps:  # w3 follows from the goal's circle
            c1 = (c0[0] + 2 * w1[0], c0[1] + 2 * w1[1])
            c2 = (c1[0] + 2 * w2[0], c1[1] + 2 * w2[1])
            h01 = heading_at(c0, ((c0[0] + c1[0]) / 2, (c0[1] + c1[1]) / 2), s)
            h12 = heading_at(c1, ((c1[0] + c2[0]) / 2, (c1[1] + c2[1]) / 2), -s)
            h23 = heading_at(c2, ((c2[0] + c3[0]) / 2, (c2[1] + c3[1]) / 2), s)
            out.append([
                (_letter(s), _arc(s, a[2], h01, False)),
                (_letter(-s), _arc(-s, h01, h12, False)),
                (_letter(s), _arc(s, h12, h23, False)),
                (_letter(-s), _arc(-s, h23, b[2], False)),
            ])  # fmt: skip
    return out


def shortest_slow(kind: str, start, goal, radius: float):
    """``(length, word)`` of the shortest path: ``word`` is ``[(letter, signed length in
    cells), ...]``, ``kind`` ``"dubins"`` or ``"reeds-shepp"``."""
    forward_only = kind == "dubins"
    x0, y0, h0 = (float(v) for v in start)
    x1, y1, h1 = (float(v) for v in goal)
    a = (0.0, 0.0, h0)
    b = ((x1 - x0) / radius, (y1 - y0) / radius, h1)
    words = _tangent_words(a, b, forward_only) + _ccc_words(a, b, forward_only)
    if not forward_only:
        words += _cccc_words(a, b)
    best, best_word = math.inf, None
    for word in words:
        ex, ey, eh = drive(a, word)
        if abs(ex - b[0]) > TOL or abs(ey - b[1]) > TOL or abs(wrap(eh - b[2])) > TOL:
            continue
        length = sum(abs(v) for _, v in word)
        if length < best:
            best, best_word = length, word
    return best * radius, [(c, v * radius) for c, v in best_word if v != 0.0]


def end_pose_slow(start, word, radius: float):
    """Where ``word`` (signed lengths in cells) leads from ``start``, in cells."""
    x0, y0, h0 = (float(v) for v in start)
    ex, ey, eh = drive((0.0, 0.0, h0), [(c, v / radius) for c, v in word])
    return x0 + ex * radius, y0 + ey * radius, eh
