"""rpnn.config: dataclasses from mappings with every key checked, and the shipped YAML files."""

from __future__ import annotations

import doctest
from dataclasses import dataclass

import pytest

import rpnn.config
from rpnn.config import from_mapping, read_yaml_mapping, shipped_config, shipped_names
from rpnn.errors import ConfigError
from rpnn.evaluation.config import EXPERIMENTS, SCALES


@dataclass(frozen=True)
class Inner:
    a: int
    b: str = "x"


@dataclass(frozen=True)
class Outer:
    inner: Inner | None = None
    n: int = 1


def test_from_mapping_builds_and_converts():
    assert from_mapping(Inner, {"a": 2}, "inner") == Inner(2, "x")
    nested = {"inner": lambda v: from_mapping(Inner, v, "outer.inner")}
    assert from_mapping(Outer, {"inner": {"a": 3, "b": "y"}}, "outer", convert=nested) == Outer(
        Inner(3, "y")
    )


@pytest.mark.parametrize(
    "data, valid, message",
    [
        ({"a": 1, "zz": 2, "c": 3}, None, "inner: unknown keys 'zz', 'c'; valid: a, b$"),
        ({"a": 1, "b": "y"}, ["a"], "inner: unknown key 'b'; valid: a$"),
        ([1, 2], None, "inner: expected a mapping, got list"),
        ({"b": "y"}, None, "inner: .*missing 1 required positional argument: 'a'"),
    ],
)
def test_from_mapping_errors_say_where_and_what(data, valid, message):
    with pytest.raises(ConfigError, match=message):
        from_mapping(Inner, data, "inner", valid=valid)


def test_nested_errors_name_the_nested_mapping():
    nested = {"inner": lambda v: from_mapping(Inner, v, "outer.inner")}
    with pytest.raises(ConfigError, match="outer.inner: unknown key 'q'"):
        from_mapping(Outer, {"inner": {"a": 1, "q": 0}}, "outer", convert=nested)


def test_shipped_configs_are_package_data():
    assert shipped_names("train") == ["car-cpu", "cpu", "cpu-long", "general", "paper"]
    for scale in SCALES:
        assert shipped_names("reproduce", scale) == sorted(EXPERIMENTS)
    assert shipped_config("train", "cpu.yaml").read_text().strip()
    assert not shipped_config("train", "nope.yaml").is_file()
    assert shipped_names("nope") == []


def test_read_yaml_mapping(tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text("")
    assert read_yaml_mapping(p) == {}
    p.write_text("a: 1\nb: [2, 3]\n")
    assert read_yaml_mapping(p) == {"a": 1, "b": [2, 3]}
    p.write_text("- 1\n- 2\n")
    with pytest.raises(ConfigError, match=r"c\.yaml: expected a mapping of config keys"):
        read_yaml_mapping(p)
    p.write_text("a: [\n")
    with pytest.raises(ConfigError, match="my file is not valid YAML"):
        read_yaml_mapping(p, "my file")


def test_docstring_examples():
    result = doctest.testmod(rpnn.config, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0
