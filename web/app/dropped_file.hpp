// fieldstar demo: a file dropped on the page or the window, read as a scene: a Moving AI .map, a
// .pgm occupancy image, a .png image (dark pixels are obstacles, as for .pgm) or a scenario .json
// (its map inline or a bundled map's path). The readers are the CLI's (fieldstar::io); a .png is
// decoded with stb_image (Debian libstb-dev) and read by the PGM reader.
#pragma once

#include "scene.hpp"

#include <string>
#include <string_view>

namespace fieldstar::app {

/// The scene of file `name` (its extension decides the reader) holding `bytes`. Throws
/// std::exception with a one-line message naming the problem (the caller adds the file name).
Scene sceneFromFile(const std::string& name, std::string_view bytes);

}  // namespace fieldstar::app
