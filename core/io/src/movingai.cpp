// fieldstar::io: Moving AI .map and .map.scen readers.
#include "fieldstar/io/movingai.hpp"

#include "text.hpp"

#include <string>

namespace fieldstar::io {

using detail::parseInteger;
using detail::quote;

namespace {
long dimension(std::string_view value, const char* what, const std::string& source, long line,
               const ReadLimits& limits) {
  const auto v = parseInteger(value);
  if (!v) throw ReadError(source, line, std::string(what) + " " + quote(value) + " is not a number");
  if (*v <= 0) throw ReadError(source, line, std::string(what) + " " + quote(value) + " must be positive");
  if (*v > limits.maxDimension)
    throw ReadError(source, line, std::string(what) + " " + quote(value) + " exceeds the limit of " +
                                      std::to_string(limits.maxDimension));
  return long(*v);
}
}  // namespace

OccupancyGrid parseMovingAiMap(std::string_view text, const std::string& source, const ReadLimits& limits) {
  if (text.empty()) throw ReadError(source, 0, "empty file");
  const auto lines = detail::splitLines(text);
  std::size_t li = 0;
  auto header = [&](long lineNo) -> std::pair<std::string_view, std::string_view> {
    if (li >= lines.size()) throw ReadError(source, lineNo, "file ends inside the header");
    const auto fields = detail::splitFields(lines[li]);
    ++li;
    if (fields.empty()) return {"", ""};
    return {fields[0], fields.size() > 1 ? fields[1] : std::string_view()};
  };
  auto [typeKey, typeValue] = header(1);
  if (typeKey != "type")
    throw ReadError(source, 1, "expected 'type octile' as the first line, got " + quote(lines[0]));
  (void)typeValue;
  long height = -1, width = -1;
  for (int k = 0; k < 2; ++k) {
    const long lineNo = long(li) + 1;
    auto [key, value] = header(lineNo);
    if (key == "height" && height < 0) height = dimension(value, "height", source, lineNo, limits);
    else if (key == "width" && width < 0) width = dimension(value, "width", source, lineNo, limits);
    else
      throw ReadError(source, lineNo, "expected a 'height' or 'width' line, got " + quote(lines[li - 1]));
  }
  {
    const long lineNo = long(li) + 1;
    auto [key, value] = header(lineNo);
    if (key != "map") throw ReadError(source, lineNo, "expected 'map', got " + quote(lines[li - 1]));
  }
  if ((long long)width * (long long)height > limits.maxCells)
    throw ReadError(source, 0, "map of " + std::to_string(width) + "x" + std::to_string(height) + " cells exceeds the limit of " +
                                   std::to_string(limits.maxCells) + " cells");
  if (lines.size() - li < std::size_t(height)) {
    // Count the rows that are there before allocating anything.
    throw ReadError(source, long(lines.size()) + 1,
                    "expected " + std::to_string(height) + " map rows, found " + std::to_string(lines.size() - li));
  }
  OccupancyGrid grid(static_cast<int>(width), static_cast<int>(height));
  for (long y = 0; y < height; ++y, ++li) {
    const std::string_view row = lines[li];
    const long lineNo = long(li) + 1;
    if (long(row.size()) != width)
      throw ReadError(source, lineNo, "row " + std::to_string(y) + " has " + std::to_string(row.size()) +
                                          " characters, width is " + std::to_string(width));
    for (long x = 0; x < width; ++x) {
      switch (row[std::size_t(x)]) {
        case '.': case 'G': case 'S': break;
        case '@': case 'O': case 'T': case 'W': grid.setBlocked(int(x), int(y)); break;
        default:
          throw ReadError(source, lineNo, "unknown terrain " + quote(row.substr(std::size_t(x), 1)) + " at column " +
                                              std::to_string(x + 1));
      }
    }
  }
  for (; li < lines.size(); ++li)
    if (!detail::trim(lines[li]).empty())
      throw ReadError(source, long(li) + 1, "more rows than the height " + std::to_string(height) + ": " + quote(lines[li]));
  return grid;
}

std::vector<ScenQuery> parseMovingAiScen(std::string_view text, const std::string& source, const ReadLimits& limits) {
  if (text.empty()) throw ReadError(source, 0, "empty file");
  const auto lines = detail::splitLines(text);
  const auto first = detail::splitFields(lines[0]);
  if (first.size() != 2 || first[0] != "version" || !(first[1] == "1" || first[1] == "1.0"))
    throw ReadError(source, 1, "expected 'version 1', got " + quote(lines[0]));
  std::vector<ScenQuery> out;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const long lineNo = long(i) + 1;
    if (detail::trim(lines[i]).empty()) continue;
    const auto f = detail::splitFields(lines[i]);
    if (f.size() != 9)
      throw ReadError(source, lineNo, "expected 9 fields, found " + std::to_string(f.size()) + ": " + quote(lines[i]));
    ScenQuery q;
    q.line = lineNo;
    q.map = std::string(f[1]);
    long long ints[7];
    const int intFields[7] = {0, 2, 3, 4, 5, 6, 7};
    static const char* names[7] = {"bucket", "map width", "map height", "start x", "start y", "goal x", "goal y"};
    for (int k = 0; k < 7; ++k) {
      const auto v = parseInteger(f[std::size_t(intFields[k])]);
      if (!v || *v < 0 || *v > (1LL << 31) - 1)
        throw ReadError(source, lineNo, std::string(names[k]) + " " + quote(f[std::size_t(intFields[k])]) +
                                            " is not a non-negative integer");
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
  return out;
}

std::string formatMovingAiMap(const OccupancyGrid& grid) {
  std::string out = "type octile\nheight " + std::to_string(grid.height()) + "\nwidth " + std::to_string(grid.width()) + "\nmap\n";
  out.reserve(out.size() + grid.cellCount() + std::size_t(grid.height()));
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) out += grid.blocked(x, y) ? '@' : '.';
    out += '\n';
  }
  return out;
}

}  // namespace fieldstar::io
