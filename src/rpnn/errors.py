"""Exceptions raised by rpnn.

Every error a user can cause derives from :class:`RpnnError`; its message says what was
wrong and how to fix it. The CLI prints ``error: <message>`` on one line and exits 2.
"""

from __future__ import annotations


class RpnnError(Exception):
    """Base class of every user-facing rpnn error."""


class MapFormatError(RpnnError):
    """A map or scenario file cannot be read or is malformed."""


class InvalidMapError(RpnnError):
    """An occupancy grid has the wrong type, shape or content."""


class InvalidProblemError(RpnnError):
    """A start or goal is outside the map, inside an obstacle, or start equals goal."""


class UnreachableGoalError(RpnnError):
    """No collision-free path joins the start and the goal."""


class DatasetError(RpnnError):
    """A dataset directory is missing, incomplete, corrupt or inconsistent."""


class ConfigError(RpnnError):
    """A configuration value or command-line option is invalid."""


class CheckpointError(RpnnError):
    """A checkpoint or run directory is missing, corrupt, or does not fit the model."""


class BackendError(RpnnError):
    """An inference backend is not installed, or cannot run a model or a precision here."""
