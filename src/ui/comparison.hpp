// The editor's comparison mode (docs/compare.md): two terrains A and B — the current document, a project file
// or (with the history) an earlier result — shown side by side with linked cameras, as one terrain (A's
// heights) coloured by the signed difference B - A, or one of them alone; with the statistics of B - A in
// metres. Headless: the model the Compare panel edits and the editor loop reads (editor_app.cpp puts A, B or
// the difference into the viewports, a second Viewport3D only while side by side).
//
// Threads: UI thread; a project file's side is loaded and evaluated on a std::async thread (request()),
// picked up by poll().
#pragma once

#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/compare/compare.hpp"
#include "core/document.hpp"
#include "core/heightmap.hpp"
#include "core/materials/materials.hpp"

namespace orogen::ui {

// One side of a comparison: what the viewport needs to draw it.
struct ComparisonSide {
  std::string label;                           // "Current", "alps.xml", ...
  std::shared_ptr<const Heightmap> heights;    // normalised (1.0 = terrain.maxHeightMetres), full resolution
  TerrainSettings terrain;
  std::shared_ptr<const Heightmap> water;      // lakes' and rivers' surface (null: none)
  std::vector<MaterialLayer> materials;        // the layers and their evaluated masks (null where none)
  std::vector<std::shared_ptr<const Heightmap>> materialMasks;
};

// Evaluates `document` at full resolution as the editor does (the final terrain, its water and the material
// layers' masks) into a side called `label`. Any thread.
Result<ComparisonSide> evaluateSide(const Document& document, std::string label, int threads = 0);

class Comparison {
 public:
  enum class Mode { SideBySide, Difference, AOnly, BOnly };
  static const char* modeName(Mode m);

  // Starts comparing (or replaces both sides): checks they are comparable (core/compare checkComparable: the same
  // size in metres and maximum height; B of another resolution is resampled onto A's grid) and computes B - A
  // and its statistics. On an error the comparison is left as it was.
  Status start(ComparisonSide a, ComparisonSide b);
  // Loads a side on a worker: `job` runs on a std::async thread; poll() starts the comparison once both
  // requested sides are there (a side given directly is ready at once).
  void request(std::future<Result<ComparisonSide>> a, std::future<Result<ComparisonSide>> b);
  void request(ComparisonSide a, std::future<Result<ComparisonSide>> b);
  void request(std::future<Result<ComparisonSide>> a, ComparisonSide b);
  // Picks up finished loads; returns the outcome of the start they led to (nullopt: nothing finished).
  std::optional<Status> poll();
  bool loading() const { return pendingA_.has_value() || pendingB_.has_value(); }
  // Back to the normal view.
  void exit();
  bool active() const { return active_; }

  Mode mode() const { return mode_; }
  void setMode(Mode m);
  // The legend's +-range in metres: the user's (setLegendRange, > 0) or max |B - A| rounded up (niceRange).
  double legendRange() const;
  void setLegendRange(double metres);  // 0: automatic
  double userRange() const { return userRange_; }

  const ComparisonSide& a() const { return a_; }
  const ComparisonSide& b() const { return b_; }
  const compare::DifferenceStats& stats() const { return stats_; }
  // B - A in metres on A's grid.
  const std::shared_ptr<const Heightmap>& difference() const { return difference_; }
  bool bResampled() const { return bResampled_; }
  // Changes whenever what the views show changes (start, mode, legend range).
  std::uint64_t serial() const { return serial_; }
  // The difference's ramp colours as linear 0..1 RGB (3 per sample) over a map of `width` x `height` (the
  // difference resampled to it when needed): the viewport's albedo in the difference view.
  std::vector<float> differenceAlbedo(int width, int height) const;
  // Colours of a ramp at `range` for difference `d` (the same for the view, the legend and `orogen compare`).
  static std::vector<float> albedoOf(const Heightmap& differenceMetres, double range, int width, int height);

 private:
  std::optional<Status> tryStart();
  bool active_ = false;
  Mode mode_ = Mode::Difference;
  double userRange_ = 0.0;
  ComparisonSide a_, b_;
  compare::DifferenceStats stats_;
  std::shared_ptr<const Heightmap> difference_;
  bool bResampled_ = false;
  std::uint64_t serial_ = 0;
  std::optional<std::future<Result<ComparisonSide>>> pendingA_, pendingB_;
  std::optional<Result<ComparisonSide>> readyA_, readyB_;
};

}  // namespace orogen::ui
