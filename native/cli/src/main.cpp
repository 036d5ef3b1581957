// fieldstar: the command-line tool. Parses the line with CLI11 and runs one command; nothing
// escapes main: bad usage and bad input print one line on stderr and exit with 2.
#include "commands.hpp"

#include "fieldstar/io/read_error.hpp"
#include "fieldstar/registry.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <new>

#ifndef FIELDSTAR_VERSION
#define FIELDSTAR_VERSION "unknown"
#endif

namespace fieldstar::cli {
namespace {

using run::oneLine;

/// The planner flags: --algo and one flag per parameterTable() row (generated, so a new
/// parameter gets its flag for free). Values stay text; applyFlags validates them.
/// Without `defaultAlgo` there is no --algo (bench runs every algorithm).
std::vector<CLI::Option*> addPlannerFlags(CLI::App& app, PlannerFlags& f, const std::string& defaultAlgo) {
  if (!defaultAlgo.empty())
    app.add_option("--algo", f.algo, plannerIdList(false, " | ") + " (hybrid = the fusion manager; default " + defaultAlgo + ")")
        ->type_name("ALGO");
  const auto& table = parameterTable();
  f.values.assign(table.size(), std::string());
  f.given.assign(table.size(), false);
  std::vector<CLI::Option*> options;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const ParameterInfo& p = table[i];
    const char* type = p.kind == ParameterKind::Integer  ? "INT"
                       : p.kind == ParameterKind::Bool   ? "BOOL"
                       : p.kind == ParameterKind::Choice ? "NAME"
                                                         : "NUM";
    options.push_back(app.add_option("--" + std::string(p.name), f.values[i], std::string(p.description) + " " + p.summary())
                          ->type_name(type)
                          ->group("Planner parameters"));
  }
  return options;
}

void markGiven(PlannerFlags& f, const std::vector<CLI::Option*>& options) {
  for (std::size_t i = 0; i < options.size() && i < f.given.size(); ++i) f.given[i] = options[i]->count() > 0;
}

}  // namespace

/// bench's flags that list planners, kept beside --algo's list.
void addBenchSuiteFlags(CLI::App* benchCmd, BenchOptions& bench) {
  benchCmd
      ->add_option("--suite", bench.suite,
                   "movingai: the hybrid against A*, A* PS, JPS, JPS PS and Theta* on every bundled Moving AI map "
                   "(and --maps): time, reached, length / the octile optimum; dynamic: the simulation on --queries seeded hard "
                   "scenes (default 200) and the moving_* scenarios, for hybrid, A* and APF")
      ->type_name("NAME");
  benchCmd->add_option("--maps", bench.maps, "suite: also every .map in DIR (its .map.scen where there is one)")
      ->type_name("DIR");
  benchCmd->add_flag("!--no-bundled", bench.bundled, "suite: leave out the bundled maps (dynamic: the moving_* scenarios)");
  benchCmd
      ->add_option("--planners", bench.planners,
                   "suite: the rows, comma-separated: astar, astar-ps, jps, jps-ps, theta, astar-taut, hybrid "
                   "(as the flags say), hybrid-astar, hybrid-jps (search astar / jps); default astar, astar-ps, "
                   "jps, jps-ps, theta, hybrid")
      ->type_name("LIST");
}

namespace {

/// The commands in `fieldstar --help` order; each adds its flags and runs from its own file.
const std::vector<Command>& commandTable() {
  static const std::vector<Command> commands{planCommand(), batchCommand(), benchCommand(), simulateCommand(),
                                             scenariosCommand()};
  return commands;
}

/// "plan, batch, bench, simulate, scenarios": the command names for messages.
std::string commandNames() {
  std::string names;
  for (const Command& c : commandTable()) names += (names.empty() ? "" : ", ") + c.name;
  return names;
}

/// A subcommand of `app` for each command, with its flags; the planner flags' options, per command.
std::vector<std::vector<CLI::Option*>> addCommands(CLI::App& app) {
  std::vector<std::vector<CLI::Option*>> plannerOptions;
  for (const Command& c : commandTable()) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    c.addFlags(*sub);
    plannerOptions.push_back(c.planner ? addPlannerFlags(*sub, *c.planner, c.defaultAlgo) : std::vector<CLI::Option*>{});
  }
  return plannerOptions;
}

/// A first word that names no command is refused before CLI11 parses (its message would be vaguer).
void requireKnownCommand(int argc, char** argv) {
  if (argc <= 1 || argv[1][0] == '-') return;
  const std::string command = argv[1];
  for (const Command& c : commandTable())
    if (c.name == command) return;
  throw UsageError("unknown command '" + command + "' (" + commandNames() + "; see fieldstar --help)");
}

int run(int argc, char** argv) {
  CLI::App app{"fieldstar " FIELDSTAR_VERSION
               ": path planning with an artificial potential field fused with A* (the enhanced hybrid APF / A* "
               "paper).\nExit codes: 0 goal reached, 1 planned but not reached, 2 bad usage or bad input.",
               "fieldstar"};
  app.set_version_flag("--version", "fieldstar " FIELDSTAR_VERSION);
  app.require_subcommand(1, 1);
  const auto plannerOptions = addCommands(app);

  requireKnownCommand(argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string where = "fieldstar";
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    std::fprintf(stderr, "%s: %s (see %s --help)\n", where.c_str(), oneLine(e.what()).c_str(), where.c_str());
    return kExitBadInput;
  }

  const auto& commands = commandTable();
  for (std::size_t i = 0; i < commands.size(); ++i) {
    if (!app.got_subcommand(commands[i].name)) continue;
    if (commands[i].planner) markGiven(*commands[i].planner, plannerOptions[i]);
    return commands[i].run();
  }
  std::fprintf(stderr, "fieldstar: no command (see fieldstar --help)\n");
  return kExitBadInput;
}

}  // namespace
}  // namespace fieldstar::cli

int main(int argc, char** argv) {
  using fieldstar::cli::kExitBadInput;
  using fieldstar::cli::oneLine;
  try {
    return fieldstar::cli::run(argc, argv);
  } catch (const fieldstar::cli::UsageError& e) {
    std::fprintf(stderr, "fieldstar: %s\n", oneLine(e.what()).c_str());
  } catch (const fieldstar::io::ReadError& e) {
    std::fprintf(stderr, "fieldstar: %s\n", oneLine(e.what()).c_str());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "fieldstar: out of memory\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fieldstar: %s\n", oneLine(e.what()).c_str());
  } catch (...) {
    std::fprintf(stderr, "fieldstar: unexpected error\n");
  }
  std::fflush(stdout);
  return kExitBadInput;
}
