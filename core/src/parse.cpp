// fieldstar: the parsers for typed-in values (fieldstar/parse.hpp).
#include "fieldstar/parse.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace fieldstar {

std::optional<double> parseStrictNumber(std::string_view text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  const std::string copy(text);  // strtod needs the terminating NUL
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size()) return std::nullopt;
  return v;
}

namespace {

/// An optional sign, then digits only, of magnitude at most `maxMagnitude`.
std::optional<int> parseCoordinate(std::string_view part, double maxMagnitude) {
  const std::size_t first = (!part.empty() && (part[0] == '-' || part[0] == '+')) ? 1 : 0;
  if (first >= part.size()) return std::nullopt;
  for (std::size_t k = first; k < part.size(); ++k)
    if (part[k] < '0' || part[k] > '9') return std::nullopt;
  const std::string copy(part);
  errno = 0;
  const long long n = std::strtoll(copy.c_str(), nullptr, 10);
  if (errno == ERANGE || std::abs(double(n)) > maxMagnitude) return std::nullopt;
  return int(n);
}

}  // namespace

std::optional<Cell> parseCellPair(std::string_view text, double maxMagnitude) {
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos) return std::nullopt;
  const std::optional<int> x = parseCoordinate(text.substr(0, comma), maxMagnitude);
  const std::optional<int> y = parseCoordinate(text.substr(comma + 1), maxMagnitude);
  if (!x || !y) return std::nullopt;
  return Cell{*x, *y};
}

}  // namespace fieldstar
