// fieldstar::io internal: line splitting and strict number parsing shared by the readers.
#pragma once

#include "fieldstar/io/read_error.hpp"
#include "fieldstar/parse.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

namespace fieldstar::io::detail {

/// The lines of a text one at a time, without their '\n' or "\r\n" (a missing final newline is
/// fine). Nothing is allocated: a file of 200 MB of newlines costs no more than its bytes.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  /// The next line; false at the end of the text.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  /// 1-based number of the line next() returned last (0 before the first).
  long number() const { return number_; }
  /// How many lines next() would still return (counted, not stored).
  std::size_t remaining() const {
    if (pos_ >= text_.size()) return 0;
    const std::string_view rest = text_.substr(pos_);
    return std::size_t(std::count(rest.begin(), rest.end(), '\n')) + (rest.back() == '\n' ? 0 : 1);
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  long number_ = 0;
};

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

/// The whitespace-separated fields of a line: the first N are stored in `out`, all are counted
/// (the return value), so a line of a million fields allocates nothing.
template <std::size_t N>
std::size_t splitFields(std::string_view s, std::array<std::string_view, N>& out) {
  std::size_t count = 0, i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    if (j > i) {
      if (count < N) out[count] = s.substr(i, j - i);
      ++count;
    }
    i = j;
  }
  return count;
}

/// Why a width x height grid cannot be read under `limits` (per side, cells, memory budget), or
/// empty when it can. Checked before the grid is allocated. `noun`: "map" or "image".
inline std::string gridSizeProblem(const ReadLimits& limits, long long width, long long height, const char* noun) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  // A grid side is an int, whatever limits.maxDimension says.
  const long long maxSide = std::min<long long>(limits.maxDimension, INT_MAX);
  if (width > maxSide || height > maxSide)
    return std::string(noun) + " of " + size + " cells: a side exceeds the limit of " + std::to_string(maxSide);
  if (width > 0 && height > limits.maxCells / width)
    return std::string(noun) + " of " + size + " cells exceeds the limit of " + std::to_string(limits.maxCells) + " cells";
  if (limits.memoryLimitMB > 0.0) {
    const double needMB = double(width) * double(height) * limits.memoryBytesPerCell / double(1 << 20);
    if (needMB > limits.memoryLimitMB) {
      char text[160];
      std::snprintf(text, sizeof text, " cells needs %.0f MB, limit %g MB (%g bytes per cell)", std::ceil(needMB),
                    limits.memoryLimitMB, limits.memoryBytesPerCell);
      return std::string(noun) + " of " + size + text;
    }
  }
  return std::string();
}

/// The whole string as a base-10 integer, or nullopt (no sign tricks, no trailing junk).
inline std::optional<long long> parseInteger(std::string_view s) {
  long long v = 0;
  if (s.empty()) return std::nullopt;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

/// The whole string as a finite decimal number, or nullopt.
inline std::optional<double> parseNumber(std::string_view s) {
  if (s.size() > 64) return std::nullopt;
  const std::optional<double> v = parseStrictNumber(s);
  if (!v || !std::isfinite(*v)) return std::nullopt;
  return v;
}

/// A value for an error message: printable, quoted, shortened.
inline std::string quote(std::string_view s) {
  std::string out = "'";
  for (char c : s.substr(0, 40)) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u >= 32 && u < 127) {
      out += c;
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    }
  }
  if (s.size() > 40) out += "...";
  return out + "'";
}

}  // namespace fieldstar::io::detail
