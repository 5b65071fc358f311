#include "ui/editor_settings.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include "io/atomic_file.hpp"

namespace fs = std::filesystem;

namespace orogen::ui {

fs::path configDir() {
  if (const char* d = std::getenv("OROGEN_CONFIG_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return fs::path(x) / "orogen";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".config" / "orogen";
  return fs::path(".orogen");
}

void EditorSettings::addRecent(const fs::path& path) {
  std::error_code ec;
  fs::path abs = fs::absolute(path, ec);
  if (ec) abs = path;
  abs = abs.lexically_normal();
  const std::string s = abs.string();
  removeRecent(s);
  recentFiles.insert(recentFiles.begin(), s);
  if (recentFiles.size() > kMaxRecent) recentFiles.resize(kMaxRecent);
  lastFolder = abs.parent_path().string();
}

void EditorSettings::removeRecent(const std::string& path) {
  recentFiles.erase(std::remove(recentFiles.begin(), recentFiles.end(), path), recentFiles.end());
}

EditorSettings EditorSettings::load(const fs::path& file) {
  EditorSettings s;
  std::ifstream in(file);
  if (!in) return s;
  std::string line;
  const auto toInt = [](const std::string& v, int lo, int hi, int fallback) {
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || n < lo || n > hi) return fallback;
    return int(n);
  };
  // A finite number, all of `v`; else `fallback` (sanitized() then clamps it to its range).
  const auto toFloat = [](const std::string& v, float fallback) {
    float f = 0.0f;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), f);
    return ec == std::errc() && end == v.data() + v.size() && std::isfinite(f) ? f : fallback;
  };
  const auto toDouble = [](const std::string& v, double fallback) {
    double f = 0.0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), f);
    return ec == std::errc() && end == v.data() + v.size() && std::isfinite(f) ? f : fallback;
  };
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq == std::string::npos || line.starts_with('#')) continue;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "window_width") s.windowWidth = toInt(value, 200, 16384, s.windowWidth);
    else if (key == "window_height") s.windowHeight = toInt(value, 150, 16384, s.windowHeight);
    else if (key == "vsync") s.vsync = value != "0";
    else if (key == "recent" && !value.empty() && s.recentFiles.size() < kMaxRecent) s.recentFiles.push_back(value);
    else if (key == "last_folder") s.lastFolder = value;
    else if (key == "history_max_entries") s.historyMaxEntries = toInt(value, 1, 100000, s.historyMaxEntries);
    else if (key == "history_disk_mb") s.historyDiskMiB = toInt(value, 1, 1 << 20, s.historyDiskMiB);
    else if (key == "history_cache_mb") s.historyCacheMiB = toInt(value, 0, 1 << 20, s.historyCacheMiB);
    else if (key == "layout_sidebar_width") s.layout.sidebarWidth = toFloat(value, s.layout.sidebarWidth);
    else if (key == "layout_graph_fraction") s.layout.graphFraction = toFloat(value, s.layout.graphFraction);
    else if (key == "layout_graph" && (value == "0" || value == "1")) s.layout.graphVisible = value == "1";
    else if (key == "layout_graph_place") (void)parseGraphPlace(value, s.layout.graphPlace);
    else if (key == "brush_sculpt" || key == "brush_paint") {
      if (const auto b = sculpt::brushFromName(value)) (key == "brush_sculpt" ? s.brush.sculptBrush : s.brush.paintBrush) = *b;
    } else if (key == "brush_radius_m") s.brush.radiusMetres = toDouble(value, s.brush.radiusMetres);
    else if (key == "brush_falloff") s.brush.falloff = toDouble(value, s.brush.falloff);
    else if (key == "brush_strength_m") s.brush.heightMetres = toDouble(value, s.brush.heightMetres);
    else if (key == "brush_amount") s.brush.amount = toDouble(value, s.brush.amount);
    else if (key == "brush_flatten_typed" && (value == "0" || value == "1")) s.brush.typedHeight = value == "1";
    else if (key == "brush_flatten_m") s.brush.flattenHeight = toDouble(value, s.brush.flattenHeight);
    else if (key == "brush_low") s.brush.low = toDouble(value, s.brush.low);
    else if (key == "brush_high") s.brush.high = toDouble(value, s.brush.high);
  }
  s.layout = sanitized(s.layout);
  s.brush = sanitized(s.brush);
  return s;
}

Status EditorSettings::save(const fs::path& file) const {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec) return Error("cannot create folder '" + file.parent_path().string() + "': " + ec.message());
  return io::writeFileAtomically(file, [&](std::ostream& out) -> Status {
    out << "# Orogen editor settings\n";
    out << "window_width=" << windowWidth << "\nwindow_height=" << windowHeight << "\n";
    out << "vsync=" << (vsync ? 1 : 0) << "\n";
    out << "last_folder=" << lastFolder << "\n";
    out << "history_max_entries=" << historyMaxEntries << "\nhistory_disk_mb=" << historyDiskMiB
        << "\nhistory_cache_mb=" << historyCacheMiB << "\n";
    // Shortest text that reads back as the same float.
    const auto number = [](float v) {
      char b[32];
      const auto r = std::to_chars(b, b + sizeof b, v);
      return std::string(b, r.ptr);
    };
    out << "layout_sidebar_width=" << number(layout.sidebarWidth) << "\nlayout_graph_fraction="
        << number(layout.graphFraction) << "\nlayout_graph=" << (layout.graphVisible ? 1 : 0)
        << "\nlayout_graph_place=" << graphPlaceName(layout.graphPlace) << "\n";
    const auto real = [](double v) {
      char b[32];
      const auto r = std::to_chars(b, b + sizeof b, v);
      return std::string(b, r.ptr);
    };
    out << "brush_sculpt=" << sculpt::brushName(brush.sculptBrush) << "\nbrush_paint=" << sculpt::brushName(brush.paintBrush)
        << "\nbrush_radius_m=" << real(brush.radiusMetres) << "\nbrush_falloff=" << real(brush.falloff)
        << "\nbrush_strength_m=" << real(brush.heightMetres) << "\nbrush_amount=" << real(brush.amount)
        << "\nbrush_flatten_typed=" << (brush.typedHeight ? 1 : 0) << "\nbrush_flatten_m=" << real(brush.flattenHeight)
        << "\nbrush_low=" << real(brush.low) << "\nbrush_high=" << real(brush.high) << "\n";
    for (const std::string& r : recentFiles) out << "recent=" << r << "\n";
    return {};
  });
}

RecoveryFile::RecoveryFile(fs::path dir) : dir_(std::move(dir)) {}

bool RecoveryFile::exists() const {
  std::error_code ec;
  return fs::is_regular_file(projectFile(), ec);
}

Result<RecoveryFile::Contents> RecoveryFile::read() const {
  std::ifstream in(projectFile(), std::ios::binary);
  if (!in) return Error("cannot read the recovery file '" + projectFile().string() + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  Contents c;
  c.text = ss.str();
  std::ifstream p(dir_ / "recovery.path");
  if (p) std::getline(p, c.originalPath);
  return c;
}

Status RecoveryFile::write(const std::string& projectText, const std::string& originalPath) const {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) return Error("cannot create folder '" + dir_.string() + "': " + ec.message());
  OROGEN_TRY(io::writeFileAtomically(dir_ / "recovery.path", [&](std::ostream& out) -> Status {
    out << originalPath << "\n";
    return {};
  }));
  return io::writeFileAtomically(projectFile(), [&](std::ostream& out) -> Status {
    out << projectText;
    return {};
  });
}

void RecoveryFile::discard() const {
  std::error_code ec;
  fs::remove(projectFile(), ec);
  fs::remove(dir_ / "recovery.path", ec);
}

bool AutosaveTimer::update(std::uint64_t revision, bool dirty, Clock::time_point now) {
  if (revision != seenRevision_) {
    seenRevision_ = revision;
    if (!pending_) firstChange_ = now;
    lastChange_ = now;
    pending_ = dirty && revision != savedRevision_;
  }
  if (!dirty) pending_ = false;
  if (!pending_) return false;
  if (now - lastChange_ >= quiet_ || now - firstChange_ >= maxDelay_) {
    pending_ = false;
    savedRevision_ = revision;
    return true;
  }
  return false;
}

std::chrono::milliseconds AutosaveTimer::timeToNext(Clock::time_point now) const {
  if (!pending_) return std::chrono::hours(1);
  const auto a = lastChange_ + quiet_ - now, b = firstChange_ + maxDelay_ - now;
  return std::max(std::chrono::milliseconds(0), std::chrono::duration_cast<std::chrono::milliseconds>(std::min(a, b)));
}

}  // namespace orogen::ui
