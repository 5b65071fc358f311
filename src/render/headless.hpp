// One-call headless rendering (the CLI's `orogen render`, tests, benchmarks) and PNG output.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/view_settings.hpp"
#include "render/terrain_mesh.hpp"

namespace orogen::render {

class Context;

struct Image {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // row-major, top row first, 4 bytes per pixel
};

struct RenderRequest {
  std::uint32_t width = 1280, height = 720;
  ViewSettings view;
  MeshOptions mesh;  // Adaptive with maxErrorMetres <= 0: viewMeshOptions(view, maxErrorPixels)
  float maxErrorPixels = kDefaultMaxErrorPixels;
  int frames = 1;  // draws the frame this many times and reports the fastest (timing runs)
  std::optional<double> seaLevelMetres;  // the terrain's sea (TerrainSettings), drawn as water
  std::shared_ptr<const Heightmap> water;  // lakes and rivers (waterSurface() of Document::waterSources()), or null
  // The material layers' colour (layerAlbedo of the document's layers: 3 floats per sample of the map), or
  // null: slope shading paints the view's palette.
  std::shared_ptr<const std::vector<float>> albedo;
  // Largest side of one rendered tile, in pixels; 0: automatic (the device's image and framebuffer limits, at
  // most kAutoTileSize). A larger picture is drawn tile by tile into one target of at most this size, each
  // tile with an off-centre projection of the whole picture's camera and the same view mesh (built once
  // for the picture's size), so the tiled picture equals the untiled one.
  std::uint32_t maxTileSize = 0;
};

inline constexpr std::uint32_t kAutoTileSize = 2048;
inline constexpr std::uint32_t kMaxRenderSize = 8192;  // largest picture side renderOffscreen accepts

struct RenderResult {
  Image image;
  double meshMs = 0.0;    // CPU view-mesh build
  double uploadMs = 0.0;  // textures + mesh upload
  double lightingMs = 0.0;  // sun shadows and ambient occlusion (core/lighting) + their upload
  double renderMs = 0.0;  // one frame: record + submit + wait (fastest of `frames`; tiled: all tiles), no readback
  double firstFrameMs = 0.0;  // the first of them (on a CPU device it compiles shader variants)
  std::size_t triangles = 0;
  float meshErrorMetres = 0.0f;  // Adaptive: the bound used
  int tiles = 1;                 // tiles drawn (1: the picture in one pass)
};

// Uploads `map`, draws it into an offscreen target of the requested size (tiled when larger than the tile
// size) and reads it back. Sizes in [1, kMaxRenderSize] (asserted; the CLI checks them).
RenderResult renderOffscreen(const Context& ctx, const Heightmap& map, const RenderRequest& request);

// Write a picture with io::writeRgbaPng(path, image.width, image.height, image.rgba).

// Root-mean-square difference of the RGB channels, in 0..255 units. Images must have the same size.
double rmse(const Image& a, const Image& b);

}  // namespace orogen::render
