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

// stb_image's reason for its last failure, cleared before each call: some of its checks fail
// without setting one (and the pointer is null until the first).
void clearStbReason() { stbi__g_failure_reason = nullptr; }
std::string stbReason() {
  const char* reason = stbi_failure_reason();
  return reason != nullptr && reason[0] != '\0' ? reason : "corrupt or truncated data";
}

std::uint32_t bigEndian32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3]);
}

// Bytes of the filtered scanlines (one filter byte per row) of a w x h PNG of `bitsPerPixel`,
// Adam7-interlaced or not: what the image data must inflate to.
std::uint64_t pngRawBytes(std::uint64_t w, std::uint64_t h, std::uint64_t bitsPerPixel, bool interlaced) {
  auto rows = [&](std::uint64_t pw, std::uint64_t ph) { return pw == 0 || ph == 0 ? 0 : ph * (1 + (pw * bitsPerPixel + 7) / 8); };
  if (!interlaced) return rows(w, h);
  static const int kAdam7[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                                   {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
  std::uint64_t total = 0;
  for (const auto& pass : kAdam7) {
    const std::uint64_t x0 = std::uint64_t(pass[0]), y0 = std::uint64_t(pass[1]), dx = std::uint64_t(pass[2]),
                        dy = std::uint64_t(pass[3]);
    total += rows(w > x0 ? (w - x0 + dx - 1) / dx : 0, h > y0 ? (h - y0 + dy - 1) / dy : 0);
  }
  return total;
}

// stb_image trusts a PNG's chunk lengths (it reserves what an IDAT chunk claims before reading
// it: 2 GB for a 72-byte file) and inflates the image data into a buffer that grows without
// bound (a small file can inflate to a thousand times its size). So before stb sees the file:
// every chunk must lie within it, and the image data must inflate to no more than the header's
// W x H needs, which is checked by inflating it once into a buffer of exactly that size.
void checkPngStructure(std::string_view bytes, const std::string& source, const ReadLimits& limits) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t n = bytes.size();
  if (n < 8 || std::memcmp(data, kPngSignature, 8) != 0) throw ReadError(source, 0, "not a PNG file (bad signature)");
  std::size_t at = 8;
  std::string idat;
  bool header = false, headerless = false;  // headerless: Apple's CgBI variant, raw deflate
  std::uint64_t raw = 0;
  while (true) {
    if (n - at < 12) {
      throw ReadError(source, 0, "PNG ends inside a chunk header at byte " + std::to_string(at) + " (no IEND chunk)");
    }
    const std::uint32_t length = bigEndian32(data + at);
    const std::string type(reinterpret_cast<const char*>(data + at + 4), 4);
    if (length > std::uint32_t(std::numeric_limits<std::int32_t>::max()) || std::uint64_t(length) + 12 > n - at) {
      throw ReadError(source, 0,
                      "PNG chunk " + detail::quote(type) + " at byte " + std::to_string(at) + " claims " +
                          std::to_string(length) + " bytes, but only " + std::to_string(n - at - 12) + " follow");
    }
    const unsigned char* body = data + at + 8;
    if (type == "IHDR" && length >= 13) {
      const std::uint64_t w = bigEndian32(body), h = bigEndian32(body + 4);
      const unsigned depth = body[8], colour = body[9], interlace = body[12];
      const unsigned channels = colour == 2 ? 3 : colour == 4 ? 2 : colour == 6 ? 4 : 1;
      if (w > std::uint64_t(std::min<long long>(limits.maxDimension, std::numeric_limits<int>::max())) ||
          h > std::uint64_t(std::min<long long>(limits.maxDimension, std::numeric_limits<int>::max()))) {
        throw ReadError(source, 0,
                        "PNG size " + std::to_string(w) + "x" + std::to_string(h) + " exceeds the limit of " +
                            std::to_string(limits.maxDimension));
      }
      if (const std::string problem = detail::gridSizeProblem(limits, int(w), int(h), "image"); !problem.empty())
        throw ReadError(source, 0, problem);
      raw = pngRawBytes(w, h, std::uint64_t(channels) * std::min(depth, 16u), interlace != 0);
      header = true;
    } else if (type == "CgBI") {
      headerless = true;
    } else if (type == "IDAT") {
      idat.append(reinterpret_cast<const char*>(body), length);
    }
    at += 12 + std::size_t(length);
    if (type == "IEND") break;
  }
  if (!header) return;  // stb names the missing or short header
  if (raw > std::uint64_t(std::numeric_limits<int>::max()) || idat.size() > std::size_t(std::numeric_limits<int>::max()))
    throw ReadError(source, 0, "PNG image data of " + std::to_string(raw) + " bytes is too large");
  // One spare byte: image data that fills it inflates to more than the image needs.
  std::vector<char> out(std::size_t(raw) + 1);
  clearStbReason();
  const int got = headerless ? stbi_zlib_decode_noheader_buffer(out.data(), int(out.size()), idat.data(), int(idat.size()))
                             : stbi_zlib_decode_buffer(out.data(), int(out.size()), idat.data(), int(idat.size()));
  const char* reason = got < 0 ? stbi_failure_reason() : nullptr;
  const bool overflowed = reason != nullptr && std::strcmp(reason, "output buffer limit") == 0;
  if (overflowed || got > std::int64_t(raw)) {
    throw ReadError(source, 0,
                    "PNG image data inflates to more than the " + std::to_string(raw) + " bytes its header's size needs");
  }
  // Other inflate errors are stb's to report, with its own message.
}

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
  checkPngStructure(bytes, source, limits);
  // The header first: the limits are checked before stb allocates the pixels.
  clearStbReason();
  if (!stbi_info_from_memory(data, size, &w, &h, &channels)) throw ReadError(source, 0, "bad PNG header: " + stbReason());
  if (const std::string problem = detail::gridSizeProblem(limits, w, h, "image"); !problem.empty())
    throw ReadError(source, 0, problem);
  if (w > limits.maxDimension || h > limits.maxDimension)
    throw ReadError(source, 0,
                    "PNG size " + std::to_string(w) + "x" + std::to_string(h) + " exceeds the limit of " +
                        std::to_string(limits.maxDimension));
  const bool deep = stbi_is_16_bit_from_memory(data, size) != 0;
  clearStbReason();
  GreyImage image;
  image.maxval = deep ? 65535u : 255u;
  int lw = 0, lh = 0, lc = 0;
  if (deep) {
    std::unique_ptr<stbi_us, void (*)(void*)> px(stbi_load_16_from_memory(data, size, &lw, &lh, &lc, 1), stbi_image_free);
    if (!px) throw ReadError(source, 0, "bad PNG data: " + stbReason());
    image.values.assign(px.get(), px.get() + std::size_t(lw) * std::size_t(lh));
  } else {
    std::unique_ptr<stbi_uc, void (*)(void*)> px(stbi_load_from_memory(data, size, &lw, &lh, &lc, 1), stbi_image_free);
    if (!px) throw ReadError(source, 0, "bad PNG data: " + stbReason());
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
