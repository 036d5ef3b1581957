"""Ctrl-C stops a long plan: SIGINT sent to a process while its main thread plans (seen by
fieldstar._runs_in_progress(), not by a clock) ends the plan with KeyboardInterrupt, and the
module plans again afterwards. Uncancelled, these plans take about 10 s (Theta*) and 0.7 s (the
hybrid) here; the signal is sent as soon as the plan is in progress and stops it within about
20 ms (Interrupts::kCheckInterval, python/src/interrupts.hpp)."""

import os
import subprocess
import sys
import textwrap

import pytest

from conftest import MODULE_DIR

CHILD = textwrap.dedent("""
    import os, signal, sys, threading
    sys.path.insert(0, {module_dir!r})
    import numpy as np
    import fieldstar

    def interrupt_once_in_progress():
        # Ends when the plan is seen in progress (or, at the latest, when the plan has returned).
        while fieldstar._runs_in_progress() == 0 and not returned.is_set():
            pass
        os.kill(os.getpid(), signal.SIGINT)

    returned = threading.Event()
    n = 1000
    grid = np.zeros((n, n), dtype=bool)
    grid[n - 3:, n - 3] = True
    grid[n - 3, n - 3:] = True  # the goal is walled off: {algo} searches the whole map
    threading.Thread(target=interrupt_once_in_progress, daemon=True).start()
    try:
        {call}
        returned.set()
        print("finished", r.status)
    except KeyboardInterrupt:
        returned.set()
        print("interrupted")
    print("again", fieldstar.plan(np.zeros((4, 4), bool), (0, 0), (3, 3)).status)
""")

CALLS = {
    "theta": "r = fieldstar.plan(grid, (0, 0), (n - 1, n - 1), algo='theta')",
    "world": "r = fieldstar.World(grid).plan((0, 0), (n - 1, n - 1), algo='theta')",
    "hybrid": "r = fieldstar.plan(grid, (0, 0), (n - 1, n - 1), algo='hybrid')",  # its escape searches
}


@pytest.mark.parametrize("case", sorted(CALLS))
def test_sigint_stops_a_long_plan(case):
    algo = "hybrid" if case == "hybrid" else "theta"
    code = CHILD.format(module_dir=MODULE_DIR, call=CALLS[case], algo=algo)
    # The timeout only guards against a hang; it asserts nothing about speed.
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300,
                       stdin=subprocess.DEVNULL)
    assert p.returncode == 0, p.stderr
    assert p.stdout.splitlines() == ["interrupted", "again reached"]


def test_sigint_with_a_handler_that_does_not_raise_lets_the_plan_finish():
    code = CHILD.format(module_dir=MODULE_DIR, algo="astar",
                        call="signal.signal(signal.SIGINT, lambda *a: print('handled')); "
                             "r = fieldstar.plan(grid, (0, 0), (n - 1, n - 1), algo='astar')")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300,
                       stdin=subprocess.DEVNULL)
    assert p.returncode == 0, p.stderr
    assert p.stdout.splitlines() == ["handled", "finished no_path", "again reached"]
