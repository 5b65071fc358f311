// The 3D view's brush without a window (docs/sculpting.md, "In the editor"): the brush settings, the stroke a
// drag builds, and the in-progress stroke applied to a copy of the shown terrain on its new part only.
//
//   BrushSettings s;                         // UiState::brush: what the Parameters panel shows
//   LiveStroke live;
//   live.begin(s, modifiers, StrokeSet::Sculpt, p0, shown);  // left button down on the terrain
//   live.moveTo(p);                          // each mouse move: a point every radius / 4 (world metres)
//   SampleRect changed = live.applyNew(rows); // the samples of live.surface() (sculpt) or live.mask() (paint)
//   ...                                      // that changed since the last call (Viewport3D::updateRegion /
//                                            // updateTint)
//   auto text = sculpt::appendStroke(set, node.strokes, live.stroke());  // release: one cmd::setText
//
// applyNew() costs the new segments' footprint (plus the smooth brush's reach), never the map: it copies the
// shown terrain there into a window (a map placed in the world, core/heightmap.hpp), applies the whole stroke
// to the window (its samples depend only on their distance to the polyline, so the window gets exactly what the
// whole map would) and copies the changed samples back. The surface copy is made once, at begin().
// Threads: the caller's (the UI thread); `rows` runs the rows of big footprints.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "core/heightmap.hpp"
#include "core/sculpt/strokes.hpp"

namespace orogen {
class RowRunner;
}

namespace orogen::ui {

// The brush the 3D view paints with (per editor session; the Parameters panel edits it).
struct BrushSettings {
  sculpt::Brush sculptBrush = sculpt::Brush::Raise;  // the sculpt node's brush (raise, smooth, flatten, roughen, erase)
  sculpt::Brush paintBrush = sculpt::Brush::Paint;   // the paint node's (paint, erase, smooth, fill-height, fill-slope)
  double radiusMetres = 0.0;   // 0: 3 % of the terrain's width, set the first time a terrain is brushed
  double falloff = 0.5;        // 0..1
  double heightMetres = 20.0;  // raise and roughen: metres per stroke, 0..1e5
  double amount = 0.5;         // the other brushes: 0..1
  bool typedHeight = false;    // flatten: to flattenHeight, else to the height where the stroke began
  double flattenHeight = 0.0;  // metres
  double low = 0.0, high = 1000.0;  // fill-height (metres) / fill-slope (degrees)

  // The radius for a terrain `widthMetres` across (the automatic one while radiusMetres is 0).
  double radiusFor(double widthMetres) const { return radiusMetres > 0.0 ? radiusMetres : 0.03 * widthMetres; }
  bool operator==(const BrushSettings&) const = default;
};

// The settings clamped to their ranges (radius 0 = automatic or kMinBrushRadius..1e6 m, falloff and amount 0..1,
// strength 0..1e5 m, heights within sculpt::kMaxHeightValueMetres, low <= high; a brush the editor does not
// offer for its set: the default): what editor.ini reads back.
BrushSettings sanitized(BrushSettings s);

// The brushed node's own maps, from the evaluation the shown terrain came from (TerrainResult::brushInput /
// brushOutput): what a live stroke needs besides the shown terrain so that it shows what the node will make.
//   sculpt: `input` the node's input height, `output` its height output (before the stroke): flatten takes its
//           height from `output`; erase shows (input - output) * weight added to the shown terrain;
//   paint:  `input` its input height (the fill brushes read it), `output` its mask: the stroke is applied to a
//           copy of the mask (LiveStroke::mask()), which the view tints the terrain with.
// Null maps (or maps of another size than the shown terrain's, for erase and paint): the live view falls back
// to the shown terrain's height (flatten) or shows only the path (erase, paint).
struct LiveNodeMaps {
  std::shared_ptr<const Heightmap> input, output;
};

// Keys held while a stroke starts: Shift inverts (raise <-> lower, paint <-> erase), Ctrl smooths.
struct BrushModifiers {
  bool invert = false, smooth = false;
};

inline constexpr double kMinBrushRadius = 0.5;       // metres
inline constexpr double kBrushRadiusStep = 1.25;     // `[` and `]`: the radius divided or multiplied by this
inline constexpr double kPointSpacing = 0.25;        // a stroke point every radius * this (metres)
// The live view's budget: samples a stroke computes (and the view re-shades) a frame. A new part whose
// footprint is larger is previewed at a stride (liveStride()); the node's evaluation after the stroke gives the
// exact full-resolution result.
inline constexpr long long kLiveSampleBudget = 1LL << 19;
inline constexpr int kMaxLiveStride = 64;

// The stride (1, 2, 4, ... kMaxLiveStride) at which a footprint of `area` samples fits in `budget`: the smallest
// s with area / s² <= budget.
int liveStride(long long area, long long budget = kLiveSampleBudget);

// The brushes the editor offers for a node's set.
std::span<const sculpt::Brush> editorBrushes(sculpt::StrokeSet set);
// The brush a stroke paints with: the set's brush, Ctrl: smooth, Shift: paint <-> erase (raise lowers through
// its strength instead).
sculpt::Brush effectiveBrush(const BrushSettings& s, BrushModifiers mods, sculpt::StrokeSet set);
// The stroke (no points yet) for the settings, modifiers and a terrain `widthMetres` wide; its values rounded
// as a user would type them (radius to a centimetre). A flatten stroke without a typed height leaves `h` out, so
// the node flattens to its own surface's height at the first point.
sculpt::Stroke makeStroke(const BrushSettings& s, BrushModifiers mods, sculpt::StrokeSet set, double widthMetres);
// The radius after `steps` presses of ] (negative: [), within kMinBrushRadius..kMaxRadiusMetres.
double steppedRadius(double radius, int steps);
// Strength after `notches` of Alt+wheel: raise/roughen metres by 10 % a notch, the others by 0.05, clamped.
void stepStrength(BrushSettings& s, sculpt::Brush brush, float notches);
// "raise r=120 s=20 m" style summary for the status line and the panel.
std::string describeBrush(const sculpt::Stroke& stroke);

// A point rounded to a centimetre (what strokes store).
sculpt::StrokePoint roundedPoint(double xMetres, double yMetres);

class LiveStroke {
 public:
  // Starts a stroke at `p` (world metres) on `shown` (the terrain the view shows: a sculpt stroke is applied to
  // a copy of it) with the node's own maps (LiveNodeMaps). set == Paint: the stroke is applied to a copy of the
  // node's mask (mask(); surface() stays null), or to nothing without one.
  void begin(const BrushSettings& s, BrushModifiers mods, sculpt::StrokeSet set, sculpt::StrokePoint p,
             std::shared_ptr<const Heightmap> shown, LiveNodeMaps node = {});
  bool active() const { return active_; }
  // A new terrain came on screen while the stroke is drawn: the stroke so far is applied again on a copy of it
  // and of the node's new maps (the next applyNew() returns the whole stroke's footprint).
  void rebase(std::shared_ptr<const Heightmap> shown, LiveNodeMaps node = {});
  // Adds `p` when it lies at least radius * kPointSpacing from the last point (true: added). Up to
  // sculpt::kMaxStrokePoints points; further moves are ignored.
  bool moveTo(sculpt::StrokePoint p);
  // Applies the points added since the last call to surface() (or mask()); returns the samples that changed
  // (empty: none, or a stroke the view does not show: erase or paint without the node's maps). A new part whose footprint exceeds the budget is a preview: the stroke is applied on the
  // world samples at multiples of stride() (at most budget() of them) and its change interpolated bilinearly
  // between them onto the full-resolution samples (the shown terrain's detail stays); below the budget (stride
  // 1) it is exact. The stride never drops within a stroke (a rebase() starts again at 1).
  sculpt::SampleRect applyNew(RowRunner& rows);
  // The stride of the last applyNew() (1: exact).
  int stride() const { return stride_; }
  void setBudget(long long samples) { budget_ = std::max(1LL, samples); }  // tests; kLiveSampleBudget
  long long budget() const { return budget_; }
  // The stroke to store (its points in world metres; flatten without a typed height leaves `h` out).
  const sculpt::Stroke& stroke() const { return stroke_; }
  sculpt::StrokeSet set() const { return set_; }
  // The shown terrain with the stroke so far (null for paint strokes, an erase without the node's maps, or
  // before begin()).
  std::shared_ptr<const Heightmap> surface() const { return set_ == sculpt::StrokeSet::Sculpt ? out_ : nullptr; }
  std::shared_ptr<const Heightmap> original() const { return original_; }
  // Paint: the node's mask with the stroke so far (null without the node's mask), and the mask before it.
  std::shared_ptr<const Heightmap> mask() const { return set_ == sculpt::StrokeSet::Paint ? out_ : nullptr; }
  std::shared_ptr<const Heightmap> maskBefore() const { return set_ == sculpt::StrokeSet::Paint ? from_ : nullptr; }
  // The height a flatten stroke without a typed height flattens to (metres; nullopt for other strokes).
  std::optional<double> flattenHeight() const { return preview_.height; }
  // Ends the stroke (the caller stores stroke() first); the surface copy stays readable until the next begin().
  void end() { active_ = false; }
  // Samples written by applyNew() over the whole stroke (the live view's cost).
  long long samplesApplied() const { return samplesApplied_; }

 private:
  bool active_ = false;
  sculpt::StrokeSet set_ = sculpt::StrokeSet::Sculpt;
  sculpt::Stroke stroke_;   // stored
  sculpt::Stroke preview_;  // applied: flatten gets its height from the shown terrain
  std::size_t applied_ = 0;  // points of stroke_ applied to out_
  std::shared_ptr<const Heightmap> original_;  // the shown terrain
  LiveNodeMaps node_;
  // What applyNew() computes: the stroke applied to `src_` (reading `base_` for erase and the fill brushes; null:
  // src_ itself), its change added to `from_` in `out_` (a copy of from_). Sculpt: src_ = from_ = the shown
  // terrain (erase: src_ the node's output, base_ its input); paint: src_ = from_ = the node's mask, base_ its
  // input. Null out_: nothing is shown.
  std::shared_ptr<const Heightmap> src_, base_, from_;
  std::shared_ptr<Heightmap> out_;
  void setUp();  // src_, base_, from_, out_ and flatten's height from original_ and node_
  long long samplesApplied_ = 0;
  int stride_ = 1;
  long long budget_ = kLiveSampleBudget;
  // applyNew()'s preview at stride_ over the changed samples `c` (reading `reach` samples around them).
  bool applyStrided(const sculpt::SampleRect& c, int reach, RowRunner& rows);
  // The stroke applied to `src` with `base` (the sculpt or paint brush, as the set says).
  bool applyTo(const Heightmap& base, Heightmap& map, RowRunner& rows) const;
};

}  // namespace orogen::ui
