// Runs fuzz inputs through a target's LLVMFuzzerTestOneInput without libFuzzer:
//   fieldstar_fuzz_replay_NAME [--mutations N] [--seed S] [--max-len B] [--artifact DIR]
//                              [--only K] FILE_OR_FOLDER...
// First every given file once (folders in sorted order): every build runs the committed corpus
// this way as a regression test. Then, with --mutations, N inputs made from those files by a
// seeded mutator with no coverage feedback (libFuzzer's choices depend on the binary's addresses,
// so its fixed-run mode explores differently from one folder or environment to the next): input
// K depends only on the files, the seed and K, so every machine runs the same inputs and reaches
// the same verdict. A finding aborts; the input that caused it is written to DIR/crash-SEED-K and
// `--only K` runs that input alone. Exit 0 when every input passed.
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

using Bytes = std::vector<std::uint8_t>;

// The input running now, for the signal handler (which may only use async-signal-safe calls).
const std::uint8_t* gCurrentData = nullptr;
std::size_t gCurrentSize = 0;
char gArtifactPath[4096] = "";

void writeCurrentInput(int signal) {
  if (gArtifactPath[0] != '\0' && gCurrentData != nullptr) {
    const int fd = ::open(gArtifactPath, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      std::size_t done = 0;
      while (done < gCurrentSize) {
        const ssize_t n = ::write(fd, gCurrentData + done, gCurrentSize - done);
        if (n <= 0) break;
        done += std::size_t(n);
      }
      ::close(fd);
      const char note[] = "fuzz replay: the failing input was written to ";
      [[maybe_unused]] ssize_t ignored = ::write(2, note, sizeof note - 1);
      ignored = ::write(2, gArtifactPath, std::strlen(gArtifactPath));
      ignored = ::write(2, "\n", 1);
    }
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

// A hang is a finding too: an input still running after this many seconds aborts (the slowest
// input of any target takes well under a second; the margin covers a loaded machine).
constexpr unsigned kHangSeconds = 120;

void onAlarm(int) {
  const char note[] = "fuzz replay: an input ran longer than 120 s (a hang)\n";
  [[maybe_unused]] ssize_t ignored = ::write(2, note, sizeof note - 1);
  writeCurrentInput(SIGABRT);
}

void run(const Bytes& input) {
  gCurrentData = input.data();
  gCurrentSize = input.size();
  ::alarm(kHangSeconds);
  LLVMFuzzerTestOneInput(input.data(), input.size());
  ::alarm(0);
  gCurrentData = nullptr;
}

// Deterministic mutator: std::mt19937_64's output sequence is fixed by the standard, and only its
// raw output is used (the distributions are implementation-defined).
class Mutator {
 public:
  Mutator(const std::vector<Bytes>& seeds, std::uint64_t seed, std::size_t maxLen) : seeds_(seeds), maxLen_(maxLen) {
    rng_.seed(seed);
  }

  // Mutant number k of the sequence: 1 to 5 stacked edits of a corpus file or, half the time, of
  // a recent mutant (a random walk reaches further than single edits).
  Bytes next() {
    Bytes out = (!recent_.empty() && below(2) == 0) ? recent_[below(recent_.size())] : seeds_[below(seeds_.size())];
    const std::size_t edits = 1 + below(5);
    for (std::size_t e = 0; e < edits; ++e) edit(out);
    if (out.size() > maxLen_) out.resize(maxLen_);
    if (recent_.size() < kRecent) recent_.push_back(out);
    else recent_[below(kRecent)] = out;
    return out;
  }

 private:
  static constexpr std::size_t kRecent = 64;

  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : rng_() % n; }

  // Byte values and text tokens that parsers treat specially (numbers at type limits, separators).
  void insertToken(Bytes& b, std::size_t at) {
    static const char* const tokens[] = {"0",
                                         "1",
                                         "-1",
                                         "2",
                                         "255",
                                         "256",
                                         "65535",
                                         "65536",
                                         "2147483647",
                                         "2147483648",
                                         "-2147483649",
                                         "4294967296",
                                         "9223372036854775808",
                                         "1e308",
                                         "1e309",
                                         "-1e308",
                                         "1e-320",
                                         "0.5",
                                         "-0.0",
                                         "nan",
                                         "NaN",
                                         "inf",
                                         "Infinity",
                                         "1e",
                                         ".",
                                         "-",
                                         "+",
                                         "e",
                                         " ",
                                         "\n",
                                         "\r\n",
                                         "\t",
                                         "#",
                                         ",",
                                         ":",
                                         "[",
                                         "]",
                                         "{",
                                         "}",
                                         "\"",
                                         "\\",
                                         "\\u0000",
                                         "null",
                                         "true",
                                         "false",
                                         "@",
                                         "T",
                                         "S",
                                         "W",
                                         "G",
                                         "height",
                                         "width",
                                         "map",
                                         "octile",
                                         "type",
                                         "version 1",
                                         "P2",
                                         "P5"};
    const char* t = tokens[below(sizeof tokens / sizeof tokens[0])];
    b.insert(b.begin() + std::ptrdiff_t(at), t, t + std::strlen(t));
  }

  void edit(Bytes& b) {
    const std::size_t n = b.size();
    switch (below(10)) {
      case 0:  // flip a bit
        if (n) b[below(n)] ^= std::uint8_t(1u << below(8));
        break;
      case 1:  // any byte value
        if (n) b[below(n)] = std::uint8_t(below(256));
        break;
      case 2: {  // a special byte value
        static const std::uint8_t special[] = {0, 1, 0x7f, 0x80, 0xff, '0', '9', ' ', '\n', '-', '.', 'e'};
        if (n) b[below(n)] = special[below(sizeof special)];
        break;
      }
      case 3: {  // insert 1-8 random bytes
        const std::size_t at = below(n + 1), k = 1 + below(8);
        for (std::size_t i = 0; i < k; ++i) b.insert(b.begin() + std::ptrdiff_t(at), std::uint8_t(below(256)));
        break;
      }
      case 4: {  // erase a range
        if (!n) break;
        const std::size_t at = below(n), k = 1 + below(std::min<std::size_t>(n - at, 64));
        b.erase(b.begin() + std::ptrdiff_t(at), b.begin() + std::ptrdiff_t(at + k));
        break;
      }
      case 5: {  // duplicate a range in place
        if (!n) break;
        const std::size_t at = below(n), k = 1 + below(std::min<std::size_t>(n - at, 256));
        const Bytes chunk(b.begin() + std::ptrdiff_t(at), b.begin() + std::ptrdiff_t(at + k));
        b.insert(b.begin() + std::ptrdiff_t(below(b.size() + 1)), chunk.begin(), chunk.end());
        break;
      }
      case 6: {  // splice in a piece of another corpus file (brings its keywords and structure)
        const Bytes& other = seeds_[below(seeds_.size())];
        if (other.empty()) break;
        const std::size_t from = below(other.size()), k = 1 + below(std::min<std::size_t>(other.size() - from, 512));
        const std::size_t at = below(n + 1);
        if (below(2) == 0 && at < n) b.erase(b.begin() + std::ptrdiff_t(at), b.begin() + std::ptrdiff_t(std::min(n, at + k)));
        b.insert(b.begin() + std::ptrdiff_t(std::min(at, b.size())), other.begin() + std::ptrdiff_t(from),
                 other.begin() + std::ptrdiff_t(from + k));
        break;
      }
      case 7:  // a text token
        insertToken(b, below(n + 1));
        break;
      case 8: {  // replace a run of digits with a token (numbers at their limits)
        if (!n) break;
        std::size_t at = below(n);
        while (at < n && !(b[at] >= '0' && b[at] <= '9')) ++at;
        if (at == n) break;
        std::size_t end = at;
        while (end < n && ((b[end] >= '0' && b[end] <= '9') || b[end] == '.' || b[end] == '-')) ++end;
        b.erase(b.begin() + std::ptrdiff_t(at), b.begin() + std::ptrdiff_t(end));
        insertToken(b, at);
        break;
      }
      default: {  // truncate (readers must reject every prefix cleanly)
        if (n) b.resize(below(n));
        break;
      }
    }
  }

  const std::vector<Bytes>& seeds_;
  std::size_t maxLen_;
  std::mt19937_64 rng_;
  std::vector<Bytes> recent_;
};

bool readFile(const std::filesystem::path& p, Bytes& out) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

bool parseCount(const char* text, std::uint64_t& out) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || text[0] == '-') return false;
  out = v;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::uint64_t mutations = 0, seed = 1, maxLen = 8192, only = 0;
  bool onlyGiven = false;
  std::string artifactDir = ".";
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](std::uint64_t& out) {
      if (i + 1 >= argc || !parseCount(argv[i + 1], out)) {
        std::fprintf(stderr, "%s: %s needs a non-negative integer\n", argv[0], arg.c_str());
        std::exit(2);
      }
      ++i;
    };
    if (arg == "--mutations") value(mutations);
    else if (arg == "--seed") value(seed);
    else if (arg == "--max-len") value(maxLen);
    else if (arg == "--only") {
      value(only);
      onlyGiven = true;
    } else if (arg == "--artifact") {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s: --artifact needs a folder\n", argv[0]);
        return 2;
      }
      artifactDir = argv[++i];
    } else if (arg.rfind("--", 0) == 0) {
      std::fprintf(stderr, "%s: unknown option '%s'\n", argv[0], arg.c_str());
      return 2;
    } else {
      const fs::path p(arg);
      if (fs::is_directory(p)) {
        std::vector<fs::path> files;
        for (const auto& entry : fs::directory_iterator(p))
          if (entry.is_regular_file()) files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        inputs.insert(inputs.end(), files.begin(), files.end());
      } else {
        inputs.push_back(p);
      }
    }
  }
  if (inputs.empty()) {
    std::fprintf(stderr, "usage: %s [--mutations N] [--seed S] FILE_OR_FOLDER... (no input found)\n", argv[0]);
    return 2;
  }
  std::vector<Bytes> seeds(inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (!readFile(inputs[i], seeds[i])) {
      std::fprintf(stderr, "%s: cannot open\n", inputs[i].c_str());
      return 2;
    }
  }
  // ASan reports a crash itself and then aborts (abort_on_error=1), which lands here; a handler
  // of our own for SIGSEGV would run instead of its report. Without ASan we take them all.
  std::signal(SIGABRT, writeCurrentInput);
  if (!kAddressSanitizer)
    for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(s, writeCurrentInput);
  std::signal(SIGALRM, onAlarm);

  if (!onlyGiven) {
    std::snprintf(gArtifactPath, sizeof gArtifactPath, "%s/crash-corpus", artifactDir.c_str());
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      std::fprintf(stderr, "replay %s (%zu bytes)\n", inputs[i].c_str(), seeds[i].size());
      run(seeds[i]);
    }
    std::printf("%zu inputs replayed, no finding\n", inputs.size());
  }
  if (mutations == 0 && !onlyGiven) return 0;

  Mutator mutator(seeds, seed, std::size_t(maxLen));
  const std::uint64_t last = onlyGiven ? only : mutations;
  // FNV-1a over every mutant: two machines that print the same digest ran the same inputs.
  std::uint64_t digest = 1469598103934665603ull;
  for (std::uint64_t k = 1; k <= last; ++k) {
    const Bytes input = mutator.next();
    for (std::uint8_t byte : input) digest = (digest ^ byte) * 1099511628211ull;
    digest = (digest ^ 0xffu) * 1099511628211ull;  // input boundary
    if (onlyGiven && k != only) continue;
    std::snprintf(gArtifactPath, sizeof gArtifactPath, "%s/crash-%llu-%llu", artifactDir.c_str(),
                  static_cast<unsigned long long>(seed), static_cast<unsigned long long>(k));
    if (onlyGiven)
      std::fprintf(stderr, "mutation %llu of seed %llu (%zu bytes)\n", static_cast<unsigned long long>(k),
                   static_cast<unsigned long long>(seed), input.size());
    run(input);
  }
  if (onlyGiven) std::printf("mutation %llu passed\n", static_cast<unsigned long long>(only));
  else
    std::printf("%llu mutations of seed %llu (inputs digest %016llx), no finding\n", static_cast<unsigned long long>(mutations),
                static_cast<unsigned long long>(seed), static_cast<unsigned long long>(digest));
  return 0;
}
