"""The module's runs equal the CLI's: to_json() is what `fieldstar plan --format json` prints, time
fields aside, on every built-in scenario and on bundled Moving AI maps, for every planner."""

import json
import os

import numpy as np
import pytest

from conftest import ALGORITHMS, ASSETS, cli_json, moving_ai_grid, run_cli, simulation_without_times, without_times


def scenario_names():
    code, out, _ = run_cli("scenarios")
    assert code == 0
    return [line.split()[0] for line in out.splitlines() if line.strip()]


SCENARIOS = scenario_names()
# (map, start, goal): a query of arena.map.scen, a long one of 64room_000.map.scen, a maze.
MAP_QUERIES = [
    ("arena.map", (1, 7), (47, 46)),
    ("64room_000.map", (496, 505), (48, 17)),
    ("maze-128-128-10.map", (1, 1), (126, 126)),
]


def test_the_cli_lists_the_scenarios_the_module_lists(fs):
    assert SCENARIOS == fs.scenarios()
    assert len(SCENARIOS) >= 10


@pytest.mark.parametrize("algo", ALGORITHMS)
@pytest.mark.parametrize("name", SCENARIOS)
def test_plan_scenario_equals_the_cli(fs, name, algo):
    cli = cli_json("plan", "--scenario", name, "--algo", algo)
    r = fs.plan_scenario(name, algo=algo)
    assert without_times(r.to_json() + "\n") == without_times(cli)
    # The text itself too, once the two time values are taken out: same fields, order, digits.
    strip = lambda t: json.dumps(without_times(t))
    assert strip(r.to_json()) == strip(cli)


@pytest.mark.parametrize("algo", ALGORITHMS)
@pytest.mark.parametrize("map_name,start,goal", MAP_QUERIES)
def test_plan_map_and_plan_on_its_grid_equal_the_cli(fs, map_name, start, goal, algo):
    path = os.path.join(ASSETS, "maps", map_name)
    cli = without_times(cli_json("plan", "--map", path, "--start", "%d,%d" % start, "--goal", "%d,%d" % goal,
                                 "--algo", algo))
    r = fs.plan_map(path, start, goal, algo=algo)
    assert without_times(r.to_json()) == cli
    # The same map as a numpy array: the same run, without the "map" field.
    grid = moving_ai_grid(path)
    a = without_times(fs.plan(grid, start, goal, algo=algo).to_json())
    del cli["map"]
    assert a == cli


@pytest.mark.parametrize("algo", ["hybrid", "astar"])
def test_parameters_equal_the_cli(fs, algo):
    flags = ["--repulsive-gain", "1500", "--mode", "paper", "--radius", "1", "--heuristic", "euclidean"]
    cli = cli_json("plan", "--scenario", "utrap", "--algo", algo, *flags)
    r = fs.plan_scenario("utrap", algo=algo, repulsive_gain=1500, mode="paper", radius=1, heuristic="euclidean")
    assert without_times(r.to_json()) == without_times(cli)
    assert r.mode == "paper" and r.radius == 1.0 and r.heuristic == "euclidean"


def write_pgm(path, grey):
    """A binary PGM (P5, maxval 255) of a uint8 array (height, width)."""
    height, width = grey.shape
    with open(path, "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (width, height))
        f.write(np.ascontiguousarray(grey, dtype=np.uint8).tobytes())


@pytest.mark.parametrize("algo", ["hybrid", "astar", "theta"])
def test_costs_as_a_file_or_an_array_equal_the_cli(fs, algo, tmp_path):
    width, height = fs.plan_scenario("utrap", algo="astar").size
    grey = np.full((height, width), 255, dtype=np.uint8)  # cost 255 / grey: 1
    grey[:, 60:90] = 85                                     # cost 3, exactly (255 * 256 / 85 = 768)
    grey[10:20, 100:110] = 0                                # walls
    path = str(tmp_path / "terrain.pgm")
    write_pgm(path, grey)
    cli = without_times(cli_json("plan", "--scenario", "utrap", "--algo", algo, "--costs", path))
    assert without_times(fs.plan_scenario("utrap", algo=algo, costs=path).to_json()) == cli
    costs = np.where(grey == 0, np.inf, 255.0 / np.maximum(grey, 1))
    assert without_times(fs.plan_scenario("utrap", algo=algo, costs=costs).to_json()) == cli
    assert cli["cost"] > cli["length"]  # the costs count


def test_attributes_are_the_json_fields(fs):
    r = fs.plan_scenario("case2")
    j = json.loads(r.to_json())
    for key, value in j.items():
        if key == "path":
            assert np.allclose(r.path, np.array(value), atol=5e-5)
        else:
            assert getattr(r, key) == value, key
    assert r.map is None and r.scenario == "case2"
    assert r.path.dtype == np.float64 and r.path.shape == (len(j["path"]), 2)
    assert isinstance(r.events, list) and all(isinstance(e, dict) for e in r.events)
    assert r.to_dict() == j
    with pytest.raises(AttributeError):
        r.no_such_field


@pytest.mark.parametrize("algo", ["hybrid", "astar"])
@pytest.mark.parametrize("name", [n for n in SCENARIOS if n.startswith("moving_")])
def test_simulate_equals_the_cli(fs, name, algo):
    cli = json.loads(cli_json("simulate", "--scenario", name, "--algo", algo))
    sim = fs.simulate(name, algo=algo)
    assert simulation_without_times(sim.to_json()) == simulation_without_times(json.dumps(cli))
    assert sim.status == cli["status"] and sim.replans == cli["replans"] and sim.finished
    assert sim.trajectory.shape == (len(cli["trajectory"]), 3)
    assert np.allclose(sim.trajectory, np.array(cli["trajectory"]), atol=5e-4)


def test_simulation_flags_equal_the_cli(fs):
    cli = json.loads(cli_json("simulate", "--scenario", "moving_door", "--dt", "0.1", "--max-time", "5", "--radius", "0.8"))
    sim = fs.Simulation("moving_door", dt=0.1, max_time=5, radius=0.8)
    assert sim.status == "running" and sim.time == 0.0
    assert sim.run() == cli["status"]
    assert simulation_without_times(sim.to_json()) == simulation_without_times(json.dumps(cli))
    assert sim.robot == cli["robot"] and sim.dt == 0.1 and sim.max_time == 5.0
