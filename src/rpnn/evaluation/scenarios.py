"""Which test problems the planning experiments use.

Scenario rule (Table 4, Figs. 1, 6, 7, 8)
    The paper shows five unnamed test maps. We take one test-split problem per CEMP
    family (all seven), in the dataset's family order (``manifest["families"]``), so
    scenario ``k`` is family ``k``. Within a family we take the problem whose *detour
    ratio* ``c* / |goal - start|`` is the family's median: the lower median
    ``sorted(ratios)[(n - 1) // 2]`` for an even count, and among problems with exactly
    that ratio the lowest dataset index. A median problem is neither the easiest nor
    the hardest of its family.
Split rule (Table 4, second part)
    The first ``k`` test-split problems of each family, by dataset index.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rpnn.errors import DatasetError

__all__ = ["Scenario", "detour_ratio", "median_index", "pick_scenarios", "split_problems"]


@dataclass(frozen=True)
class Scenario:
    """One scenario: number (1-based), family and dataset index."""

    number: int
    family: str
    index: int
    detour_ratio: float


def detour_ratio(cost: float, start_xy, goal_xy) -> float:
    """``c* / |goal - start|`` (>= 1; 1 for a straight line).

    Examples
    --------
    >>> detour_ratio(10.0, (0.0, 0.0), (6.0, 8.0))
    1.0
    """
    d = float(np.hypot(*(np.asarray(goal_xy, float) - np.asarray(start_xy, float))))
    return float(cost) / d


def median_index(indices, ratios) -> int:
    """The index whose ratio is the lower median; ties go to the lowest index.

    Parameters
    ----------
    indices : array_like of shape (n,), int
    ratios : array_like of shape (n,), float

    Examples
    --------
    >>> median_index([5, 3, 9, 7], [2.0, 1.0, 3.0, 2.0])  # lower median 2.0: indices 5, 7
    5
    """
    idx = np.asarray(indices, dtype=np.int64)
    r = np.asarray(ratios, dtype=np.float64)
    if idx.size == 0:
        raise ValueError("no problems to choose from")
    m = np.sort(r)[(r.size - 1) // 2]
    return int(idx[r == m].min())


def _by_family(ds, split: str) -> dict[str, list[tuple[int, float]]]:
    """``family -> [(index, detour ratio), ...]`` of ``split``, in index order."""
    by: dict[str, list] = {f: [] for f in ds.families}
    for i in ds.split_indices(split):
        s = ds[int(i)]
        by[s.family].append((s.index, detour_ratio(s.cost, s.start_xy, s.goal_xy)))
    return by


def pick_scenarios(ds, split: str = "test") -> list[Scenario]:
    """One scenario per family by the median-detour rule (module docstring).

    Parameters
    ----------
    ds : rpnn.data.CempDataset
    split : str

    Returns
    -------
    list of Scenario
        In family order, numbered from 1.
    """
    out = []
    for k, (family, rows) in enumerate(_by_family(ds, split).items(), 1):
        if not rows:
            raise DatasetError(f"the {split} split has no {family} problem; use a larger dataset")
        idx, ratios = zip(*rows)
        i = median_index(idx, ratios)
        out.append(Scenario(k, family, i, ratios[idx.index(i)]))
    return out


def split_problems(ds, per_family: int, split: str = "test") -> list[int]:
    """The first ``per_family`` indices of each family in ``split``, family by family."""
    out: list[int] = []
    for rows in _by_family(ds, split).values():
        out += [i for i, _ in rows[:per_family]]
    return out
