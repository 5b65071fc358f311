// Editor settings kept between runs: window size, the panels' splits, recent files, last folder. One small key=value file,
// editor.ini, in the editor's config folder (configDir()). Written atomically; a missing or damaged file
// gives the defaults.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "ui/brush_stroke.hpp"
#include "ui/editor_layout.hpp"

namespace orogen::ui {

// $OROGEN_CONFIG_DIR if set (tests), else $XDG_CONFIG_HOME/orogen, else $HOME/.config/orogen, else
// ./.orogen. The folder is not created here.
std::filesystem::path configDir();

struct EditorSettings {
  static constexpr std::size_t kMaxRecent = 10;
  int windowWidth = 1600;
  int windowHeight = 900;
  bool vsync = true;
  std::vector<std::string> recentFiles;  // newest first, absolute paths
  std::string lastFolder;                // folder of the last opened/saved/exported file
  // Terrain history (ui/history.hpp, docs/history.md): entries kept, the disk its folder may use, and the
  // memory of the result cache (MiB; 0 keeps no heightmaps).
  int historyMaxEntries = 100;
  int historyDiskMiB = 256;
  int historyCacheMiB = 512;
  // The panels' splits (ui/editor_layout.hpp): layout_sidebar_width, layout_graph_fraction, layout_graph
  // (shown or not), layout_graph_place (below, beside). A damaged value gives its default.
  LayoutSplits layout;
  // The 3D view's brush (brush_sculpt, brush_paint: names; brush_radius_m (0: 3 % of the terrain), brush_falloff,
  // brush_strength_m, brush_amount, brush_flatten_typed, brush_flatten_m, brush_low, brush_high), sanitized().
  BrushSettings brush;

  // Moves `path` (made absolute) to the front of the recent list, trimming to kMaxRecent; sets lastFolder.
  void addRecent(const std::filesystem::path& path);
  void removeRecent(const std::string& path);

  static EditorSettings load(const std::filesystem::path& file);  // defaults for what is missing/invalid
  Status save(const std::filesystem::path& file) const;           // creates the folder
  bool operator==(const EditorSettings&) const = default;
};

// Autosave to a recovery file so a crash loses at most a few seconds of work.
//
// The editor writes the project text to DIR/recovery.xml (and the path of the project it belongs to into
// DIR/recovery.path) a short quiet time after each change, and deletes both on a clean exit, after a save,
// and when the user declines to restore. If the files exist at start-up the previous session did not end
// cleanly: the editor offers to restore.
class RecoveryFile {
 public:
  explicit RecoveryFile(std::filesystem::path dir);

  std::filesystem::path projectFile() const { return dir_ / "recovery.xml"; }
  bool exists() const;
  // The project text and the path of the project it was recovered from (empty if never saved).
  struct Contents {
    std::string text;
    std::string originalPath;
  };
  Result<Contents> read() const;
  Status write(const std::string& projectText, const std::string& originalPath) const;
  void discard() const;

 private:
  std::filesystem::path dir_;
};

// When to autosave: `quiet` after the last change, but at least every `maxDelay` while changes continue.
class AutosaveTimer {
 public:
  using Clock = std::chrono::steady_clock;
  explicit AutosaveTimer(std::chrono::milliseconds quiet = std::chrono::seconds(2),
                         std::chrono::milliseconds maxDelay = std::chrono::seconds(20))
      : quiet_(quiet), maxDelay_(maxDelay) {}

  // Call once per frame with the document revision and whether it has unsaved changes. Returns true when
  // the caller should write the recovery file now (then the timer waits for the next change).
  bool update(std::uint64_t revision, bool dirty, Clock::time_point now = Clock::now());
  // Time until the next update() might return true (to bound an event wait), or a large value.
  std::chrono::milliseconds timeToNext(Clock::time_point now = Clock::now()) const;

 private:
  std::chrono::milliseconds quiet_, maxDelay_;
  std::uint64_t seenRevision_ = 0;
  std::uint64_t savedRevision_ = 0;
  bool pending_ = false;
  Clock::time_point lastChange_{}, firstChange_{};
};

}  // namespace orogen::ui
