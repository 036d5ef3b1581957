// fieldstar CLI: `fieldstar bench`, the paper's Table 6 (Case, Algorithm, Time, Distance) with our
// measurements beside the paper's figures, and the ratios that carry the paper's claims.
#include "commands.hpp"
#include "report.hpp"

#include "fieldstar/assets.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <fstream>
#include <optional>
#include <thread>

namespace fieldstar::cli {

namespace {

/// A figure of the paper's Table 6 (seconds, units). Absent: the paper has no such row; failed:
/// the paper prints "-" (the planner did not reach the goal).
struct PaperFigure {
  bool present = false;
  bool failed = false;
  double seconds = 0.0;
  double length = 0.0;
  std::string note;
};

PaperFigure figure(double s, double l, std::string note = "") { return PaperFigure{true, false, s, l, std::move(note)}; }
PaperFigure failedFigure() { return PaperFigure{true, true, 0.0, 0.0, ""}; }

const char* kNoteCase1Fusion =
    "the paper's Case I has no fusion row: with no local minimum its fusion is its modified APF (Table 3)";
const char* kNoteCase2Fusion = "the paper's Case II row 'the Modified APF' is its fusion (APF + A*, Table 5)";
const char* kNoteCase2Modified = "the paper's Case II has no row for modified APF alone (its 'Modified APF' is the fusion)";

enum class RowKind { AStar4, Apf, ModifiedApf, Hybrid, AStar8, Theta, AStarPs, Jps, JpsPs };

struct RowSpec {
  RowKind kind;
  const char* key;
  const char* label;
  bool reference;  // not in the paper's table
};

const RowSpec kRows[] = {
    {RowKind::AStar4, "astar-4", "A* (4-connected, Manhattan)", false},
    {RowKind::Apf, "apf", "traditional APF", false},
    {RowKind::ModifiedApf, "modified-apf", "modified APF", false},
    {RowKind::Hybrid, "hybrid", "hybrid (fusion manager)", false},
    {RowKind::AStar8, "astar-8", "A* (8-connected, octile) [ref]", true},
    {RowKind::Theta, "theta", "Theta* (8-connected) [ref]", true},
    // The fair baselines: what a user would do instead (docs/reproduction.md).
    {RowKind::AStarPs, "astar-ps", "A* PS (post-smoothed) [ref]", true},
    {RowKind::Jps, "jps", "JPS (8-connected) [ref]", true},
    {RowKind::JpsPs, "jps-ps", "JPS PS (post-smoothed) [ref]", true},
};

PaperFigure paperFigure(const std::string& scenario, RowKind kind) {
  if (scenario == "case1") {
    switch (kind) {
      case RowKind::AStar4: return figure(1.163, 929);
      case RowKind::Apf: return figure(0.032, 669.7);
      case RowKind::ModifiedApf: return figure(0.046, 669.7);
      case RowKind::Hybrid: return figure(0.046, 669.7, kNoteCase1Fusion);
      default: return {};
    }
  }
  if (scenario == "case2") {
    switch (kind) {
      case RowKind::AStar4: return figure(2.084, 951);
      case RowKind::Apf: return failedFigure();
      case RowKind::ModifiedApf: {
        PaperFigure f;
        f.note = kNoteCase2Modified;
        return f;
      }
      case RowKind::Hybrid: return figure(1.621, 748.4, kNoteCase2Fusion);
      default: return {};
    }
  }
  return {};
}

std::string caseLabel(const std::string& name) {
  if (name == "case1") return "Case I";
  if (name == "case2") return "Case II";
  return name;
}

struct Measured {
  RowSpec spec;
  Algorithm algo = Algorithm::AStar;
  int connectivity = 8;
  std::string heuristic;
  Status status = Status::Running;
  double medianMs = 0.0, minMs = 0.0, maxMs = 0.0;
  double length = 0.0;
  std::int64_t expansions = 0, iterations = 0;
  int localMinima = 0;
  bool deterministic = true;
  PaperFigure paper;
};

struct CaseResult {
  std::string name;
  int width = 0, height = 0;
  Cell start, goal;
  double fieldMs = 0.0;
  std::string mode;
  std::string hybridSearch;  // the hybrid's modified A*: "8-connected octile"
  std::vector<Measured> rows;
  const Measured* find(RowKind k) const {
    for (const Measured& m : rows)
      if (m.spec.kind == k) return &m;
    return nullptr;
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

CaseResult measureCase(const std::string& name, const BenchOptions& o) {
  io::Scenario s = assets::loadScenario(name);
  const PlannerConfig config = applyFlags(s.config, o.planner);
  CaseResult c;
  c.name = name;
  c.width = s.grid.width();
  c.height = s.grid.height();
  c.start = s.start;
  c.goal = s.goal;
  c.mode = modeName(config);
  c.hybridSearch =
      std::to_string(config.astar.connectivity) + "-connected, " + std::string(heuristicName(config.astar.heuristic));
  World world(std::move(s.grid), config.field);
  world.setMemoryLimitMB(o.maxMemoryMB);  // makePlanner refuses a row over the budget
  if (o.costs.empty() && !s.costs.empty()) world.setCosts(s.costs);
  applyCostsFlag(world, o.costs, io::ReadLimits{});
  world.distance();  // build the field once, outside every timed row
  c.fieldMs = world.fieldBuildMs();
  const Query query{centreOf(c.start), centreOf(c.goal)};
  for (const RowSpec& spec : kRows) {
    PlannerConfig rc = config;
    Measured m;
    m.spec = spec;
    switch (spec.kind) {
      case RowKind::AStar4: {
        const std::int64_t bound = rc.astar.maxExpansions;
        rc.astar = paperAStarParams();  // 4-connected, Manhattan: the A* the paper tested
        rc.astar.maxExpansions = bound;
        m.algo = Algorithm::AStar;
        break;
      }
      case RowKind::AStar8:
      case RowKind::Theta:
      case RowKind::AStarPs:
      case RowKind::Jps:
      case RowKind::JpsPs: {
        const std::int64_t bound = rc.astar.maxExpansions;
        rc.astar = defaultAStarParams();  // 8-connected, octile
        rc.astar.maxExpansions = bound;
        m.algo = spec.kind == RowKind::Theta                                ? Algorithm::ThetaStar
                 : spec.kind == RowKind::Jps || spec.kind == RowKind::JpsPs ? Algorithm::Jps
                                                                            : Algorithm::AStar;
        if (spec.kind == RowKind::AStarPs || spec.kind == RowKind::JpsPs) rc.shorten.mode = Shortening::Greedy;
        break;
      }
      case RowKind::Apf: m.algo = Algorithm::Apf; break;
      case RowKind::ModifiedApf: m.algo = Algorithm::ModifiedApf; break;
      case RowKind::Hybrid: m.algo = Algorithm::Hybrid; break;
    }
    m.connectivity = rc.astar.connectivity;
    m.heuristic = std::string(heuristicName(rc.astar.heuristic));
    const auto planner = makePlanner(m.algo, world, rc);
    planner->plan(query);  // warm-up (first-touch of the search buffers), not counted
    std::vector<double> times;
    for (int k = 0; k < o.repeat; ++k) {
      const PlanResult& r = planner->plan(query);
      times.push_back(r.elapsedMs);
      if (k == 0) {
        m.status = r.status;
        m.length = r.length;
        m.expansions = r.expansions;
        m.iterations = r.iterations;
        m.localMinima = r.localMinimumCount();
      } else if (r.status != m.status || r.length != m.length) {
        m.deterministic = false;
      }
    }
    m.medianMs = median(times);
    m.minMs = *std::min_element(times.begin(), times.end());
    m.maxMs = *std::max_element(times.begin(), times.end());
    m.paper = paperFigure(name, spec.kind);
    c.rows.push_back(m);
  }
  return c;
}

std::string machineDescription() {
  std::string model;
  std::ifstream cpu("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpu, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(colon + 1);
      while (!model.empty() && model.front() == ' ') model.erase(model.begin());
      break;
    }
  }
  const unsigned n = std::thread::hardware_concurrency();
  return (model.empty() ? std::string("unknown CPU") : model) + ", " + std::to_string(n) + " hardware thread" +
         (n == 1 ? "" : "s") + " (single-threaded runs)";
}

struct Ratio {
  const char* key;
  const char* label;
  std::optional<double> ours;
  std::optional<double> paper;
};

/// The hybrid against one peer row: its time or its length over the peer's.
struct RatioSpec {
  const char* key;
  const char* label;
  RowKind peer;
  bool time;  // else length
};

const RatioSpec kRatios[] = {
    {"hybrid_time_over_astar_time", "hybrid time / A* time", RowKind::AStar4, true},
    {"hybrid_length_over_astar_length", "hybrid length / A* length", RowKind::AStar4, false},
    {"hybrid_length_over_theta_length", "hybrid length / Theta* length", RowKind::Theta, false},
    {"hybrid_length_over_astar8_length", "hybrid length / A* (8-conn) length", RowKind::AStar8, false},
    {"hybrid_time_over_astar8_time", "hybrid time / A* (8-conn) time", RowKind::AStar8, true},
    {"hybrid_length_over_astar_ps_length", "hybrid length / A* PS length", RowKind::AStarPs, false},
    {"hybrid_time_over_astar_ps_time", "hybrid time / A* PS time", RowKind::AStarPs, true},
    {"hybrid_time_over_jps_ps_time", "hybrid time / JPS PS time", RowKind::JpsPs, true},
};

std::vector<Ratio> ratios(const CaseResult& c) {
  const Measured* h = c.find(RowKind::Hybrid);
  auto usable = [](const PaperFigure& f) { return f.present && !f.failed; };
  std::vector<Ratio> out;
  for (const RatioSpec& spec : kRatios) {
    Ratio r{spec.key, spec.label, std::nullopt, std::nullopt};
    const Measured* peer = c.find(spec.peer);
    if (h && peer && h->status == Status::Reached && peer->status == Status::Reached) {
      const double mine = spec.time ? h->medianMs : h->length, theirs = spec.time ? peer->medianMs : peer->length;
      if (theirs > 0.0) r.ours = mine / theirs;
    }
    // The paper's own ratio exists against its A* only.
    if (h && peer && spec.peer == RowKind::AStar4 && usable(h->paper) && usable(peer->paper))
      r.paper = spec.time ? h->paper.seconds / peer->paper.seconds : h->paper.length / peer->paper.length;
    out.push_back(r);
  }
  return out;
}

std::string paperTime(const PaperFigure& f) {
  if (!f.present) return "n/a";
  if (f.failed) return "-";
  return format("%.3f s", f.seconds);
}

std::string paperLength(const PaperFigure& f) {
  if (!f.present) return "n/a";
  if (f.failed) return "-";
  return format("%g", f.length);
}

Json optionalJson(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

/// The cases --scenario names: "all" is the paper's two; any other name must be a built-in scenario.
std::vector<std::string> benchCaseNames(const std::string& scenario) {
  if (scenario == "all") return {"case1", "case2"};  // the paper's two cases
  const auto known = assets::scenarioNames();
  if (std::find(known.begin(), known.end(), scenario) == known.end()) {
    std::string list;
    for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
    throw UsageError("--scenario '" + scenario + "': unknown (all, " + list + ")");
  }
  return {scenario};
}

/// Whether the rows the paper compares (its A* and the hybrid) reached the goal in every case.
bool paperRowsReached(const std::vector<CaseResult>& cases) {
  for (const CaseResult& c : cases)
    for (const Measured& m : c.rows)
      if ((m.spec.kind == RowKind::AStar4 || m.spec.kind == RowKind::Hybrid) && m.status != Status::Reached) return false;
  return true;
}

Json rowJson(const Measured& m) {
  Json r;
  r["row"] = m.spec.key;
  r["label"] = m.spec.label;
  r["algo"] = std::string(algorithmName(m.algo));
  r["connectivity"] = m.connectivity;
  r["heuristic"] = m.heuristic;
  r["reference"] = m.spec.reference;
  r["status"] = std::string(statusName(m.status));
  r["time_ms"] = roundTo(m.medianMs, 6);
  r["min_ms"] = roundTo(m.minMs, 6);
  r["max_ms"] = roundTo(m.maxMs, 6);
  r["length"] = m.length;
  r["expansions"] = m.expansions;
  r["iterations"] = m.iterations;
  r["local_minima"] = m.localMinima;
  r["deterministic"] = m.deterministic;
  if (m.paper.present && !m.paper.failed) {
    r["paper_time_s"] = m.paper.seconds;
    r["paper_length"] = m.paper.length;
  } else {
    r["paper_time_s"] = nullptr;
    r["paper_length"] = nullptr;
  }
  r["paper_reached"] = m.paper.present ? Json(!m.paper.failed) : Json(nullptr);
  if (!m.paper.note.empty()) r["paper_note"] = m.paper.note;
  return r;
}

Json caseJson(const CaseResult& c) {
  Json x;
  x["case"] = c.name;
  x["label"] = caseLabel(c.name);
  x["size"] = Json::array({c.width, c.height});
  x["start"] = cellJson(c.start);
  x["goal"] = cellJson(c.goal);
  x["mode"] = c.mode;
  x["field_ms"] = roundTo(c.fieldMs, 6);
  Json rows = Json::array();
  for (const Measured& m : c.rows) rows.push_back(rowJson(m));
  x["rows"] = rows;
  Json rj;
  for (const Ratio& ra : ratios(c)) rj[ra.key] = Json{{"ours", optionalJson(ra.ours)}, {"paper", optionalJson(ra.paper)}};
  x["ratios"] = rj;
  return x;
}

void writeBenchJson(std::ostream& out, int repeat, const std::string& machine, const std::vector<CaseResult>& cases) {
  Json j;
  j["repeat"] = repeat;
  j["machine"] = machine;
  j["time"] = "median planning time in ms over `repeat` runs after one warm-up run; field build excluded";
  Json jc = Json::array();
  for (const CaseResult& c : cases) jc.push_back(caseJson(c));
  j["cases"] = jc;
  out << j.dump(2) << "\n";
}

/// Table 6 with ours beside the paper's figures; returns the notes its rows mark (a), (b), ...
std::vector<std::string> writeTable(std::ostream& out, const std::vector<CaseResult>& cases) {
  const char* rowFmt = "%-8s %-31s %-14s %11s %9s   %10s %14s%s\n";
  out << format(rowFmt, "Case", "Algorithm", "Status", "Time", "Distance", "Paper time", "Paper distance", "");
  out << format(rowFmt, "--------", "-------------------------------", "--------------", "-----------", "---------", "----------",
                "--------------", "");
  std::vector<std::string> notes;
  for (const CaseResult& c : cases) {
    bool first = true;
    for (const Measured& m : c.rows) {
      std::string mark;
      if (!m.paper.note.empty()) {
        auto it = std::find(notes.begin(), notes.end(), m.paper.note);
        if (it == notes.end()) it = notes.insert(notes.end(), m.paper.note);
        mark = format(" (%c)", char('a' + (it - notes.begin())));
      }
      const std::string status = std::string(statusName(m.status)) + (m.deterministic ? "" : "*");
      out << format(rowFmt, first ? caseLabel(c.name).c_str() : "", m.spec.label, status.c_str(),
                    format("%.3f ms", m.medianMs).c_str(), format("%.1f", m.length).c_str(), paperTime(m.paper).c_str(),
                    paperLength(m.paper).c_str(), mark.c_str());
      first = false;
    }
  }
  return notes;
}

void writeRatios(std::ostream& out, const std::vector<CaseResult>& cases) {
  out << "\nRatios (the paper's claims: the hybrid is faster and shorter than A*)\n";
  const char* ratioFmt = "%-8s %-36s %10s %10s\n";
  out << format(ratioFmt, "Case", "Ratio", "ours", "paper");
  out << format(ratioFmt, "--------", "------------------------------------", "----------", "----------");
  for (const CaseResult& c : cases) {
    bool first = true;
    for (const Ratio& r : ratios(c)) {
      out << format(ratioFmt, first ? caseLabel(c.name).c_str() : "", r.label, r.ours ? format("%.4f", *r.ours).c_str() : "-",
                    r.paper ? format("%.4f", *r.paper).c_str() : "-");
      first = false;
    }
  }
  out << "\n";
}

/// The notes, what the [ref] rows are, the hybrid's mode and each case's map and field build.
void writeFooter(std::ostream& out, const std::vector<std::string>& notes, const std::vector<CaseResult>& cases) {
  for (std::size_t k = 0; k < notes.size(); ++k) out << "(" << char('a' + k) << ") " << notes[k] << "\n";
  out << "[ref] rows are not in the paper: 8-connected A* and Theta* are the fair length references; A* PS, JPS and\n"
         "JPS PS (line-of-sight post-smoothing) are what a user would run instead of the hybrid.\n";
  out << "A* ratios use the paper's A* (4-connected, Manhattan).";
  if (!cases.empty())
    out << " The hybrid runs in " << cases.front().mode << " mode; its modified A* is " << cases.front().hybridSearch << ".";
  out << "\n";
  for (const CaseResult& c : cases)
    out << format("%s: %dx%d cells, start (%d,%d), goal (%d,%d), distance field built in %.3f ms; hybrid met %d local minima.\n",
                  caseLabel(c.name).c_str(), c.width, c.height, c.start.x, c.start.y, c.goal.x, c.goal.y, c.fieldMs,
                  c.find(RowKind::Hybrid) ? c.find(RowKind::Hybrid)->localMinima : 0);
}

void writeBenchText(std::ostream& out, int repeat, const std::string& machine, const std::vector<CaseResult>& cases) {
  out << "Table 6 of the paper (Case, Algorithm, Time, Distance), ours beside the paper's.\n";
  out << "Ours: median planning time of " << repeat << " run" << (repeat == 1 ? "" : "s")
      << " after one warm-up run (field build excluded, listed below), length in cells.\n";
  out << "Machine: " << machine << ".\n\n";
  const std::vector<std::string> notes = writeTable(out, cases);
  writeRatios(out, cases);
  writeFooter(out, notes, cases);
}

}  // namespace

int runBench(const BenchOptions& o) {
  if (o.format != "text" && o.format != "json") throw UsageError("--format '" + o.format + "': must be text or json");
  if (o.repeat < 1 || o.repeat > 100000) throw UsageError("--repeat '" + std::to_string(o.repeat) + "': must be 1 to 100000");
  requireMemoryFlag(o.maxMemoryMB);
  if (!o.costs.empty() && (!o.suite.empty() || o.scenario == "all"))
    throw UsageError("--costs " + o.costs + ": needs a single --scenario NAME (the cost map is of one map's size)");
  if (!o.suite.empty()) return runBenchSuite(o);
  const std::vector<std::string> names = benchCaseNames(o.scenario);

  Output output(o.output);
  std::vector<CaseResult> cases;
  for (const std::string& n : names) cases.push_back(measureCase(n, o));
  const std::string machine = machineDescription();
  if (o.format == "json") writeBenchJson(output.stream(), o.repeat, machine, cases);
  else writeBenchText(output.stream(), o.repeat, machine, cases);
  output.finish();
  return paperRowsReached(cases) ? kExitReached : kExitNotReached;
}

Command benchCommand() {
  const auto o = std::make_shared<BenchOptions>();
  Command c;
  c.name = "bench";
  c.description = "The paper's Table 6 (Case, Algorithm, Time, Distance): ours beside the paper's";
  c.addFlags = [o](CLI::App& app) {
    app.add_option("--scenario", o->scenario, "case1 | case2 | all (the paper's two cases; default all) or any built-in")
        ->type_name("NAME");
    addCostsFlag(app, o->costs, "(one --scenario only)");
    addBenchSuiteFlags(&app, *o);
    app.add_option("--queries", o->queries, "suite: at most N queries per map, spread over the .scen (0 = all; default 200)")
        ->type_name("N");
    app.add_option("--repeat", o->repeat, "runs per row; the median time is reported (suite: the minimum per query; default 5)")
        ->type_name("N");
    addOutputFlags(app, o->format, "text | json (default text)", o->output, o->maxMemoryMB);
  };
  c.planner = &o->planner;  // no --algo: bench runs every algorithm
  c.run = [o] { return runBench(*o); };
  return c;
}

}  // namespace fieldstar::cli
