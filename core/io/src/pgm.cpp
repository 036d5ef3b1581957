// fieldstar::io: PGM (P2 / P5) occupancy images.
#include "fieldstar/io/pgm.hpp"

#include "text.hpp"

#include <cmath>

namespace fieldstar::io {

namespace {
// Header tokenizer: whitespace and '#' comments, tracking line numbers for messages.
struct Tokens {
  std::string_view data;
  std::size_t pos = 0;
  long line = 1;
  std::string_view next() {
    for (;;) {
      while (pos < data.size() && (data[pos] == ' ' || data[pos] == '\t' || data[pos] == '\r' || data[pos] == '\n')) {
        if (data[pos] == '\n') ++line;
        ++pos;
      }
      if (pos < data.size() && data[pos] == '#') {
        while (pos < data.size() && data[pos] != '\n') ++pos;
        continue;
      }
      break;
    }
    const std::size_t start = pos;
    while (pos < data.size() &&
           !(data[pos] == ' ' || data[pos] == '\t' || data[pos] == '\r' || data[pos] == '\n' || data[pos] == '#'))
      ++pos;
    return data.substr(start, pos - start);
  }
};
}  // namespace

namespace {
// The one PGM parser: begin(width, height, maxval) once the header and the limits are checked
// (and, for P2, the pixel count), then put(index, value) per pixel; allocation is begin's.
template <class Begin, class Put>
void readPgm(std::string_view bytes, const std::string& source, const ReadLimits& limits, Begin begin, Put put) {
  if (bytes.empty()) throw ReadError(source, 0, "empty file");
  Tokens t{bytes};
  const std::string_view magic = t.next();
  if (magic != "P2" && magic != "P5")
    throw ReadError(source, 1, "not a PGM file: magic " + detail::quote(magic) + " is not P2 or P5");
  long long dims[3];
  static const char* names[3] = {"width", "height", "maxval"};
  for (int k = 0; k < 3; ++k) {
    const std::string_view tok = t.next();
    if (tok.empty()) throw ReadError(source, t.line, std::string("file ends before the ") + names[k]);
    const auto v = detail::parseInteger(tok);
    if (!v) throw ReadError(source, t.line, std::string(names[k]) + " " + detail::quote(tok) + " is not a number");
    if (*v <= 0) throw ReadError(source, t.line, std::string(names[k]) + " " + detail::quote(tok) + " must be positive");
    if (k < 2 && *v > limits.maxDimension)
      throw ReadError(
          source, t.line,
          std::string(names[k]) + " " + detail::quote(tok) + " exceeds the limit of " + std::to_string(limits.maxDimension));
    if (k == 2 && *v > 65535) throw ReadError(source, t.line, "maxval " + detail::quote(tok) + " exceeds 65535");
    dims[k] = *v;
  }
  const long long w = dims[0], h = dims[1], maxval = dims[2];
  if (const std::string problem = detail::gridSizeProblem(limits, w, h, "image"); !problem.empty())
    throw ReadError(source, t.line, problem);
  if (magic == "P5") {
    if (t.pos >= bytes.size()) throw ReadError(source, t.line, "file ends before the pixel data");
    const std::size_t dataStart = t.pos + 1;  // exactly one whitespace byte after maxval
    const std::size_t bpp = maxval < 256 ? 1 : 2;
    const std::size_t need = std::size_t(w) * std::size_t(h) * bpp;
    if (bytes.size() < dataStart || bytes.size() - dataStart < need)
      throw ReadError(source, t.line,
                      "truncated pixel data: " + std::to_string(bytes.size() - std::min(bytes.size(), dataStart)) +
                          " bytes, expected " + std::to_string(need));
    begin(int(w), int(h), unsigned(maxval));
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + dataStart);
    for (long long i = 0; i < w * h; ++i) {
      const unsigned v = bpp == 1 ? p[i] : (unsigned(p[2 * i]) << 8) | p[2 * i + 1];
      if (v > unsigned(maxval))
        throw ReadError(source, 0,
                        "pixel " + std::to_string(i) + " (x " + std::to_string(i % w) + ", y " + std::to_string(i / w) +
                            ", byte offset " + std::to_string(dataStart + std::size_t(i) * bpp) + ") value " + std::to_string(v) +
                            " exceeds maxval " + std::to_string(maxval));
      put(std::size_t(i), v);
    }
    return;
  }
  {
    // P2: count the pixel tokens that are there before allocating (a 22-byte header must not cost
    // the image it asks for).
    Tokens count = t;
    long long found = 0;
    while (found < w * h && !count.next().empty()) ++found;
    if (found < w * h)
      throw ReadError(source, count.line,
                      "truncated pixel data: " + std::to_string(found) + " of " + std::to_string(w * h) + " pixels");
  }
  begin(int(w), int(h), unsigned(maxval));
  for (long long i = 0; i < w * h; ++i) {
    const std::string_view tok = t.next();
    if (tok.empty())
      throw ReadError(source, t.line, "truncated pixel data: " + std::to_string(i) + " of " + std::to_string(w * h) + " pixels");
    const auto v = detail::parseInteger(tok);
    if (!v || *v < 0 || *v > maxval)
      throw ReadError(source, t.line, "pixel value " + detail::quote(tok) + " is not in [0, " + std::to_string(maxval) + "]");
    put(std::size_t(i), unsigned(*v));
  }
}
}  // namespace

GreyImage parsePgmGrey(std::string_view bytes, const std::string& source, const ReadLimits& limits) {
  GreyImage image;
  readPgm(
      bytes, source, limits,
      [&](int w, int h, unsigned maxval) {
        image.width = w;
        image.height = h;
        image.maxval = maxval;
        image.values.resize(std::size_t(w) * std::size_t(h));
      },
      [&](std::size_t i, unsigned v) { image.values[i] = std::uint16_t(v); });
  return image;
}

OccupancyGrid parsePgm(std::string_view bytes, const std::string& source, double freeThreshold, const ReadLimits& limits) {
  if (bytes.empty()) throw ReadError(source, 0, "empty file");
  if (!(freeThreshold >= 0.0 && freeThreshold <= 1.0))
    throw ReadError(source, 0, "free threshold " + std::to_string(freeThreshold) + " must be in [0, 1]");
  OccupancyGrid grid;
  double threshold = 0.0;
  std::size_t w = 1;
  readPgm(
      bytes, source, limits,
      [&](int width, int height, unsigned maxval) {
        grid = OccupancyGrid(width, height);
        threshold = freeThreshold * double(maxval);
        w = std::size_t(width);
      },
      [&](std::size_t i, unsigned v) {
        if (double(v) < threshold) grid.setBlocked(int(i % w), int(i / w));
      });
  return grid;
}

std::string formatPgm(const OccupancyGrid& grid) {
  std::string out = "P5\n" + std::to_string(grid.width()) + " " + std::to_string(grid.height()) + "\n255\n";
  out.reserve(out.size() + grid.cellCount());
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) out += grid.blocked(x, y) ? char(0) : char(255);
  return out;
}

OccupancyGrid occupancyFromGrey(const GreyImage& image, double freeThreshold) {
  OccupancyGrid grid(image.width, image.height);
  const double threshold = freeThreshold * double(image.maxval);
  for (std::size_t i = 0; i < image.values.size() && i < grid.cellCount(); ++i)
    if (double(image.values[i]) < threshold)
      grid.setBlocked(int(i % std::size_t(image.width)), int(i / std::size_t(image.width)));
  return grid;
}

}  // namespace fieldstar::io
