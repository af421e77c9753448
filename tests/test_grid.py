import numpy as np
import pytest

from rpnn.errors import InvalidMapError, InvalidProblemError, UnreachableGoalError
from rpnn.maps import GridMap, PlanningProblem


def test_gridmap_is_immutable_copy():
    occ = np.zeros((3, 5), dtype=bool)
    m = GridMap(occ)
    occ[0, 0] = True
    assert not m.occupancy[0, 0]
    with pytest.raises(ValueError):
        m.occupancy[0, 0] = True
    assert m.shape == (3, 5) and m.height == 3 and m.width == 5


def test_gridmap_accepts_0_1_ints_and_rejects_other_values():
    assert GridMap(np.array([[0, 1], [1, 0]])).occupancy.dtype == bool
    with pytest.raises(InvalidMapError, match="only 0"):
        GridMap(np.array([[0, 2], [1, 0]]))
    with pytest.raises(InvalidMapError, match="2-D"):
        GridMap(np.zeros((2, 2, 3)))
    with pytest.raises(InvalidMapError, match="2x2"):
        GridMap(np.zeros((1, 5)))


def test_problem_validation_messages():
    occ = np.zeros((4, 6), dtype=bool)
    occ[1, 2] = True
    m = GridMap(occ)
    PlanningProblem(m, (0.5, 0.5), (5.5, 3.5))
    with pytest.raises(InvalidProblemError, match="outside the map"):
        PlanningProblem(m, (6.5, 0.5), (0.5, 0.5))
    with pytest.raises(InvalidProblemError, match="outside the map"):
        PlanningProblem(m, (0.0, 0.5), (1.5, 0.5))
    with pytest.raises(InvalidProblemError, match="obstacle"):
        PlanningProblem(m, (2.5, 1.5), (0.5, 0.5))
    with pytest.raises(InvalidProblemError, match="obstacle"):  # on its boundary
        PlanningProblem(m, (2.0, 1.5), (0.5, 0.5))
    with pytest.raises(InvalidProblemError, match="same point"):
        PlanningProblem(m, (0.5, 0.5), (0.5, 0.5))
    with pytest.raises(InvalidProblemError, match="finite"):
        PlanningProblem(m, (np.nan, 0.5), (0.5, 0.5))


def test_pinch_point_separates_components():
    occ = np.array([[False, True], [True, False]])
    p = PlanningProblem(GridMap(occ), (0.5, 0.5), (1.5, 1.5))
    assert not p.is_reachable()
    with pytest.raises(UnreachableGoalError, match="cannot be reached"):
        p.check_reachable()


def test_point_on_free_grid_line_belongs_to_its_component():
    occ = np.zeros((3, 3), dtype=bool)
    occ[:, 1] = True
    m = GridMap(occ)
    assert m.component_of((1.0, 1.5)) == 0  # on the wall
    assert m.component_of((0.5, 1.0)) == m.component_of((0.5, 2.5)) != 0
    assert m.component_of((0.5, 1.0)) != m.component_of((2.5, 1.0))


def test_free_cells_are_argwhere_of_free_space_computed_once():
    occ = np.random.default_rng(3).random((9, 13)) < 0.4
    m = GridMap(occ)
    cells = m.free_cells()
    np.testing.assert_array_equal(cells, np.argwhere(~occ))
    assert m.free_cells() is cells and not cells.flags.writeable
