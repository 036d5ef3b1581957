// fieldstar demo: dropped files as scenes.
#include "dropped_file.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/io/costmap.hpp"
#include "fieldstar/io/pgm.hpp"
#include "fieldstar/io/scenario.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <memory>
#include <stdexcept>

namespace fieldstar::app {

namespace {

std::string extensionOf(const std::string& name) {
  const std::size_t dot = name.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : name.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

Scene sceneFromGrid(OccupancyGrid grid, const std::string& name) {
  Scene s;
  s.id = "custom";
  s.description = "map from the file " + name;
  s.grid = std::move(grid);
  if (!pickEndpoints(s.grid, s.start, s.goal)) throw std::runtime_error("the map has no two connected free cells");
  return s;
}

}  // namespace

Scene sceneFromFile(const std::string& name, std::string_view bytes) {
  const std::string ext = extensionOf(name);
  const io::ReadLimits limits = pageReadLimits();
  if (ext == ".map" || ext == ".pgm") return sceneFromGrid(io::parseMapFile(bytes, name, limits), name);
  if (ext == ".png") return sceneFromGrid(io::occupancyFromGrey(io::parsePngGrey(bytes, name, limits)), name);
  if (ext == ".json") {
    io::Scenario sc = io::parseScenario(bytes, name, assets::resolver(), limits);
    Scene s;
    s.id = "custom";
    s.description = sc.description.empty() ? "scenario from the file " + name : sc.description;
    s.grid = std::move(sc.grid);
    s.start = sc.start;
    s.goal = sc.goal;
    s.config = sc.config;
    if (!sc.costs.empty()) blockWalls(s.grid, sc.costs);  // as loadScene: the cost map's walls are obstacles
    s.costs = std::move(sc.costs);
    return s;
  }
  throw std::runtime_error("not a .map, .pgm, .png or scenario .json file");
}

}  // namespace fieldstar::app
