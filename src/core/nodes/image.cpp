// Image: a heightmap loaded from a file (PNG 8/16-bit, TIFF, EXR, ESRI .asc, RAW/R16, DEMs through GDAL),
// resampled to the document size, so generated detail can be stacked on real elevation data. The core knows
// nothing of files: it asks the loader that src/io registers (core/image_source.hpp, io::registerImageLoader()).
#include <algorithm>
#include <cmath>

#include "core/document.hpp"
#include "core/image_source.hpp"
#include "core/node.hpp"
#include "core/nodes/all_nodes.hpp"
#include "core/parallel.hpp"

namespace orogen::nodes {
namespace {

class ImageNode final : public NodeType {
 public:
  std::string_view type() const override { return "image"; }
  std::string_view label() const override { return "Image"; }
  std::string_view help() const override {
    return "A heightmap from a file (PNG, TIFF, EXR, .asc, RAW), resampled to the terrain size";
  }
  NodeCategory category() const override { return NodeCategory::Generator; }
  Reach reach() const override { return Reach::Local; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::string_view notes() const override {
    return "Row 0 of the file is the north edge, as Orogen's exporters write it (`flip_y` for files written "
           "south-up). With `fit` = auto, files in metres (float TIFF, EXR, .asc) keep their heights (metres / "
           "the terrain's max height) and integer files (PNG, TIFF, RAW) map 0..65535 (or 0..255) to 0..1; "
           "`stretch` maps the file's lowest..highest sample to 0..1. Then `scale` and `offset` apply. "
           "Resampling is bilinear, corner to corner. Relative paths are relative to the project's folder. "
           "DEMs (GeoTIFFs with georeferencing, SRTM .hgt, .dem, any other raster GDAL reads) are read through "
           "GDAL, loaded on first use: their heights are metres (any sample type but 8-bit; feet are converted), "
           "nodata and NaN samples become the raster's lowest height, and the geotransform's pixel size is the "
           "loaded map's spacing (`orogen analyze FILE` shows it); see docs/gis.md.";
  }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> outputs) const override {
    Heightmap& out = *outputs[0];
    const std::string& path = ctx.params.getText("path");
    if (path.empty()) return Error::usage("no file chosen: set the 'path' parameter").forParameter("path");
    const ImageLoader& loader = imageLoader();
    if (!loader) return Error("image loading is not available in this program (no loader registered)");
    ImageLoadRequest req;
    req.path = path;
    req.baseDir = std::string(ctx.baseDir);
    req.rawWidth = ctx.params.getInt("raw_width");
    req.rawHeight = ctx.params.getInt("raw_height");
    req.rawBigEndian = ctx.params.getBool("big_endian");
    auto loaded = loader(req);
    if (!loaded) return std::move(loaded).error();
    if (ctx.rows.cancelled()) return Error::cancelled();
    const Heightmap& src = *loaded;

    // Normalise the file's values to document units.
    float mul = 1.0f, add = 0.0f;
    if (ctx.params.getInt("fit") == 1) {  // stretch
      float lo = INFINITY, hi = -INFINITY;
      for (float v : src.data()) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      mul = hi > lo ? 1.0f / (hi - lo) : 0.0f;
      add = -lo * mul;
    } else if (src.extent().maxHeightMetres > 0.0) {  // values in metres (times maxHeightMetres)
      mul = float(src.extent().maxHeightMetres / ctx.terrain.maxHeightMetres);
    }
    const float scale = ctx.params.getFloat("scale");
    mul *= scale;
    add = add * scale + ctx.params.getFloat("offset");
    const bool flip = ctx.params.getBool("flip_y");

    // The file covers the whole world; a tile reads its window of it (world columns and rows).
    const int w = out.width(), h = out.height(), ox = out.originX(), oy = out.originY();
    const int ww = out.worldWidth(), wh = out.worldHeight();
    const double sx = ww > 1 ? double(src.width() - 1) / double(ww - 1) : 0.0;
    const double sy = wh > 1 ? double(src.height() - 1) / double(wh - 1) : 0.0;
    const bool same = src.width() == ww && src.height() == wh;
    if (!ctx.rows.forRows(h, [&](int y0, int y1) {
          for (int y = y0; y < y1; ++y) {
            float* o = out.row(y);
            const int sy0 = flip ? wh - 1 - (oy + y) : oy + y;
            if (same) {
              const float* s = src.row(sy0) + ox;
              for (int x = 0; x < w; ++x) o[x] = s[x] * mul + add;
            } else {
              for (int x = 0; x < w; ++x) o[x] = src.sampleBilinear(double(ox + x) * sx, double(sy0) * sy) * mul + add;
            }
          }
        }))
      return Error::cancelled();
    return {};
  }

 private:
  const std::vector<ParamSpec> params_ = {
      fileParam("path", "File", "Heightmap file: .png .tif .exr .asc .r16 .raw, or a DEM GDAL reads (.tif .hgt ...; relative to the project folder)"),
      enumParam("fit", "Fit", {"auto", "stretch"}, 0,
                "auto: metres for float files, 0..1 of the format's range for integer files; stretch: lowest..highest to 0..1"),
      floatParam("scale", "Scale", 0.0, 10.0, 1.0, "", "Multiplies the loaded heights"),
      floatParam("offset", "Offset", -2.0, 2.0, 0.0, "× max height", "Added after scaling"),
      boolParam("flip_y", "Flip north/south", false, "The file's first row is the south edge"),
      intParam("raw_width", "RAW width", 0, 16385, 0, "RAW/R16 only: samples per row (0 = square file)"),
      intParam("raw_height", "RAW height", 0, 16385, 0, "RAW/R16 only: rows (0 = square file)"),
      boolParam("big_endian", "RAW big-endian", false, "RAW/R16 only: bytes in big-endian order (Unity 'Mac')"),
  };
};

}  // namespace

const NodeType& imageNode() {
  static const ImageNode node;
  return node;
}

}  // namespace orogen::nodes
