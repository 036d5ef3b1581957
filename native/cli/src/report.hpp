// fieldstar CLI: a run as JSON (the documented contract: README, docs/embedding.md) or as text.
#pragma once

#include "fieldstar/fieldstar.hpp"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

namespace fieldstar::cli {

using Json = nlohmann::ordered_json;

/// What a `plan` run was about (everything but the result).
struct RunInfo {
  std::string scenario;  ///< built-in name or scenario file; empty for --map
  std::string map;       ///< map file for --map; empty for scenarios
  int width = 0;
  int height = 0;
  Cell start;
  Cell goal;
  Algorithm algorithm = Algorithm::Hybrid;
  PlannerConfig config;
  double fieldMs = 0.0;
};

Json pointJson(const Vec2& p);
Json cellJson(Cell c);
Json eventJson(const Event& e);
Json segmentJson(const Segment& s);

/// The `plan` object: algo, status, length, time_ms, field_ms, expansions, path, segments, events,
/// then the additions (iterations, local_minima, message, scenario/map, size, start, goal, mode,
/// connectivity, heuristic).
Json planJson(const RunInfo& info, const PlanResult& result);
void writePlanText(std::ostream& out, const RunInfo& info, const PlanResult& result);

}  // namespace fieldstar::cli
