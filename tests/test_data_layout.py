"""Dataset layout (rpnn.data.layout) and what reading a dataset imports."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

import rpnn.data
from rpnn.data import generate as gen_mod
from rpnn.data.layout import (
    GENERATION_FILE,
    MANIFEST_FILE,
    GenerationConfig,
    load_complete_shard,
    load_generation_config,
    shard_name,
    stats_name,
)
from rpnn.errors import DatasetError

CONFIG = GenerationConfig(count=5, size=(32, 32), shard_size=2, seed=4)

# Loaded only by generation: the generator itself, the oracle and the map families.
GENERATOR_MODULES = ("rpnn.data.generate", "rpnn.oracle", "rpnn.maps.families")


def _modules_after(statement: str) -> set[str]:
    code = f"import sys, json\n{statement}\nprint(json.dumps(sorted(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True)
    return set(json.loads(out.stdout))


@pytest.mark.parametrize(
    "statement",
    [
        "import rpnn.data.reader",
        "import rpnn.data",
        "from rpnn.data import CempDataset, GenerationConfig, Sample",
        "import rpnn.data.merge",
    ],
)
def test_reading_does_not_import_the_generator(statement):
    loaded = _modules_after(statement)
    assert "rpnn.data.layout" in loaded  # the statement ran
    leaked = sorted(m for m in loaded if m.startswith(GENERATOR_MODULES))
    assert not leaked


def test_generator_names_are_reached_lazily():
    assert rpnn.data.generate_dataset is gen_mod.generate_dataset
    assert rpnn.data.make_sample is gen_mod.make_sample
    with pytest.raises(AttributeError, match="no attribute 'generate_datasets'"):
        _ = rpnn.data.generate_datasets


@pytest.fixture(scope="module")
def root(tmp_path_factory):
    out = tmp_path_factory.mktemp("layout")
    gen_mod.generate_dataset(out, CONFIG, progress=False)
    return out


def test_generator_writes_the_layout_names(root):
    files = {p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file()}
    shards = [shard_name(j) for j in range(CONFIG.n_shards)]
    assert files == {GENERATION_FILE, MANIFEST_FILE, *shards, *map(stats_name, shards)}
    manifest = json.loads((root / MANIFEST_FILE).read_text())
    assert [s["file"] for s in manifest["shards"]] == shards


def test_generation_config_reads_back(root):
    assert load_generation_config(root) == CONFIG
    with pytest.raises(DatasetError, match="no generation.json"):
        load_generation_config(root / "shards")


def test_load_complete_shard_checks_ownership(root, tmp_path):
    arrays = load_complete_shard(root, CONFIG, 1)
    assert arrays is not None and arrays["indices"].tolist() == [2, 3]
    other = GenerationConfig(count=5, size=(32, 32), shard_size=2, seed=5)
    assert load_complete_shard(root, other, 1) is None  # another dataset's shard
    assert load_complete_shard(root, CONFIG, CONFIG.n_shards) is None  # not there
    damaged = tmp_path / shard_name(0)
    damaged.parent.mkdir(parents=True)
    damaged.write_bytes((root / shard_name(0)).read_bytes()[:50])
    assert load_complete_shard(tmp_path, CONFIG, 0) is None
