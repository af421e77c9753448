"""Reading a finished dataset: :class:`CempDataset` and its :class:`Sample` records."""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from rpnn.data import shards as fmt
from rpnn.data.layout import GENERATION_FILE, MANIFEST_FILE
from rpnn.errors import DatasetError
from rpnn.fileio import sha256_file
from rpnn.maps.grid import GridMap, PlanningProblem

SPLITS = ("train", "val", "test")


@dataclass(frozen=True)
class Sample:
    """One dataset sample.

    Attributes
    ----------
    index : int
        Global index.
    seed : int
        Per-sample seed (``rpnn.data.make_sample`` regenerates the sample from it).
    family : str
    split : str
        ``"train"``, ``"val"`` or ``"test"``.
    occupancy : ndarray of shape (H, W), bool
    region : ndarray of shape (H, W), bool
        Ground-truth promising region.
    start_xy, goal_xy : ndarray of shape (2,), float64
    cost : float
        Exact optimal cost ``c*``.
    path_xy : ndarray of shape (N, 2), float64
        Exact optimal path.
    start_theta, goal_theta : float or None
        A car sample's headings (radians; ``start_xy``/``goal_xy`` hold the positions).
    path_theta : ndarray of shape (N,), float64, or None
        A car sample's label-path headings (``path_xy`` its waypoints' positions, joined
        by the robot's steering curves; ``cost`` its length).
    turning_radius : float or None
        A car sample's turning radius (cells).
    reverse : bool or None
        Whether a car sample's robot may reverse (Reeds–Shepp).
    footprint : str or None
        A car dataset's footprint (:meth:`rpnn.maps.poses.Footprint.parse` text).
    """

    index: int
    seed: int
    family: str
    split: str
    occupancy: np.ndarray
    region: np.ndarray
    start_xy: np.ndarray
    goal_xy: np.ndarray
    cost: float
    path_xy: np.ndarray
    start_theta: float | None = None
    goal_theta: float | None = None
    path_theta: np.ndarray | None = None
    turning_radius: float | None = None
    reverse: bool | None = None
    footprint: str | None = None

    @property
    def is_car(self) -> bool:
        return self.turning_radius is not None

    def problem(self):
        """The sample as a :class:`PlanningProblem` (a car sample: a
        :class:`~rpnn.maps.poses.CarProblem`)."""
        if not self.is_car:
            return PlanningProblem(GridMap(self.occupancy), self.start_xy, self.goal_xy)
        from rpnn.maps.poses import CarProblem, CarRobot, Footprint

        robot = CarRobot(self.turning_radius, Footprint.parse(self.footprint), self.reverse)
        return CarProblem(GridMap(self.occupancy), self.start_pose, self.goal_pose, robot)

    @property
    def start_pose(self) -> np.ndarray:
        """A car sample's start ``(x, y, theta)``, shape (3,)."""
        return np.array([*self.start_xy, self.start_theta], dtype=np.float64)

    @property
    def goal_pose(self) -> np.ndarray:
        """A car sample's goal ``(x, y, theta)``, shape (3,)."""
        return np.array([*self.goal_xy, self.goal_theta], dtype=np.float64)

    def route_xy(self, spacing: float = 0.25) -> np.ndarray:
        """The reference path as a polyline ``(M, 2)``: ``path_xy`` itself for a point
        sample; a car sample's steering curves through its waypoints, every ``spacing``
        cells of arc length at most (what path coverage is measured on)."""
        if not self.is_car:
            return self.path_xy
        return self.problem().robot.curve_poses(self.path_poses, spacing)[:, :2]

    @property
    def path_poses(self) -> np.ndarray:
        """A car sample's label-path waypoints ``(N, 3)``."""
        return np.column_stack([self.path_xy, self.path_theta])


class CempDataset:
    """A finished dataset directory (one with ``manifest.json``).

    Parameters
    ----------
    root : path
        Dataset directory.
    in_memory : bool
        Load and keep every shard at once instead of a small cache of recent ones.
    verify : bool
        Check every shard against the manifest's SHA-256 on open.

    Raises
    ------
    DatasetError
        If the directory has no manifest (unfinished generation or unmerged parts), uses
        another format version, or a shard fails its checksum.
    """

    def __init__(self, root: str | Path, *, in_memory: bool = False, verify: bool = False):
        self.root = Path(root)
        self._in_memory = in_memory
        path = self.root / MANIFEST_FILE
        if not path.exists():
            hint = (
                "generation was interrupted or its parts are not merged: rerun the same "
                "`rpnn generate` command, or `rpnn dataset merge`"
                if (self.root / GENERATION_FILE).exists()
                else "make one with `rpnn generate --out DIR --count N`"
            )
            raise DatasetError(f"{self.root} is not a finished rpnn dataset ({hint})")
        try:
            self.manifest = json.loads(path.read_text())
        except json.JSONDecodeError as exc:
            raise DatasetError(f"{path} is not valid JSON ({exc})") from None
        if self.manifest.get("format_version") != fmt.FORMAT_VERSION:
            raise DatasetError(
                f"{self.root} uses dataset format {self.manifest.get('format_version')}; this "
                f"rpnn reads format {fmt.FORMAT_VERSION}: regenerate the dataset"
            )
        self.shape: tuple[int, int] = tuple(self.manifest["shape"])  # type: ignore[assignment]
        self.families: list[str] = list(self.manifest["families"])
        #: A car dataset's :class:`~rpnn.data.layout.CarSpec` parameters, else ``None``.
        self.car: dict | None = self.manifest.get("params", {}).get("car")
        self._shards = self.manifest["shards"]
        self._starts = np.array([s["first_index"] for s in self._shards], dtype=np.int64)
        self._split_of = np.empty(len(self), dtype=np.int8)
        for k, name in enumerate(SPLITS):
            self._split_of[self.manifest["split"][name]] = k
        if verify:
            self.verify()
        self._load = lru_cache(maxsize=None if in_memory else 4)(self._read)
        if in_memory:
            for j in range(len(self._shards)):
                self._load(j)

    def __getstate__(self) -> dict:
        # The shard cache does not pickle (DataLoader workers under spawn); reopen instead.
        return {"root": self.root, "in_memory": self._in_memory}

    def __setstate__(self, state: dict) -> None:
        self.__init__(state["root"], in_memory=state["in_memory"])

    def __len__(self) -> int:
        return int(self.manifest["counts"]["total"])

    def __repr__(self) -> str:
        return f"CempDataset({str(self.root)!r}, count={len(self)}, shape={self.shape})"

    def split_indices(self, split: str) -> np.ndarray:
        """Indices of ``split`` (``train``, ``val``, ``test``) as int64 (n,)."""
        if split not in SPLITS:
            raise DatasetError(f"unknown split {split!r}; valid: {', '.join(SPLITS)}")
        return np.asarray(self.manifest["split"][split], dtype=np.int64)

    def verify(self) -> None:
        """Check every shard's SHA-256 against the manifest."""
        for s in self._shards:
            if sha256_file(self.root / s["file"]) != s["sha256"]:
                raise DatasetError(
                    f"{self.root / s['file']} does not match its checksum in the manifest; "
                    "it was modified or damaged: regenerate that shard"
                )

    def _read(self, shard: int) -> dict:
        # Kept bit-packed: a 16 000-map dataset stays ~260 MB in memory.
        return fmt.read_shard(self.root / self._shards[shard]["file"])

    def __getitem__(self, index: int) -> Sample:
        index = int(index)
        if not 0 <= index < len(self):
            raise IndexError(f"sample index {index} out of range; the dataset has {len(self)}")
        shard = int(np.searchsorted(self._starts, index, side="right") - 1)
        a = self._load(shard)
        k = index - int(self._starts[shard])
        lo, hi = a["path_offsets"][k], a["path_offsets"][k + 1]
        path = a["paths"][lo:hi]
        car = {}
        if "radii" in a:
            car = {
                "start_theta": float(a["starts"][k, 2]),
                "goal_theta": float(a["goals"][k, 2]),
                "path_theta": path[:, 2].copy(),
                "turning_radius": float(a["radii"][k]),
                "reverse": bool(a["reverse"][k]),
                "footprint": self.car["footprint"],
            }
        return Sample(
            index=index,
            seed=int(a["seeds"][k]),
            family=self.families[int(a["families"][k])],
            split=SPLITS[self._split_of[index]],
            occupancy=fmt.unpack_masks(a["maps"][k : k + 1], self.shape)[0],
            region=fmt.unpack_masks(a["regions"][k : k + 1], self.shape)[0],
            start_xy=a["starts"][k, :2].copy(),
            goal_xy=a["goals"][k, :2].copy(),
            cost=float(a["costs"][k]),
            path_xy=path[:, :2].copy(),
            **car,
        )

    def stats(self) -> dict[str, np.ndarray]:
        """Generation timings recorded beside the shards (not part of the checksums).

        Returns
        -------
        dict
            ``family`` (n,) str, ``oracle_time_s`` (n,), ``total_time_s`` (n,); empty arrays
            when the stats files are absent.
        """
        fam, oracle, total = [], [], []
        for path in sorted((self.root / "stats").glob("shard-*.json")):
            s = json.loads(path.read_text())
            fam += s["family"]
            oracle += s["oracle_time_s"]
            total += s["total_time_s"]
        return {
            "family": np.array(fam, dtype=str),
            "oracle_time_s": np.array(oracle, dtype=np.float64),
            "total_time_s": np.array(total, dtype=np.float64),
        }
