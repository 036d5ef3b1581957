// fieldstar demo: URL / command-line options.
#include "options.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/world.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace fieldstar::app {

namespace {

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

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool parseBool(const std::string& v, bool& out) {
  const std::string s = lower(v);
  if (s == "1" || s == "true" || s == "yes" || s == "on" || s.empty()) { out = true; return true; }
  if (s == "0" || s == "false" || s == "no" || s == "off") { out = false; return true; }
  return false;
}

/// A readable, bounded echo of a user value for notices.
std::string quoted(const std::string& v) {
  std::string s = v.size() > 40 ? v.substr(0, 40) + "..." : v;
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32) c = '?';
  return "'" + s + "'";
}

void apply(AppOptions& o, const std::string& rawKey, const std::string& value) {
  const std::string key = lower(rawKey);
  const AppOptions defaults;
  if (key == "scenario" || key == "map") {
    const std::string id = resolveScenarioId(key == "map" && value.rfind("map:", 0) != 0 ? "map:" + value : value);
    if (id.empty()) {
      o.notices.push_back("unknown scenario " + quoted(value) + ", showing '" + defaults.scenario + "'");
      o.scenario = defaults.scenario;
    } else {
      o.scenario = id;
    }
  } else if (key == "algo" || key == "algorithm") {
    std::string v = lower(value);
    if (v == "a*" || v == "a-star") v = "astar";
    if (v == "modified_apf" || v == "mapf") v = "modified-apf";
    if (v == "hybrid-paper") {
      o.algo = "hybrid";
      o.mode = "paper";
      return;
    }
    if (v == "compare") {
      o.compare = true;
      return;
    }
    const auto a = parseAlgorithm(v);
    if (!a || *a == Algorithm::ModifiedAStar) {
      o.notices.push_back("unknown algo " + quoted(value) + " (astar, theta, jps, apf, modified-apf, hybrid), using '" +
                          defaults.algo + "'");
      o.algo = defaults.algo;
    } else {
      o.algo = std::string(algorithmName(*a));
    }
  } else if (key == "mode") {
    const std::string v = lower(value);
    if (v == "robust" || v == "paper") o.mode = v;
    else if (v == "compare") o.compare = true;
    else o.notices.push_back("unknown mode " + quoted(value) + " (robust, paper), using the scenario's");
  } else if (key == "autoplay") {
    if (!parseBool(value, o.autoplay)) {
      o.notices.push_back("autoplay " + quoted(value) + " is not 1 or 0, using 1");
      o.autoplay = defaults.autoplay;
    }
  } else if (key == "speed") {
    const std::string v = lower(value);
    if (v == "max") {
      o.speedMax = true;
      return;
    }
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (v.empty() || end == nullptr || *end != '\0' || !std::isfinite(d) || d <= 0.0 || d > 1e7) {
      o.notices.push_back("speed " + quoted(value) + " is not a positive number or 'max', using " +
                          std::to_string(int(defaults.speed)));
      o.speed = defaults.speed;
      o.speedMax = false;
    } else {
      o.speed = d;
      o.speedMax = false;
    }
  } else if (key == "ui") {
    const std::string v = lower(value);
    if (v == "full") o.minimalUi = false;
    else if (v == "minimal") o.minimalUi = true;
    else o.notices.push_back("ui " + quoted(value) + " is not full or minimal, using full");
  } else if (key == "compare") {
    if (!parseBool(value, o.compare)) o.notices.push_back("compare " + quoted(value) + " is not 1 or 0");
  } else if (key == "bench") {
    if (!parseBool(value, o.bench)) o.notices.push_back("bench " + quoted(value) + " is not 1 or 0");
  } else if (key == "layers") {
    Layers l;
    l.field = FieldLayer::None;
    l.arrows = l.search = l.path = l.markers = l.legend = false;
    bool any = false;
    std::size_t pos = 0;
    const std::string v = lower(value);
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
      else if (item == "legend") l.legend = true;
      else if (item == "all") { l.field = FieldLayer::Total; l.arrows = l.search = l.path = l.markers = l.legend = true; }
      else o.notices.push_back("unknown layer " + quoted(item) +
                               " (total, attractive, repulsive, none, arrows, search, path, markers, legend)");
    }
    if (!any) {
      o.notices.push_back("layers " + quoted(value) + " names no layer, using the default");
      o.layers = defaults.layers;
    } else {
      o.layers = l;
    }
  } else {
    o.notices.push_back("unknown parameter " + quoted(rawKey) + " ignored");
  }
}

}  // namespace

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
  if (l.legend) s += ",legend";
  return s;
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
    const std::string key = urlDecode(pair.substr(0, eq));
    const std::string value = eq == std::string_view::npos ? std::string() : urlDecode(pair.substr(eq + 1));
    apply(o, key, value);
  }
  return o;
}

AppOptions parseArguments(const std::vector<std::string>& args) {
  std::string query;
  auto encode = [](const std::string& v) {
    std::string out;
    for (char c : v) {
      if (c == '%' || c == '&' || c == '+' || c == '=' || c == '#') {
        const char* hex = "0123456789ABCDEF";
        out += '%';
        out += hex[(static_cast<unsigned char>(c) >> 4) & 15];
        out += hex[static_cast<unsigned char>(c) & 15];
      } else {
        out += c;
      }
    }
    return out;
  };
  auto add = [&](const std::string& k, const std::string& v) {
    if (!query.empty()) query += '&';
    query += encode(k) + "=" + encode(v);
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

}  // namespace fieldstar::app
