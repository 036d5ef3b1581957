"""The rest of the API: parameters() is the parameter table, World keeps its field, Simulation
steps as simulate() runs, the docstring example and the README example run."""

import doctest
import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest

from conftest import ALGORITHMS, MODULE_DIR, ROOT, run_cli, simulation_without_times


def test_parameters_are_the_cli_flags(fs):
    code, out, _ = run_cli("plan", "--help")
    assert code == 0
    group = out[out.index("Planner parameters"):]
    flags = re.findall(r"^\s+--([a-z0-9-]+)", group, re.M)
    names = [p["name"] for p in fs.parameters()]
    assert names == flags and len(names) > 30
    for p in fs.parameters():
        assert p["python_name"] == p["name"].replace("-", "_")
        assert p["kind"] in ("number", "integer", "bool", "choice")
        if p["kind"] == "choice":
            assert p["default"] in p["choices"] and p["minimum"] is None
        else:
            assert p["minimum"] <= p["default"] <= p["maximum"], p["name"]
        assert isinstance(p["unit"], str) and p["description"]


def test_every_default_given_explicitly_changes_nothing(fs):
    grid = np.zeros((30, 40), bool)
    grid[0:24, 12] = True
    defaults = {p["python_name"]: p["default"] for p in fs.parameters()}
    for algo in ("hybrid", "astar", "apf"):
        plain = json.loads(fs.plan(grid, (2, 2), (37, 27), algo=algo).to_json())
        given = json.loads(fs.plan(grid, (2, 2), (37, 27), algo=algo, **defaults).to_json())
        for r in (plain, given):
            del r["time_ms"], r["field_ms"]
        assert plain == given


def test_algorithms(fs):
    assert fs.algorithms() == ALGORITHMS
    assert re.match(r"\d+\.\d+\.\d+$", fs.__version__)


def test_the_world_keeps_its_field(fs):
    grid = np.zeros((60, 80), bool)
    grid[10:50, 40] = True
    world = fs.World(grid)
    assert not world.has_distance_field
    assert world.plan((5, 30), (75, 30), algo="astar").status == "reached"
    assert not world.has_distance_field  # A* needs none
    first = world.plan((5, 30), (75, 30))
    assert world.has_distance_field
    for start, goal in [((5, 30), (75, 30)), ((70, 5), (3, 55)), ((20, 20), (60, 40))]:
        for algo in ("hybrid", "apf", "astar"):
            a = json.loads(world.plan(start, goal, algo=algo, repulsive_gain=800).to_json())
            b = json.loads(fs.plan(grid, start, goal, algo=algo, repulsive_gain=800).to_json())
            for r in (a, b):
                del r["time_ms"], r["field_ms"]
            assert a == b
    # The field is built once: later queries report the same build time.
    assert world.plan((5, 30), (75, 30)).field_ms == first.field_ms
    # A parameter of the field itself rebuilds it, and the result is again plan()'s.
    a = json.loads(world.plan((5, 30), (75, 30), border_is_obstacle=False).to_json())
    b = json.loads(fs.plan(grid, (5, 30), (75, 30), border_is_obstacle=False).to_json())
    for r in (a, b):
        del r["time_ms"], r["field_ms"]
    assert a == b


def test_stepping_a_simulation_is_running_it(fs):
    whole = fs.simulate("moving_corridor", dt=0.1)
    sim = fs.Simulation("moving_corridor", dt=0.1)
    for _ in range(100000):  # bounded: max_time / dt ticks end it
        if sim.finished:
            break
        sim.step()
    assert simulation_without_times(sim.to_json()) == simulation_without_times(whole.to_json())
    assert sim.trajectory[0, 0] == 0.0 and sim.time == pytest.approx(whole.time)
    assert sim.plans == whole.plans and len(sim.events) == len(whole.events)


def test_moving_the_goal_replans(fs):
    sim = fs.Simulation("moving_crowd")
    for _ in range(5):
        sim.step()
    sim.set_goal((30.0, 8.0))
    sim.run()
    assert any(e["type"] == "replan" and e.get("reason") == "goal_moved" for e in sim.events)
    assert sim.goal == [36, 36]  # the JSON's goal is the query's cell; the driven goal moved
    if sim.status == "reached":
        assert np.hypot(*(np.array(sim.position) - (30.0, 8.0))) < 1.0


def test_the_module_docstring_example(fs):
    failures, tried = doctest.testmod(fs, verbose=False)[:2]
    assert tried >= 2 and failures == 0


def test_the_readme_example_runs(tmp_path):
    with open(os.path.join(ROOT, "README.md")) as f:
        readme = f.read()
    blocks = re.findall(r"```python\n(.*?)```", readme, re.S)
    assert blocks, "README.md has no python example"
    env = dict(os.environ, PYTHONPATH=MODULE_DIR, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, "-c", blocks[0]], capture_output=True, text=True, env=env, timeout=300,
                       cwd=str(tmp_path), stdin=subprocess.DEVNULL)
    assert p.returncode == 0, p.stderr
    assert "reached" in p.stdout


def test_results_print_themselves(fs):
    r = fs.plan(np.zeros((3, 3), bool), (0, 0), (2, 2), algo="astar")
    assert re.match(r"<fieldstar.Result astar reached, length 2\.83, \d+ points>$", repr(r))
    assert "path" in dir(r) and "status" in dir(r) and "to_json" in dir(r)
