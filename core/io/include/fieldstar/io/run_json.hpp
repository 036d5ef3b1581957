// fieldstar::io: a run (PlanResult) as JSON, the one serialiser behind `fieldstar plan --format json`
// and the page's plan() / state(). The field names are the CLI's (docs/embedding.md lists them);
// names of statuses, algorithms, segments and events come from the core (statusName,
// algorithmName, segmentName, eventName).
//
//   {"algo", "status", "length", "raw_length", "clearance", "time_ms", "field_ms", "expansions", "path",
//    "segments", "events", "iterations", "local_minima", "message", "scenario" | "map", "size", "start",
//    "goal", "mode", "connectivity", "heuristic", "radius", "version"}
// clearance is null for an empty path; it appears only when RunInfo::grid is given.
// "version" (kRunJsonVersion) is in the plan and simulate objects, not in resultJson's.
// An event: {"type", "at", "iteration", "value", "algo" (the planner that emitted it), by type
// "direction", "status", "to" (the other end, a point); then readable copies under names of their
// own: "planner" (= "algo"), "from", "handoff_to", the value's key ("all_the_way", "ratio",
// "angle", "gain", "route_index", "reason", "first") and the to's ("minimum", "probe_end"),
// "segment"}. The keys per type come from the event table (eventInfo, fieldstar/events.hpp).
// Version 2 keeps the duplicates ("planner" beside "algo", "ratio" / "angle" / "gain" beside
// "value"); the next version drops them (docs/embedding.md).
#pragma once

#include "fieldstar/config.hpp"
#include "fieldstar/planner.hpp"
#include "fieldstar/simulation.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace fieldstar::io {

/// The run JSON's format version: the "version" field of planJson and simulationJson.
constexpr int kRunJsonVersion = 2;

/// Objects keep their fields in the order written (the CLI prints them in that order).
using Json = nlohmann::ordered_json;

/// What a run was about (everything but the result).
struct RunInfo {
  std::string scenario;  ///< built-in name, scenario file or the page's scene id; empty for a map file
  std::string map;       ///< map file (the CLI's --map); empty otherwise
  int width = 0;
  int height = 0;
  Cell start;
  Cell goal;
  Algorithm algorithm = Algorithm::Hybrid;
  PlannerConfig config;
  double fieldMs = 0.0;  ///< distance-field build time [ms]
  /// The map the run was on (uninflated): with it, planJson writes `clearance`, the smallest
  /// distance from the path to an obstacle cell or the map's edge (pathClearance) [cells].
  const OccupancyGrid* grid = nullptr;
};

/// What to leave out (the page's plan() can skip the path and the events).
struct RunJsonOptions {
  bool path = true;
  bool events = true;
};

/// `v` rounded to `decimals` decimal places (keeps the JSON short; sums use the raw values).
/// Non-finite values come back unchanged.
double roundTo(double v, int decimals);

Json pointJson(const Vec2& p);  ///< [x, y], 4 decimals
Json cellJson(Cell c);          ///< [x, y]
Json eventJson(const Event& e);
Json segmentJson(const Segment& s);  ///< {"algo": segmentName, "first", "last", "planner"}

/// The result alone: algo, status, length, raw_length, time_ms, expansions, path, segments, events,
/// iterations, local_minima, message (a compare row, a run in progress); no version.
Json resultJson(const PlanResult& result, const RunJsonOptions& options = {});
/// The `plan` object: the result with field_ms and what the run was about (the CLI's JSON).
Json planJson(const RunInfo& info, const PlanResult& result, const RunJsonOptions& options = {});

/// The `simulate` object: algo, status (reached | collision | timeout | no_path), time [s],
/// trajectory [[t, x, y], ...] (one per tick from t = 0), replans, plans, min_clearance [cells],
/// min_disc_clearance and min_static_clearance [cells; null with nothing to be near],
/// time_below_margin (the share of ticks ending nearer than safety_margin to a disc), length
/// [cells], plan_ms and plan_expansions (the first plan), replan_ms and replan_expansions (per
/// replan), incremental_replans (replans that repaired the last search), events (the planner's,
/// each with "time"; "replan" with its "reason"), message, robot, dt, max_time, moving (the
/// count), predict, prediction_horizon [s], safety_margin [cells], then what the run was about as
/// in planJson, and version.
Json simulationJson(const RunInfo& info, const Simulation& sim, const RunJsonOptions& options = {});

}  // namespace fieldstar::io
