"""OMPL's planners on our problems, side by side with ours (optional extra ``rpnn[ompl]``).

:mod:`~rpnn.planning.ompl.adapter` holds :class:`OmplPlanner`, the table
:data:`OMPL_PLANNERS` and how the adapter poses the same problem to OMPL; the callbacks
OMPL calls are in :mod:`~rpnn.planning.ompl.callbacks`, the readers of its paths and trees
in :mod:`~rpnn.planning.ompl.planner_data`, the region variant's grid in
:mod:`~rpnn.planning.ompl.region`; OMPL's car planners (:class:`OmplCarPlanner`,
:data:`OMPL_CAR_PLANNERS`) in :mod:`~rpnn.planning.ompl.car`. None of them imports the
bindings (:func:`~rpnn.planning.ompl.bindings.bindings` does, when an OMPL planner is
built).
"""

from rpnn.planning.ompl.adapter import (
    BIT_SAMPLES_PER_BATCH,
    OMPL_PLANNERS,
    OmplKind,
    OmplPlanner,
    ompl_rewire_factor,
)
from rpnn.planning.ompl.car import OMPL_CAR_PLANNERS, FootprintChecker, OmplCarPlanner
from rpnn.planning.ompl.region import region_occupancy

__all__ = [
    "BIT_SAMPLES_PER_BATCH",
    "OMPL_CAR_PLANNERS",
    "OMPL_PLANNERS",
    "FootprintChecker",
    "OmplCarPlanner",
    "OmplKind",
    "OmplPlanner",
    "ompl_rewire_factor",
    "region_occupancy",
]
