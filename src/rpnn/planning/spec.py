"""What every planner is: the :class:`Planner` protocol and the :class:`PlannerSpec` it is
built from.

A planner is any object with a ``name`` and
``solve(problem, rng, *, c_star, termination, record_tree, seed) -> PlanResult``: our
compiled :class:`~rpnn.planning.RRTStar` with a sampler, the OMPL adapters
(:mod:`rpnn.planning.ompl`), and the neural planners of :mod:`rpnn.guided`, which predict
a region and then run RRT*. Registries map names to builders ``build(spec) -> Planner``.

This module imports no planner, so the registries, the OMPL adapter and the neural
planners all depend on it and never on each other.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

from rpnn.errors import ConfigError
from rpnn.planning.rrt_star import RRTStarConfig
from rpnn.planning.samplers import DEFAULT_BIAS

if TYPE_CHECKING:
    from rpnn.maps.grid import PlanningProblem
    from rpnn.planning.result import PlanResult
    from rpnn.planning.termination import Termination

__all__ = ["Planner", "PlannerSpec"]


@runtime_checkable
class Planner(Protocol):
    """A path planner: one problem and one random generator in, a result out."""

    name: str

    def solve(
        self,
        problem: PlanningProblem,
        rng: np.random.Generator,
        *,
        c_star: float | None = None,
        termination: Termination | None = None,
        record_tree: bool = False,
        seed: int | None = None,
    ) -> PlanResult:
        """Plan from ``problem.start_xy`` to ``problem.goal_xy``.

        ``c_star`` (optional) lets the run stop at ``(1 + epsilon) c*``; ``termination``
        defaults to the paper's (epsilon 0.03, 5 000 samples); ``seed`` is recorded.
        """
        ...


@dataclass(frozen=True, eq=False)
class PlannerSpec:
    """What a planner is built from (the planning side; a neural planner's model is
    chosen separately, by :class:`rpnn.guided.Guidance`).

    Parameters
    ----------
    region : ndarray of shape (H, W), bool or float, optional
        Promising region, a mask or probabilities in [0, 1] (required by the region
        planners, which threshold probabilities at 0.5). A neural planner given one
        samples from it instead of predicting (``inference_time_s`` is then 0).
    bias : float
        Region sampling probability ``b_h`` (the robust planner's largest guided share).
    rrt : RRTStarConfig
        Step, rewire factor and goal radius (shared with the OMPL adapters).
    options : dict of str to float
        A planner's own settings beyond those (its entry's other ``params``, already
        checked against their ranges by :func:`rpnn.planners.make_planner`), e.g.
        Hybrid A*'s heading bins; a planner reads those it knows, with its defaults.
    """

    region: np.ndarray | None = None
    bias: float = DEFAULT_BIAS
    rrt: RRTStarConfig = field(default_factory=RRTStarConfig)
    options: dict[str, float] = field(default_factory=dict)

    def need_region(self, planner: str) -> np.ndarray:
        """The region, or a :class:`~rpnn.errors.ConfigError` saying how to give one."""
        if self.region is None:
            raise ConfigError(f"planner {planner!r} needs a region: pass --region MASK.png")
        return self.region
