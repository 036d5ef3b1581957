// fieldstar::io: terrain cost maps from grey images (fieldstar/costs.hpp): PGM (P2 / P5) and PNG
// (through stb_image, Debian libstb-dev; 8- or 16-bit, grey or colour, which is turned grey).
// Grey 0 is a wall; grey g >= 1 costs maxval / g (white 1, mid-grey about 2).
#pragma once

#include "fieldstar/costs.hpp"
#include "fieldstar/io/pgm.hpp"
#include "fieldstar/io/read_error.hpp"

#include <string>
#include <string_view>

namespace fieldstar::io {

/// The grey pixels of a PNG (8- or 16-bit; colour turned grey by stb's luma, alpha ignored); the
/// limits checked from the header before stb allocates; errors name the source and the problem.
GreyImage parsePngGrey(std::string_view bytes, const std::string& source, const ReadLimits& limits = {});

/// PNG when the bytes start with the PNG signature, else PGM. Limits (ReadLimits) are checked
/// from the header before any pixel is allocated; every error names the source, the line or byte
/// offset and the value (ReadError).
CostMap parseCostMap(std::string_view bytes, const std::string& source, const ReadLimits& limits = {});

/// Reads a cost map file (the size limit of loadMap applies).
CostMap loadCostMap(const std::string& path, const ReadLimits& limits = {});

/// Binary P5 of a cost map (maxval 255, grey = round(255 / cost), walls 0): parseCostMap reads it
/// back to the same costs up to that rounding.
std::string formatCostPgm(const CostMap& costs);

}  // namespace fieldstar::io
