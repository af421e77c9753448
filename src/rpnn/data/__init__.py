"""CEMP dataset: deterministic, resumable generation into shards; reading; torch Dataset.

Reading (:class:`CempDataset`) does not import the generator: :func:`generate_dataset` and
:func:`make_sample` (:mod:`rpnn.data.generate`, which loads the map families and the
oracle) are imported on first use.
"""

from rpnn.data.layout import GenerationConfig
from rpnn.data.reader import CempDataset, Sample
from rpnn.data.shards import FORMAT_VERSION

__all__ = [
    "FORMAT_VERSION",
    "CempDataset",
    "GenerationConfig",
    "Sample",
    "generate_dataset",
    "make_sample",
]

_GENERATOR_NAMES = ("generate_dataset", "make_sample")


def __getattr__(name: str):
    if name in _GENERATOR_NAMES:
        from rpnn.data import generate

        return getattr(generate, name)
    raise AttributeError(f"module 'rpnn.data' has no attribute {name!r}")
