#include "fuzz_common.hpp"

#include "fieldstar/io/scenario.hpp"

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace {
// Every file a scenario names resolves to this small map (or, for .pgm, a 4x3 image); "missing*"
// does not resolve.
std::optional<std::string> resolve(const std::string& path) {
  if (path.rfind("missing", 0) == 0) return std::nullopt;
  if (path.size() >= 4 && path.compare(path.size() - 4, 4, ".pgm") == 0)
    return std::string("P2\n4 3\n255\n255 255 0 255\n255 0 255 255\n255 255 255 255\n");
  return std::string("type octile\nheight 4\nwidth 6\nmap\n......\n.@@@..\n...@..\n......\n");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view json(reinterpret_cast<const char*>(data), size);
  const fieldstar::io::ReadLimits limits = fsfuzz::fuzzLimits();
  fsfuzz::expectOnlyReadErrors("parseScenario", [&] {
    const fieldstar::io::Scenario s = fieldstar::io::parseScenario(json, "fuzz.json", resolve, limits);
    const auto& g = s.grid;
    if (g.width() <= 0 || g.height() <= 0) fsfuzz::fail("parseScenario returned an empty grid");
    if ((long long)g.cellCount() > limits.maxCells) fsfuzz::fail("parseScenario exceeded maxCells");
    if (!(s.robot.radius >= 0.0) || !(s.robot.speed > 0.0)) fsfuzz::fail("parseScenario accepted a bad robot");
    for (const auto& d : s.moving)
      if (d.path.empty() || !(d.radius >= 0.0) || !(d.speed >= 0.0)) fsfuzz::fail("parseScenario accepted a bad moving disc");
    try {
      fieldstar::validate(s.config);  // a parsed config must be a valid one
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "parseScenario accepted an invalid config: %s\n", e.what());
      std::abort();
    }
  });
  return 0;
}
