"""Shared by the bundle scripts: which of the given datasets a bundled model was trained on."""

from __future__ import annotations

from rpnn.data.reader import CempDataset
from rpnn.weights import provenance


def own_dataset(paths: list[str], name: str) -> tuple[str, CempDataset]:
    """The dataset (of ``paths``) that bundle ``name`` was trained on, by manifest SHA-256.

    Raises
    ------
    SystemExit
        If none is, with the command that generates it.
    """
    want = provenance(name)["dataset_sha256"]
    for path in paths:
        ds = CempDataset(path)
        if ds.manifest.get("dataset_sha256") == want:
            return path, ds
    raise SystemExit(
        f"none of {paths} is the dataset {name} was trained on ({want[:12]}...): "
        f"{provenance(name)['dataset_command']}"
    )
