// fieldstar::assets: the built-in scenarios and bundled maps, embedded at build time from
// assets/ (one source for tests, CLI, benchmarks and demo).
#pragma once

#include "fieldstar/io/scenario.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fieldstar::assets {

struct Asset {
  std::string_view path;  ///< relative to assets/, e.g. "maps/arena.map", "scenarios/case1.json"
  std::string_view content;
};

/// Every embedded file, sorted by path.
const std::vector<Asset>& all();
std::optional<std::string_view> find(std::string_view path);

/// Names of the built-in scenarios (the stems of scenarios/*.json), sorted.
std::vector<std::string> scenarioNames();
/// Loads a built-in scenario by name; ReadError when unknown or malformed.
io::Scenario loadScenario(const std::string& name, const io::ReadLimits& limits = {});
/// A resolver for scenario map paths ("../maps/arena.map" from scenarios/).
io::Resolver resolver();
/// Bundled Moving AI maps (the stems of maps/*.map), sorted.
std::vector<std::string> mapNames();

namespace detail {
const std::vector<Asset>& table();
}

}  // namespace fieldstar::assets
