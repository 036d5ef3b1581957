#include "fuzz_common.hpp"

#include "fieldstar/io/movingai.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const fieldstar::io::ReadLimits limits = fsfuzz::fuzzLimits();
  fsfuzz::expectOnlyReadErrors("parseMovingAiMap", [&] {
    const fieldstar::OccupancyGrid g = fieldstar::io::parseMovingAiMap(text, "fuzz.map", limits);
    if (g.width() <= 0 || g.height() <= 0 || g.cellCount() != std::size_t(g.width()) * std::size_t(g.height()))
      fsfuzz::fail("parseMovingAiMap returned an inconsistent grid");
    if ((long long)g.cellCount() > limits.maxCells) fsfuzz::fail("parseMovingAiMap exceeded maxCells");
    // Round trip: what we write, we read back identically.
    if (!(fieldstar::io::parseMovingAiMap(fieldstar::io::formatMovingAiMap(g), "roundtrip.map", limits) == g))
      fsfuzz::fail("formatMovingAiMap / parseMovingAiMap round trip differs");
  });
  return 0;
}
