// fieldstar CLI: `fieldstar scenarios`, one line per built-in scenario.
#include "commands.hpp"
#include "report.hpp"

#include "fieldstar/assets.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>

namespace fieldstar::cli {

int runScenarios(const ScenariosOptions& o) {
  if (o.format != "text" && o.format != "json") throw UsageError("--format '" + o.format + "': must be text or json");
  Output output(o.output);
  std::ostream& out = output.stream();
  std::string firstError;
  const std::vector<std::string> names = assets::scenarioNames();
  int nameWidth = 4;
  for (const std::string& name : names) nameWidth = std::max(nameWidth, int(name.size()));
  for (const std::string& name : names) {
    try {
      const io::Scenario s = assets::loadScenario(name);
      if (o.format == "json") {
        Json j;
        j["name"] = name;
        j["size"] = Json::array({s.grid.width(), s.grid.height()});
        j["start"] = cellJson(s.start);
        j["goal"] = cellJson(s.goal);
        j["description"] = s.description;
        Json expected = Json::object();
        for (const auto& [algo, status] : s.expected.status) expected[algo] = status;
        j["expected"] = expected;
        out << j.dump() << "\n";
      } else {
        out << format("%-*s %5dx%-5d start %-11s goal %-11s %s\n", nameWidth, name.c_str(), s.grid.width(), s.grid.height(),
                      cellText(s.start).c_str(), cellText(s.goal).c_str(), s.description.c_str());
      }
    } catch (const std::exception& e) {
      // Keep listing the others; the exit code says something was wrong.
      if (firstError.empty()) firstError = e.what();
      if (o.format == "json") out << Json{{"name", name}, {"error", e.what()}}.dump() << "\n";
      else out << format("%-*s (cannot load: %s)\n", nameWidth, name.c_str(), e.what());
    }
  }
  output.finish();
  if (!firstError.empty()) throw UsageError(firstError);
  return kExitReached;
}

Command scenariosCommand() {
  const auto o = std::make_shared<ScenariosOptions>();
  Command c;
  c.name = "scenarios";
  c.description = "List the built-in scenarios, one line each";
  c.addFlags = [o](CLI::App& app) {
    addFormatFlag(app, o->format, "text | json (default text)");
    addOutputFlag(app, o->output);
  };
  c.run = [o] { return runScenarios(*o); };
  return c;
}

}  // namespace fieldstar::cli
