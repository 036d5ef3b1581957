"""No reference or memory leak over 10,000 plans: the inputs' reference counts stay as they were,
no Python object is left behind, and the process's resident memory stops growing (a leaked
result, a few KB each, would add tens of MB)."""

import gc
import sys
import tracemalloc

import numpy as np
import pytest

PLANS = 10000


def resident_kb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096 // 1024


def grid_and_costs():
    g = np.zeros((24, 32), dtype=bool)
    g[0:18, 10] = True
    g[6:24, 21] = True
    return g, np.ones(g.shape)


def one_round(fs, world, grid, costs, start, goal, k):
    """A plan of each kind, its attributes read, and an error path."""
    algo = ("astar", "hybrid", "jps", "theta")[k % 4]
    r = fs.plan(grid, start, goal, algo=algo, costs=costs if k % 2 else None)
    assert r.status == "reached"
    _ = (r.path, r.events, r.segments, r.to_json(), r.length)
    w = world.plan(start, goal, algo=algo, repulsive_gain=1000.0)
    _ = w.path.sum()
    try:
        fs.plan(grid, (10, 0), goal)
    except ValueError:
        pass


@pytest.mark.skipif(not hasattr(sys, "getrefcount"), reason="needs sys.getrefcount")
def test_ten_thousand_plans_leak_nothing(fs):
    grid, costs = grid_and_costs()
    start, goal = (1, 1), (30, 22)
    world = fs.World(grid, costs)
    for k in range(200):  # warm-up: caches, allocator pools, the module's first imports
        one_round(fs, world, grid, costs, start, goal, k)
    gc.collect()
    refs = [sys.getrefcount(x) for x in (grid, costs, start, goal, world)]
    objects = len(gc.get_objects())
    tracemalloc.start()
    python_before = tracemalloc.get_traced_memory()[0]
    rss_before = resident_kb()
    for k in range(PLANS // 2):  # two plans a round
        one_round(fs, world, grid, costs, start, goal, k)
    gc.collect()
    python_growth = tracemalloc.get_traced_memory()[0] - python_before
    tracemalloc.stop()
    rss_growth = resident_kb() - rss_before
    print("\nleak check over %d plans: Python heap %+d bytes, resident %+d KB, gc objects %+d"
          % (PLANS, python_growth, rss_growth, len(gc.get_objects()) - objects))
    assert [sys.getrefcount(x) for x in (grid, costs, start, goal, world)] == refs
    assert len(gc.get_objects()) - objects < 100
    assert python_growth < 64 * 1024
    assert rss_growth < 4 * 1024
