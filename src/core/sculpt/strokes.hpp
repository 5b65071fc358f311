// Strokes: hand-made terrain as vector data (the `sculpt` and `paint` nodes, docs/sculpting.md).
//
// A stroke is a brush swept along a polyline of points in world metres (x east from the west edge, y south
// from the north edge, as in core/paths/path.hpp: sample (i, j) stands at (i * spacing, j * spacing)). The
// node stores its strokes in the `strokes` text parameter; the editor edits them through the existing set-text
// command (cmd::setText), exactly like the `path` node's `points`, so undo, saving and `orogen generate` need
// nothing of their own:
//
//   auto strokes = sculpt::parseStrokes(sculpt::StrokeSet::Sculpt, node.params.getText("strokes"));
//   strokes->push_back(stroke);                      // or sculpt::appendStroke(set, text, stroke)
//   cmd::setText(..., "strokes", sculpt::formatStrokes(*strokes));
//
// While a stroke is being drawn, the editor applies just that stroke to its copy of the node's output with
// applySculptStroke() / applyPaintStroke(): they touch only the samples within the stroke's footprint
// (strokeFootprint(); the smooth brush also reads its kernel's reach around it), so their cost follows the
// brush, not the map.
//
// Every brush is a continuous function of world position, a swept disk: a sample at distance d (metres) from
// the stroke's polyline gets the weight w = brushWeight(stroke, d), applied once per stroke (no per-pixel
// dabs that pile up), so a 513² preview and a 2049² export agree (tests/core/sculpt_test.cpp states the
// RMSE). Strokes apply in order. Everything here is a pure function of its arguments: bit-identical for any
// thread count, and on a tile's window (a map with an origin in a larger world) exactly what the whole world
// has there, given the reach strokesReachSamples() says.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/paths/path.hpp"

namespace orogen {
class RowRunner;
}

namespace orogen::sculpt {

using StrokePoint = paths::PathPoint;  // world metres, see above

// ---- brushes
//
// Heights are metres (a map's normalised value * maxHeightMetres); w is the brush weight (0..1, see
// brushWeight); h the surface before the stroke; s the stroke's strength.
//   sculpt brushes (the sculpt node's surface):
//     raise       h + w * s                     s: metres, signed (negative lowers), |s| <= 1e5
//     smooth      h + (blur(h) - h) * w * s     s: 0..1; blur: a Gaussian of sigma `scale` metres (its taps
//                                               capped at kMaxBlurTaps a side: wider, the truncated kernel; default
//                                               radius / 4), truncated at 3 sigma (its reach), edges clamped
//     flatten     h + (H - h) * w * s           s: 0..1; H = `height` metres, or, without one, the surface's
//                                               height at the stroke's first point (bilinear, before this stroke)
//     roughen     h + w * s * noise(p / scale)  s: amplitude in metres, 0..1e5; noise: gradient noise in
//                                               -1..1 of feature size `scale` metres, seeded by the stroke
//                                               itself (strokeSeed: its values and points), so editing other
//                                               strokes never changes it
//     ramp        h + (R(p) - h) * w * s        s: 0..1; R: linear from `height` at the first point to
//                                               `height2` at the last, along the line between them (clamped
//                                               to its ends); a missing height: the surface's at that point
//     erase       h + (base - h) * w * s        s: 0..1; base: the node's input (with its image layer):
//                                               undoes earlier strokes under the brush
//   paint brushes (the paint node's 0..1 mask m, which starts at 0 or its image layer):
//     paint       m + (1 - m) * w * s           s: 0..1
//     erase       m - m * w * s                 s: 0..1
//     smooth      as the sculpt smooth, on the mask
//     fill-height m + (1 - m) * w * s where the node's input height (metres) lies in [low, high], else m
//     fill-slope  the same for its slope in degrees (central differences in metres), low..high in 0..90
//   The mask is clamped to 0..1 after every stroke.
enum class Brush { Raise, Smooth, Flatten, Roughen, Ramp, Erase, Paint, FillHeight, FillSlope };
enum class StrokeSet { Sculpt, Paint };  // which brushes a node takes

std::string_view brushName(Brush b);  // "raise", "smooth", ..., "fill-height", "fill-slope"
std::optional<Brush> brushFromName(std::string_view name);
bool brushAllowed(StrokeSet set, Brush b);
std::string brushNames(StrokeSet set);  // "raise, smooth, flatten, roughen, ramp, erase"

struct Stroke {
  Brush brush = Brush::Raise;
  double radius = 20.0;    // metres, > 0: the swept disk's radius
  double falloff = 0.5;    // 0..1: the share of the radius that fades (0: a hard edge, 1: fades from the centre)
  double strength = 1.0;   // see the brushes above (metres for raise and roughen, else 0..1)
  std::optional<double> height;   // flatten: target height; ramp: height at the first point (metres)
  std::optional<double> height2;  // ramp: height at the last point (metres)
  double scale = 5.0;      // smooth: the blur's sigma; roughen: the noise's feature size (metres, >= 0.01)
  double low = 0.0;        // fill-height (metres) / fill-slope (degrees): the selected range, low <= high
  double high = 0.0;
  std::vector<StrokePoint> points;  // >= 1; one point: a disk
  bool operator==(const Stroke&) const = default;
};

// ---- limits
inline constexpr std::size_t kMaxStrokePoints = 100000;     // per stroke
inline constexpr std::size_t kMaxTotalPoints = 2000000;     // over all strokes of a node
inline constexpr std::size_t kMaxStrokes = 100000;
inline constexpr double kMaxRadiusMetres = 1.0e6;
inline constexpr int kMaxBlurTaps = 256;               // the smooth brush's kernel, samples each side
inline constexpr double kMinScaleMetres = 0.01;        // smooth sigma, roughen feature size
inline constexpr double kMaxHeightValueMetres = 1.0e6;      // |height|, |height2|, |low|, |high|, |raise s|
inline constexpr double kMaxStrengthMetres = 1.0e5;

// ---- the `strokes` text parameter
//
// Strokes separated by "; " (one line: no newlines, which XML attributes would fold), each
//   BRUSH KEY=VALUE ...: X Y, X Y, ...
// e.g. "raise r=40 f=0.5 s=12: 1200 3400, 1250 3460; flatten r=30 f=0.3 s=1 h=420: 800 800".
// Keys: r (radius, required), f (falloff, default 0.5), s (strength, default 1), and per brush: smooth and
// roughen `scale` (default radius / 4), flatten `h` (optional), ramp `h` and `h2` (optional), fill-height and
// fill-slope `lo` and `hi` (defaults 0 and 1e6 m / 90 degrees). The canonical text (formatStrokes) writes the
// keys in that order (only those the brush uses), each number the shortest decimal that reads back to the same
// double (std::to_chars), so parseStrokes(set, formatStrokes(s)) == s bit for bit (-0 included) for strokes
// whose unused fields are at Stroke{}'s defaults, as parseStrokes leaves them, and formatStrokes(parseStrokes(t))
// == t for a canonical text t: a project file round-trips byte for byte. Reading
// accepts any blanks around tokens, keys in any order, and an empty (or blank) text: no strokes.
//
// Errors are usage errors naming the stroke (1-based) and what is wrong, in one line:
//   "stroke 3: radius must be > 0 and at most 1e+06 m, found 0"
//   "stroke 2: point 5: x is not a finite number ('nan')"
//   "stroke 1 has 1000000 points (at most 100000 a stroke)"
//   "stroke 4: unknown brush 'blur' (sculpt brushes: raise, smooth, flatten, roughen, ramp, erase)"
// (the node adds "node 'ID': parameter 'strokes': ").
Result<std::vector<Stroke>> parseStrokes(StrokeSet set, std::string_view text);
std::string formatStrokes(std::span<const Stroke> strokes);
std::string formatStroke(const Stroke& stroke);  // one stroke's canonical text (no separator)

// The checks parseStrokes applies to each stroke (index: 0-based, reported 1-based): for strokes built in code.
Status validateStroke(StrokeSet set, const Stroke& stroke, std::size_t index);
Status validateStrokes(StrokeSet set, std::span<const Stroke> strokes);  // each, and the totals

// The editor's "one stroke done" edit: parses `text`, validates `stroke` as the next one and returns the
// canonical text with it appended (store it with cmd::setText). Errors: the parse error or the stroke's.
Result<std::string> appendStroke(StrokeSet set, std::string_view text, const Stroke& stroke);

// ---- geometry

// The brush profile: 1 within radius * (1 - falloff) of the polyline, 0 from the radius on, and between them
// a smoothstep of t = (radius - d) / (radius * falloff): t² (3 - 2t).
double brushWeight(const Stroke& stroke, double distanceMetres);
// The distance from p to the stroke's polyline (to its point, for one point), metres.
double distanceToStroke(const Stroke& stroke, StrokePoint p);
// The smooth brush's Gaussian taps on each side: ceil(3 sigma / spacing), at most kMaxBlurTaps (computed in double,
// so no sigma overflows it).
int blurTaps(double sigmaMetres, double spacingMetres);

// The seed of a roughen stroke's noise: a hash of its brush, values and first point (not the points after it, so
// the editor's live view, drawn while points are still added, has the stored stroke's pattern).
std::uint64_t strokeSeed(const Stroke& stroke);

// Samples of a map, [x0, x1) x [y0, y1) in the map's own columns and rows.
struct SampleRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  long long area() const { return empty() ? 0 : (long long)(x1 - x0) * (y1 - y0); }
};
// The samples of `map` a stroke may change: those within its radius of its points' bounding box, clipped to
// the map (a window's world position included). Empty when the stroke misses the map.
SampleRect strokeFootprint(const Stroke& stroke, const Heightmap& map);
// How many samples beyond a sample a stroke reads the surface before it: the smooth kernel's 3 sigma, the
// distance to a flatten or ramp point it samples (plus one for the bilinear read), one for fill-slope.
int strokeReachSamples(const Stroke& stroke, double spacingMetres);
// The node's reach (NodeType::reachSamples): the sum over its strokes (a stroke reads what earlier strokes
// made, so what they read adds up), capped at 1 << 20. Bad strokes: 0 (the run reports them).
int strokesReachSamples(std::span<const Stroke> strokes, double spacingMetres);

// ---- applying
//
// `map` is the surface (sculpt: normalised heights; paint: the 0..1 mask), changed in place; `base` the node's
// input at the same size and place (sculpt erase restores it; paint's fill brushes read its heights and slopes);
// maxHeightMetres converts metres to map units. Only samples in strokeFootprint() change. Rows run on `rows`
// (small footprints serially): bit-identical for any thread count. Return false when cancelled (then `map` is
// partly updated). The stroke must be valid (validateStroke): an invalid one is a programmer error.
bool applySculptStroke(const Stroke& stroke, const Heightmap& base, double maxHeightMetres, Heightmap& map,
                       RowRunner& rows);
bool applyPaintStroke(const Stroke& stroke, const Heightmap& base, double maxHeightMetres, Heightmap& mask,
                      RowRunner& rows);
// Every stroke in order (what the nodes run), checking for cancellation between strokes.
bool applySculptStrokes(std::span<const Stroke> strokes, const Heightmap& base, double maxHeightMetres,
                        Heightmap& map, RowRunner& rows);
bool applyPaintStrokes(std::span<const Stroke> strokes, const Heightmap& base, double maxHeightMetres,
                       Heightmap& mask, RowRunner& rows);

}  // namespace orogen::sculpt
