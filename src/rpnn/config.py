"""Config plumbing shared by training and evaluation.

* :func:`from_mapping` builds a frozen dataclass from a mapping (a YAML document, a
  ``config.json``), checking every key: an unknown key raises
  :class:`~rpnn.errors.ConfigError` naming it and listing the valid ones.
* :func:`shipped_config` and :func:`shipped_names` reach the YAML files that ship inside
  the package, in ``rpnn/configs/`` (``train/<preset>.yaml``,
  ``reproduce/<scale>/<experiment>.yaml``), through :mod:`importlib.resources`, so they
  are found in an installed wheel as in a source checkout.
* :func:`read_yaml_mapping` reads one such file (or any other) as a mapping.

This module imports nothing of rpnn but :mod:`rpnn.errors`.

Examples
--------
>>> from dataclasses import dataclass
>>> @dataclass(frozen=True)
... class Point:
...     x: int = 0
...     y: int = 0
>>> from_mapping(Point, {"x": 1}, "point")
Point(x=1, y=0)
>>> from_mapping(Point, {"x": 1, "z": 2}, "point")
Traceback (most recent call last):
...
rpnn.errors.ConfigError: point: unknown key 'z'; valid: x, y
>>> "cpu" in shipped_names("train")
True
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable, Mapping
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

import yaml

from rpnn.errors import ConfigError

if TYPE_CHECKING:
    from importlib.resources.abc import Traversable

__all__ = [
    "check_keys",
    "from_mapping",
    "read_yaml_mapping",
    "shipped_config",
    "shipped_names",
]

T = TypeVar("T")

#: The package folder holding the shipped YAML configs.
_SHIPPED = "configs"


def check_keys(data: Any, valid: Iterable[str], where: str) -> dict:
    """``data`` as a dict, after checking that it is a mapping with only ``valid`` keys.

    Parameters
    ----------
    data : mapping
    valid : iterable of str
        The accepted keys.
    where : str
        What ``data`` is (``"training config"``, ``"dataset"``); prefixes the messages.

    Raises
    ------
    ConfigError
        ``data`` is not a mapping, or has keys outside ``valid`` (all of them named, then
        the valid keys, sorted).
    """
    if not isinstance(data, Mapping):
        raise ConfigError(f"{where}: expected a mapping, got {type(data).__name__}")
    valid = set(valid)
    unknown = [k for k in data if k not in valid]
    if unknown:
        names = ", ".join(repr(k) for k in unknown)
        raise ConfigError(
            f"{where}: unknown key{'s' if len(unknown) > 1 else ''} {names}; "
            f"valid: {', '.join(sorted(valid))}"
        )
    return dict(data)


def from_mapping(
    cls: type[T],
    data: Any,
    where: str,
    *,
    valid: Iterable[str] | None = None,
    convert: Mapping[str, Callable[[Any], Any]] | None = None,
) -> T:
    """Build the dataclass ``cls`` from a mapping of its field values.

    Parameters
    ----------
    cls : dataclass type
    data : mapping
        Field values; missing fields take their defaults.
    where : str
        What ``data`` is; prefixes every error message (see :func:`check_keys`).
    valid : iterable of str, optional
        The accepted keys (default: every field of ``cls``).
    convert : mapping of str to callable, optional
        ``key -> function`` applied to that key's value when present (e.g. a nested
        mapping -> its own dataclass, built with :func:`from_mapping` too).

    Returns
    -------
    cls instance

    Raises
    ------
    ConfigError
        Not a mapping, an unknown key, a missing required field, or a value the class
        rejects (its ``__post_init__`` raising :class:`ConfigError`).
    """
    names = [f.name for f in dataclasses.fields(cls)]
    kwargs = check_keys(data, names if valid is None else valid, where)
    for key, fn in (convert or {}).items():
        if key in kwargs:
            kwargs[key] = fn(kwargs[key])
    try:
        return cls(**kwargs)
    except TypeError as exc:
        raise ConfigError(f"{where}: {exc}") from None


def shipped_config(*parts: str) -> Traversable:
    """The shipped file or folder ``rpnn/configs/<parts...>`` (it may not exist).

    Examples
    --------
    >>> shipped_config("reproduce", "cpu", "table4.yaml").is_file()
    True
    """
    return resources.files("rpnn").joinpath(_SHIPPED, *parts)


def shipped_names(*parts: str) -> list[str]:
    """Sorted names (without ``.yaml``) of the YAML files in ``rpnn/configs/<parts...>``."""
    folder = shipped_config(*parts)
    if not folder.is_dir():
        return []
    return sorted(p.name[: -len(".yaml")] for p in folder.iterdir() if p.name.endswith(".yaml"))


def read_yaml_mapping(source: Path | Traversable, label: str | None = None) -> dict:
    """The mapping in a YAML file (``{}`` for an empty file).

    Parameters
    ----------
    source : path or Traversable
        A file, e.g. from :func:`shipped_config`.
    label : str, optional
        How messages name the file (default ``str(source)``).

    Raises
    ------
    ConfigError
        Invalid YAML, or a document that is not a mapping.
    """
    label = label or str(source)
    try:
        data = yaml.safe_load(source.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise ConfigError(f"{label} is not valid YAML: {exc}") from None
    if data is not None and not isinstance(data, Mapping):
        raise ConfigError(f"{label}: expected a mapping of config keys")
    return dict(data or {})
