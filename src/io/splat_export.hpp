// Splat-map (layer weight map) export for game engines: the material layers' normalised weights
// (core/materials/materials.hpp) as 8-bit PNGs, the same size, orientation and tiling as the heightmap export
// (row 0 = north, column 0 = west; flipY as there). For PREFIX (a path without extension, e.g. "out/alps"):
//
//   - PREFIX_splat0.png, PREFIX_splat1.png, ...: RGBA, four layers each in layer order (layer 4k+c in channel
//     c of file k; unused channels 0): Unity terrain layers (alphamaps);
//   - PREFIX_NAME.png per layer: 8-bit grayscale, Unreal landscape paint layers;
//   - PREFIX.json: the layers in order (name, colour, splat file and channel, grayscale file), size, world
//     size, max height and engine notes.
//
// At every pixel the layers' 8-bit weights sum to exactly 255 (largest-remainder rounding, quantiseWeights),
// in the RGBA files together and in the grayscale files together. Every file is written atomically; a
// failed export removes the files it wrote. docs/materials.md is the user-facing guide.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/materials/materials.hpp"

namespace orogen {
class RowRunner;
}

namespace orogen::io {

struct SplatExportOptions {
  bool flipY = false;      // write row 0 = south, as the heightmap export's flipY
  int pngCompression = 6;  // zlib level 0-9 (weight maps compress well)
};

struct SplatExportResult {
  std::vector<std::filesystem::path> files;  // every file written, the sidecar last
};

// Checks that `prefix` can name a splat-map set for `layers` before anything is evaluated: at least one
// layer, valid unique names (validateMaterials), no name that would collide with a splat file ("splat0"),
// an existing folder. Usage errors naming the problem.
Status checkSplatExport(std::span<const MaterialLayer> layers, const std::filesystem::path& prefix);

// Writes the set for `weights` (computeLayerWeights of `layers` over `height`; `height` gives the world
// extent for the sidecar). `rows` (optional) parallelises the quantisation.
Result<SplatExportResult> exportSplatMaps(std::span<const MaterialLayer> layers, const LayerWeights& weights,
                                          const Heightmap& height, const std::filesystem::path& prefix,
                                          const SplatExportOptions& options = {}, RowRunner* rows = nullptr);

// The files of a set: PREFIX_splatK.png, PREFIX_NAME.png, PREFIX.json.
std::filesystem::path splatFilePath(const std::filesystem::path& prefix, int k);
std::filesystem::path splatLayerPath(const std::filesystem::path& prefix, std::string_view layerName);
std::filesystem::path splatSidecarPath(const std::filesystem::path& prefix);

}  // namespace orogen::io
