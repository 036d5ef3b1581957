// fieldstar: the parsers for typed-in values (flags, URL parameters, text fields of files), one
// of each, shared by the readers (fieldstar::io), the CLI, fieldstar::run and the page.
#pragma once

#include "fieldstar/types.hpp"

#include <optional>
#include <string_view>

namespace fieldstar {

/// The whole text as a decimal number in strtod's syntax ("2", "-0.5", "1e3", "inf"), or nullopt
/// when the text is empty, starts with white space or has anything after the number. Overflow
/// gives +-inf and underflow a denormal or 0: callers that need a finite value check it.
std::optional<double> parseStrictNumber(std::string_view text);

/// "X,Y" with X and Y whole numbers (an optional sign, then digits only) of at most `maxMagnitude`
/// each, or nullopt (no comma, a second comma, spaces, a fraction, a number out of range).
std::optional<Cell> parseCellPair(std::string_view text, double maxMagnitude = 1e9);

}  // namespace fieldstar
