// fieldstar::assets: lookup over the generated table.
#include "fieldstar/assets.hpp"

#include <algorithm>

namespace fieldstar::assets {

const std::vector<Asset>& all() { return detail::table(); }

std::optional<std::string_view> find(std::string_view path) {
  for (const Asset& a : all())
    if (a.path == path) return a.content;
  return std::nullopt;
}

namespace {
std::vector<std::string> stems(std::string_view folder, std::string_view suffix) {
  std::vector<std::string> out;
  for (const Asset& a : all()) {
    const std::string_view p = a.path;
    if (p.size() > folder.size() + suffix.size() && p.substr(0, folder.size()) == folder &&
        p.substr(p.size() - suffix.size()) == suffix && p.find('/', folder.size()) == std::string_view::npos)
      out.emplace_back(p.substr(folder.size(), p.size() - folder.size() - suffix.size()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

// "scenarios/../maps/x.map" -> "maps/x.map"
std::string normalise(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t i = 0;
  while (i <= path.size()) {
    std::size_t j = path.find('/', i);
    if (j == std::string::npos) j = path.size();
    const std::string part = path.substr(i, j - i);
    if (part == "..") {
      if (!parts.empty()) parts.pop_back();
    } else if (!part.empty() && part != ".") {
      parts.push_back(part);
    }
    i = j + 1;
  }
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : "/") + p;
  return out;
}
}  // namespace

std::vector<std::string> scenarioNames() { return stems("scenarios/", ".json"); }
std::vector<std::string> mapNames() {
  auto names = stems("maps/", ".map");
  return names;
}

io::Resolver resolver() {
  return [](const std::string& rel) -> std::optional<std::string> {
    const auto hit = find(normalise("scenarios/" + rel));
    if (!hit) return std::nullopt;
    return std::string(*hit);
  };
}

io::Scenario loadScenario(const std::string& name, const io::ReadLimits& limits) {
  const std::string path = "scenarios/" + name + ".json";
  const auto text = find(path);
  if (!text) {
    std::string known;
    for (const auto& n : scenarioNames()) known += (known.empty() ? "" : ", ") + n;
    throw io::ReadError(name, 0, "unknown scenario (built-in scenarios: " + known + ")");
  }
  return io::parseScenario(*text, "assets/" + path, resolver(), limits);
}

}  // namespace fieldstar::assets
