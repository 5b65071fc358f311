// Heightmap import: PNG (8/16-bit), TIFF (8/16-bit, float), OpenEXR, ESRI ASCII grid (.asc), RAW/R16.
//
// Orientation: row 0 of the file is row 0 of the heightmap (north), the way every exporter writes it.
// Units of the returned heightmap's values, flagged by extent().maxHeightMetres:
//   - integer formats (PNG, integer TIFF, RAW): 0..1 over the format's range (v / 65535, v / 255), and
//     extent().maxHeightMetres == 0 ("no unit");
//   - float formats (float TIFF, EXR) and .asc: metres, and extent().maxHeightMetres == 1 (1.0 == 1 m).
// Corrupt, truncated or oversized (over 16385 samples a side) files give an error naming the file; nothing
// crashes (tests/io feed random and truncated bytes to every loader under ASan+UBSan).
#pragma once

#include <cstdint>
#include <filesystem>

#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/image_source.hpp"

namespace orogen::io {

// Loads `request.path` (relative paths resolve against `request.baseDir`; empty = the current folder).
Result<Heightmap> importHeightmap(const ImageLoadRequest& request);

// What importHeightmap(request) holds at its peak, in bytes, from the file's header (core/image_source.hpp's
// ImageProber; registerImageLoader registers it). ImageMemory.* (tests/io) measures each format's figure.
Result<std::uint64_t> probeLoadBytes(const ImageLoadRequest& request);

// Registers importHeightmap (with a small cache of recently decoded files, kept from a file's second load on)
// as the core's image loader
// (orogen::setImageLoader); relative paths resolve against each request's baseDir (Document::baseDir).
// The program calls it once at start (app::runCli), before anything evaluates. Not thread-safe against
// evaluation.
void registerImageLoader();

}  // namespace orogen::io
