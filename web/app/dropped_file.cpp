// fieldstar demo: dropped files as scenes.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#include <stb/stb_image.h>

#include "dropped_file.hpp"

#include "fieldstar/assets.hpp"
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

/// A PNG as a binary PGM (8-bit grey, stb's luma of colour images; alpha ignored), for the PGM reader.
std::string pngAsPgm(std::string_view bytes, const io::ReadLimits& limits) {
  if (bytes.size() > std::size_t(INT_MAX)) throw std::runtime_error("the file is too large");
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  int w = 0, h = 0, channels = 0;
  if (stbi_info_from_memory(data, int(bytes.size()), &w, &h, &channels) == 0)
    throw std::runtime_error(std::string("not a PNG image (") + stbi_failure_reason() + ")");
  // The reader's size limits before the pixels are decoded.
  if (w > limits.maxDimension || h > limits.maxDimension || (long long)w * h > limits.maxCells)
    throw std::runtime_error("the image is " + std::to_string(w) + " x " + std::to_string(h) +
                             " pixels, more than the page takes (" + std::to_string(limits.maxDimension) +
                             " per side, " + std::to_string(limits.maxCells) + " in all)");
  std::unique_ptr<stbi_uc, void (*)(void*)> grey(stbi_load_from_memory(data, int(bytes.size()), &w, &h, &channels, 1),
                                                 stbi_image_free);
  if (!grey) throw std::runtime_error(std::string("the PNG could not be decoded (") + stbi_failure_reason() + ")");
  std::string pgm = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  pgm.append(reinterpret_cast<const char*>(grey.get()), std::size_t(w) * std::size_t(h));
  return pgm;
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
  if (ext == ".png") return sceneFromGrid(io::parsePgm(pngAsPgm(bytes, limits), name, 0.5, limits), name);
  if (ext == ".json") {
    io::Scenario sc = io::parseScenario(bytes, name, assets::resolver(), limits);
    Scene s;
    s.id = "custom";
    s.description = sc.description.empty() ? "scenario from the file " + name : sc.description;
    s.grid = std::move(sc.grid);
    s.start = sc.start;
    s.goal = sc.goal;
    s.config = sc.config;
    return s;
  }
  throw std::runtime_error("not a .map, .pgm, .png or scenario .json file");
}

}  // namespace fieldstar::app
