// Heightmap images for the image node. The core knows nothing of files: src/io registers a loader at
// start-up (io::registerImageLoader(), called once by the program's entry point, app::runCli, for every
// command and the editor alike), and the image node asks it for the decoded heightmap. The folder relative
// paths resolve against travels with each request (Document::baseDir), not with the loader.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/error.hpp"
#include "core/heightmap.hpp"

namespace orogen {

struct ImageLoadRequest {
  std::string path;      // as written in the project (relative paths: relative to baseDir)
  int rawWidth = 0;      // RAW/R16 only: the size of the file's grid
  int rawHeight = 0;
  bool rawBigEndian = false;
  std::string baseDir = {};  // the document's folder (Document::baseDir); empty: the current folder
};

// Returns the image as a heightmap of its own size, heights normalised to [0, 1] of the format's range
// (or metres / maxHeight for float formats, decided by the loader). Errors name the file.
using ImageLoader = std::function<Result<Heightmap>(const ImageLoadRequest&)>;

// Set once at start-up by the application, before any evaluation (not thread-safe against evaluation).
void setImageLoader(ImageLoader loader);
const ImageLoader& imageLoader();  // empty if none registered

// What loading an image holds at its peak, in bytes (the decoded heightmap, the decoder's buffers and, for
// text and RAW files, the file's bytes), read from the file's header without decoding it: memory estimates
// (estimateMemory) add it at the nodes that load images. Registered with the loader (io::registerImageLoader, io::probeLoadBytes).
using ImageProber = std::function<Result<std::uint64_t>(const ImageLoadRequest&)>;
void setImageProber(ImageProber prober);
// The prober's figure for `request`; 0 when no prober is registered or the header cannot be read (the run
// itself then reports the file's error).
std::uint64_t imageLoadBytes(const ImageLoadRequest& request);

}  // namespace orogen
