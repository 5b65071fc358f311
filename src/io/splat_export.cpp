#include "io/splat_export.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <nlohmann/json.hpp>

#include "core/parallel.hpp"
#include "io/atomic_file.hpp"
#include "io/png_codec.hpp"

namespace orogen::io {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

constexpr std::array<const char*, 4> kChannels = {"r", "g", "b", "a"};

// "splat" followed by digits only: a layer of that name would overwrite a splat file.
bool collidesWithSplatFile(std::string_view name) {
  if (!name.starts_with("splat") || name.size() == 5) return false;
  return std::all_of(name.begin() + 5, name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

Status writePngFile(const fs::path& path, int w, int h, int channels, const std::vector<std::uint8_t>& px,
                    int compression) {
  return writePathAtomically(path, [&](const fs::path& tmp) -> Status {
    return writePng(tmp, w, h, channels, 8, px.data(), {compression});
  });
}

}  // namespace

fs::path splatFilePath(const fs::path& prefix, int k) {
  return fs::path(prefix.string() + "_splat" + std::to_string(k) + ".png");
}
fs::path splatLayerPath(const fs::path& prefix, std::string_view layerName) {
  return fs::path(prefix.string() + "_" + std::string(layerName) + ".png");
}
fs::path splatSidecarPath(const fs::path& prefix) { return fs::path(prefix.string() + ".json"); }

Status checkSplatExport(std::span<const MaterialLayer> layers, const fs::path& prefix) {
  const std::string flag = "--splat-maps " + prefix.string();
  if (layers.empty())
    return Error::usage(flag + ": the document has no material layers (add a <materials> element, see "
                               "docs/materials.md)");
  if (auto st = validateMaterials(layers); !st) return Error::usage(flag + ": " + st.error().message());
  for (const MaterialLayer& m : layers)
    if (collidesWithSplatFile(m.name))
      return Error::usage(flag + ": material layer name '" + m.name + "' is taken by the RGBA splat file " +
                          splatLayerPath(prefix, m.name).filename().string() + ": rename the layer");
  if (prefix.empty() || !prefix.has_filename()) return Error::usage(flag + ": give a file name prefix, e.g. out/alps");
  const fs::path dir = prefix.has_parent_path() ? prefix.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Error::usage(flag + ": folder " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0) return Error::usage(flag + ": folder " + dir.string() + " is not writable");
  return {};
}

Result<SplatExportResult> exportSplatMaps(std::span<const MaterialLayer> layers, const LayerWeights& weights,
                                          const Heightmap& height, const fs::path& prefix,
                                          const SplatExportOptions& options, RowRunner* rows) {
  OROGEN_TRY(checkSplatExport(layers, prefix));
  assert(std::size_t(weights.layers) == layers.size() && weights.width == height.width() &&
         weights.height == height.height() && "exportSplatMaps: weights of other layers or another size");
  const int w = weights.width, h = weights.height, L = weights.layers;
  const std::size_t n = std::size_t(w) * std::size_t(h);
  const int files = (L + 3) / 4;
  std::vector<std::vector<std::uint8_t>> grey(std::size_t(L), std::vector<std::uint8_t>(n, 0));
  std::vector<std::vector<std::uint8_t>> rgba(std::size_t(files), std::vector<std::uint8_t>(n * 4, 0));
  const auto body = [&](int y0, int y1) {
    std::array<float, kMaxMaterialLayers> wv{};
    std::array<std::uint8_t, kMaxMaterialLayers> q{};
    for (int y = y0; y < y1; ++y) {
      const int srcY = options.flipY ? h - 1 - y : y;
      for (int x = 0; x < w; ++x) {
        const std::size_t src = std::size_t(srcY) * std::size_t(w) + std::size_t(x);
        const std::size_t dst = std::size_t(y) * std::size_t(w) + std::size_t(x);
        for (int l = 0; l < L; ++l) wv[std::size_t(l)] = weights.weights[std::size_t(l) * n + src];
        quantiseWeights(std::span<const float>(wv.data(), std::size_t(L)), std::span<std::uint8_t>(q.data(), std::size_t(L)));
        for (int l = 0; l < L; ++l) {
          grey[std::size_t(l)][dst] = q[std::size_t(l)];
          rgba[std::size_t(l / 4)][dst * 4 + std::size_t(l % 4)] = q[std::size_t(l)];
        }
      }
    }
  };
  if (rows)
    rows->forRows(h, body);
  else
    body(0, h);

  SplatExportResult result;
  const auto fail = [&](Error e) -> Result<SplatExportResult> {
    std::error_code ec;
    for (const fs::path& p : result.files) fs::remove(p, ec);
    return e;
  };
  Json layerList = Json::array();
  Json splatList = Json::array();
  for (int k = 0; k < files; ++k) {
    const fs::path p = splatFilePath(prefix, k);
    if (auto st = writePngFile(p, w, h, 4, rgba[std::size_t(k)], options.pngCompression); !st) return fail(st.error());
    result.files.push_back(p);
    splatList.push_back(p.filename().string());
  }
  for (int l = 0; l < L; ++l) {
    const MaterialLayer& m = layers[std::size_t(l)];
    const fs::path p = splatLayerPath(prefix, m.name);
    if (auto st = writePngFile(p, w, h, 1, grey[std::size_t(l)], options.pngCompression); !st) return fail(st.error());
    result.files.push_back(p);
    Json j;
    j["index"] = l;
    j["name"] = m.name;
    j["colour"] = {m.colour[0], m.colour[1], m.colour[2]};
    j["splat_file"] = splatFilePath(prefix, l / 4).filename().string();
    j["channel"] = kChannels[std::size_t(l % 4)];
    j["weight_file"] = p.filename().string();
    layerList.push_back(std::move(j));
  }
  const double mh = height.extent().maxHeightMetres;
  Json j;
  j["generator"] = "orogen";
  j["kind"] = "splat-maps";
  j["width"] = w;
  j["height"] = h;
  j["metres_per_pixel"] = height.spacingMetres();
  j["size_m"] = {{"x", height.widthMetres()}, {"z", height.depthMetres()}};
  j["max_height_setting_m"] = mh;
  j["bits"] = 8;
  j["weights"] = "normalised: the layers' weights sum to 255 at every pixel (in the splat files together and in "
                 "the weight files together)";
  j["orientation"] = {{"row0", options.flipY ? "south" : "north"}, {"column0", "west"}};
  j["layers"] = std::move(layerList);
  j["splat_files"] = std::move(splatList);
  j["engines"] = {
      {"unity",
       "Terrain > Paint Texture: add one Terrain Layer per entry of 'layers', in this order; layer 4k+c is channel "
       "c (r, g, b, a) of splat_files[k]. Import each splat PNG as a texture (sRGB off, Read/Write on, no "
       "compression, no mip maps) and copy it into TerrainData.alphamapTextures[k] (or SetAlphamaps); set the "
       "alphamap resolution to the width. Same orientation as the heightmap export: flip vertically if you "
       "flipped the heightmap."},
      {"unreal",
       "Landscape > Manage > Import: add one paint layer per entry of 'layers' (a Layer Info per name, "
       "weight-blended) and choose its weight_file (8-bit grayscale, the heightmap's size) as the layer's import "
       "file, next to the PNG heightmap of the same export."}};
  const fs::path side = splatSidecarPath(prefix);
  const std::string text = j.dump(2) + "\n";
  Status st = writeFileAtomically(side, [&](std::ostream& out) -> Status {
    out.write(text.data(), std::streamsize(text.size()));
    return {};
  });
  if (!st) return fail(st.error());
  result.files.push_back(side);
  return result;
}

}  // namespace orogen::io
