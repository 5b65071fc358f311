#include "core/system_memory.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#if defined(__linux__)
#include <sys/resource.h>
#endif

namespace orogen {
namespace {

// "Key:   123 kB" lines of a /proc file: the value in bytes (kB scaled), nullopt if absent.
std::optional<std::uint64_t> procValue(const char* path, const std::string& key) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, key.size(), key) != 0 || line.size() <= key.size() || line[key.size()] != ':') continue;
    std::istringstream rest(line.substr(key.size() + 1));
    std::uint64_t v = 0;
    std::string unit;
    if (!(rest >> v)) return std::nullopt;
    rest >> unit;
    return unit == "kB" ? v * 1024u : v;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> fileNumber(const char* path) {
  std::ifstream in(path);
  std::string text;
  if (!(in >> text) || text == "max") return std::nullopt;
  try {
    return std::stoull(text);
  } catch (...) {
    return std::nullopt;
  }
}

void consider(std::optional<AvailableMemory>& best, std::uint64_t bytes, const char* source) {
  if (!best || bytes < best->bytes) best = AvailableMemory{bytes, source};
}

}  // namespace

std::optional<AvailableMemory> availableMemory() {
  std::optional<AvailableMemory> best;
  if (auto v = procValue("/proc/meminfo", "MemAvailable")) consider(best, *v, "MemAvailable");
  const auto limit = fileNumber("/sys/fs/cgroup/memory.max");
  const auto used = fileNumber("/sys/fs/cgroup/memory.current");
  if (limit && used) consider(best, *limit > *used ? *limit - *used : 0, "the cgroup limit");
#if defined(__linux__)
  const auto rlimit = [&](int resource, const char* statusKey, const char* source) {
    rlimit64 rl{};
    if (getrlimit64(resource, &rl) != 0 || rl.rlim_cur == RLIM64_INFINITY) return;
    const std::uint64_t inUse = procValue("/proc/self/status", statusKey).value_or(0);
    consider(best, rl.rlim_cur > inUse ? rl.rlim_cur - inUse : 0, source);
  };
  rlimit(RLIMIT_AS, "VmSize", "ulimit -v");
  rlimit(RLIMIT_DATA, "VmData", "ulimit -d");
#endif
  return best;
}

std::string formatBytes(std::uint64_t bytes) {
  char buf[32];
  const double mib = double(bytes) / double(1u << 20);
  if (mib >= 1024.0)
    std::snprintf(buf, sizeof buf, "%.1f GiB", mib / 1024.0);
  else
    std::snprintf(buf, sizeof buf, "%.0f MiB", mib);
  return buf;
}

}  // namespace orogen
