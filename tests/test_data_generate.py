import json
import shutil

import numpy as np
import pytest

from rpnn.cli import main
from rpnn.data import CempDataset, GenerationConfig, generate_dataset, make_sample
from rpnn.data import generate as gen_mod
from rpnn.data.merge import merge_parts
from rpnn.errors import ConfigError, DatasetError
from rpnn.geometry import path_is_free
from rpnn.oracle import shortest_path

CONFIG = GenerationConfig(count=12, size=(48, 48), shard_size=4, seed=7)


@pytest.fixture(scope="module")
def dataset_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("cemp")
    generate_dataset(out, CONFIG, progress=False)
    return out


def _checksum(root):
    return json.loads((root / "manifest.json").read_text())["dataset_sha256"]


def test_manifest_counts_and_split(dataset_dir):
    m = json.loads((dataset_dir / "manifest.json").read_text())
    assert m["counts"]["total"] == 12
    assert sum(m["counts"]["per_family"].values()) == 12
    split = m["split"]
    all_idx = sorted(split["train"] + split["val"] + split["test"])
    assert all_idx == list(range(12))
    assert len(m["shards"]) == 3 and m["params"]["region_radius"] == pytest.approx(1.44)


def test_samples_are_consistent(dataset_dir):
    ds = CempDataset(dataset_dir, verify=True)
    for i in range(len(ds)):
        s = ds[i]
        assert s.occupancy.shape == (48, 48) and s.region.shape == (48, 48)
        assert path_is_free(s.occupancy, s.path_xy)
        assert s.cost == pytest.approx(shortest_path(s.problem()).cost)
        assert not (s.region & s.occupancy).any()
        assert s.family == CONFIG.families[i % len(CONFIG.families)]
    # a stored seed regenerates its sample exactly
    again = make_sample(5, CONFIG)
    np.testing.assert_array_equal(again["occupancy"], ds[5].occupancy)
    assert again["seed"] == ds[5].seed and again["cost"] == ds[5].cost


def test_same_seed_same_bytes_whatever_workers(dataset_dir, tmp_path):
    generate_dataset(tmp_path / "w2", CONFIG, workers=2, progress=False)
    assert _checksum(tmp_path / "w2") == _checksum(dataset_dir)
    assert (tmp_path / "w2" / "manifest.json").read_bytes() == (
        dataset_dir / "manifest.json"
    ).read_bytes()


def test_shards_as_dask_tasks_give_the_same_bytes(dataset_dir, tmp_path):
    from rpnn.executors import ExecutorSpec, open_executor

    with open_executor(ExecutorSpec("dask", workers=2, processes=False)) as executor:
        generate_dataset(tmp_path / "dask", CONFIG, executor=executor, progress=False)
    from rpnn.data.layout import shard_name

    for f in ("manifest.json", *(shard_name(j) for j in range(3))):
        assert (tmp_path / "dask" / f).read_bytes() == (dataset_dir / f).read_bytes(), f


def test_cli_generate_on_dask(tmp_path, capsys):
    code = main(
        [
            "generate",
            "--out",
            str(tmp_path / "d"),
            "--count",
            "4",
            "--size",
            "32",
            "--shard-size",
            "2",
            "--executor",
            "dask",
            "--workers",
            "1",
            "--no-progress",
        ]
    )
    assert code == 0 and "dataset complete" in capsys.readouterr().out
    assert CempDataset(tmp_path / "d", verify=True).manifest["counts"]["total"] == 4


def test_interrupted_run_resumes_to_identical_dataset(dataset_dir, tmp_path, monkeypatch):
    out = tmp_path / "resumed"
    real = gen_mod._write_shard
    calls = []

    def flaky(job):
        if len(calls) == 1:
            raise KeyboardInterrupt
        calls.append(job)
        return real(job)

    monkeypatch.setattr(gen_mod, "_write_shard", flaky)
    with pytest.raises(KeyboardInterrupt):
        generate_dataset(out, CONFIG, progress=False)
    monkeypatch.setattr(gen_mod, "_write_shard", real)
    assert not (out / "manifest.json").exists()
    with pytest.raises(DatasetError, match="interrupted"):
        CempDataset(out)
    # a stray temp file and a damaged shard must not be taken as valid
    (out / "shards" / ".shard-00001.npz.tmp-999").write_bytes(b"garbage")
    first = out / "shards" / "shard-00000.npz"
    first.write_bytes(first.read_bytes()[:100])
    generate_dataset(out, CONFIG, progress=False)
    assert _checksum(out) == _checksum(dataset_dir)


def test_other_parameters_in_same_directory_are_refused(dataset_dir, tmp_path):
    out = tmp_path / "copy"
    shutil.copytree(dataset_dir, out)
    with pytest.raises(DatasetError, match="other parameters"):
        generate_dataset(out, GenerationConfig(count=12, size=(48, 48), seed=8), progress=False)


def test_parts_merge_into_the_same_dataset(dataset_dir, tmp_path):
    parts = [tmp_path / f"part{i}" for i in range(2)]
    for i, p in enumerate(parts):
        record = generate_dataset(p, CONFIG, part=(i, 2), progress=False)
        assert record.name == f"part-{i}-of-2.json"
    with pytest.raises(DatasetError, match="misses"):
        merge_parts(tmp_path / "half", parts[:1])
    merge_parts(tmp_path / "merged", parts)
    assert _checksum(tmp_path / "merged") == _checksum(dataset_dir)
    # parts written into one shared directory finalise in place
    shared = tmp_path / "shared"
    for i in range(2):
        generate_dataset(shared, CONFIG, part=(i, 2), progress=False)
    merge_parts(shared, [])
    assert _checksum(shared) == _checksum(dataset_dir)


def test_bad_config_errors():
    with pytest.raises(ConfigError, match="unknown map families"):
        GenerationConfig(count=3, families=("nope",))
    with pytest.raises(ConfigError, match="at least 32"):
        GenerationConfig(count=3, size=(16, 16))


def test_cli_info_show_export(dataset_dir, tmp_path, capsys):
    assert main(["dataset", "info", str(dataset_dir), "--json", "--verify"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["count"] == 12 and set(info["per_family"]) == set(CONFIG.families)
    assert main(["dataset", "info", str(dataset_dir)]) == 0
    assert "oracle ms" in capsys.readouterr().out
    assert (
        main(
            ["dataset", "show", str(dataset_dir), "--index", "3", "--out", str(tmp_path / "s.png")]
        )
        == 0
    )
    assert (tmp_path / "s.png").stat().st_size > 1000
    out = tmp_path / "exp"
    assert main(["dataset", "export", str(dataset_dir), "--index", "3", "--out", str(out)]) == 0
    problem = json.loads((out / "problem.json").read_text())
    assert set(problem) >= {"start", "goal", "cost", "path", "family"}
    from rpnn.maps.io import load_map_png, load_mask_png

    ds = CempDataset(dataset_dir)
    np.testing.assert_array_equal(load_map_png(out / "map.png").occupancy, ds[3].occupancy)
    np.testing.assert_array_equal(load_mask_png(out / "region.png"), ds[3].region)


def test_cli_errors_are_one_line_exit_2(dataset_dir, tmp_path, capsys):
    assert main(["dataset", "show", str(dataset_dir), "--index", "99", "--out", "x.png"]) == 2
    err = capsys.readouterr().err
    assert "out of range" in err and err.count("\n") == 1
    assert main(["dataset", "info", str(tmp_path)]) == 2
    assert "not a finished rpnn dataset" in capsys.readouterr().err
    assert main(["generate", "--out", str(tmp_path / "g"), "--count", "2", "--families", "x"]) == 2
    assert "unknown map families" in capsys.readouterr().err
    afile = tmp_path / "taken.png"
    afile.write_bytes(b"x")
    assert main(["dataset", "export", str(dataset_dir), "--index", "0", "--out", str(afile)]) == 2
    assert "is a file" in capsys.readouterr().err
