"""RRT*'s neighbour rules: which vertices a new vertex may choose as parent and rewire.

Two rules, objects on :class:`~rpnn.planning.RRTStarConfig` (``neighbours=``):

:class:`KNearestRule` (the default)
    The ``k = ceil(k_rrt log n)`` nearest vertices within ``step``, with
    ``k_rrt = rewire_factor * e * (1 + 1/d)`` (OMPL's ``RRTstar`` with ``useKNearest``).
    Karaman & Frazzoli (2011, Thm. 38) prove k-nearest RRT* asymptotically optimal for
    ``k_rrt > e (1 + 1/d)``, i.e. ``rewire_factor > 1``. The cap at ``step`` bounds the
    length of every collision test; it stops binding once the ``k`` nearest lie within
    ``step``, which the shrinking k-nearest radius guarantees as ``n`` grows, so it does not
    change the asymptotic argument. The near set holds at most ``k`` vertices however
    densely a sampler fills an area, so the work per sample stays ``O(log n)`` queries and
    collision tests.
:class:`RadiusRule`
    The vertices within ``r = min(gamma sqrt(log n / n), step)``,
    ``gamma = rewire_factor * gamma*`` (Karaman & Frazzoli, Thm. 38: optimal for
    ``gamma > gamma*``). Under uniform sampling a near set holds ``O(log n)`` vertices; a
    sampler that concentrates its samples makes it grow with the local density (every
    vertex of a crowded area is a neighbour), so each sample costs more the more the
    sampler favours one area.

Both give the kernel (:func:`rpnn.planning._rrt_kernel.extend`) a rule code and a constant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from rpnn.planning import _rrt_kernel

__all__ = ["KNearestRule", "NeighbourRule", "RadiusRule", "gamma_star", "k_rrt"]


def gamma_star(free_area: float, dim: int = 2) -> float:
    """Karaman & Frazzoli's lower bound on the RRT* rewire constant.

    ``gamma* = 2 (1 + 1/d)^(1/d) (mu(X_free) / zeta_d)^(1/d)``, with ``zeta_d`` the
    volume of the unit ball (``pi`` in 2-D).
    """
    zeta = math.pi ** (dim / 2) / math.gamma(dim / 2 + 1)
    return 2.0 * (1.0 + 1.0 / dim) ** (1.0 / dim) * (free_area / zeta) ** (1.0 / dim)


def k_rrt(rewire_factor: float, dim: int = 2) -> float:
    """OMPL's k-nearest constant ``rewire_factor * e * (1 + 1/d)`` (optimal for factor > 1)."""
    return rewire_factor * math.e * (1.0 + 1.0 / dim)


@dataclass(frozen=True)
class RadiusRule:
    """Neighbours within ``min(gamma sqrt(log n / n), step)``, ``gamma = f gamma*``."""

    name: str = field(default="radius", init=False)

    def kernel_args(self, rewire_factor: float, free_area: float) -> tuple[int, float]:
        """``(rule code, gamma)`` for :func:`rpnn.planning._rrt_kernel.extend`."""
        return _rrt_kernel.RULE_RADIUS, rewire_factor * gamma_star(free_area)


@dataclass(frozen=True)
class KNearestRule:
    """The ``ceil(k_rrt log n)`` nearest neighbours within ``step``, ``k_rrt = f e (1 + 1/d)``."""

    name: str = field(default="k-nearest", init=False)

    def kernel_args(self, rewire_factor: float, free_area: float) -> tuple[int, float]:
        """``(rule code, k_rrt)`` for :func:`rpnn.planning._rrt_kernel.extend`."""
        return _rrt_kernel.RULE_KNEAREST, k_rrt(rewire_factor)


#: Either rule.
NeighbourRule = RadiusRule | KNearestRule
