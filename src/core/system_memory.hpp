// How much memory this process may still use: the least of what the machine has free (MemAvailable), what
// its cgroup allows (memory.max less memory.current, cgroup v2), and its address-space and data limits
// (RLIMIT_AS, RLIMIT_DATA, less what it uses). For refusing work that would not fit before it starts, instead
// of being killed by the OOM killer halfway through.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace orogen {

struct AvailableMemory {
  std::uint64_t bytes = 0;
  std::string source;  // which limit it is: "MemAvailable", "the cgroup limit", "ulimit -v", "ulimit -d"
};

// nullopt where nothing is known (no /proc/meminfo).
std::optional<AvailableMemory> availableMemory();

// "1.5 GiB", "640 MiB": one decimal above 1 GiB, whole MiB below.
std::string formatBytes(std::uint64_t bytes);

}  // namespace orogen
