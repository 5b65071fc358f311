#include "io/deflate_chunks.hpp"

#include <libdeflate.h>
#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstddef>
#include <atomic>
#include <memory>

namespace orogen::io {

Result<std::vector<std::vector<unsigned char>>> deflateChunks(
    std::size_t count, const std::function<void(std::size_t, std::vector<unsigned char>&)>& prepare, int level,
    int threads, bool storeIfLarger) {
  std::vector<std::vector<unsigned char>> out(count);
  std::atomic<bool> failed{false};
  const auto run = [&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count), [&](const tbb::blocked_range<std::size_t>& r) {
      struct Free {
        void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
      };
      std::unique_ptr<libdeflate_compressor, Free> c(libdeflate_alloc_compressor(level));
      if (!c) {
        failed = true;
        return;
      }
      // One scratch buffer per task for the stream, so only the compressed bytes are copied out (a buffer of
      // the bound's size per chunk cost a zero-fill and fresh pages the size of the image).
      std::vector<unsigned char> raw, scratch;
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        prepare(i, raw);
        const std::size_t bound = libdeflate_zlib_compress_bound(c.get(), raw.size());
        if (scratch.size() < bound) scratch.resize(bound);
        const std::size_t n = libdeflate_zlib_compress(c.get(), raw.data(), raw.size(), scratch.data(), bound);
        if (n == 0) {
          failed = true;
          return;
        }
        if (!storeIfLarger || n < raw.size()) out[i].assign(scratch.begin(), scratch.begin() + std::ptrdiff_t(n));
        // else: left empty, the caller stores the chunk's own bytes
      }
    });
  };
  // Never more threads than oneTBB has (it warns on stderr otherwise).
  tbb::task_arena arena(std::clamp(threads, 1, tbb::info::default_concurrency()));
  arena.execute(run);
  if (failed) return Error("out of memory while compressing");
  return out;
}

}  // namespace orogen::io
