// Stamps: a shape placed on a terrain (the `stamp` node, docs/sculpting.md "Stamps"), and the geometry its
// 3D-view handle uses (src/ui/stamp_editor.hpp).
//
// Everything here is a pure function of its arguments, in world metres as core/paths/path.hpp describes them:
//   x east, 0 at the west edge; y south, 0 at the north edge. Heights are metres.
//
// The stamp's frame: a centre (x, y), an axis u at `rotation` degrees (0 = east, 90 = south, as the
// linear-gradient node's direction) and v at rotation + 90; local coordinates
//   u = ((X - x) cos a + (Y - y) sin a) / halfU,   v = (-(X - x) sin a + (Y - y) cos a) / halfV,
// halfU = size / 2, halfV = size / 2 * aspect (times the image's rows / columns for an image stamp). The
// footprint is |u|, |v| <= 1: the disc u² + v² <= 1 for the round shapes (peak, crater, mesa), the square for
// dune, ridge and image. Outside it the stamp leaves its input alone, bit for bit.
//
// The profiles f(u, v), with r = sqrt(u² + v²) and S(t) = t²(3 - 2t) (smoothstep) for t clamped to 0..1:
//   peak:   f = (1 - r)²                                        a pointed summit, a foot meeting the plain flat
//   crater: r <= 0.6: f = -0.4 + 1.4 (r / 0.6)²                 a bowl whose floor is 0.4 below the plain,
//           r >  0.6: f = ((1 - r) / 0.4)²                      a rim at r = 0.6, an outer slope down to 0 at r = 1
//   mesa:   f = 1 - S((r - 0.6) / 0.3)                          a flat top to r = 0.6, a steep side, 0 past 0.9
//   dune:   g(u) = S((u + 1) / 1.5) for u <= 0.5, 1 - S((u - 0.5) / 0.5) beyond,  f = g(u) (1 - v²)²
//                                                               the wind blows along +u: a long windward slope,
//                                                               the crest at u = 0.5, a lee face 3x steeper
//   ridge:  f = (1 - |v| / 0.4)² (|v| < 0.4, else 0) * (1 - S((|u| - 0.6) / 0.4))
//                                                               a sharp crest along u, full height over the
//                                                               middle, tapering to 0 at the ends
//   image:  f = (I(u, v) - lo) / (hi - lo): the image sampled bilinearly (u = -1 .. 1: first .. last column,
//           v = -1 .. 1: first (north) .. last row), its lowest .. highest sample mapped to 0..1 (a flat
//           image: 0)
// The stamp's surface is s = base + height * f (metres), applied with the weight
//   w = S(e / falloff) (falloff > 0; falloff 0: w = 1),  e = 1 - r (round shapes) or 1 - max(|u|, |v|),
// so w is 0 on the footprint's edge and 1 from `falloff` (a fraction of the half size) inwards. Blends, with
// `in` the input height:
//   add:     in + w s                      (base and height added: a hill, or a hole for height < 0)
//   max:     in + w (max(in, s) - in)      (raises the input to the stamp, never lowers it)
//   min:     in + w (min(in, s) - in)      (lowers the input to the stamp: carves, never raises)
//   replace: in + w (s - in)               (the stamp's surface, blended into the input by the falloff)
#pragma once

#include <array>
#include <vector>

namespace orogen::stamp {

enum class Shape { Peak = 0, Crater, Mesa, Dune, Ridge, Image };
enum class Blend { Add = 0, Max, Min, Replace };

bool isRound(Shape shape);  // peak, crater, mesa: a disc footprint; the others a square

struct Placement {
  double x = 5000.0, y = 5000.0;  // the centre, world metres
  double rotationDegrees = 0.0;   // the u axis: 0 = east, 90 = south
  double sizeMetres = 2000.0;     // the footprint's length along u
  double aspect = 1.0;            // its width across (along v) over its length
};

struct Frame {
  double cx = 0.0, cy = 0.0;      // the centre
  double cosA = 1.0, sinA = 0.0;  // the u axis
  double halfU = 1.0, halfV = 1.0;
};
// imageAspect: an image's (rows - 1) / (columns - 1); 1 for the built-in shapes.
Frame frameOf(const Placement& p, double imageAspect = 1.0);

struct Local {
  double u = 0.0, v = 0.0;
};
Local toLocal(const Frame& f, double x, double y);
std::array<double, 2> toWorld(const Frame& f, double u, double v);

// The footprint's bounding box in world metres (the corners of the square |u|, |v| <= 1).
struct Box {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};
Box footprintBox(const Frame& f);

// 1 at the centre, 0 on the footprint's edge, below 0 outside it.
double edgeDistance(Shape shape, Local l);
// The weight w above (0 where e <= 0).
double falloffWeight(double e, double falloff);
// f(u, v) of a built-in shape (not Image); 0 outside the footprint.
double profile(Shape shape, Local l);
// The blends above.
double blend(Blend mode, double in, double s, double w);

// ---- the editor's handle

// The footprint's outline in local coordinates, n points (a circle or the square's perimeter), closed by
// joining the last to the first.
std::vector<Local> outline(Shape shape, int n);
// The rotation knob: on the u axis beyond the footprint, at u = kKnobU.
inline constexpr double kKnobU = 1.25;
std::array<double, 2> knobPosition(const Frame& f);
// The rotation (degrees, -180 .. 180) whose u axis points from the centre at world point (x, y); the current
// one for the centre itself.
double rotationTowards(const Placement& p, double x, double y);

}  // namespace orogen::stamp
