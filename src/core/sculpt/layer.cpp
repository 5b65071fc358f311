// Image layers (layer.hpp): loading through the image node's loader and sampling in world space.
#include "core/sculpt/layer.hpp"

#include <algorithm>
#include <cmath>

#include "core/image_source.hpp"

namespace orogen::sculpt {

Result<Heightmap> loadLayer(const std::string& file, std::string_view baseDir) {
  const ImageLoader& loader = imageLoader();
  if (!loader) return Error("image loading is not available in this program (no loader registered)").forParameter("layer");
  ImageLoadRequest req;
  req.path = file;
  req.baseDir = std::string(baseDir);
  auto loaded = loader(req);
  if (!loaded) return std::move(std::move(loaded).error().forParameter("layer"));
  Heightmap layer = std::move(*loaded);
  for (int y = 0; y < layer.height(); ++y) {
    float* row = layer.row(y);
    for (int x = 0; x < layer.width(); ++x) {
      if (!std::isfinite(row[x]))
        return std::move(Error("layer '" + file + "': sample (" + std::to_string(x) + ", " + std::to_string(y) +
                               ") is not a finite number (a 0..1 image is expected)")
                             .forParameter("layer"));
      row[x] = std::clamp(row[x], 0.0f, 1.0f);
    }
  }
  return layer;
}

void layerRow(const Heightmap& layer, const Heightmap& map, int y, float* out) {
  const int w = map.width(), ox = map.originX(), wy = map.originY() + y;
  const int ww = map.worldWidth(), wh = map.worldHeight();
  if (layer.width() == ww && layer.height() == wh) {
    std::copy(layer.row(wy) + ox, layer.row(wy) + ox + w, out);
    return;
  }
  const double sx = ww > 1 ? double(layer.width() - 1) / double(ww - 1) : 0.0;
  const double sy = wh > 1 ? double(layer.height() - 1) / double(wh - 1) : 0.0;
  const double py = double(wy) * sy;
  for (int x = 0; x < w; ++x) out[x] = layer.sampleBilinear(double(ox + x) * sx, py);
}

}  // namespace orogen::sculpt
