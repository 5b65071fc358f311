#include "io/presets.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace orogen::io {
namespace fs = std::filesystem;
namespace {

bool validPresetName(std::string_view name) {
  if (name.empty() || name.size() > 64) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
}

std::vector<fs::path> presetFolders() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("OROGEN_PRESET_DIR"); env && *env) dirs.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "orogen" / "presets");
#ifdef OROGEN_SOURCE_PRESET_DIR
  dirs.emplace_back(OROGEN_SOURCE_PRESET_DIR);
#endif
  return dirs;
}

}  // namespace

std::string_view embeddedPresetXml(std::string_view name) {
  for (const auto& p : detail::embeddedPresets())
    if (name == p.name) return p.xml;
  return {};
}

std::vector<std::string> presetNames() {
  std::vector<std::string> names;
  for (const auto& p : detail::embeddedPresets()) names.emplace_back(p.name);
  for (const fs::path& dir : presetFolders()) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().extension() != ".xml") continue;
      const std::string stem = it->path().stem().string();
      if (validPresetName(stem)) names.push_back(stem);
    }
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

Result<Project> loadPreset(std::string_view name) {
  if (validPresetName(name)) {
    for (const fs::path& dir : presetFolders()) {
      const fs::path file = dir / (std::string(name) + ".xml");
      std::error_code ec;
      if (fs::is_regular_file(file, ec)) return loadProject(file);
    }
    const std::string_view xml = embeddedPresetXml(name);
    if (!xml.empty()) return parseProject(xml, "presets/" + std::string(name) + ".xml (built in)");
  }
  std::string known;
  for (const auto& n : presetNames()) known += (known.empty() ? "" : ", ") + n;
  return Error::usage("unknown preset '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace orogen::io
