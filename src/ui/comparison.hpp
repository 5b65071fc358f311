// The editor's comparison mode (docs/compare.md): two terrains A and B — the current document, a project file
// or (with the history) an earlier result — shown side by side with linked cameras, as one terrain (A's
// heights) coloured by the signed difference B - A, or one of them alone; with the statistics of B - A in
// metres. Headless: the model the Compare panel edits and the editor loop reads (editor_app.cpp puts A, B or
// the difference into the viewports, a second Viewport3D only while side by side).
//
// Threads: UI thread. request() runs the sides' jobs (a project file loaded and evaluated, a history entry's
// document evaluated) and then B - A on a BackgroundTask (ui/background_task.hpp); poll() picks the finished
// comparison up (a move: nothing is computed on the UI thread). A new request() or cancel() cancels the
// running one without waiting for it: its thread is left to stop (the evaluation sees the cancel within one
// block of rows) and is reaped by a later poll(). start() is the synchronous form (tests, one-off callers).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/compare/compare.hpp"
#include "core/document.hpp"
#include "core/heightmap.hpp"
#include "core/materials/materials.hpp"
#include "core/parallel.hpp"
#include "ui/background_task.hpp"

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
// layers' masks) into a side called `label`. Any thread; `cancel` (may be null) stops it (Error::cancelled()).
Result<ComparisonSide> evaluateSide(const Document& document, std::string label, int threads = 0,
                                    const CancelToken* cancel = nullptr);

class Comparison {
 public:
  enum class Mode { SideBySide, Difference, AOnly, BOnly };
  static const char* modeName(Mode m);

  // What makes a side, run on the comparison's worker thread; it should stop early when `cancel` is set.
  using SideJob = std::function<Result<ComparisonSide>(const CancelToken& cancel)>;
  // A side that is already there (the current terrain) as a job.
  static SideJob ready(ComparisonSide side);

  Comparison();
  ~Comparison();  // cancels a running request and joins its threads (the editor's exit)
  Comparison(const Comparison&) = delete;
  Comparison& operator=(const Comparison&) = delete;

  // Starts comparing (or replaces both sides) at once, on the calling thread: checks they are comparable
  // (core/compare checkComparable: the same size in metres and maximum height; B of another resolution is
  // resampled onto A's grid) and computes B - A and its statistics. On an error the comparison is left as it was.
  Status start(ComparisonSide a, ComparisonSide b);
  // The same on a worker: runs `a`, then `b`, then B - A on a BackgroundTask; poll() shows the result. A request
  // still running is cancelled (not waited for: its result is dropped).
  void request(SideJob a, SideJob b);
  // Cancels the running request (the Compare window's Cancel); the comparison on screen stays.
  void cancel();
  // Picks up a finished request; returns its outcome (nullopt: nothing finished). Also reaps cancelled threads.
  std::optional<Status> poll();
  bool loading() const { return pending_ != nullptr; }
  // Requests cancelled and not yet ended (their threads still run; poll() reaps them).
  std::size_t stopping() const { return retiring_.size(); }
  // Blocks until the running request has finished (tests).
  void waitForRequest();
  // Back to the normal view (a request still running is cancelled).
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
  struct Prepared;  // a request's outcome: the sides, B - A and its statistics
  struct Request;
  static Result<Prepared> prepare(ComparisonSide a, ComparisonSide b);
  void apply(Prepared p);
  bool active_ = false;
  Mode mode_ = Mode::Difference;
  double userRange_ = 0.0;
  ComparisonSide a_, b_;
  compare::DifferenceStats stats_;
  std::shared_ptr<const Heightmap> difference_;
  bool bResampled_ = false;
  std::uint64_t serial_ = 0;
  std::unique_ptr<Request> pending_;
  std::vector<std::unique_ptr<Request>> retiring_;  // cancelled, their threads not ended yet
};

}  // namespace orogen::ui
