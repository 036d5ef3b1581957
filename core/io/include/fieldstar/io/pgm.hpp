// fieldstar::io: PGM occupancy images (Netpbm P2 ASCII and P5 binary, maxval up to 65535), as
// written by ROS map_server: dark pixels are obstacles.
#pragma once

#include "fieldstar/grid.hpp"
#include "fieldstar/io/read_error.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fieldstar::io {

/// A grey image as read: row-major values 0..maxval.
struct GreyImage {
  int width = 0;
  int height = 0;
  unsigned maxval = 255;
  std::vector<std::uint16_t> values;
};

/// The pixels of a P2 / P5 file; the same checks and errors as parsePgm (limits before allocating).
GreyImage parsePgmGrey(std::string_view bytes, const std::string& source, const ReadLimits& limits = {});

/// A pixel is blocked when value / maxval < `freeThreshold` (0.5 by default: dark = occupied).
OccupancyGrid parsePgm(std::string_view bytes, const std::string& source, double freeThreshold = 0.5,
                       const ReadLimits& limits = {});

/// The occupancy of a grey image by parsePgm's rule (blocked when value / maxval < freeThreshold),
/// for images read another way (a PNG through parsePngGrey).
OccupancyGrid occupancyFromGrey(const GreyImage& image, double freeThreshold = 0.5);

/// Binary P5, free = 255, blocked = 0.
std::string formatPgm(const OccupancyGrid& grid);

}  // namespace fieldstar::io
