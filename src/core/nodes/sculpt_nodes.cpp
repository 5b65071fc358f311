// Sculpt and paint: strokes painted by hand, stored in the `strokes` text parameter and applied in order
// (core/sculpt/strokes.hpp, docs/sculpting.md).
#include <algorithm>
#include <string>
#include <vector>

#include "core/node.hpp"
#include "core/node_builder.hpp"
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/node_util.hpp"
#include "core/sculpt/strokes.hpp"

namespace orogen::nodes {
namespace {

// The node's reach: what its strokes read around the samples they change, summed over the strokes.
NodeTypeBuilder::ReachFn strokesReach(sculpt::StrokeSet set, ParamHandle<std::string> strokes) {
  return [=](const NodeValues& v, double spacing) {
    auto parsed = sculpt::parseStrokes(set, v[strokes]);
    return parsed ? sculpt::strokesReachSamples(*parsed, spacing) : 0;
  };
}

// Scratch: a smooth stroke as wide as the map holds its blur (a float) and the blur's first pass (a double).
NodeTypeBuilder::ScratchFn strokesScratch(sculpt::StrokeSet set, ParamHandle<std::string> strokes) {
  return [=](const NodeValues& v) {
    auto parsed = sculpt::parseStrokes(set, v[strokes]);
    if (!parsed) return 0.0;
    const bool smooth = std::any_of(parsed->begin(), parsed->end(),
                                    [](const sculpt::Stroke& s) { return s.brush == sculpt::Brush::Smooth; });
    return smooth ? 12.0 : 0.0;
  };
}

constexpr std::string_view kStrokesHelp =
    "The strokes, in order: 'BRUSH r=RADIUS f=FALLOFF s=STRENGTH ...: X Y, X Y' separated by ';' (metres from "
    "the north-west corner; see docs/sculpting.md)";

}  // namespace

const NodeType& sculptNode() {
  static const auto type = [] {
    NodeTypeBuilder b("sculpt", "Sculpt", NodeCategory::Filter,
                      "Hand-made strokes applied to the input: raise, lower, smooth, flatten, roughen, ramp, erase");
    const auto strokes = b.textParam("strokes", "Strokes", kStrokesHelp);
    b.notes("Each stroke is a brush swept along a polyline: a sample at distance d from it gets the weight 1 "
            "within radius × (1 − falloff), a smoothstep down to 0 at the radius, and the brush applies once "
            "per stroke (no dabs that pile up), so strokes are resolution independent. raise adds `s` metres "
            "(negative lowers); smooth blends toward a Gaussian blur of sigma `scale` metres (3 sigma reach); "
            "flatten toward `h` metres or the height where the stroke begins; roughen adds gradient noise of "
            "feature size `scale` and amplitude `s` metres, seeded by the stroke itself; ramp toward the slope "
            "from the first point to the last (at `h` and `h2`, or the heights there); erase restores the "
            "input. The reach on tiles is what the strokes read beyond the samples they change (the smooth "
            "kernels and the distances to sampled flatten and ramp points), summed over the strokes. See "
            "docs/sculpting.md.");
    b.reach(Reach::Radius, strokesReach(sculpt::StrokeSet::Sculpt, strokes));
    b.scratch(0.0, strokesScratch(sculpt::StrokeSet::Sculpt, strokes));
    b.run([=](const NodeRun& r) -> Status {
      auto parsed = sculpt::parseStrokes(sculpt::StrokeSet::Sculpt, r[strokes]);
      if (!parsed) return std::move(parsed).error().forParameter("strokes");
      copyInput(r.context(), r.height());
      if (r.rows().cancelled()) return Error::cancelled();
      if (!sculpt::applySculptStrokes(*parsed, r.input(), r.input().extent().maxHeightMetres, r.height(), r.rows()))
        return Error::cancelled();
      return {};
    });
    return b.build();
  }();
  return *type;
}

const NodeType& paintNode() {
  static const auto type = [] {
    NodeTypeBuilder b("paint", "Paint", NodeCategory::Filter,
                      "A 0..1 mask painted by hand (paint, erase, smooth, fill by height or slope); the height passes through");
    const auto strokes = b.textParam("strokes", "Strokes", kStrokesHelp);
    const PortHandle maskPort = b.port("mask", "Mask", "0..1: the painted mask (0 where nothing was painted)");
    b.notes("The height output is the input, unchanged; the `mask` port is the painted mask, for any node's "
            "`mask` input (`mask=\"paint1:mask\"`) or a map-driven parameter (`--link NODE.KEY=paint1:mask,MIN,MAX`). "
            "It starts at 0; paint moves it toward 1 by the strength times the brush weight, erase toward 0, "
            "smooth toward its Gaussian blur (sigma `scale` metres), fill-height and fill-slope toward 1 where the "
            "input's height (metres) or slope (degrees) lies in `lo`..`hi`. It stays in 0..1. See docs/sculpting.md.");
    b.reach(Reach::Radius, strokesReach(sculpt::StrokeSet::Paint, strokes));
    b.scratch(0.0, strokesScratch(sculpt::StrokeSet::Paint, strokes));
    b.run([=](const NodeRun& r) -> Status {
      auto parsed = sculpt::parseStrokes(sculpt::StrokeSet::Paint, r[strokes]);
      if (!parsed) return std::move(parsed).error().forParameter("strokes");
      copyInput(r.context(), r.height());
      Heightmap* mask = r.port(maskPort);
      if (!mask) return r.rows().cancelled() ? Status(Error::cancelled()) : Status{};
      zeroFill(mask, r.rows());
      if (!sculpt::applyPaintStrokes(*parsed, r.input(), r.input().extent().maxHeightMetres, *mask, r.rows()))
        return Error::cancelled();
      return {};
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
