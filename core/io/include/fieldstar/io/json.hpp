// fieldstar::io: JSON that comes from users (scenario files, the CLI, the page's JSON API). Parsing
// refuses nesting deeper than a stated limit before nlohmann-json sees the text (its dump(), copy
// and comparison recurse once per level: '[' x 100000 overflowed the stack), and error messages
// quote values with a bounded, iterative shortener instead of dump().
#pragma once

#include "fieldstar/io/read_error.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace fieldstar::io {

/// Deepest nesting of arrays and objects accepted from users (a scenario file needs 5).
constexpr int kMaxJsonDepth = 64;

/// Parses `text`. Throws ReadError naming `source` and the line: nesting deeper than `maxDepth`
/// ("JSON nested deeper than 64 levels"), and every nlohmann-json error ("invalid JSON: ...").
nlohmann::json parseJson(std::string_view text, const std::string& source, int maxDepth = kMaxJsonDepth);

/// The nesting depth of arrays and objects in `text` (brackets inside strings do not count),
/// scanning no further than the first bracket deeper than `stopAt`; `line` is that bracket's line
/// (1-based), else 0. Invalid JSON gets a depth too: nlohmann-json then finds the error.
struct JsonDepth {
  int depth = 0;
  long line = 0;
};
JsonDepth jsonNestingDepth(std::string_view text, int stopAt);

/// `value` as compact JSON of at most `maxChars` characters (a longer one is cut and ends in
/// "..."). Iterative, and it stops once it has enough text, whatever the size or depth of `value`.
std::string shortJson(const nlohmann::json& value, std::size_t maxChars = 60);

}  // namespace fieldstar::io
