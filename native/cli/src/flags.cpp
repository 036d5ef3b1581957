// fieldstar CLI: the shared flags (flags.hpp).
#include "flags.hpp"

#include "common.hpp"

#include "fieldstar/memory.hpp"

#include <CLI/CLI.hpp>

namespace fieldstar::cli {

void addScenarioFlag(CLI::App& app, std::string& scenario) {
  app.add_option("--scenario", scenario, "a built-in scenario (see `fieldstar scenarios`) or a scenario .json file")
      ->type_name("NAME");
}

void addCostsFlag(CLI::App& app, std::string& costs, const std::string& note) {
  const std::string help =
      "terrain costs: a PGM or PNG of the map's size; grey 0 is a wall, grey g costs 255 / g (white 1); "
      "the grid searches minimise the cost";
  app.add_option("--costs", costs, note.empty() ? help : help + " " + note)->type_name("FILE");
}

void addFormatFlag(CLI::App& app, std::string& format, const std::string& help) {
  app.add_option("--format", format, help)->type_name("FORMAT");
}

void addOutputFlag(CLI::App& app, std::string& output) {
  app.add_option("-o,--output", output, "write to FILE instead of stdout")->type_name("FILE");
}

void addMemoryFlag(CLI::App& app, double& maxMemoryMB) {
  app.add_option("--max-memory", maxMemoryMB,
                 "memory budget of the run [MB]: a run that would need more (grid, distance field, search, path, APF "
                 "history) is refused before it allocates, exit 2 (default " +
                     format("%g", kDefaultMemoryLimitMB) + ")")
      ->type_name("MB");
}

void addOutputFlags(CLI::App& app, std::string& format, const std::string& formatHelp, std::string& output, double& maxMemoryMB) {
  addFormatFlag(app, format, formatHelp);
  addOutputFlag(app, output);
  addMemoryFlag(app, maxMemoryMB);
}

}  // namespace fieldstar::cli
