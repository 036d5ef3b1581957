"""pytest set-up for the fieldstar module's tests (run by ctest: tests/python/CMakeLists.txt).

FIELDSTAR_PYTHON_DIR is the folder with the built module (<build>/python), FIELDSTAR_CLI the
built `fieldstar` binary, FIELDSTAR_ASSETS the assets/ folder; without them the paths of
scripts/test's build (build/test) are used.
"""

import json
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODULE_DIR = os.path.abspath(os.environ.get("FIELDSTAR_PYTHON_DIR", os.path.join(ROOT, "build", "test", "python")))
CLI = os.environ.get("FIELDSTAR_CLI", os.path.join(ROOT, "build", "test", "native", "cli", "fieldstar"))
ASSETS = os.environ.get("FIELDSTAR_ASSETS", os.path.join(ROOT, "assets"))
sys.path.insert(0, MODULE_DIR)

ALGORITHMS = ["astar", "jps", "theta", "apf", "modified-apf", "modified-astar", "hybrid"]
TIME_FIELDS = ("time_ms", "field_ms")
# A simulation's wall-clock figures: the first plan's and the mean replan's [ms].
SIMULATION_TIME_FIELDS = ("plan_ms", "replan_ms")


def run_cli(*args):
    """Runs the CLI; returns (exit code, stdout, stderr)."""
    p = subprocess.run([CLI, *args], capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=600)
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    code, out, err = run_cli(*args)
    assert code in (0, 1), f"fieldstar {' '.join(args)} exited {code}: {err}"
    assert out.endswith("\n") and out.count("\n") == 1
    return out


def cli_error(*args):
    """The CLI's message for bad input (exit 2), without the 'fieldstar: ' prefix."""
    code, out, err = run_cli(*args)
    assert code == 2, f"fieldstar {' '.join(args)} exited {code}, expected 2"
    assert err.startswith("fieldstar: ") and err.endswith("\n")
    return err[len("fieldstar: "):-1]


def without_times(text, keys=TIME_FIELDS):
    """The JSON text parsed, its time fields dropped (they differ from run to run); each must be there."""
    value = json.loads(text)
    for key in keys:
        assert key in value
        del value[key]
    return value


def simulation_without_times(text):
    """A simulation's JSON text parsed, its wall-clock fields dropped."""
    return without_times(text, SIMULATION_TIME_FIELDS)


def moving_ai_grid(path):
    """A Moving AI map read here, in Python: '.', 'G' and 'S' passable, anything else blocked."""
    import numpy as np

    with open(path) as f:
        lines = f.read().splitlines()
    rows = lines[lines.index("map") + 1:]
    assert len(rows) == int(lines[1].split()[1])
    return np.array([[c not in ".GS" for c in row] for row in rows], dtype=bool)


@pytest.fixture(scope="session")
def fs():
    import fieldstar

    return fieldstar
