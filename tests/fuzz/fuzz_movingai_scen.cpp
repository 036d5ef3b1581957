#include "fuzz_common.hpp"

#include "fieldstar/io/movingai.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fieldstar::io::ReadLimits limits;
  limits.maxScenQueries = 100000;
  fsfuzz::expectOnlyReadErrors("parseMovingAiScen", [&] {
    const auto queries = fieldstar::io::parseMovingAiScen(text, "fuzz.map.scen", limits);
    if (queries.size() > limits.maxScenQueries) fsfuzz::fail("parseMovingAiScen exceeded maxScenQueries");
    for (const auto& q : queries)
      if (!std::isfinite(q.optimalLength)) fsfuzz::fail("parseMovingAiScen accepted a non-finite optimal length");
  });
  return 0;
}
