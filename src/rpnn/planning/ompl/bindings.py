"""OMPL's Python bindings, imported on the first OMPL planner built.

Not at import time: the optional extra costs nothing to a run that plans without it, and
a process that never builds an OMPL planner never loads its bindings
(``tests/test_default_install.py`` runs the command line with ``ompl`` blocked).
"""

from __future__ import annotations

import functools

from rpnn.errors import ConfigError

__all__ = ["bindings"]


@functools.cache
def bindings():
    """OMPL's ``base``, ``geometric`` and ``util`` modules, imported on first use.

    Raises
    ------
    ConfigError
        If the bindings are not installed (the message names the extra).
    """
    try:
        from ompl import base as ob
        from ompl import geometric as og
        from ompl import util as ou
    except ImportError:
        raise ConfigError(
            "the OMPL planners need the OMPL Python bindings (package 'ompl'); "
            "install the optional extra: pip install 'rpnn[ompl]'"
        ) from None
    return ob, og, ou
