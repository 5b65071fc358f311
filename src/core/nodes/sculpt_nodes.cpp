// Sculpt and paint: strokes painted by hand, stored in the `strokes` text parameter and applied in order
// (core/sculpt/strokes.hpp, docs/sculpting.md).
#include <algorithm>
#include <string>
#include <vector>

#include "core/node.hpp"
#include "core/node_builder.hpp"
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/node_util.hpp"
#include "core/image_source.hpp"
#include "core/sculpt/layer.hpp"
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

bool hasBrush(const std::vector<sculpt::Stroke>& strokes, sculpt::Brush brush) {
  return std::any_of(strokes.begin(), strokes.end(), [=](const sculpt::Stroke& s) { return s.brush == brush; });
}

// Scratch: a smooth stroke as wide as the map holds its blur (a float) and the blur's first pass (a double); with
// a layer, the sculpt node's erase strokes hold the layered input (a float). The layer's image: layerImageScratch.
NodeTypeBuilder::ScratchFn strokesScratch(sculpt::StrokeSet set, ParamHandle<std::string> strokes,
                                          ParamHandle<std::string> layer) {
  return [=](const NodeValues& v) {
    auto parsed = sculpt::parseStrokes(set, v[strokes]);
    if (!parsed) return 0.0;
    double bytes = hasBrush(*parsed, sculpt::Brush::Smooth) ? 12.0 : 0.0;
    if (!v[layer].empty() && set == sculpt::StrokeSet::Sculpt && hasBrush(*parsed, sculpt::Brush::Erase)) bytes += 4.0;
    return bytes;
  };
}

// The layer image, decoded at its own size while run() applies it.
NodeTypeBuilder::FixedScratchFn layerImageScratch(ParamHandle<std::string> layer) {
  return [=](const NodeValues& v, std::string_view baseDir) -> std::uint64_t {
    ImageLoadRequest req;
    req.path = v[layer];
    req.baseDir = std::string(baseDir);
    return imageLoadBytes(req);
  };
}

// The sculpt node's output before its strokes: the input plus the layer's (v - 0.5) * 2 * layer_scale metres.
Status applyHeightLayer(const NodeRun& r, const Heightmap& layer, double layerScale) {
  const Heightmap& in = r.input();
  Heightmap& out = r.height();
  const double k = 2.0 * layerScale / in.extent().maxHeightMetres;  // map units per unit of the layer
  return r.forEachRow([&](int y) {
    float* o = out.row(y);
    const float* i = in.row(y);
    sculpt::layerRow(layer, out, y, o);
    for (int x = 0; x < r.width(); ++x) o[x] = float(double(i[x]) + (double(o[x]) - 0.5) * k);
  });
}

// The sculpt node's `delta` port: (out - in) / (2 * layer_scale) + 0.5 in metres, clamped to 0..1.
Status writeDelta(const NodeRun& r, Heightmap& delta, double layerScale) {
  const double k = r.input().extent().maxHeightMetres / (2.0 * layerScale);
  return r.forEachRow([&](int y) {
    const float* i = r.input().row(y);
    const float* o = r.height().row(y);
    float* d = delta.row(y);
    for (int x = 0; x < r.width(); ++x) d[x] = float(std::clamp((double(o[x]) - i[x]) * k + 0.5, 0.0, 1.0));
  });
}

constexpr std::string_view kLayerHelp =
    "Optional: a 0..1 image over the whole terrain (16-bit PNG, EXR, any file the image node reads; relative to "
    "the project folder), applied before the strokes";

constexpr std::string_view kStrokesHelp =
    "The strokes, in order: 'BRUSH r=RADIUS f=FALLOFF s=STRENGTH ...: X Y, X Y' separated by ';' (metres from "
    "the north-west corner; see docs/sculpting.md)";

}  // namespace

const NodeType& sculptNode() {
  static const auto type = [] {
    NodeTypeBuilder b("sculpt", "Sculpt", NodeCategory::Filter,
                      "Hand-made strokes applied to the input: raise, lower, smooth, flatten, roughen, ramp, erase");
    const auto strokes = b.textParam("strokes", "Strokes", kStrokesHelp);
    const auto layer = b.fileParam("layer", "Image layer", kLayerHelp);
    const auto layerScale = b.param("layer_scale", "Layer scale", 0.01, 1.0e5, 100.0, "m",
                                    "The layer's height change at 1 (at 0 its negative, at 0.5 none); the delta port's too");
    const PortHandle deltaPort =
        b.port("delta", "Delta", "0..1: (output − input) / (2 × layer_scale) + 0.5, clamped: the bake `layer` reads back");
    b.notes("Each stroke is a brush swept along a polyline: a sample at distance d from it gets the weight 1 "
            "within radius × (1 − falloff), a smoothstep down to 0 at the radius, and the brush applies once "
            "per stroke (no dabs that pile up), so strokes are resolution independent. raise adds `s` metres "
            "(negative lowers); smooth blends toward a Gaussian blur of sigma `scale` metres (3 sigma reach); "
            "flatten toward `h` metres or the height where the stroke begins; roughen adds gradient noise of "
            "feature size `scale` and amplitude `s` metres, seeded by the stroke itself; ramp toward the slope "
            "from the first point to the last (at `h` and `h2`, or the heights there); erase restores the "
            "input. The reach on tiles is what the strokes read beyond the samples they change (the smooth "
            "kernels and the distances to sampled flatten and ramp points), summed over the strokes. An image "
            "`layer` (0..1, spanning the terrain, sampled bilinearly) adds (v − 0.5) × 2 × `layer_scale` metres to "
            "the input before the strokes (erase restores that); the `delta` port, (output − input) / (2 × "
            "`layer_scale`) + 0.5, is its bake: `--export NODE:delta=FILE.png`. Changes beyond ± `layer_scale` "
            "clip. See docs/sculpting.md.");
    b.reach(Reach::Radius, strokesReach(sculpt::StrokeSet::Sculpt, strokes));
    b.scratch(0.0, strokesScratch(sculpt::StrokeSet::Sculpt, strokes, layer));
    b.fixedScratch(layerImageScratch(layer));
    b.run([=](const NodeRun& r) -> Status {
      auto parsed = sculpt::parseStrokes(sculpt::StrokeSet::Sculpt, r[strokes]);
      if (!parsed) return std::move(parsed).error().forParameter("strokes");
      const double maxH = r.input().extent().maxHeightMetres;
      if (r[layer].empty()) {
        copyInput(r.context(), r.height());
        if (r.rows().cancelled()) return Error::cancelled();
        if (!sculpt::applySculptStrokes(*parsed, r.input(), maxH, r.height(), r.rows())) return Error::cancelled();
      } else {
        auto image = sculpt::loadLayer(r[layer], r.context().baseDir);
        if (!image) return std::move(image).error();
        OROGEN_TRY(applyHeightLayer(r, *image, r[layerScale]));
        if (r.rows().cancelled()) return Error::cancelled();
        // Erase restores the layered input: a copy of it, only when a stroke erases.
        const Heightmap layered = hasBrush(*parsed, sculpt::Brush::Erase) ? r.height() : Heightmap();
        if (!sculpt::applySculptStrokes(*parsed, layered.empty() ? r.input() : layered, maxH, r.height(), r.rows()))
          return Error::cancelled();
      }
      if (Heightmap* delta = r.port(deltaPort)) return writeDelta(r, *delta, r[layerScale]);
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
    const auto layer = b.fileParam("layer", "Image layer", kLayerHelp);
    const PortHandle maskPort = b.port("mask", "Mask", "0..1: the painted mask (0, or the layer, where nothing was painted)");
    b.notes("The height output is the input, unchanged; the `mask` port is the painted mask, for any node's "
            "`mask` input (`mask=\"paint1:mask\"`) or a map-driven parameter (`--link NODE.KEY=paint1:mask,MIN,MAX`). "
            "It starts at 0, or at the image `layer` (0..1, spanning the terrain, sampled bilinearly; a `mask` bake "
            "reads back: `--export NODE:mask=FILE.png`); paint moves it toward 1 by the strength times the brush weight, erase toward 0, "
            "smooth toward its Gaussian blur (sigma `scale` metres), fill-height and fill-slope toward 1 where the "
            "input's height (metres) or slope (degrees) lies in `lo`..`hi`. It stays in 0..1. See docs/sculpting.md.");
    b.reach(Reach::Radius, strokesReach(sculpt::StrokeSet::Paint, strokes));
    b.scratch(0.0, strokesScratch(sculpt::StrokeSet::Paint, strokes, layer));
    b.fixedScratch(layerImageScratch(layer));
    b.run([=](const NodeRun& r) -> Status {
      auto parsed = sculpt::parseStrokes(sculpt::StrokeSet::Paint, r[strokes]);
      if (!parsed) return std::move(parsed).error().forParameter("strokes");
      copyInput(r.context(), r.height());
      Heightmap* mask = r.port(maskPort);
      if (!mask) return r.rows().cancelled() ? Status(Error::cancelled()) : Status{};
      if (r[layer].empty()) {
        zeroFill(mask, r.rows());
      } else {
        auto image = sculpt::loadLayer(r[layer], r.context().baseDir);
        if (!image) return std::move(image).error();
        OROGEN_TRY(r.forEachRow([&](int y) { sculpt::layerRow(*image, *mask, y, mask->row(y)); }));
      }
      if (!sculpt::applyPaintStrokes(*parsed, r.input(), r.input().extent().maxHeightMetres, *mask, r.rows()))
        return Error::cancelled();
      return {};
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
