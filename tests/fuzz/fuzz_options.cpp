// The demo's one options parser (web/app/options.cpp) in its three forms. Byte 0 picks the form,
// the rest is the text:
//   0: a URL query (parseQuery): never throws, every bad value becomes a bounded notice;
//   1: command-line arguments, split at newlines (parseArguments): the same;
//   2: the JS API's object as JSON text (parseOptionsJson): only std::invalid_argument escapes,
//      with a bounded message.
// Whatever is kept is usable (fuzz_app.hpp, checkOptions), and the URL form's planner
// parameters, applied in table order, either validate or are refused with invalid_argument.
#include "fuzz_app.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

using namespace fieldstar::app;

namespace {

std::vector<std::string> splitLines(std::string_view text) {
  std::vector<std::string> args;
  std::size_t at = 0;
  while (at <= text.size() && args.size() < 256) {
    std::size_t nl = text.find('\n', at);
    if (nl == std::string_view::npos) nl = text.size();
    args.emplace_back(text.substr(at, nl - at));
    at = nl + 1;
  }
  return args;
}

void checkParameters(const AppOptions& o) {
  fieldstar::PlannerConfig config = fieldstar::defaultPlannerConfig();
  try {
    applyParameters(config, o);
  } catch (const std::invalid_argument& e) {
    fsfuzz::checkMessage(e.what(), "applyParameters");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 3) {
    case 0:
      fsfuzz::expectNoException("parseQuery", [&] {
        const AppOptions o = parseQuery(text);
        fsfuzz::checkOptions(o, "parseQuery");
        checkParameters(o);
      });
      break;
    case 1:
      fsfuzz::expectNoException("parseArguments", [&] {
        const AppOptions o = parseArguments(splitLines(text));
        fsfuzz::checkOptions(o, "parseArguments");
        checkParameters(o);
      });
      break;
    default:
      try {
        const AppOptions o = parseOptionsJson(text);
        fsfuzz::checkOptions(o, "parseOptionsJson");
        if (!o.notices.empty()) fsfuzz::fail("parseOptionsJson left notices instead of throwing");
        checkParameters(o);
      } catch (const std::invalid_argument& e) {
        fsfuzz::checkMessage(e.what(), "parseOptionsJson");
      }
      break;
  }
  return 0;
}
