// fieldstar::io: file access (the only place that opens files).
#include "fieldstar/io/files.hpp"

#include <fstream>
#include <sstream>

namespace fieldstar::io {

std::string readFile(const std::string& path, std::size_t maxBytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReadError(path, 0, "cannot open file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw ReadError(path, 0, "cannot read file (not a regular file?)");
  if (std::size_t(size) > maxBytes)
    throw ReadError(path, 0, "file of " + std::to_string(size) + " bytes exceeds the limit of " + std::to_string(maxBytes));
  in.seekg(0, std::ios::beg);
  std::string data(std::size_t(size), '\0');
  if (size > 0 && !in.read(data.data(), size)) throw ReadError(path, 0, "read error");
  return data;
}

OccupancyGrid loadMap(const std::string& path, const ReadLimits& limits) {
  return parseMapFile(readFile(path), path, limits);
}

Scenario loadScenarioFile(const std::string& path, const ReadLimits& limits) {
  const std::string text = readFile(path, std::size_t(64) << 20);
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  return parseScenario(text, path,
                       [&](const std::string& rel) -> std::optional<std::string> {
                         try {
                           return readFile(rel.empty() || rel[0] == '/' ? rel : folder + rel);
                         } catch (const ReadError&) {
                           return std::nullopt;
                         }
                       },
                       limits);
}

}  // namespace fieldstar::io
