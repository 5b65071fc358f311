// Independent chunks compressed in parallel with libdeflate (internal): TIFF strips and OpenEXR ZIP blocks are
// separate zlib streams, so a heightmap's compression can use every core. libdeflate at level 1 is also
// about twice as fast as zlib on heights, whose low mantissa bits hardly compress at all.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "core/error.hpp"

namespace orogen::io {

// Chunk i's raw bytes are made by prepare(i, raw) (it resizes and fills `raw`), then compressed to a zlib
// stream at `level` (1-12). With storeIfLarger, a chunk whose stream is not smaller than its raw bytes comes
// back empty: the caller stores the chunk's original samples instead (OpenEXR's rule; `raw` may be a
// transformed copy). Runs on at most `threads` threads. Returns the chunks in order, or an error (out of
// memory).
Result<std::vector<std::vector<unsigned char>>> deflateChunks(
    std::size_t count, const std::function<void(std::size_t i, std::vector<unsigned char>& raw)>& prepare,
    int level, int threads, bool storeIfLarger);

}  // namespace orogen::io
