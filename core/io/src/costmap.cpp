// fieldstar::io: cost maps from PGM and PNG images (fieldstar/io/costmap.hpp).
#include "fieldstar/io/costmap.hpp"

#include "fieldstar/io/files.hpp"
#include "fieldstar/io/pgm.hpp"
#include "text.hpp"

// stb_image, PNG only, from memory only; compiled here and nowhere else (static linkage).
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#define STBI_NO_LINEAR
#define STBI_NO_HDR
#define STBI_MAX_DIMENSIONS (1 << 16)
#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace fieldstar::io {

namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

CostMap fromImage(const GreyImage& image, const std::string& source) {
  try {
    return CostMap::fromGrey(image.width, image.height, image.values, image.maxval);
  } catch (const std::invalid_argument& e) {
    throw ReadError(source, 0, e.what());
  }
}

}  // namespace

GreyImage parsePngGrey(std::string_view bytes, const std::string& source, const ReadLimits& limits) {
  if (bytes.size() > std::size_t(std::numeric_limits<int>::max()))
    throw ReadError(source, 0, "PNG of " + std::to_string(bytes.size()) + " bytes is too large");
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int size = int(bytes.size());
  int w = 0, h = 0, channels = 0;
  // The header first: the limits are checked before stb allocates the pixels.
  if (!stbi_info_from_memory(data, size, &w, &h, &channels))
    throw ReadError(source, 0, std::string("bad PNG header: ") + stbi_failure_reason());
  if (const std::string problem = detail::gridSizeProblem(limits, w, h, "image"); !problem.empty())
    throw ReadError(source, 0, problem);
  if (w > limits.maxDimension || h > limits.maxDimension)
    throw ReadError(source, 0, "PNG size " + std::to_string(w) + "x" + std::to_string(h) + " exceeds the limit of " +
                                   std::to_string(limits.maxDimension));
  const bool deep = stbi_is_16_bit_from_memory(data, size) != 0;
  GreyImage image;
  image.maxval = deep ? 65535u : 255u;
  int lw = 0, lh = 0, lc = 0;
  if (deep) {
    std::unique_ptr<stbi_us, void (*)(void*)> px(stbi_load_16_from_memory(data, size, &lw, &lh, &lc, 1), stbi_image_free);
    if (!px) throw ReadError(source, 0, std::string("bad PNG data: ") + stbi_failure_reason());
    image.values.assign(px.get(), px.get() + std::size_t(lw) * std::size_t(lh));
  } else {
    std::unique_ptr<stbi_uc, void (*)(void*)> px(stbi_load_from_memory(data, size, &lw, &lh, &lc, 1), stbi_image_free);
    if (!px) throw ReadError(source, 0, std::string("bad PNG data: ") + stbi_failure_reason());
    image.values.assign(px.get(), px.get() + std::size_t(lw) * std::size_t(lh));
  }
  if (lw != w || lh != h) throw ReadError(source, 0, "PNG size changed between header and data");
  image.width = w;
  image.height = h;
  return image;
}

namespace {
CostMap parsePng(std::string_view bytes, const std::string& source, const ReadLimits& limits) {
  return fromImage(parsePngGrey(bytes, source, limits), source);
}
}  // namespace

CostMap parseCostMap(std::string_view bytes, const std::string& source, const ReadLimits& limits) {
  if (bytes.empty()) throw ReadError(source, 0, "empty file");
  if (bytes.size() >= sizeof kPngSignature && std::memcmp(bytes.data(), kPngSignature, sizeof kPngSignature) == 0)
    return parsePng(bytes, source, limits);
  if (bytes[0] != 'P')
    throw ReadError(source, 1, "not a cost map: neither PNG nor PGM (starts with " + detail::quote(bytes.substr(0, 8)) + ")");
  return fromImage(parsePgmGrey(bytes, source, limits), source);
}

CostMap loadCostMap(const std::string& path, const ReadLimits& limits) {
  return parseCostMap(readFile(path, limits.maxFileBytes), path, limits);
}

std::string formatCostPgm(const CostMap& costs) {
  std::string out = "P5\n" + std::to_string(costs.width()) + " " + std::to_string(costs.height()) + "\n255\n";
  out.reserve(out.size() + costs.cellCount());
  for (std::size_t i = 0; i < costs.cellCount(); ++i)
    out += costs.wall(i) ? char(0) : char(std::max(1L, std::lround(255.0 / costs.cost(i))));
  return out;
}

}  // namespace fieldstar::io
