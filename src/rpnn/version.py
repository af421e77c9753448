"""The installed version of rpnn; ``pyproject.toml`` is its one source.

A leaf module (it imports nothing of rpnn), so every layer can record which version wrote
a file without importing the root package and, through it, the upper layers.
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, version

__all__ = ["__version__"]

try:
    __version__ = version("rpnn")
except PackageNotFoundError:  # a source tree on sys.path that was never installed
    __version__ = "0+unknown"
