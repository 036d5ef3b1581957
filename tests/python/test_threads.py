"""Planning releases the GIL, shown by event order rather than by a clock: a Python thread runs
while a C++ plan is in progress (fieldstar._runs_in_progress() is nonzero only then), and two
plans on two threads are in progress at once. Results are the same as on one thread."""

import json
import threading

import numpy as np
import pytest

from conftest import simulation_without_times


def open_box(n):
    """An n x n open map whose far corner is walled off: A* expands every reachable cell."""
    g = np.zeros((n, n), dtype=bool)
    g[n - 3:, n - 3] = True
    g[n - 3, n - 3:] = True
    return g, (0, 0), (n - 1, n - 1)


def without_times(r):
    value = json.loads(r.to_json())
    del value["time_ms"], value["field_ms"]
    return value


def test_python_code_runs_while_a_plan_is_in_progress(fs):
    grid, start, goal = open_box(800)
    done = threading.Event()
    seen = []  # values of _runs_in_progress() the other thread read while it ran Python code

    def watch():
        while not done.is_set():  # ends when the plan has returned
            seen.append(fs._runs_in_progress())

    watcher = threading.Thread(target=watch)
    watcher.start()
    assert fs._runs_in_progress() == 0
    r = fs.plan(grid, start, goal, algo="astar")
    done.set()
    watcher.join()
    assert r.status == "no_path" and r.expansions > 600000
    # The watcher read 1 at least once: it held the GIL while the plan was inside C++.
    assert 1 in seen, "no Python code ran during the plan: the GIL was not released"


@pytest.mark.parametrize("algo", ["astar", "hybrid"])
def test_two_threads_plan_at_once_and_get_the_serial_results(fs, algo):
    grids = [open_box(700), open_box(640)]
    serial = [without_times(fs.plan(g, s, t, algo=algo)) for g, s, t in grids]
    barrier = threading.Barrier(2)
    results = [None, None]
    done = threading.Event()
    most = [0]

    def work(i):
        g, s, t = grids[i]
        barrier.wait()
        results[i] = without_times(fs.plan(g, s, t, algo=algo))

    def watch():
        while not done.is_set():
            most[0] = max(most[0], fs._runs_in_progress())

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    watcher = threading.Thread(target=watch)
    watcher.start()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    done.set()
    watcher.join()
    assert results == serial
    if algo == "astar":  # long enough (about 0.1 s each) to be seen at once
        assert most[0] == 2, "the two plans never ran at the same time"


def test_threads_sharing_one_world_take_turns(fs):
    grid, start, goal = open_box(120)
    world = fs.World(grid)
    queries = [((0, 0), (100, 100)), ((5, 90), (90, 5)), ((0, 119), (116, 0)), ((60, 60), (3, 3))]
    serial = [without_times(world.plan(s, g, algo=a)) for s, g in queries for a in ("astar", "hybrid")]
    results = {}

    def work(k):
        s, g = queries[k]
        results[k] = [without_times(world.plan(s, g, algo=a)) for a in ("astar", "hybrid")]

    threads = [threading.Thread(target=work, args=(k,)) for k in range(len(queries))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [r for k in range(len(queries)) for r in results[k]] == serial
    assert world.has_distance_field


def test_threads_simulate_at_once(fs):
    names = ["moving_door", "moving_corridor", "moving_crowd"]
    serial = [simulation_without_times(fs.simulate(n).to_json()) for n in names]
    results = {}

    def work(k):
        results[k] = simulation_without_times(fs.simulate(names[k]).to_json())

    threads = [threading.Thread(target=work, args=(k,)) for k in range(len(names))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [results[k] for k in range(len(names))] == serial
