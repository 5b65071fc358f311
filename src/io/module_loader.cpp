#include "io/module_loader.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <vector>

namespace orogen::io {
namespace fs = std::filesystem;

LoadedModule loadModule(const char* fileName, const char* entry, int version, const char* buildPath,
                        const std::string& what) {
  LoadedModule l;
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path() / fileName);
    candidates.push_back(exe.parent_path().parent_path() / "lib" / "orogen" / fileName);
  }
  if (buildPath) candidates.emplace_back(buildPath);
  std::string tried;
  for (const fs::path& c : candidates) {
    if (!fs::exists(c, ec)) {
      tried += (tried.empty() ? "" : ", ") + c.string();
      continue;
    }
    void* handle = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = ::dlerror();
      l.error = "cannot load " + c.string() + ": " + (why ? why : "?");
      continue;
    }
    using Fn = const void* (*)();
    auto fn = reinterpret_cast<Fn>(::dlsym(handle, entry));
    const void* api = fn ? fn() : nullptr;
    if (!api || *static_cast<const int*>(api) != version) {
      l.error = c.string() + " is not a matching Orogen " + what + " module (rebuild Orogen)";
      continue;
    }
    l.api = api;
    return l;
  }
  if (l.error.empty()) l.error = "the " + what + " module " + fileName + " is missing (looked in: " + tried + ")";
  return l;
}

}  // namespace orogen::io
