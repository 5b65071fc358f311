// Stamp: a built-in shape or an image placed on the input at a position, rotation and size in world metres
// (core/stamp/stamp.hpp has the formulas, docs/sculpting.md "Stamps" the guide). Only the footprint is computed;
// every other sample is the input, bit for bit.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>

#include "core/document.hpp"
#include "core/image_source.hpp"
#include "core/node.hpp"
#include "core/node_builder.hpp"
#include "core/nodes/all_nodes.hpp"
#include "core/stamp/stamp.hpp"

namespace orogen::nodes {
namespace {

// An image stamp's picture: the loaded heightmap and its lowest .. highest sample.
struct StampImage {
  Heightmap map;
  float lo = 0.0f, hi = 0.0f;
  double aspect() const { return map.width() > 1 ? double(map.height() - 1) / double(map.width() - 1) : 1.0; }
  // f at local (u, v): bilinear, -1 .. 1 corner to corner, stretched to 0..1.
  double at(stamp::Local l) const {
    const double px = (l.u + 1.0) * 0.5 * double(map.width() - 1), py = (l.v + 1.0) * 0.5 * double(map.height() - 1);
    return hi > lo ? (double(map.sampleBilinear(px, py)) - lo) / (double(hi) - lo) : 0.0;
  }
};

Result<StampImage> loadStampImage(const std::string& file, const NodeRun& r) {
  if (file.empty())
    return Error::usage("shape 'image' needs a file: set the 'image' parameter").forParameter("image");
  const ImageLoader& loader = imageLoader();
  if (!loader) return Error("image loading is not available in this program (no loader registered)");
  ImageLoadRequest req;
  req.path = file;
  req.baseDir = std::string(r.context().baseDir);
  auto loaded = loader(req);
  if (!loaded) return std::move(std::move(loaded).error().forParameter("image"));
  StampImage img{std::move(*loaded)};
  img.lo = INFINITY;
  img.hi = -INFINITY;
  for (float v : img.map.data()) {
    img.lo = std::min(img.lo, v);
    img.hi = std::max(img.hi, v);
  }
  return img;
}

}  // namespace

const NodeType& stampNode() {
  static const auto type = [] {
    NodeTypeBuilder b("stamp", "Stamp", NodeCategory::Filter,
                      "A shape (peak, crater, mesa, dune, ridge) or an image placed on the input at a position, rotation and size");
    const auto shape = b.enumParam<stamp::Shape>(
        "shape", "Shape", {"peak", "crater", "mesa", "dune", "ridge", "image"}, 0,
        "peak: pointed summit; crater: bowl and rim; mesa: flat top, steep sides; dune: long windward slope along the "
        "rotation, steep lee; ridge: a crest along the rotation; image: the file in 'image'");
    const auto image = b.fileParam("image", "Image", "Shape 'image': a heightmap file the image node reads (.png .tif .exr .asc ...; relative to the project folder)");
    const auto x = b.param("x", "X", -1.0e7, 1.0e7, 5000.0, "m", "Centre, metres from the west edge");
    const auto y = b.param("y", "Y", -1.0e7, 1.0e7, 5000.0, "m", "Centre, metres from the north edge");
    const auto rotation = b.param("rotation", "Rotation", -180.0, 180.0, 0.0, "°", "Direction of the stamp's length: 0 = east, 90 = south");
    const auto size = b.param("size", "Size", 1.0, 1.0e7, 2000.0, "m", "Length of the footprint (its diameter for the round shapes)");
    const auto aspect = b.param("aspect", "Aspect", 0.05, 20.0, 1.0, "", "Width across over the length (an image: times its own rows/columns)");
    const auto height = b.param("height", "Height", -1.0e5, 1.0e5, 500.0, "m", "Height of the shape's top above its base (negative: a dent)");
    const auto base = b.param("base", "Base", -1.0e5, 1.0e5, 0.0, "m", "Height of the shape's foot: added in 'add', the absolute level in the others");
    const auto mode = b.enumParam<stamp::Blend>("blend", "Blend", {"add", "max", "min", "replace"}, 0,
                                                "add: onto the input; max: raise the input to it; min: carve the input down to it; replace: its surface, blended in by the falloff");
    const auto falloff = b.param("falloff", "Edge falloff", 0.0, 1.0, 0.2, "× half size", "Width of the band inside the edge where the stamp fades out");
    b.notes("Local coordinates u, v run -1..1 across the footprint (u along `rotation`); the shape's profile f "
            "(0..1, the crater's floor -0.4) gives the surface s = base + height × f metres, weighted by "
            "w = smoothstep(e / falloff) (e: 1 at the centre, 0 on the edge). add: in + w s; max: in + w (max(in, s) "
            "- in); min: in + w (min(in, s) - in); replace: in + w (s - in). Outside the footprint (a disc for peak, "
            "crater and mesa, a square for the others) the input passes unchanged. An image is sampled bilinearly, "
            "its lowest..highest sample giving f = 0..1, row 0 at v = -1. Everything is in world metres, so every "
            "resolution and every tile gets the same stamp. The formulas: src/core/stamp/stamp.hpp; docs/sculpting.md#stamps.");
    b.reach(Reach::Local);
    b.fixedScratch([=](const NodeValues& v, std::string_view baseDir) -> std::uint64_t {
      if (v[shape] != stamp::Shape::Image) return 0;
      ImageLoadRequest req;
      req.path = v[image];
      req.baseDir = std::string(baseDir);
      return imageLoadBytes(req);
    });
    b.run([=](const NodeRun& r) -> Status {
      const stamp::Shape sh = r[shape];
      std::optional<StampImage> img;
      if (sh == stamp::Shape::Image) {
        auto loaded = loadStampImage(r[image], r);
        if (!loaded) return std::move(loaded).error();
        img = std::move(*loaded);
      }
      if (r.rows().cancelled()) return Error::cancelled();
      stamp::Placement p{r[x], r[y], r[rotation], r[size], r[aspect]};
      const stamp::Frame fr = stamp::frameOf(p, img ? img->aspect() : 1.0);
      const stamp::Blend bm = r[mode];
      const double maxH = r.terrain().maxHeightMetres, h = r[height], s0 = r[base], fo = r[falloff];

      // The samples the footprint may touch (a sample of margin), as this map's columns and rows.
      const double dx = r.spacing();
      const stamp::Box box = stamp::footprintBox(fr);
      const auto first = [&](double m, int origin) { return int(std::clamp(std::floor(m / dx) - 1.0, -1.0e9, 1.0e9)) - origin; };
      const auto last = [&](double m, int origin) { return int(std::clamp(std::ceil(m / dx) + 1.0, -1.0e9, 1.0e9)) - origin; };
      const int W = r.width();
      const int c0 = std::max(first(box.x0, r.worldX(0)), 0), c1 = std::min(last(box.x1, r.worldX(0)), W - 1);
      const int j0 = first(box.y0, r.worldY(0)), j1 = last(box.y1, r.worldY(0));
      Heightmap& out = r.height();
      return r.forEachRow([&](int row) {
        const float* in = r.input().row(row);
        float* o = out.row(row);
        std::memcpy(o, in, std::size_t(W) * sizeof(float));
        if (row < j0 || row > j1) return;
        const double wy = double(r.worldY(row)) * dx;
        for (int c = c0; c <= c1; ++c) {
          const stamp::Local l = stamp::toLocal(fr, double(r.worldX(c)) * dx, wy);
          const double w = stamp::falloffWeight(stamp::edgeDistance(sh, l), fo);
          if (w <= 0.0) continue;
          const double f = img ? img->at(l) : stamp::profile(sh, l);
          const double s = (s0 + h * f) / maxH;
          o[c] = float(stamp::blend(bm, double(in[c]), s, w));
        }
      });
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
