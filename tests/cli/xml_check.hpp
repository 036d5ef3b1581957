// tests/cli: XML well-formedness check for the SVG output.
#pragma once

#include <string>

namespace fieldstar::test {

/// Empty when `text` is a well-formed XML document; otherwise what is wrong and where.
std::string xmlWellFormednessError(const std::string& text);

}  // namespace fieldstar::test
