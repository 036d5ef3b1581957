"""numpy input of every kind: dtypes, byte orders, memory layouts, slices, odd shapes; the same
cells give the same run whatever the array looks like."""

import json
import sys

import numpy as np
import pytest

from conftest import ALGORITHMS


def maze():
    """A 30 x 40 grid with two walls to go round (True = wall)."""
    g = np.zeros((30, 40), dtype=bool)
    g[0:24, 12] = True
    g[6:30, 26] = True
    return g


START, GOAL = (2, 2), (37, 27)


def run_json(fs, grid, algo="hybrid", **kwargs):
    value = json.loads(fs.plan(grid, START, GOAL, algo=algo, **kwargs).to_json())
    del value["time_ms"], value["field_ms"]
    return value


@pytest.fixture(scope="module")
def reference(fs):
    return {algo: run_json(fs, maze(), algo) for algo in ALGORITHMS}


@pytest.mark.parametrize("dtype", [np.bool_, np.uint8, np.int8, np.int16, np.uint16, np.int32, np.uint32,
                                   np.int64, np.uint64, ">i4", "<u2", ">u8"])
def test_every_bool_and_integer_dtype(fs, reference, dtype):
    grid = maze().astype(dtype)
    assert run_json(fs, grid) == reference["hybrid"]
    assert run_json(fs, grid, "astar") == reference["astar"]


def test_any_nonzero_value_is_a_wall(fs, reference):
    grid = maze().astype(np.int32) * np.int32(-7)
    assert run_json(fs, grid) == reference["hybrid"]
    grid = maze().astype(np.uint8) * np.uint8(255)
    assert run_json(fs, grid, "theta") == reference["theta"]


@pytest.mark.parametrize("algo", ALGORITHMS)
def test_fortran_order_and_strided_views(fs, reference, algo):
    g = maze()
    views = [np.asfortranarray(g),
             np.pad(g, ((3, 5), (7, 2)))[3:-5, 7:-2],        # a slice of a larger array
             np.repeat(np.repeat(g, 2, axis=0), 3, axis=1)[::2, ::3],  # steps over rows and columns
             np.ascontiguousarray(g.T).T,                    # a transposed view
             np.ascontiguousarray(g[::-1, ::-1])[::-1, ::-1]]  # negative strides
    for v in views:
        assert not v.flags.c_contiguous or v is views[0]
        assert run_json(fs, v, algo) == reference[algo]


def test_lists_of_lists(fs, reference):
    assert run_json(fs, maze().astype(int).tolist()) == reference["hybrid"]


@pytest.mark.parametrize("algo", ALGORITHMS)
def test_one_row_one_column_and_one_cell(fs, algo):
    # Every planner ends at the goal (modified A* on its own too: only the fusion's stretch stops at its border).
    def end(p, goal):
        return p[-1].tolist() == goal

    r = fs.plan(np.zeros((1, 9), bool), (0, 0), (8, 0), algo=algo)
    assert r.status == "reached" and r.size == [9, 1]
    assert r.path[0].tolist() == [0.0, 0.0] and end(r.path, [8.0, 0.0])
    assert np.all(r.path[:, 1] == 0.0)
    r = fs.plan(np.zeros((7, 1), np.uint8), (0, 6), (0, 0), algo=algo)
    assert r.status == "reached" and end(r.path, [0.0, 0.0]) and np.all(r.path[:, 0] == 0.0)
    r = fs.plan(np.zeros((1, 1), bool), (0, 0), (0, 0), algo=algo)
    assert r.status == "reached" and r.path.shape[1] == 2


def test_an_unreachable_goal(fs):
    grid = np.zeros((10, 10), bool)
    grid[:, 5] = True
    r = fs.plan(grid, (1, 1), (8, 8), algo="astar")
    assert r.status == "no_path" and r.path.shape == (0, 2) and r.clearance is None


def test_costs_of_every_real_dtype_and_layout(fs):
    grid = maze()
    costs = np.ones(grid.shape)
    costs[:, 30:34] = 4.0
    costs[0:3, 5:9] = np.inf
    costs[27:30, 14:18] = 0
    ref = run_json(fs, grid, "astar", costs=costs)
    assert ref["cost"] > ref["length"]
    for c in [costs.astype(np.float32), np.asfortranarray(costs), np.pad(costs, 2)[2:-2, 2:-2],
              costs.astype(">f8"), costs.astype(np.float16), np.where(np.isinf(costs), 0, costs).astype(np.int16)]:
        assert run_json(fs, grid, "astar", costs=c) == ref


def test_the_input_arrays_are_left_as_they_were(fs):
    grid = maze()
    costs = np.ones(grid.shape)
    before = (grid.copy(), costs.copy(), sys.getrefcount(grid), sys.getrefcount(costs))
    world = fs.World(grid, costs)
    fs.plan(grid, START, GOAL, costs=costs)
    world.plan(START, GOAL)
    assert np.array_equal(grid, before[0]) and np.array_equal(costs, before[1])
    assert (sys.getrefcount(grid), sys.getrefcount(costs)) == before[2:]


def test_the_world_grid_has_the_cost_walls(fs):
    grid = maze()
    costs = np.ones(grid.shape)
    costs[1, 1] = 0
    world = fs.World(grid, costs)
    seen = world.grid
    assert seen.dtype == np.uint8 and seen.shape == grid.shape and (world.width, world.height) == (40, 30)
    expected = grid.astype(np.uint8)
    expected[1, 1] = 1
    assert np.array_equal(seen, expected)
