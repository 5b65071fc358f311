// Paths: roads, ski runs and trails carved into a terrain along a spline (the `path` node, docs/paths.md).
//
// Everything here is a pure function of its arguments (no globals), in world metres:
//   x east, 0 at the west edge .. sizeMetres at the east edge; y south, 0 at the north edge .. depthMetres.
//   Sample (i, j) of a heightmap stands at (i * spacing, j * spacing), spacing = Heightmap::spacingMetres().
//   Heights are metres (normalised value * maxHeightMetres).
//
// The pipeline, used by the node's run() and by `orogen generate --export-paths` alike:
//   text --parsePathPoints--> control points --sampleCurve--> curve samples (uniform in arc length, in metres,
//   independent of the map's resolution) --computePathBed--> bed heights along the curve (terrain followed,
//   then cut and filled to the grade) --carvePath--> the carved heightmap and the `path` / `banks` masks.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/heightmap.hpp"

namespace orogen {
class RowRunner;
class ParamSet;
}  // namespace orogen

namespace orogen::paths {

// A control point in world metres (see above). Points outside the terrain are allowed: the terrain is sampled
// clamped to its edges there and the carving is clipped to the map.
struct PathPoint {
  double x = 0.0;
  double y = 0.0;
  bool operator==(const PathPoint&) const = default;
};

// ---- the `points` text parameter
//
// Canonical text: "X Y" pairs in metres separated by ", ", each number the shortest decimal that round-trips
// (std::to_chars), e.g. "1200 3400, 2500.5 3900, 4000 5200". The parser also accepts any whitespace around
// the numbers and the commas, and an empty (or all-blank) text: no points. Numbers must be finite and within
// ±kMaxCoordinateMetres; at most kMaxPathPoints points.
inline constexpr double kMaxCoordinateMetres = 1.0e8;
inline constexpr std::size_t kMaxPathPoints = 100000;

// Errors are usage errors naming the point (1-based) and the character (1-based offset in the text):
//   "point 3 (character 17): expected a number for y, found 'abc'".
Result<std::vector<PathPoint>> parsePathPoints(std::string_view text);
// The canonical text; parsePathPoints(formatPathPoints(p)) == p exactly (bit for bit, -0 included).
std::string formatPathPoints(std::span<const PathPoint> points);

// Edit helpers for the editor: each parses `text`, edits and returns the canonical text to store with the
// existing set-text command (so undo and saving come for free). The editor may equally parse once, edit the
// vector and format it: these are just that, with the index checks.
//   insertPathPoint: inserts before `index` (0..size; size appends). movePathPoint / removePathPoint: 0..size-1.
// Errors: the parse error, or "point index N out of range (the path has M points)" (usage).
Result<std::string> insertPathPoint(std::string_view text, std::size_t index, PathPoint p);
Result<std::string> movePathPoint(std::string_view text, std::size_t index, PathPoint p);
Result<std::string> removePathPoint(std::string_view text, std::size_t index);
// Where a new point `p` clicked near the path should go: the insertion index that adds the least length to the
// control polygon (0 = before the first point, size = after the last; a tie with the end appends, so a second
// click extends a one-point path from its first point). 0 for an empty path.
std::size_t insertionIndexFor(std::span<const PathPoint> points, PathPoint p);

// ---- the curve

enum class Interpolation { Polyline = 0, CatmullRom = 1 };  // CatmullRom: centripetal (alpha 0.5), through every point

// The arc-length step the curve is sampled at, from the world size alone (never from the resolution):
// min(1 m, sizeMetres / 4096), raised if needed so a path of `lengthMetres` has at most 2^18 samples.
double curveStepMetres(double sizeMetres, double lengthMetres);

// Samples the curve through `points` (consecutive duplicates dropped) at uniform arc length `stepMetres`
// (adjusted down so the last sample is the last point; the first sample is the first point). Fewer than two
// distinct points: returns the distinct points (0 or 1).
std::vector<PathPoint> sampleCurve(std::span<const PathPoint> points, Interpolation interpolation, double stepMetres);

// ---- the bed profile along the curve
//
// gradeProfile(t, limit, descendOnly): z closest to the terrain profile t under the step limits
// limit[i] >= 0 (limit[0] unused), with limit[i] = maxGrade * |p[i] - p[i-1]|:
//   U = the highest admissible profile nowhere above t (t with every violation cut), L = the lowest admissible
//   profile nowhere below t (every violation filled), z = (U + L) / 2: the admissible profile with the least
//   largest difference |z - t| (cut and fill balanced); where t already satisfies the limits, z == t there.
//   A last forward pass clamps each z[i] into its window in floating point. Guaranteed exactly, in double,
//   for every i >= 1:
//     z[i] >= z[i-1] - limit[i]     and, without descendOnly,  z[i] <= z[i-1] + limit[i];
//     with descendOnly:             z[i] <= z[i-1]  (never climbs from the first point to the last).
std::vector<double> gradeProfile(std::span<const double> terrain, std::span<const double> limit, bool descendOnly);

// A path's bed: the sampled curve with its arc length and heights, in metres.
struct PathBed {
  std::vector<PathPoint> points;   // curve samples (sampleCurve), >= 2 unless the path is empty
  std::vector<double> s;           // arc length at each sample: s[0] = 0, s[i] = s[i-1] + |p[i] - p[i-1]|
  std::vector<double> terrain;     // the input sampled bilinearly under each sample, then smoothed
  std::vector<double> limit;       // the largest step allowed into sample i: maxGrade * |p[i] - p[i-1]|
  std::vector<double> z;           // the bed: gradeProfile(terrain, limit, descendOnly)
  bool empty() const { return points.size() < 2; }
};

struct PathBedParams {
  std::vector<PathPoint> points;
  Interpolation interpolation = Interpolation::CatmullRom;
  double maxGradePercent = 12.0;  // |dz/ds| <= maxGradePercent / 100
  bool descendOnly = false;
  double smoothingMetres = 50.0;  // the terrain profile is smoothed by a moving average this long (twice: a tent)
};

// Reads the path node's parameters (points, interpolation, max_grade, descend_only, smoothing). Errors: the
// points' parse error, for parameter `points`.
Result<PathBedParams> pathBedParamsFrom(const ParamSet& params);

// The bed against `input` (normalised heights, its extent giving metres). Fewer than two distinct points:
// an empty bed (not an error).
PathBed computePathBed(const PathBedParams& params, const Heightmap& input);

// ---- carving

enum class Profile { Flat = 0, U = 1, V = 2 };

struct CarveParams {
  double widthMetres = 8.0;         // the bed's width
  double bankMetres = 10.0;         // the banks beyond the bed's edges, blending back into the input
  Profile profile = Profile::Flat;
  double profileDepthMetres = 1.0;  // U and V: how much deeper the middle is than the edges
};

// The bed height at lateral distance d from the centre line (cross-section): bedZ at the edges, deeper by
// profileDepth in the middle for U (parabola) and V (linear). d >= width / 2: bedZ.
double crossSection(const CarveParams& c, double bedZ, double d);

// Writes the carved terrain into `height` (same size and extent as `input`) and, when not null, the masks:
// for each sample, d = distance to the nearest point of the sampled curve (a segment grid keeps this fast),
// s = the arc length there, b = the bed height at s (linear between samples):
//   d <= w/2:           height = crossSection(b, d);        banks = 0
//   w/2 < d < w/2+bank: k = smoothstep(1 - (d - w/2) / bank),
//                       height = input + (b - input) * k;   banks = k
//   beyond:             height = input (bit-equal);         banks = 0
//   path = clamp(0.5 + (w/2 - d) / spacing, 0, 1): 1 on the bed, 0 off it, a one-sample soft edge centred on the
//   bed's edge (so the mask's area is the bed's at any resolution).
// An empty bed copies the input. Rows are independent: bit-identical for any thread count. Returns false if
// cancelled.
bool carvePath(const PathBed& bed, const CarveParams& c, const Heightmap& input, Heightmap& height,
               Heightmap* pathMask, Heightmap* banks, RowRunner& rows);

}  // namespace orogen::paths
