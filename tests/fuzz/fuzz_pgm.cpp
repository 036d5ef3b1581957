#include "fuzz_common.hpp"

#include "fieldstar/io/pgm.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  // First byte picks the threshold (0..1, including both ends); the rest is the file.
  const double threshold = double(data[0]) / 255.0;
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  const fieldstar::io::ReadLimits limits = fsfuzz::fuzzLimits();
  fsfuzz::expectOnlyReadErrors("parsePgm", [&] {
    const fieldstar::OccupancyGrid g = fieldstar::io::parsePgm(bytes, "fuzz.pgm", threshold, limits);
    if (g.width() <= 0 || g.height() <= 0 || g.cellCount() != std::size_t(g.width()) * std::size_t(g.height()))
      fsfuzz::fail("parsePgm returned an inconsistent grid");
    if ((long long)g.cellCount() > limits.maxCells) fsfuzz::fail("parsePgm exceeded maxCells");
    if (!(fieldstar::io::parsePgm(fieldstar::io::formatPgm(g), "roundtrip.pgm", 0.5, limits) == g))
      fsfuzz::fail("formatPgm / parsePgm round trip differs");
  });
  return 0;
}
