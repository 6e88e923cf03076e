"""terraclean._core.grid_astar: the planner's A* on numpy occupancy grids,
checked against a breadth-first search written here."""

from __future__ import annotations

import math
from collections import deque

import numpy as np
import pytest

from terraclean import _core


def chebyshev_distance(blocked: np.ndarray, start, goal) -> float:
    """Fewest 8-connected steps from start to goal, or inf."""
    rows, cols = blocked.shape
    if blocked[start] or blocked[goal]:
        return math.inf
    seen = {start: 0}
    queue = deque([start])
    while queue:
        cell = queue.popleft()
        if cell == goal:
            return float(seen[cell])
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                nxt = (cell[0] + dr, cell[1] + dc)
                if 0 <= nxt[0] < rows and 0 <= nxt[1] < cols and not blocked[nxt] and nxt not in seen:
                    seen[nxt] = seen[cell] + 1
                    queue.append(nxt)
    return math.inf


def test_path_around_a_wall():
    blocked = np.zeros((5, 5), dtype=bool)
    blocked[1:4, 2] = True
    path, cost, expansions = _core.grid_astar(blocked, (2, 0), (2, 4))
    assert path.dtype == np.int32 and path.shape[1] == 2
    assert path[0].tolist() == [2, 0] and path[-1].tolist() == [2, 4]
    assert not blocked[path[:, 0], path[:, 1]].any()
    assert np.abs(np.diff(path, axis=0)).max() == 1
    assert cost == pytest.approx(4 * math.sqrt(2))
    assert expansions > 0


@pytest.mark.parametrize("seed", range(20))
def test_cost_is_optimal_on_random_grids(seed):
    rng = np.random.default_rng(seed)
    blocked = rng.random((30, 40)) < 0.3
    blocked[0, 0] = blocked[-1, -1] = False
    expected = chebyshev_distance(blocked, (0, 0), (29, 39))
    path, cost, _ = _core.grid_astar(blocked.astype(np.uint8), (0, 0), (29, 39), diagonal_cost=1.0)
    if math.isinf(expected):
        assert path is None and cost == 0.0
    else:
        assert cost == expected == len(path) - 1


def test_same_grid_same_path():
    rng = np.random.default_rng(3)
    blocked = rng.random((64, 64)) < 0.25
    blocked[0, 0] = blocked[63, 63] = False
    first = _core.grid_astar(blocked, (0, 0), (63, 63))
    _core.grid_astar(~blocked, (1, 1), (2, 2))  # another search in between
    second = _core.grid_astar(blocked, (0, 0), (63, 63))
    assert (first[0] is None) == (second[0] is None)
    if first[0] is not None:
        assert np.array_equal(first[0], second[0])
    assert first[1:] == second[1:]


def test_bad_arguments_are_named():
    blocked = np.zeros((5, 5), dtype=bool)
    with pytest.raises(ValueError, match="start is outside the grid"):
        _core.grid_astar(blocked, (9, 0), (2, 4))
    with pytest.raises(ValueError, match="2-D array"):
        _core.grid_astar(np.zeros(3), (0, 0), (0, 1))
    blocked[0, 0] = True
    assert _core.grid_astar(blocked, (0, 0), (4, 4)) == (None, 0.0, 0)
