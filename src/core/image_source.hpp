// Heightmap images for the image node. The core knows nothing of files: src/io registers a loader at
// start-up (io::registerImageLoader(), called once by the program's entry point, app::runCli, for every
// command and the editor alike), and the image node asks it for the decoded heightmap. The folder relative
// paths resolve against travels with each request (Document::baseDir), not with the loader.
#pragma once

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

}  // namespace orogen
