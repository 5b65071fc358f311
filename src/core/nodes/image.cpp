// Image: a heightmap loaded from a file (PNG 8/16-bit, TIFF, EXR, ESRI .asc, RAW/R16, DEMs through GDAL),
// resampled to the document size, so generated detail can be stacked on real elevation data. The core knows
// nothing of files: it asks the loader that src/io registers (core/image_source.hpp, io::registerImageLoader()).
#include <algorithm>
#include <cmath>

#include "core/document.hpp"
#include "core/image_source.hpp"
#include "core/node.hpp"
#include "core/node_builder.hpp"
#include "core/nodes/all_nodes.hpp"
#include "core/parallel.hpp"

namespace orogen::nodes {

const NodeType& imageNode() {
  static const auto type = [] {
    NodeTypeBuilder b("image", "Image", NodeCategory::Generator,
                      "A heightmap from a file (PNG, TIFF, EXR, .asc, RAW), resampled to the terrain size");
    const auto path = b.fileParam("path", "File", "Heightmap file: .png .tif .exr .asc .r16 .raw, or a DEM GDAL reads (.tif .hgt ...; relative to the project folder)");
    const auto fit = b.enumParam("fit", "Fit", {"auto", "stretch"}, 0,
                                 "auto: metres for float files, 0..1 of the format's range for integer files; stretch: lowest..highest to 0..1");
    const auto scaleParam = b.spec<float>(floatParam("scale", "Scale", 0.0, 10.0, 1.0, "", "Multiplies the loaded heights"));
    const auto offset = b.spec<float>(floatParam("offset", "Offset", -2.0, 2.0, 0.0, "× max height", "Added after scaling"));
    const auto flipY = b.boolParam("flip_y", "Flip north/south", false, "The file's first row is the south edge");
    const auto rawWidth = b.intParam("raw_width", "RAW width", 0, 16385, 0, "RAW/R16 only: samples per row (0 = square file)");
    const auto rawHeight = b.intParam("raw_height", "RAW height", 0, 16385, 0, "RAW/R16 only: rows (0 = square file)");
    const auto bigEndian = b.boolParam("big_endian", "RAW big-endian", false, "RAW/R16 only: bytes in big-endian order (Unity 'Mac')");
    b.notes("Row 0 of the file is the north edge, as Orogen's exporters write it (`flip_y` for files written "
            "south-up). With `fit` = auto, files in metres (float TIFF, EXR, .asc) keep their heights (metres / "
            "the terrain's max height) and integer files (PNG, TIFF, RAW) map 0..65535 (or 0..255) to 0..1; "
            "`stretch` maps the file's lowest..highest sample to 0..1. Then `scale` and `offset` apply. "
            "Resampling is bilinear, corner to corner. Relative paths are relative to the project's folder. "
            "DEMs (GeoTIFFs with georeferencing, SRTM .hgt, .dem, any other raster GDAL reads) are read through "
            "GDAL, loaded on first use: their heights are metres (any sample type but 8-bit; feet are converted), "
            "nodata and NaN samples become the raster's lowest height, and the geotransform's pixel size is the "
            "loaded map's spacing (`orogen analyze FILE` shows it); see docs/gis.md.");
    b.reach(Reach::Local);
    b.fixedScratch([=](const NodeValues& v, std::string_view baseDir) {
      return imageLoadBytes({v[path], v[rawWidth], v[rawHeight], v[bigEndian], std::string(baseDir)});
    });
    b.run([=](const NodeRun& r) -> Status {
      Heightmap& out = r.height();
      const std::string& file = r[path];
      if (file.empty()) return Error::usage("no file chosen: set the 'path' parameter").forParameter("path");
      const ImageLoader& loader = imageLoader();
      if (!loader) return Error("image loading is not available in this program (no loader registered)");
      ImageLoadRequest req;
      req.path = file;
      req.baseDir = std::string(r.context().baseDir);
      req.rawWidth = r[rawWidth];
      req.rawHeight = r[rawHeight];
      req.rawBigEndian = r[bigEndian];
      auto loaded = loader(req);
      if (!loaded) return std::move(loaded).error();
      if (r.rows().cancelled()) return Error::cancelled();
      const Heightmap& src = *loaded;

      // Normalise the file's values to document units.
      float mul = 1.0f, add = 0.0f;
      if (r[fit] == 1) {  // stretch
        float lo = INFINITY, hi = -INFINITY;
        for (float v : src.data()) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
        mul = hi > lo ? 1.0f / (hi - lo) : 0.0f;
        add = -lo * mul;
      } else if (src.extent().maxHeightMetres > 0.0) {  // values in metres (times maxHeightMetres)
        mul = float(src.extent().maxHeightMetres / r.terrain().maxHeightMetres);
      }
      const float scale = r[scaleParam];
      mul *= scale;
      add = add * scale + r[offset];
      const bool flip = r[flipY];

      // The file covers the whole world; a tile reads its window of it (world columns and rows).
      const int w = r.width(), ox = r.worldX(0), oy = r.worldY(0);
      const int ww = out.worldWidth(), wh = out.worldHeight();
      const double sx = ww > 1 ? double(src.width() - 1) / double(ww - 1) : 0.0;
      const double sy = wh > 1 ? double(src.height() - 1) / double(wh - 1) : 0.0;
      const bool same = src.width() == ww && src.height() == wh;
      return r.forEachRow([&](int y) {
        float* o = out.row(y);
        const int sy0 = flip ? wh - 1 - (oy + y) : oy + y;
        if (same) {
          const float* s = src.row(sy0) + ox;
          for (int x = 0; x < w; ++x) o[x] = s[x] * mul + add;
        } else {
          for (int x = 0; x < w; ++x) o[x] = src.sampleBilinear(double(ox + x) * sx, double(sy0) * sy) * mul + add;
        }
      });
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
