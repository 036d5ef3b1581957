// fieldstar CLI: the flags more than one command takes, each defined once (name, help, type name).
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace fieldstar::cli {

/// --scenario NAME: a built-in scenario or a scenario .json file (plan, simulate).
void addScenarioFlag(CLI::App& app, std::string& scenario);
/// --costs FILE: a terrain cost map; `note` follows the shared help text (bench: "(one --scenario only)").
void addCostsFlag(CLI::App& app, std::string& costs, const std::string& note = "");
/// --format FORMAT, with the command's own list of formats and default in `help`.
void addFormatFlag(CLI::App& app, std::string& format, const std::string& help);
/// -o,--output FILE: where the command writes (stdout without it).
void addOutputFlag(CLI::App& app, std::string& output);
/// --max-memory MB: the run's memory budget (fieldstar/memory.hpp).
void addMemoryFlag(CLI::App& app, double& maxMemoryMB);
/// --format, -o,--output and --max-memory, in that order: the output flags of a command that plans.
void addOutputFlags(CLI::App& app, std::string& format, const std::string& formatHelp, std::string& output, double& maxMemoryMB);

}  // namespace fieldstar::cli
