"""Docstring examples of every module of the package run as tests."""

import doctest
import importlib
import pkgutil

import pytest

import rpnn

MODULES = sorted(m.name for m in pkgutil.walk_packages(rpnn.__path__, prefix="rpnn."))


def test_the_package_has_examples():
    total = sum(
        len(t.examples)
        for name in MODULES
        for t in doctest.DocTestFinder().find(importlib.import_module(name))
    )
    assert total >= 100, f"only {total} docstring examples left in the package"


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.failed == 0
