"""Every error path: bad input raises ValueError with the CLI's message for the same input, a run
over the memory budget MemoryError with "needs N MB, limit M MB"."""

import math
import os
import re

import numpy as np
import pytest

from conftest import ASSETS, cli_error, moving_ai_grid

ARENA = os.path.join(ASSETS, "maps", "arena.map")


def raised(kind, call, *args, **kwargs):
    with pytest.raises(kind) as info:
        call(*args, **kwargs)
    return str(info.value)


@pytest.fixture(scope="module")
def arena():
    return moving_ai_grid(ARENA)


@pytest.mark.parametrize("start,goal", [((0, 0), (47, 46)), ((1, 7), (0, 0)), ((60, 7), (47, 46)),
                                        ((1, 7), (-1, 3)), ((1, 7), (3, 49))])
def test_start_and_goal_off_the_free_cells(fs, arena, start, goal):
    cli = cli_error("plan", "--map", ARENA, "--start", "%d,%d" % start, "--goal", "%d,%d" % goal)
    assert re.match(r"(start|goal) \(-?\d+,-?\d+\) is (on an obstacle|outside the 49x49 map)$", cli)
    assert raised(ValueError, fs.plan, arena, start, goal) == cli
    assert raised(ValueError, fs.plan_map, ARENA, start, goal) == cli
    assert raised(ValueError, fs.World(arena).plan, start, goal) == cli


@pytest.mark.parametrize("flag,value", [("repulsive-gain", -4), ("mode", "nope"), ("connectivity", 5),
                                        ("border-is-obstacle", "maybe"), ("max-iterations", 1.5),
                                        ("influence", math.inf), ("step", math.nan), ("heuristic", 3)])
def test_bad_parameter_values(fs, arena, flag, value):
    text = {math.inf: "inf"}.get(value, str(value)) if not isinstance(value, float) or not math.isnan(value) else "nan"
    cli = cli_error("plan", "--map", ARENA, "--start", "1,7", "--goal", "47,46", "--" + flag, text)
    assert cli.startswith("--%s '%s': " % (flag, text))
    kwargs = {flag.replace("-", "_"): value}
    assert raised(ValueError, fs.plan, arena, (1, 7), (47, 46), **kwargs) == cli
    assert raised(ValueError, fs.World(arena).plan, (1, 7), (47, 46), **kwargs) == cli
    assert raised(ValueError, fs.plan_scenario, "arena", **kwargs) == cli


def test_a_configuration_that_breaks_a_rule(fs, arena):
    cli = cli_error("plan", "--scenario", "arena", "--minimum-distance", "5", "--influence", "4")
    assert cli.startswith("invalid configuration: ")
    assert raised(ValueError, fs.plan_scenario, "arena", minimum_distance=5, influence=4) == cli
    assert raised(ValueError, fs.plan, arena, (1, 7), (47, 46), minimum_distance=5, influence=4) == cli


def test_unknown_parameter_algorithm_and_values_of_no_kind(fs, arena):
    assert "unknown parameter 'repulsive_gian'" in raised(ValueError, fs.plan, arena, (1, 7), (47, 46), repulsive_gian=1)
    cli = cli_error("plan", "--scenario", "arena", "--algo", "dijkstra")
    assert raised(ValueError, fs.plan, arena, (1, 7), (47, 46), algo="dijkstra") == cli
    assert raised(ValueError, fs.plan_scenario, "arena", algo="dijkstra") == cli
    assert "expected a number, a bool or a string" in raised(ValueError, fs.plan, arena, (1, 7), (47, 46), step=[1])


@pytest.mark.parametrize("mb", [0, -1, math.nan, math.inf])
def test_bad_memory_budget(fs, arena, mb):
    cli = cli_error("plan", "--scenario", "arena", "--max-memory", str(mb))
    assert raised(ValueError, fs.plan, arena, (1, 7), (47, 46), max_memory=mb) == cli
    assert raised(ValueError, fs.plan_scenario, "arena", max_memory=mb) == cli
    assert raised(ValueError, fs.World, arena, max_memory=mb) == cli


def test_runs_over_the_memory_budget(fs, arena):
    budget = re.compile(r"needs \d+ MB, limit 0\.01 MB")
    cli = cli_error("plan", "--map", ARENA, "--start", "1,7", "--goal", "47,46", "--max-memory", "0.01")
    assert budget.search(cli)
    assert raised(MemoryError, fs.plan_map, ARENA, (1, 7), (47, 46), max_memory=0.01) == cli
    cli = cli_error("plan", "--scenario", "arena", "--max-memory", "0.01")
    assert budget.search(cli)
    assert raised(MemoryError, fs.plan_scenario, "arena", max_memory=0.01) == cli
    # A numpy grid is there already: the planner's own estimate refuses the run.
    assert budget.search(raised(MemoryError, fs.plan, arena, (1, 7), (47, 46), max_memory=0.01))
    world = fs.World(arena, max_memory=0.01)
    assert budget.search(raised(MemoryError, world.plan, (1, 7), (47, 46)))
    world.max_memory = 100
    assert world.plan((1, 7), (47, 46)).status == "reached"


@pytest.mark.parametrize("grid,why", [
    (np.zeros(5, bool), r"expected a 2-D array of shape \(height, width\), got shape \(5,\)"),
    (np.zeros((2, 2, 2), bool), r"expected a 2-D array .*, got shape \(2, 2, 2\)"),
    (np.zeros((4, 4)), r"dtype float64 is not bool or integer"),
    (np.zeros((4, 4), complex), r"dtype complex128 is not bool or integer"),
    (np.zeros((4, 4), object), r"dtype object is not bool or integer"),
    (np.array([["a", "b"]]), r"dtype <U1 is not bool or integer"),
    (np.zeros((0, 5), bool), r"shape \(0, 5\) has no cells"),
    (np.zeros((5, 0), np.uint8), r"shape \(5, 0\) has no cells"),
    (np.zeros((0, 0), np.int32), r"shape \(0, 0\) has no cells"),
    (None, r"expected a 2-D array .*, got shape \(\)"),
])
def test_grids_of_a_wrong_shape_or_dtype(fs, grid, why):
    message = raised(ValueError, fs.plan, grid, (0, 0), (0, 0))
    assert re.match("grid: " + why, message), message
    assert re.match("grid: " + why, raised(ValueError, fs.World, grid))


@pytest.mark.parametrize("costs,why", [
    (np.ones((3, 4)), r"shape \(3, 4\) differs from the grid's \(4, 5\)"),
    (np.ones((4, 5), bool), r"dtype bool is not a real number type"),
    (np.full((4, 5), 0.5), r"cell \(0,0\) \(row 0, column 0\) is 0.5; a cost is 1 to 255.996"),
    (np.full((4, 5), -1.0), r"cell \(0,0\) .* is -1"),
    (np.full((4, 5), math.nan), r"cell \(0,0\) .* is nan"),
    (np.full((4, 5), -math.inf), r"cell \(0,0\) .* is -inf"),
    (np.full((4, 5), 300), r"cell \(0,0\) .* is 300"),
])
def test_costs_of_a_wrong_shape_dtype_or_value(fs, costs, why):
    grid = np.zeros((4, 5), bool)
    message = raised(ValueError, fs.plan, grid, (0, 0), (4, 3), costs=costs)
    assert re.match("costs: " + why, message), message
    assert re.match("costs: " + why, raised(ValueError, fs.World, grid, costs))


def test_a_cost_wall_on_the_start(fs):
    grid = np.zeros((4, 5), bool)
    costs = np.ones((4, 5))
    costs[3, 4] = np.inf
    assert raised(ValueError, fs.plan, grid, (0, 0), (4, 3), costs=costs) == "goal (4,3) is on an obstacle"
    costs[3, 4] = 0
    assert raised(ValueError, fs.World(grid, costs).plan, (4, 3), (0, 0)) == "start (4,3) is on an obstacle"


@pytest.mark.parametrize("cell", [(1,), (1, 2, 3), "ab", (1.5, 2), (True, 1), None, 7, (2**40, 1)])
def test_cells_that_are_not_integer_pairs(fs, cell):
    grid = np.zeros((4, 5), bool)
    message = raised(ValueError, fs.plan, grid, cell, (1, 1))
    assert message.startswith("start: expected (x, y) with integer cell coordinates (x = column, y = row), got ")
    assert raised(ValueError, fs.plan, grid, (1, 1), cell).startswith("goal: expected (x, y)")


def test_a_start_the_robot_disc_does_not_fit(fs):
    grid = np.zeros((20, 20), bool)
    grid[:, 5] = True
    message = raised(ValueError, fs.plan, grid, (4, 10), (15, 10), algo="apf", radius=0.9)
    assert message.startswith("invalid_start: ") and "radius" in message


def test_files_the_readers_refuse(fs, tmp_path):
    for name in ["no_such_scenario", str(tmp_path / "missing.json")]:
        cli = cli_error("plan", "--scenario", name)
        assert raised(ValueError, fs.plan_scenario, name) == cli
    bad = tmp_path / "bad.json"
    bad.write_text('{"map": {"width": 10, "height": 5}, "start": [1, 1],\n "goal": [30, 2]}')
    cli = cli_error("plan", "--scenario", str(bad))
    assert raised(ValueError, fs.plan_scenario, bad) == cli  # os.PathLike works too
    bad_map = tmp_path / "bad.map"
    bad_map.write_text("type octile\nheight 2\nwidth x\nmap\n..\n..\n")
    cli = cli_error("plan", "--map", str(bad_map), "--start", "0,0", "--goal", "1,1")
    assert str(bad_map) in cli and ":3:" in cli
    assert raised(ValueError, fs.plan_map, str(bad_map), (0, 0), (1, 1)) == cli
    cli = cli_error("plan", "--map", str(tmp_path / "none.map"), "--start", "0,0", "--goal", "1,1")
    assert raised(ValueError, fs.plan_map, tmp_path / "none.map", (0, 0), (1, 1)) == cli


def test_a_costs_file_of_another_size(fs, tmp_path):
    path = tmp_path / "small.pgm"
    path.write_bytes(b"P5\n3 2\n255\n" + bytes([255] * 6))
    cli = cli_error("plan", "--scenario", "arena", "--costs", str(path))
    assert cli.startswith("--costs %s: " % path)
    assert raised(ValueError, fs.plan_scenario, "arena", costs=str(path)) == cli
    assert raised(ValueError, fs.plan_scenario, "arena", costs=np.ones((2, 3))) == \
        "costs: shape (2, 3) differs from the grid's (49, 49)"


@pytest.mark.parametrize("flags,kwargs", [
    (["--dt", "0"], {"dt": 0}), (["--dt", "abc"], {"dt": "abc"}), (["--max-time", "-1"], {"max_time": -1}),
    (["--dt", "1e-6", "--max-time", "100"], {"dt": 1e-06, "max_time": 100}),
    (["--radius", "-1"], {"radius": -1}), (["--algo", "dijkstra"], {"algo": "dijkstra"}),
])
def test_simulation_errors(fs, flags, kwargs):
    cli = cli_error("simulate", "--scenario", "moving_door", *flags)
    assert raised(ValueError, fs.Simulation, "moving_door", **kwargs) == cli
    assert raised(ValueError, fs.simulate, "moving_door", **kwargs) == cli


def test_simulation_step_and_goal_errors(fs):
    sim = fs.Simulation("moving_door")
    assert "dt" in raised(ValueError, sim.step, -1.0)
    assert raised(ValueError, sim.step, "soon") == "dt='soon': expected a number of seconds"
    assert sim.step(0.5) == "running" and sim.time == 0.5
    assert raised(ValueError, sim.set_goal, (1, "x")).startswith("goal: expected (x, y)")
    assert "no_such" in raised(ValueError, fs.Simulation, "no_such")
