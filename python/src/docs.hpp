// fieldstar Python module: the docstrings (python/fieldstar.pyi repeats them for type checkers;
// tests/python/test_stubs.py checks that both name the same functions and arguments).
#pragma once

namespace fieldstar::python::docs {

inline constexpr const char* kModule = R"(fieldstar: path planning on grids, an artificial potential field fused with A*.

The planners are the C++ library's (the same code as the `fieldstar` command line and the web
demo): astar, jps, theta, apf, modified-apf, modified-astar and hybrid (the fusion manager).
Cells are (x, y) = (column, row); a grid is a 2-D numpy array of shape (height, width) whose
nonzero cells are walls. Planning releases the GIL, so threads plan in parallel, and Ctrl-C
stops a long plan (KeyboardInterrupt). Bad input raises ValueError with the command line's
message; a run over the memory budget (max_memory, MB) raises MemoryError.

    >>> import numpy as np, fieldstar
    >>> grid = np.zeros((40, 60), dtype=bool); grid[5:35, 30] = True
    >>> r = fieldstar.plan(grid, (5, 20), (55, 20))
    >>> r.status, r.path.shape[1]
    ('reached', 2)
)";

inline constexpr const char* kPlan = R"(Plans one query on a numpy grid.

grid: 2-D array of shape (height, width), bool or integer; nonzero is a wall. Any layout
    (C or Fortran order, slices with strides) is read as it is.
start, goal: (x, y) cells, x the column and y the row.
algo: "astar", "jps", "theta", "apf", "modified-apf", "modified-astar" or "hybrid".
costs: optional terrain costs, an array of the grid's shape: 1 to 255.99 per cell (open
    ground 1), 0 or inf a wall. The grid searches minimise the cost.
max_memory: the memory budget of the run [MB] (the command line's --max-memory).
**parameters: planner parameters by their command-line flag names with '_' for '-'
    (repulsive_gain=1500, mode="paper", radius=1, heuristic="octile"); fieldstar.parameters()
    lists them with their kinds, ranges, defaults and units.

Returns a Result. Raises ValueError for bad input (a start on a wall, an unknown or
out-of-range parameter, a grid of the wrong shape or dtype), MemoryError when the run would
need more than max_memory, KeyboardInterrupt when Ctrl-C stops it.
)";

inline constexpr const char* kPlanScenario =
    R"(Plans a scenario: a built-in name (fieldstar.scenarios()) or a scenario .json file.

As `fieldstar plan --scenario NAME_OR_FILE`: the scenario's map, start, goal, costs and
parameters, with the given parameters on top. costs: a cost map file (PGM or PNG, as
--costs) or an array of the map's shape; it replaces the scenario's costs. start, goal:
(x, y) cells that replace the scenario's. Returns a Result; errors as plan().
)";

inline constexpr const char* kPlanMap = R"(Plans on a map file: a Moving AI .map or a PGM image.

As `fieldstar plan --map PATH_TO_MAP --start X,Y --goal X,Y`. costs: a cost map file (PGM or
PNG) or an array of the map's shape. Returns a Result; errors as plan(), and ValueError naming
the file, the line and the value for a file the reader refuses.
)";

inline constexpr const char* kResult = R"(The result of a plan.

Its attributes are the fields of the run's JSON (to_json()): algo, status ("reached",
"local_minimum", "no_path", "iteration_limit", "cancelled", ...), length, raw_length, cost,
clearance (None for an empty path), time_ms, field_ms, expansions, iterations, local_minima,
message, events (a list of dicts), segments (a list of dicts: algo, first, last, planner),
size, start, goal, mode, connectivity, heuristic, radius, and scenario or map when the run had
one (else None). path is a float64 array of shape (N, 2), the points (x, y) at full precision
(the JSON rounds them to 4 decimals). Lengths are in cells, times in ms.
)";

inline constexpr const char* kResultPath = "The path: float64 array of shape (N, 2), points (x, y) [cells], start first.";
inline constexpr const char* kResultScenario = "The scenario the run planned (name or file), or None.";
inline constexpr const char* kResultMap = "The map file the run planned on, or None.";
inline constexpr const char* kResultGetattr = "A field of the run's JSON (AttributeError when it has none).";
inline constexpr const char* kResultDir = "The attributes: the JSON's fields and the methods.";
inline constexpr const char* kResultToJson =
    "The run as JSON text: what `fieldstar plan --format json` prints for the same run (io::planJson), without "
    "the final newline.";
inline constexpr const char* kResultToDict = "The run's JSON as a dict (path as a list of [x, y], rounded as in the JSON).";

inline constexpr const char* kWorld = R"(A grid with its distance field and cost layers, kept for many queries.

The distance field is built by the first query that needs it and reused by the next ones.
A World plans one query at a time (its caches are shared); threads that plan at once on
different Worlds, or with fieldstar.plan(), run in parallel.
)";
inline constexpr const char* kWorldInit = R"(Makes a World of a numpy grid.

grid: 2-D array (height, width), bool or integer, nonzero = wall. costs: optional terrain
costs of the same shape (1 to 255.99, 0 or inf = wall). max_memory: the budget of each
query [MB].
)";
inline constexpr const char* kWorldPlan = R"(Plans one query on this world.

start, goal: (x, y) cells. algo and **parameters as fieldstar.plan(). Returns a Result.
)";
inline constexpr const char* kWorldWidth = "The grid's width [cells].";
inline constexpr const char* kWorldHeight = "The grid's height [cells].";
inline constexpr const char* kWorldGrid =
    "The grid the planners search (the cost map's walls included): a uint8 array (height, width), 1 = wall (a copy).";
inline constexpr const char* kWorldHasField = "Whether the distance field has been built (by a query that needs it).";
inline constexpr const char* kWorldMaxMemory = "The memory budget of each query [MB]; settable.";

inline constexpr const char* kSimulation = R"(A robot driving among moving obstacles, as `fieldstar simulate` runs it.

The scenario (built-in name or .json file) gives the map, the robot ("robot") and the moving
discs ("moving"); the planner replans when a disc blocks the path ahead. Attributes: status
("running", "reached", "collision", "timeout", "no_path"), finished, time [s], position,
trajectory, plan, events, replans, plans, min_clearance, length, message, and the other
fields of the JSON (robot, dt, max_time, moving, scenario, size, start, goal, mode, ...).
)";
inline constexpr const char* kSimulationInit = R"(Reads a scenario for a simulation (nothing runs yet).

scenario: a built-in name or a scenario .json file. algo and **parameters as
fieldstar.plan() (radius is the robot's). costs: a cost map file (PGM or PNG) or an array of
the map's shape, replacing the scenario's. dt: tick length [s] (default 0.05). max_time: the
run ends with "timeout" then [s] (default 60). max_memory: the planners' budget [MB]. Errors
as fieldstar.plan().
)";
inline constexpr const char* kSimulationRun =
    "Runs ticks of dt until the run ends (as `fieldstar simulate`); returns the status. Ctrl-C stops it between "
    "two ticks (KeyboardInterrupt; run() again goes on).";
inline constexpr const char* kSimulationStep = "Runs one tick of dt seconds (default: the simulation's dt); returns the status.";
inline constexpr const char* kSimulationSetGoal = "Moves the goal to the point (x, y) [cells]; the next tick replans.";
inline constexpr const char* kSimulationToJson =
    "The run as JSON text: what `fieldstar simulate --format json` prints for the same run, without the final newline.";
inline constexpr const char* kSimulationToDict = "The run's JSON as a dict.";
inline constexpr const char* kSimulationGetattr = "A field of the run's JSON (AttributeError when it has none).";
inline constexpr const char* kSimulationStatus = "\"running\", \"reached\", \"collision\", \"timeout\" or \"no_path\".";
inline constexpr const char* kSimulationFinished = "Whether the run has ended.";
inline constexpr const char* kSimulationTime = "Simulated time [s].";
inline constexpr const char* kSimulationPosition = "The robot's centre (x, y) [cells].";
inline constexpr const char* kSimulationTrajectory =
    "float64 array of shape (N, 3): t [s], x, y [cells], one row per tick from t = 0.";
inline constexpr const char* kSimulationPlan = "The plan being driven: float64 array (N, 2) of points [cells].";
inline constexpr const char* kSimulationEvents =
    "The events so far (the planner's, replans and the end), dicts as in the JSON, each with its time [s].";
inline constexpr const char* kSimulationReplans = "Plans after the first one.";
inline constexpr const char* kSimulationPlans = "Plans in all.";
inline constexpr const char* kSimulationMinClearance =
    "Smallest distance from the robot's disc to a wall or a disc over the run [cells] (negative: overlap).";
inline constexpr const char* kSimulationLength = "Distance driven [cells].";
inline constexpr const char* kSimulationMessage = "Why the run ended, for people.";
inline constexpr const char* kSimulate =
    "Reads a scenario and runs its simulation to the end (Simulation(...).run()); returns the Simulation.";

inline constexpr const char* kParameters = R"(The planner parameters (the library's parameter table), one dict each.

Keys: name (the command-line flag), python_name ('_' for '-', the keyword of plan()), kind
("number", "integer", "bool", "choice"), minimum and maximum (the valid range, inclusive; None
for a choice), default (a float, int, bool or the choice's name), default_text (as the command
line writes it), choices (the names, for a choice), unit, description.
)";
inline constexpr const char* kScenarios = "The names of the built-in scenarios (`fieldstar scenarios`).";
inline constexpr const char* kAlgorithms = "The planners' names, as plan()'s algo takes them.";
inline constexpr const char* kRunsInProgress =
    "How many plans or simulations run without the GIL right now (for tests of the GIL's release).";
inline constexpr const char* kCancelledRuns =
    "How many runs a signal handler's exception (Ctrl-C) has stopped in this process (for tests of Ctrl-C).";

}  // namespace fieldstar::python::docs
