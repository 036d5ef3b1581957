// fieldstar demo: the options parser (URL, command line, JS API).
#include "options.hpp"

#include "algorithms.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/io/json.hpp"
#include "fieldstar/params.hpp"
#include "fieldstar/parse.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace fieldstar::app {

using nlohmann::json;

namespace {

/// A bad option value: `message` names it; from the URL, `fallback` says what is used instead.
struct Problem {
  std::string message;
  std::string fallback;  ///< appended to the URL notice (", using 1", " ignored")
  bool unknownKey = false;
};

constexpr double kMaxSpeed = 1e7;             // steps per frame
constexpr double kMaxTimeLimitMs = 600000.0;  // plan()'s deadline: ten minutes at most
constexpr double kMaxCoordinate = 1e9;        // |x|, |y| of a cell, as the CLI's --start / --goal

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// The first `n` bytes of `s` or fewer: never the first bytes of a UTF-8 sequence alone.
std::string_view prefixAtCharacter(std::string_view s, std::size_t n) {
  if (s.size() <= n) return s;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  return s.substr(0, n);
}

/// A readable, bounded echo of a user value: 'text' for strings, JSON for the rest (invalid
/// UTF-8 in it replaced, as messageLine does).
std::string shown(const json& v) {
  const std::string s = v.is_string() ? v.get<std::string>() : v.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string cut(prefixAtCharacter(s, 40));
  if (cut.size() < s.size()) cut += "...";
  return v.is_string() ? "'" + messageLine(cut) + "'" : messageLine(cut);
}

/// A key as messages quote it: shortened, one line.
std::string shownKey(const std::string& key) { return shown(json(key)); }

/// The value as a string: URL values are strings; JS API names must be strings too.
std::string text(const json& v, const std::string& key, const std::string& what) {
  if (!v.is_string()) throw Problem{key + ": " + shown(v) + " is not " + what, ""};
  return v.get<std::string>();
}

/// 1/0, true/false, yes/no, on/off (and "" = true, for a bare URL key); JSON booleans.
bool boolean(const json& v, const std::string& key, const std::string& fallback) {
  if (v.is_boolean()) return v.get<bool>();
  if (v.is_number() && (v == 0 || v == 1)) return v == 1;
  if (v.is_string()) {
    const std::string s = lower(v.get<std::string>());
    if (s == "1" || s == "true" || s == "yes" || s == "on" || s.empty()) return true;
    if (s == "0" || s == "false" || s == "no" || s == "off") return false;
  }
  throw Problem{key + " " + shown(v) + " is not 1 or 0", fallback};
}

/// A number from JSON or from text (the whole string).
std::optional<double> number(const json& v) {
  if (v.is_number()) return v.get<double>();
  if (!v.is_string()) return std::nullopt;
  return parseStrictNumber(v.get<std::string>());
}

/// "X,Y" with integer X and Y (the CLI's --start), or [x, y] from JSON (rounded to the cell).
Cell cell(const json& v, const std::string& key) {
  const Problem bad{key + " " + shown(v) + " is not X,Y (integer cell coordinates) or [x, y]", ", using the scenario's"};
  if (v.is_array()) {
    if (v.size() != 2 || !v[0].is_number() || !v[1].is_number()) throw bad;
    const double x = v[0].get<double>(), y = v[1].get<double>();
    if (!std::isfinite(x) || !std::isfinite(y) || std::abs(x) > kMaxCoordinate || std::abs(y) > kMaxCoordinate) throw bad;
    return Cell{int(std::lround(x)), int(std::lround(y))};
  }
  if (!v.is_string()) throw bad;
  const std::optional<Cell> c = parseCellPair(v.get<std::string>(), kMaxCoordinate);
  if (!c) throw bad;
  return *c;
}

/// A planner parameter's value as the scenario reader and the CLI take it: strings as they are,
/// booleans as true/false, numbers as written.
std::string parameterText(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return v.dump();
}

/// Checks one parameter against the table (range, kind, choices) and records it.
void parameter(AppOptions& o, const ParameterInfo& p, const json& v) {
  const std::string value = parameterText(v);
  PlannerConfig scratch = defaultPlannerConfig();
  try {
    setParameterText(scratch, p.name, value);
  } catch (const std::invalid_argument& e) {
    throw Problem{messageLine(e.what()), ", using the scenario's"};
  }
  o.parameters.emplace_back(std::string(p.name), value);
  o.given.insert("parameters");
}

void scenario(AppOptions& o, const std::string& name, const std::string& shownName) {
  const std::string id = resolveScenarioId(name);
  if (id.empty()) throw Problem{"unknown scenario " + shownName, ", showing '" + AppOptions().scenario + "'"};
  o.scenario = id;
  o.given.insert("scenario");
}

void applyScenario(AppOptions& o, const std::string& key, const json& v) {
  scenario(o, text(v, key, "a scenario name"), shown(v));
}

void applyMap(AppOptions& o, const std::string& key, const json& v) {
  if (v.is_object() || (v.is_string() && v.get<std::string>().find('\n') != std::string::npos)) {
    o.map = v;  // a map of the caller's own (JS API): resolved with start and goal
    o.given.insert("map");
    return;
  }
  const std::string name = text(v, key, "a bundled map name, Moving AI map text or a map object");
  const std::string id = name.rfind("map:", 0) == 0 ? name : "map:" + name;
  if (resolveScenarioId(id).empty())
    throw Problem{"map: no bundled map " + shown(v), ", showing '" + AppOptions().scenario + "'"};
  scenario(o, id, shown(v));
}

void applyCosts(AppOptions& o, const std::string&, const json& v) {
  json c = v;
  if (v.is_string()) {  // from the URL: the JSON text
    try {
      c = io::parseJson(v.get<std::string>(), "costs");
    } catch (const std::exception& e) {
      throw Problem{std::string("costs: ") + e.what(), ", using the scenario's"};
    }
  }
  if (!c.is_array() && !c.is_object())
    throw Problem{"costs " + shown(v) + " is neither an array of {rect, cost} regions nor {regions: [...]}",
                  ", using the scenario's"};
  o.costs = std::move(c);
  o.given.insert("costs");
}

void applyEnd(AppOptions& o, const std::string& key, const json& v) {
  (key == "start" ? o.start : o.goal) = cell(v, key);
  o.given.insert(key);
}

/// "compare" given as an algo or a mode: the comparison table.
void compareAll(AppOptions& o) {
  o.compare = true;
  o.given.insert("compare");
}

void applyAlgo(AppOptions& o, const std::string&, const json& v) {
  const Problem bad{"unknown algo " + shown(v) + " (" + algorithmList() + ")", ", using '" + AppOptions().algo + "'"};
  if (!v.is_string()) throw bad;
  if (lower(v.get<std::string>()) == "compare") return compareAll(o);
  const AlgorithmEntry* a = findAlgorithm(v.get<std::string>());
  if (a == nullptr) throw bad;
  o.algo = a->paperMode ? std::string(algorithmName(a->algorithm)) : a->id;
  o.given.insert("algo");
  if (a->paperMode) {
    o.mode = "paper";
    o.given.insert("mode");
  }
}

void applyMode(AppOptions& o, const std::string&, const json& v) {
  const ParameterInfo& p = *findParameter("mode");
  std::string choices;
  for (std::string_view c : p.choices) choices += (choices.empty() ? "" : ", ") + std::string(c);
  const Problem bad{"unknown mode " + shown(v) + " (" + choices + ")", ", using the scenario's"};
  if (!v.is_string()) throw bad;
  const std::string m = lower(v.get<std::string>());
  if (m == "compare") return compareAll(o);
  if (std::find(p.choices.begin(), p.choices.end(), m) == p.choices.end()) throw bad;
  o.mode = m;
  o.given.insert("mode");
}

void applyAutoplay(AppOptions& o, const std::string& key, const json& v) {
  o.autoplay = boolean(v, key, ", using 1");
  o.given.insert("autoplay");
}

void applySpeed(AppOptions& o, const std::string&, const json& v) {
  if (v.is_string() && lower(v.get<std::string>()) == "max") {
    o.speedMax = true;
  } else {
    const auto d = number(v);
    if (!d || !std::isfinite(*d) || *d <= 0.0 || *d > kMaxSpeed)
      throw Problem{"speed " + shown(v) + " is not a positive number or 'max'",
                    ", using " + std::to_string(int(AppOptions().speed))};
    o.speed = *d;
    o.speedMax = false;
  }
  o.given.insert("speed");
}

void applyUi(AppOptions& o, const std::string&, const json& v) {
  const std::string u = v.is_string() ? lower(v.get<std::string>()) : std::string();
  if (u != "full" && u != "minimal") throw Problem{"ui " + shown(v) + " is not full or minimal", ", using full"};
  o.minimalUi = u == "minimal";
  o.given.insert("ui");
}

/// The 0/1 switches: compare, bench, path, events, simulate.
void applySwitch(AppOptions& o, const std::string& key, const json& v) {
  bool& flag = key == "compare"  ? o.compare
               : key == "bench"  ? o.bench
               : key == "path"   ? o.path
               : key == "events" ? o.events
                                 : o.simulate;
  flag = boolean(v, key, "");
  o.given.insert(key);
}

void applyTimeLimit(AppOptions& o, const std::string& key, const json& v) {
  const auto d = number(v);
  if (!d || !std::isfinite(*d) || *d <= 0.0 || *d > kMaxTimeLimitMs)
    throw Problem{
        "time_limit_ms " + shown(v) + " is not a number of milliseconds in (0, " + std::to_string(int(kMaxTimeLimitMs)) + "]",
        ", using " + std::to_string(int(AppOptions().timeLimitMs))};
  o.timeLimitMs = *d;
  o.given.insert(key);
}

void applyLayers(AppOptions& o, const std::string& key, const json& v) {
  try {
    o.layers = parseLayers(text(v, key, "a layer list"));
  } catch (const std::invalid_argument& e) {
    throw Problem{e.what(), ", using the default"};
  }
  o.given.insert("layers");
}

void applyParameters(AppOptions& o, const std::string&, const json& v) {
  if (!v.is_object()) throw Problem{"parameters: " + shown(v) + " is not an object", ""};
  for (auto it = v.begin(); it != v.end(); ++it) {
    const ParameterInfo* p = findParameter(it.key());
    if (p == nullptr) throw Problem{"unknown parameter " + shownKey(it.key()), ""};
    parameter(o, *p, *it);
  }
}

/// One option of the page (URL parameter, JS API key) and the desktop demo (--NAME): the one list
/// behind apply() and optionsHelp(). Every planner parameter is an option too (by its CLI name).
struct OptionEntry {
  std::vector<std::string_view> names;  ///< the first is the one the help shows; the rest are aliases
  std::string_view value;               ///< what the value looks like, for the help
  void (*apply)(AppOptions&, const std::string& key, const json& value);  ///< throws Problem
  std::string help;
};

// "astar, jps, ..., or compare": the picker's ids (the planner registry's order).
std::string algoHelp() {
  std::string ids;
  for (const AlgorithmEntry& a : algorithmEntries()) ids += a.id + ", ";
  return ids + "or compare";
}

const std::vector<OptionEntry>& optionTable() {
  static const std::vector<OptionEntry> table = {
      {{"scenario"}, "NAME", applyScenario, "case1, case2, ... or map:NAME for a bundled Moving AI map"},
      {{"map"}, "NAME", applyMap, "a bundled Moving AI map (the JS API: its text or a map object too)"},
      {{"costs"}, "JSON", applyCosts, "terrain cost regions: [{rect: [x0, y0, x1, y1], cost}, ...] or {regions: [...]}"},
      {{"start"}, "X,Y", applyEnd, "the query's start cell"},
      {{"goal"}, "X,Y", applyEnd, "the query's goal cell"},
      {{"algo", "algorithm"}, "NAME", applyAlgo, algoHelp()},
      {{"mode"}, "robust|paper", applyMode, "fusion manager mode (compare: the comparison table)"},
      {{"autoplay", "play"}, "0|1", applyAutoplay, "start the run at once"},
      {{"speed"}, "N|max", applySpeed, "APF steps per frame (A*: 50x as many expansions), or max"},
      {{"ui"}, "full|minimal", applyUi, "the control panels, or the map alone"},
      {{"layers"}, "LIST", applyLayers, "total,arrows,search,path,markers,basin,raw,legend,cost,steps (or none, all)"},
      {{"compare"}, "0|1", applySwitch, "run every algorithm and show the comparison table"},
      {{"bench"}, "0|1", applySwitch, "rebuild the heat map every frame (frame-time figures)"},
      {{"simulate"}, "0|1", applySwitch, "drive the robot among the moving obstacles"},
      {{"path"}, "0|1", applySwitch, "plan(): include the path in the answer"},
      {{"events"}, "0|1", applySwitch, "plan(): include the events in the answer"},
      {{"time_limit_ms"}, "MS", applyTimeLimit, "plan(): stop with an error after this long"},
      {{"parameters"}, "{NAME: VALUE}", applyParameters, "JS API: planner parameters as an object"},
  };
  return table;
}

const OptionEntry* findOption(const std::string& key) {
  for (const OptionEntry& entry : optionTable())
    if (std::find(entry.names.begin(), entry.names.end(), key) != entry.names.end()) return &entry;
  return nullptr;
}

/// Applies one option; throws Problem for a bad value (the option is then left as it was).
void apply(AppOptions& o, const std::string& key, const json& v) {
  if (const OptionEntry* entry = findOption(key)) return entry->apply(o, key, v);
  if (const ParameterInfo* p = findParameter(key)) return parameter(o, *p, v);
  throw Problem{"unknown parameter " + shownKey(key), " ignored", true};
}

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string urlDecode(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && i + 2 < s.size() && hexValue(s[i + 1]) >= 0 && hexValue(s[i + 2]) >= 0) {
      out += char(hexValue(s[i + 1]) * 16 + hexValue(s[i + 2]));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace

std::string messageLine(std::string_view text) {
  // nlohmann-json replaces what is not UTF-8 with U+FFFD when it writes; reading that back gives
  // the text as valid UTF-8.
  std::string line = json::parse(json(std::string(text)).dump(-1, ' ', false, json::error_handler_t::replace)).get<std::string>();
  for (char& c : line)
    if (static_cast<unsigned char>(c) < 32 || c == 127) c = '?';
  if (line.size() > kMaxMessageBytes) line = std::string(prefixAtCharacter(line, kMaxMessageBytes - 3)) + "...";
  return line;
}

std::string optionsHelp(std::string_view flagPrefix) {
  std::string text;
  for (const OptionEntry& entry : optionTable()) {
    std::string usage = "  " + std::string(flagPrefix) + std::string(entry.names.front()) + " " + std::string(entry.value);
    usage.resize(std::max<std::size_t>(usage.size() + 1, 28), ' ');
    text += usage + entry.help + "\n";
  }
  std::string usage = "  " + std::string(flagPrefix) + "NAME VALUE";
  usage.resize(28, ' ');
  return text + usage + "any planner parameter by its CLI flag name (fieldstar plan --help)\n";
}

std::string queryEscape(const std::string& v) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (char c : v) {
    if (c == '%' || c == '&' || c == '+' || c == '=' || c == '#') {
      out += '%';
      out += hex[(static_cast<unsigned char>(c) >> 4) & 15];
      out += hex[static_cast<unsigned char>(c) & 15];
    } else {
      out += c;
    }
  }
  return out;
}

std::string_view fieldLayerName(FieldLayer layer) {
  switch (layer) {
    case FieldLayer::None: return "none";
    case FieldLayer::Attractive: return "attractive";
    case FieldLayer::Repulsive: return "repulsive";
    case FieldLayer::Total: return "total";
  }
  return "total";
}

std::string layersToString(const Layers& l) {
  std::string s(fieldLayerName(l.field));
  if (l.arrows) s += ",arrows";
  if (l.search) s += ",search";
  if (l.path) s += ",path";
  if (l.markers) s += ",markers";
  if (l.basin) s += ",basin";
  if (l.raw) s += ",raw";
  if (l.legend) s += ",legend";
  if (l.cost) s += ",cost";
  if (l.steps) s += ",steps";
  return s;
}

Layers parseLayers(std::string_view raw) {
  Layers l;
  l.field = FieldLayer::None;
  l.arrows = l.search = l.path = l.markers = l.basin = l.raw = l.legend = false;
  bool any = false;
  const std::string v = lower(std::string(raw));
  std::size_t pos = 0;
  while (pos <= v.size()) {
    std::size_t comma = v.find_first_of(",; ", pos);
    if (comma == std::string::npos) comma = v.size();
    const std::string item = v.substr(pos, comma - pos);
    pos = comma + 1;
    if (item.empty()) continue;
    any = true;
    if (item == "total" || item == "field") l.field = FieldLayer::Total;
    else if (item == "attractive") l.field = FieldLayer::Attractive;
    else if (item == "repulsive") l.field = FieldLayer::Repulsive;
    else if (item == "none") l.field = FieldLayer::None;
    else if (item == "arrows" || item == "gradient") l.arrows = true;
    else if (item == "search") l.search = true;
    else if (item == "path") l.path = true;
    else if (item == "markers") l.markers = true;
    else if (item == "basin") l.basin = true;
    else if (item == "raw") l.raw = true;
    else if (item == "legend") l.legend = true;
    else if (item == "cost" || item == "costs") l.cost = true;
    else if (item == "steps") l.steps = true;
    else if (item == "all") {
      l.field = FieldLayer::Total;
      l.arrows = l.search = l.path = l.markers = l.basin = l.raw = l.legend = l.steps = true;
    } else
      throw std::invalid_argument(
          "unknown layer " + shown(item) +
          " (total, attractive, repulsive, none, arrows, search, path, markers, basin, raw, legend, cost, steps)");
  }
  if (!any) throw std::invalid_argument("layers " + shown(std::string(raw)) + " names no layer");
  return l;
}

std::vector<std::string> scenarioIds() {
  std::vector<std::string> ids = assets::scenarioNames();
  for (const std::string& m : assets::mapNames()) ids.push_back("map:" + m);
  return ids;
}

std::string resolveScenarioId(std::string_view rawName) {
  std::string name(rawName);
  if (name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0) name.resize(name.size() - 5);
  if (name.rfind("scenarios/", 0) == 0) name = name.substr(10);
  if (name.rfind("maps/", 0) == 0) name = "map:" + name.substr(5);
  if (name.size() > 4 && name.compare(name.size() - 4, 4, ".map") == 0) {
    name.resize(name.size() - 4);
    if (name.rfind("map:", 0) != 0) name = "map:" + name;
  }
  const auto scenarios = assets::scenarioNames();
  const auto maps = assets::mapNames();
  if (name.rfind("map:", 0) == 0) {
    const std::string stem = name.substr(4);
    return std::find(maps.begin(), maps.end(), stem) != maps.end() ? name : std::string();
  }
  if (std::find(scenarios.begin(), scenarios.end(), name) != scenarios.end()) return name;
  if (std::find(maps.begin(), maps.end(), name) != maps.end()) return "map:" + name;
  return {};
}

AppOptions parseQuery(std::string_view query) {
  AppOptions o;
  if (!query.empty() && query.front() == '?') query.remove_prefix(1);
  std::size_t pos = 0;
  while (pos < query.size()) {
    std::size_t amp = query.find('&', pos);
    if (amp == std::string_view::npos) amp = query.size();
    const std::string_view pair = query.substr(pos, amp - pos);
    pos = amp + 1;
    if (pair.empty()) continue;
    const std::size_t eq = pair.find('=');
    const std::string key = lower(urlDecode(pair.substr(0, eq)));
    const std::string value = eq == std::string_view::npos ? std::string() : urlDecode(pair.substr(eq + 1));
    try {
      apply(o, key, json(value));
    } catch (const Problem& p) {
      o.notices.push_back(messageLine(p.message + p.fallback));
    }
  }
  return o;
}

AppOptions parseArguments(const std::vector<std::string>& args) {
  std::string query;
  auto add = [&](const std::string& k, const std::string& v) {
    if (!query.empty()) query += '&';
    query += queryEscape(k) + "=" + queryEscape(v);
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) == 0) {
      std::string key = a.substr(2);
      const std::size_t eq = key.find('=');
      if (eq != std::string::npos) {
        add(key.substr(0, eq), key.substr(eq + 1));
      } else if (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) {
        add(key, args[++i]);
      } else {
        add(key, "1");
      }
    } else if (!a.empty()) {
      if (!query.empty()) query += '&';
      query += a.front() == '?' ? a.substr(1) : a;
    }
  }
  return parseQuery(query);
}

AppOptions parseOptionsJson(std::string_view text) {
  json root = json::object();
  if (!text.empty()) {
    try {
      root = io::parseJson(text, "options");  // bounded nesting, like every JSON reader here
    } catch (const std::exception& e) {
      throw std::invalid_argument(messageLine(e.what()));
    }
  }
  if (!root.is_object()) throw std::invalid_argument("options: expected an object, got " + shown(root));
  AppOptions o;
  for (auto it = root.begin(); it != root.end(); ++it) {
    try {
      apply(o, it.key(), *it);
    } catch (const Problem& p) {
      if (p.unknownKey) throw std::invalid_argument("options: unknown key " + shownKey(it.key()));
      throw std::invalid_argument(messageLine(p.message));
    }
  }
  return o;
}

}  // namespace fieldstar::app
