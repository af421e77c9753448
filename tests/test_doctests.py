"""Docstring examples run as tests."""

import doctest
import importlib

import pytest

MODULES = [
    "rpnn.maps.grid",
    "rpnn.oracle",
    "rpnn.maps.encoding",
    "rpnn.maps.io.problem_png",
    "rpnn.data.layout",
    "rpnn.maps.families",
    "rpnn.planning.rrt_star",
    "rpnn.planning.ompl",
    "rpnn.planning.neural",
    "rpnn.weights",
    "rpnn.api",
]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    if name.endswith(".ompl"):
        pytest.importorskip("ompl")
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0
