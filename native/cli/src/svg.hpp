// fieldstar CLI: the SVG figures, which live in fieldstar::io (fieldstar/io/svg.hpp) so that the
// demo's "Save SVG" writes the same figure.
#pragma once

#include "fieldstar/io/svg.hpp"

namespace fieldstar::cli {
using io::encodePngBase64;
using io::planFigureSubtitle;
using io::planFigureTitle;
using io::renderSimulationSvg;
using io::renderSvg;
using io::searchAreaOf;
using io::SimulationSvgScene;
using io::SvgScene;
using io::xmlEscape;
}  // namespace fieldstar::cli
