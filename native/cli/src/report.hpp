// fieldstar CLI: a run as JSON (fieldstar::io's run serialiser, shared with the page) or as text.
#pragma once

#include "fieldstar/fieldstar.hpp"
#include "fieldstar/io/run_json.hpp"

#include <ostream>

namespace fieldstar::cli {

using io::cellJson;
using io::eventJson;
using io::Json;
using io::planJson;
using io::pointJson;
using io::RunInfo;
using io::segmentJson;

void writePlanText(std::ostream& out, const RunInfo& info, const PlanResult& result);

}  // namespace fieldstar::cli
