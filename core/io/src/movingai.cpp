// fieldstar::io: Moving AI .map and .map.scen readers. Both stream the text line by line (no
// vector of lines), and the map reader counts its rows before it allocates the grid.
#include "fieldstar/io/movingai.hpp"

#include "text.hpp"

#include <array>
#include <string>

namespace fieldstar::io {

using detail::parseInteger;
using detail::quote;

namespace {
long dimension(std::string_view value, const char* what, const std::string& source, long line, const ReadLimits& limits) {
  const auto v = parseInteger(value);
  if (!v) throw ReadError(source, line, std::string(what) + " " + quote(value) + " is not a number");
  if (*v <= 0) throw ReadError(source, line, std::string(what) + " " + quote(value) + " must be positive");
  if (*v > limits.maxDimension)
    throw ReadError(source, line,
                    std::string(what) + " " + quote(value) + " exceeds the limit of " + std::to_string(limits.maxDimension));
  return long(*v);
}
}  // namespace

OccupancyGrid parseMovingAiMap(std::string_view text, const std::string& source, const ReadLimits& limits) {
  if (text.empty()) throw ReadError(source, 0, "empty file");
  detail::LineReader lines(text);
  std::string_view line;
  // A header line: its first two fields ("height" "17").
  auto header = [&]() -> std::pair<std::string_view, std::string_view> {
    if (!lines.next(line)) throw ReadError(source, lines.number() + 1, "file ends inside the header");
    std::array<std::string_view, 2> fields;
    const std::size_t n = detail::splitFields(line, fields);
    if (n == 0) return {"", ""};
    return {fields[0], n > 1 ? fields[1] : std::string_view()};
  };
  auto [typeKey, typeValue] = header();
  if (typeKey != "type") throw ReadError(source, 1, "expected 'type octile' as the first line, got " + quote(line));
  (void)typeValue;
  long height = -1, width = -1;
  for (int k = 0; k < 2; ++k) {
    auto [key, value] = header();
    const long lineNo = lines.number();
    if (key == "height" && height < 0) height = dimension(value, "height", source, lineNo, limits);
    else if (key == "width" && width < 0) width = dimension(value, "width", source, lineNo, limits);
    else throw ReadError(source, lineNo, "expected a 'height' or 'width' line, got " + quote(line));
  }
  {
    auto [key, value] = header();
    if (key != "map") throw ReadError(source, lines.number(), "expected 'map', got " + quote(line));
  }
  if (const std::string problem = detail::gridSizeProblem(limits, width, height, "map"); !problem.empty())
    throw ReadError(source, 0, problem);
  // Count the rows that are there before allocating anything.
  const std::size_t rowsLeft = lines.remaining();
  if (rowsLeft < std::size_t(height))
    throw ReadError(source, lines.number() + long(rowsLeft) + 1,
                    "expected " + std::to_string(height) + " map rows, found " + std::to_string(rowsLeft));
  OccupancyGrid grid(static_cast<int>(width), static_cast<int>(height));
  for (long y = 0; y < height; ++y) {
    lines.next(line);
    const long lineNo = lines.number();
    if (long(line.size()) != width)
      throw ReadError(
          source, lineNo,
          "row " + std::to_string(y) + " has " + std::to_string(line.size()) + " characters, width is " + std::to_string(width));
    for (long x = 0; x < width; ++x) {
      switch (line[std::size_t(x)]) {
        case '.':
        case 'G':
        case 'S': break;
        case '@':
        case 'O':
        case 'T':
        case 'W': grid.setBlocked(int(x), int(y)); break;
        default:
          throw ReadError(source, lineNo,
                          "unknown terrain " + quote(line.substr(std::size_t(x), 1)) + " at column " + std::to_string(x + 1));
      }
    }
  }
  while (lines.next(line))
    if (!detail::trim(line).empty())
      throw ReadError(source, lines.number(), "more rows than the height " + std::to_string(height) + ": " + quote(line));
  return grid;
}

std::vector<ScenQuery> parseMovingAiScen(std::string_view text, const std::string& source, const ReadLimits& limits) {
  if (text.empty()) throw ReadError(source, 0, "empty file");
  detail::LineReader lines(text);
  std::string_view line;
  lines.next(line);
  {
    std::array<std::string_view, 2> first;
    if (detail::splitFields(line, first) != 2 || first[0] != "version" || !(first[1] == "1" || first[1] == "1.0"))
      throw ReadError(source, 1, "expected 'version 1', got " + quote(line));
  }
  std::vector<ScenQuery> out;
  while (lines.next(line)) {
    const long lineNo = lines.number();
    if (detail::trim(line).empty()) continue;
    std::array<std::string_view, 9> f;
    const std::size_t fieldCount = detail::splitFields(line, f);
    if (fieldCount != 9)
      throw ReadError(source, lineNo, "expected 9 fields, found " + std::to_string(fieldCount) + ": " + quote(line));
    ScenQuery q;
    q.line = lineNo;
    q.map = std::string(f[1]);
    long long ints[7];
    const int intFields[7] = {0, 2, 3, 4, 5, 6, 7};
    static const char* names[7] = {"bucket", "map width", "map height", "start x", "start y", "goal x", "goal y"};
    for (int k = 0; k < 7; ++k) {
      const auto v = parseInteger(f[std::size_t(intFields[k])]);
      if (!v || *v < 0 || *v > (1LL << 31) - 1)
        throw ReadError(source, lineNo,
                        std::string(names[k]) + " " + quote(f[std::size_t(intFields[k])]) + " is not a non-negative integer");
      ints[k] = *v;
    }
    q.bucket = int(ints[0]);
    q.mapWidth = int(ints[1]);
    q.mapHeight = int(ints[2]);
    q.start = Cell{int(ints[3]), int(ints[4])};
    q.goal = Cell{int(ints[5]), int(ints[6])};
    const auto opt = detail::parseNumber(f[8]);
    if (!opt || *opt < 0) throw ReadError(source, lineNo, "optimal length " + quote(f[8]) + " is not a non-negative number");
    q.optimalLength = *opt;
    if (out.size() >= limits.maxScenQueries)
      throw ReadError(source, lineNo, "more than " + std::to_string(limits.maxScenQueries) + " queries");
    out.push_back(std::move(q));
  }
  if (out.empty()) throw ReadError(source, 0, "no queries after 'version 1' (one tab-separated query per line)");
  return out;
}

std::string formatMovingAiMap(const OccupancyGrid& grid) {
  std::string out =
      "type octile\nheight " + std::to_string(grid.height()) + "\nwidth " + std::to_string(grid.width()) + "\nmap\n";
  out.reserve(out.size() + grid.cellCount() + std::size_t(grid.height()));
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) out += grid.blocked(x, y) ? '@' : '.';
    out += '\n';
  }
  return out;
}

}  // namespace fieldstar::io
