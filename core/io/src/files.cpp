// fieldstar::io: file access (the only place that opens files). Files are opened without
// blocking (a FIFO must not hang the open) and anything but a regular file is refused by name.
#include "fieldstar/io/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

namespace fieldstar::io {

namespace {
struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};
}  // namespace

std::string readFile(const std::string& path, std::size_t maxBytes) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer for ever.
  const FileDescriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)};
  if (file.fd < 0) throw ReadError(path, 0, std::string("cannot open file: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) throw ReadError(path, 0, std::string("cannot read file: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw ReadError(path, 0, "is a directory");
  if (!S_ISREG(st.st_mode)) throw ReadError(path, 0, "is not a regular file");
  if (st.st_size < 0 || std::uint64_t(st.st_size) > maxBytes)
    throw ReadError(
        path, 0, "file of " + std::to_string(st.st_size) + " bytes exceeds the limit of " + std::to_string(maxBytes) + " bytes");
  // Read what fstat announced (a file that grows meanwhile is cut there, one that shrinks ends early).
  std::string data(std::size_t(st.st_size), '\0');
  std::size_t got = 0;
  while (got < data.size()) {
    const ssize_t n = ::read(file.fd, data.data() + got, data.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw ReadError(path, 0, std::string("read error: ") + std::strerror(errno));
    if (n == 0) break;
    got += std::size_t(n);
  }
  data.resize(got);
  return data;
}

OccupancyGrid loadMap(const std::string& path, const ReadLimits& limits) {
  return parseMapFile(readFile(path, limits.maxFileBytes), path, limits);
}

Scenario loadScenarioFile(const std::string& path, const ReadLimits& limits) {
  const std::string text = readFile(path, std::min(limits.maxFileBytes, std::size_t(64) << 20));
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  // A map file that cannot be read throws its own ReadError ("maps/x.map: is a directory"),
  // which parseScenario reports under the scenario's name.
  return parseScenario(
      text, path,
      [&](const std::string& rel) -> std::optional<std::string> {
        return readFile(rel.empty() || rel[0] == '/' ? rel : folder + rel, limits.maxFileBytes);
      },
      limits);
}

}  // namespace fieldstar::io
