"""fieldstar: path planning on grids, an artificial potential field fused with A*.

Type stubs of the extension module (python/src; tests/python/test_stubs.py checks that the
functions, classes and arguments here are the module's). Cells are (x, y) = (column, row);
a grid is a 2-D array of shape (height, width) whose nonzero cells are walls.
"""

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

Cell = Tuple[int, int]
Point = Tuple[float, float]
PathLike = Union[str, "os.PathLike[str]"]
Parameter = Union[float, int, bool, str]

class Result:
    """The result of a plan: the fields of the run's JSON as attributes, path as an (N, 2) array."""

    algo: str
    status: str
    length: float
    raw_length: float
    cost: float
    clearance: Optional[float]
    time_ms: float
    field_ms: float
    expansions: int
    segments: List[Dict[str, Any]]
    events: List[Dict[str, Any]]
    iterations: int
    local_minima: int
    message: str
    size: List[int]
    start: List[int]
    goal: List[int]
    mode: str
    connectivity: int
    heuristic: str
    radius: float
    version: int
    @property
    def path(self) -> npt.NDArray[np.float64]:
        """The path: float64 array of shape (N, 2), points (x, y) [cells], start first."""
    @property
    def scenario(self) -> Optional[str]:
        """The scenario the run planned (name or file), or None."""
    @property
    def map(self) -> Optional[str]:
        """The map file the run planned on, or None."""
    def __getattr__(self, name: str) -> Any:
        """A field of the run's JSON (AttributeError when it has none)."""
    def __dir__(self) -> List[str]:
        """The attributes: the JSON's fields and the methods."""
    def to_json(self) -> str:
        """What `fieldstar plan --format json` prints for the same run, without the final newline."""
    def to_dict(self) -> Dict[str, Any]:
        """The run's JSON as a dict."""

def plan(
    grid: npt.ArrayLike,
    start: Sequence[int],
    goal: Sequence[int],
    algo: str = "hybrid",
    costs: Optional[npt.ArrayLike] = None,
    *,
    max_memory: float = 2048.0,
    **parameters: Parameter,
) -> Result:
    """Plans one query on a numpy grid (nonzero = wall); parameters by their CLI flag names with '_'."""

def plan_scenario(
    name_or_file: PathLike,
    algo: str = "hybrid",
    costs: Union[None, PathLike, npt.ArrayLike] = None,
    *,
    start: Optional[Sequence[int]] = None,
    goal: Optional[Sequence[int]] = None,
    max_memory: float = 2048.0,
    **parameters: Parameter,
) -> Result:
    """Plans a built-in scenario or a scenario .json file, as `fieldstar plan --scenario`."""

def plan_map(
    path_to_map: PathLike,
    start: Sequence[int],
    goal: Sequence[int],
    algo: str = "hybrid",
    costs: Union[None, PathLike, npt.ArrayLike] = None,
    *,
    max_memory: float = 2048.0,
    **parameters: Parameter,
) -> Result:
    """Plans on a Moving AI .map or a PGM image, as `fieldstar plan --map`."""

class World:
    """A grid with its distance field and cost layers, kept for many queries (one at a time)."""

    def __init__(
        self, grid: npt.ArrayLike, costs: Optional[npt.ArrayLike] = None, *, max_memory: float = 2048.0
    ) -> None:
        """Makes a World of a numpy grid (nonzero = wall) and optional terrain costs."""
    def plan(self, start: Sequence[int], goal: Sequence[int], algo: str = "hybrid", **parameters: Parameter) -> Result:
        """Plans one query on this world; as fieldstar.plan()."""
    @property
    def width(self) -> int:
        """The grid's width [cells]."""
    @property
    def height(self) -> int:
        """The grid's height [cells]."""
    @property
    def grid(self) -> npt.NDArray[np.uint8]:
        """The grid the planners search (cost walls included), 1 = wall (a copy)."""
    @property
    def has_distance_field(self) -> bool:
        """Whether the distance field has been built."""
    @property
    def max_memory(self) -> float:
        """The memory budget of each query [MB]."""
    @max_memory.setter
    def max_memory(self, value: float) -> None: ...

class Simulation:
    """A robot driving among moving obstacles, as `fieldstar simulate` runs it."""

    robot: Dict[str, float]
    dt: float
    max_time: float
    moving: int
    size: List[int]
    start: List[int]
    goal: List[int]
    mode: str
    connectivity: int
    heuristic: str
    version: int
    scenario: str
    algo: str
    min_disc_clearance: Optional[float]
    min_static_clearance: Optional[float]
    time_below_margin: float
    plan_ms: float
    plan_expansions: int
    replan_ms: float
    replan_expansions: float
    incremental_replans: int
    predict: str
    prediction_horizon: float
    safety_margin: float
    def __init__(
        self,
        scenario: PathLike,
        algo: str = "hybrid",
        costs: Union[None, PathLike, npt.ArrayLike] = None,
        *,
        dt: Optional[float] = None,
        max_time: Optional[float] = None,
        max_memory: float = 2048.0,
        **parameters: Parameter,
    ) -> None:
        """Reads a scenario for a simulation (nothing runs yet)."""
    def run(self) -> str:
        """Runs ticks of dt until the run ends; returns the status."""
    def step(self, dt: Optional[float] = None) -> str:
        """Runs one tick; returns the status."""
    def set_goal(self, goal: Sequence[float]) -> None:
        """Moves the goal to the point (x, y) [cells]."""
    def to_json(self) -> str:
        """What `fieldstar simulate --format json` prints for the same run, without the final newline."""
    def to_dict(self) -> Dict[str, Any]:
        """The run's JSON as a dict."""
    def __getattr__(self, name: str) -> Any:
        """A field of the run's JSON (AttributeError when it has none)."""
    @property
    def status(self) -> str:
        """"running", "reached", "collision", "timeout" or "no_path"."""
    @property
    def finished(self) -> bool:
        """Whether the run has ended."""
    @property
    def time(self) -> float:
        """Simulated time [s]."""
    @property
    def position(self) -> Point:
        """The robot's centre (x, y) [cells]."""
    @property
    def trajectory(self) -> npt.NDArray[np.float64]:
        """float64 array (N, 3): t [s], x, y [cells], one row per tick."""
    @property
    def plan(self) -> npt.NDArray[np.float64]:
        """The plan being driven: float64 array (N, 2)."""
    @property
    def events(self) -> List[Dict[str, Any]]:
        """The events so far, each with its time [s]."""
    @property
    def replans(self) -> int:
        """Plans after the first one."""
    @property
    def plans(self) -> int:
        """Plans in all."""
    @property
    def min_clearance(self) -> float:
        """Smallest distance from the robot's disc to a wall or a disc [cells]."""
    @property
    def length(self) -> float:
        """Distance driven [cells]."""
    @property
    def message(self) -> str:
        """Why the run ended."""

def simulate(
    scenario: PathLike,
    algo: str = "hybrid",
    costs: Union[None, PathLike, npt.ArrayLike] = None,
    *,
    dt: Optional[float] = None,
    max_time: Optional[float] = None,
    max_memory: float = 2048.0,
    **parameters: Parameter,
) -> Simulation:
    """Reads a scenario and runs its simulation to the end; returns the Simulation."""

def parameters() -> List[Dict[str, Any]]:
    """The planner parameters: name, python_name, kind, minimum, maximum, default, default_text, choices, unit,
    description."""

def scenarios() -> List[str]:
    """The names of the built-in scenarios."""

def algorithms() -> List[str]:
    """The planners' names, as plan()'s algo takes them."""

def _runs_in_progress() -> int:
    """How many plans or simulations run without the GIL right now."""

def _cancelled_runs() -> int:
    """How many runs a signal handler's exception (Ctrl-C) has stopped in this process."""
