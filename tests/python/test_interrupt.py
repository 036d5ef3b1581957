"""Ctrl-C stops a long plan: SIGINT sent to a process while its main thread plans (seen by
fieldstar._runs_in_progress(), not by a clock) runs Python's handler during the plan, the plan
stops (fieldstar._cancelled_runs() counts it) and KeyboardInterrupt comes out; the module plans
again afterwards. Uncancelled, these runs take about 10 s (Theta*), 0.7 s (the hybrid) and
7 s (the simulation) here; the signal is sent as soon as the plan is in progress and is seen within about 20 ms
(Interrupts::kCheckInterval, python/src/interrupts.hpp)."""

import os
import subprocess
import sys
import textwrap

import pytest

from conftest import ASSETS, MODULE_DIR

CHILD = textwrap.dedent("""
    import json, os, signal, sys, tempfile, threading
    sys.path.insert(0, {module_dir!r})
    import numpy as np
    import fieldstar

    def interrupt_once_in_progress():
        # Ends when the plan is seen in progress (or, at the latest, when the plan has returned).
        while fieldstar._runs_in_progress() == 0 and not returned.is_set():
            pass
        os.kill(os.getpid(), signal.SIGINT)

    def handler(signum, frame):
        # Runs during the plan (from its cancel callback) when the plan takes the GIL back for it.
        print("handler, runs in progress:", fieldstar._runs_in_progress())
        {handler_action}

    returned = threading.Event()
    n = 1000
    grid = np.zeros((n, n), dtype=bool)
    grid[n - 3:, n - 3] = True
    grid[n - 3, n - 3:] = True  # the goal is walled off: the search covers the whole map
    signal.signal(signal.SIGINT, handler)
    threading.Thread(target=interrupt_once_in_progress, daemon=True).start()
    try:
        {call}
        returned.set()
        print("finished", r.status)
    except KeyboardInterrupt:
        returned.set()
        print("interrupted")
    print("cancelled runs:", fieldstar._cancelled_runs())
    print("again", fieldstar.plan(np.zeros((4, 4), bool), (0, 0), (3, 3)).status)
""")

CALLS = {
    "theta": "r = fieldstar.plan(grid, (0, 0), (n - 1, n - 1), algo='theta')",
    "world": "r = fieldstar.World(grid).plan((0, 0), (n - 1, n - 1), algo='theta')",
    "hybrid": "r = fieldstar.plan(grid, (0, 0), (n - 1, n - 1), algo='hybrid')",  # its escape searches
    # A robot so slow that it never arrives: 1.9 million ticks of 0.1 ms to max_time.
    "simulation": "s = json.load(open({scenario!r})); s['robot']['speed'] = 0.1; "
                  "f = tempfile.NamedTemporaryFile('w', suffix='.json', delete=False); json.dump(s, f); f.close(); "
                  "r = fieldstar.Simulation(f.name, dt=1e-4, max_time=190); os.unlink(f.name); r.run()",
}


def child(call, handler_action):
    call = call.format(scenario=os.path.join(ASSETS, "scenarios", "moving_crowd.json"))
    code = CHILD.format(module_dir=MODULE_DIR, call=call, handler_action=handler_action)
    # The timeout only guards against a hang; it asserts nothing about speed.
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300,
                       stdin=subprocess.DEVNULL)
    assert p.returncode == 0, p.stderr
    return p.stdout.splitlines()


@pytest.mark.parametrize("case", sorted(CALLS))
def test_sigint_stops_a_long_run(case):
    out = child(CALLS[case], "raise KeyboardInterrupt")
    assert out == ["handler, runs in progress: 1", "interrupted", "cancelled runs: 1", "again reached"]


def test_sigint_with_a_handler_that_does_not_raise_lets_the_plan_finish():
    out = child("r = fieldstar.plan(grid, (0, 0), (n - 1, n - 1), algo='astar')", "pass")
    assert out == ["handler, runs in progress: 1", "finished no_path", "cancelled runs: 0", "again reached"]
