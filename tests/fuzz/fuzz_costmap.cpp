#include "fuzz_common.hpp"

#include "fieldstar/io/costmap.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

// The cost-map reader (PGM and PNG through stb_image): only ReadErrors, a consistent map within
// the limits, costs in [1, kMaxCost] or walls, and the PGM writer's round trip keeps the walls.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const fieldstar::io::ReadLimits limits = fsfuzz::fuzzLimits();
  fsfuzz::expectOnlyReadErrors("parseCostMap", [&] {
    const fieldstar::CostMap c = fieldstar::io::parseCostMap(bytes, "fuzz.costs", limits);
    if (c.width() <= 0 || c.height() <= 0 || c.cellCount() != std::size_t(c.width()) * std::size_t(c.height()))
      fsfuzz::fail("parseCostMap returned an inconsistent map");
    if ((long long)c.cellCount() > limits.maxCells) fsfuzz::fail("parseCostMap exceeded maxCells");
    for (std::size_t i = 0; i < c.cellCount(); ++i)
      if (!c.wall(i) && !(c.cost(i) >= fieldstar::CostMap::kMinCost && c.cost(i) <= fieldstar::CostMap::kMaxCost))
        fsfuzz::fail("parseCostMap returned a cost outside [1, kMaxCost]");
    const fieldstar::CostMap back = fieldstar::io::parseCostMap(fieldstar::io::formatCostPgm(c), "roundtrip.pgm", limits);
    for (std::size_t i = 0; i < c.cellCount(); ++i)
      if (back.wall(i) != c.wall(i)) fsfuzz::fail("formatCostPgm / parseCostMap round trip moved a wall");
  });
  return 0;
}
