"""Fixtures shared by the test files: one inference thread, a private cache of exported
ONNX graphs, tiny datasets, a tiny trained run.

Everything here is session-scoped and built on first use, so a file that needs a dataset
or a trained model pays for it once per test session, whichever file asks first.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from rpnn.data import GenerationConfig, generate_dataset
from rpnn.data.layout import CarSpec
from rpnn.models import ModelConfig
from rpnn.training.config import TrainConfig

#: The training tests' dataset: 24 maps of 64 x 64 (train 20, val 2, test 2).
TINY_DATA = GenerationConfig(count=24, size=(64, 64), shard_size=8, seed=3)

#: A dataset whose test split holds every map family (8 maps: the seven scenarios), with
#: train (9) and val (4) maps to train on: what the planning experiments need.
SCENARIO_DATA = GenerationConfig(
    count=21, size=(64, 64), shard_size=7, seed=3, split=(0.4, 0.2, 0.4)
)

#: A tiny SE(2) car dataset: 10 maps of 64 x 64 (train 8, val 1, test 1), both steerings.
TINY_CAR_DATA = GenerationConfig(
    count=10, size=(64, 64), shard_size=5, seed=3, families=("parking", "city", "rooms"),
    car=CarSpec.scaled(64), min_distance_fraction=0.3,
)  # fmt: skip

#: A tiny RPNN at 32 px: ~15 iterations per 3-epoch run on TINY_DATA, about a second.
TINY_TRAIN = TrainConfig(
    model=ModelConfig("rpnn", width=6),
    resolution=32,
    epochs=3,
    batch_size=4,
    lr=3e-3,
    t_0=10,
    log_every=2,
    device="cpu",
)


@pytest.fixture(autouse=True, scope="session")
def one_thread():
    """One torch thread and one thread for every inference backend (``RPNN_THREADS``, seen
    by subprocesses too): tiny models gain nothing from threads, and OpenMP spinning on a
    busy 2-core machine hurts."""
    import torch

    before = torch.get_num_threads()
    torch.set_num_threads(1)
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("RPNN_THREADS", "1")
        yield
    torch.set_num_threads(before)


@pytest.fixture(autouse=True, scope="session")
def graph_cache(tmp_path_factory):
    """A session-private ``RPNN_CACHE_DIR``: graphs exported for the tiny test models never
    land in the user's cache (each architecture is exported once per session)."""
    with pytest.MonkeyPatch.context() as mp:
        path = tmp_path_factory.mktemp("rpnn-cache")
        mp.setenv("RPNN_CACHE_DIR", str(path))
        yield path


@pytest.fixture(scope="session")
def tiny_data(tmp_path_factory) -> Path:
    """The :data:`TINY_DATA` dataset directory."""
    out = tmp_path_factory.mktemp("cemp-tiny")
    generate_dataset(out, TINY_DATA, progress=False)
    return out


@pytest.fixture(scope="session")
def car_data(tmp_path_factory) -> Path:
    """The :data:`TINY_CAR_DATA` dataset directory (about 2 s to make)."""
    out = tmp_path_factory.mktemp("car-tiny")
    generate_dataset(out, TINY_CAR_DATA, progress=False)
    return out


def is_car_bundle(model: str) -> bool:
    """Whether bundle ``model`` takes car problems (the ``"car"`` encoding)."""
    from rpnn.maps.encoding import CAR_CHANNELS
    from rpnn.weights import provenance

    return provenance(model)["model"].get("in_channels", 3) == CAR_CHANNELS


@pytest.fixture(scope="session")
def car_problems() -> list:
    """A car problem on each of three 128 x 128 car maps (parking, city, rooms), Dubins
    and Reeds-Shepp in turn, for the car the bundled ``rpnn-car`` was trained for: what
    the tests over every bundle give a car model instead of point problems."""
    import numpy as np

    from rpnn.maps.families import generate_map
    from rpnn.maps.poses import CarRobot, Footprint
    from rpnn.planning.car_poses import draw_car_poses

    out = []
    for k, family in enumerate(("parking", "city", "rooms")):
        rng = np.random.default_rng([8, k])
        robot = CarRobot(3.5, Footprint.parse("2.5,1.25,0.75"), reverse=k % 2 == 1)
        grid = generate_map(family, (128, 128), rng)
        problem, _ = draw_car_poses(grid, family, robot, rng, clearance=0.5, straight=3.5,
                                    min_distance=38.0)  # fmt: skip
        out.append(problem)
    return out


@pytest.fixture(scope="session")
def scenario_data(tmp_path_factory) -> Path:
    """The :data:`SCENARIO_DATA` dataset directory."""
    out = tmp_path_factory.mktemp("cemp-scenarios")
    generate_dataset(out, SCENARIO_DATA, progress=False)
    return out


@pytest.fixture(scope="session")
def tiny_run(tiny_data, tmp_path_factory) -> tuple[Path, dict]:
    """``(run directory, train() result)`` of :data:`TINY_TRAIN` on :func:`tiny_data`.

    Read it, do not write to it: other files share it.
    """
    from rpnn.training import train

    out = tmp_path_factory.mktemp("runs") / "tiny"
    return out, train(tiny_data, TINY_TRAIN, out, progress=False)


@pytest.fixture(scope="session")
def dataset_section():
    """``dataset_section(root)``: the ``dataset:`` mapping of an experiment config that
    names the dataset at ``root`` with its generation parameters (``rpnn reproduce``
    refuses a dataset made with other ones)."""

    def section(root: Path) -> dict:
        params = json.loads((Path(root) / "manifest.json").read_text())["params"]
        return {
            "dir": str(root), "count": params["count"], "size": params["size"][0],
            "seed": params["seed"], "shard_size": params["shard_size"],
            "split": params["split"], "workers": 1,
        }  # fmt: skip

    return section
