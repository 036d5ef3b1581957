// fieldstar::io: the only code that touches the file system.
#pragma once

#include "fieldstar/io/scenario.hpp"

#include <string>

namespace fieldstar::io {

/// Whole file as bytes. ReadError when it cannot be opened, is not a regular file ("is a
/// directory", "is not a regular file"; the open never blocks, so a FIFO is refused, not waited
/// for) or exceeds `maxBytes`.
std::string readFile(const std::string& path, std::size_t maxBytes = std::size_t(1) << 31);
/// A .map or .pgm file (at most limits.maxFileBytes).
OccupancyGrid loadMap(const std::string& path, const ReadLimits& limits = {});
/// A scenario file; its map paths resolve relative to the file's folder.
Scenario loadScenarioFile(const std::string& path, const ReadLimits& limits = {});

}  // namespace fieldstar::io
