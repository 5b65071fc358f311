#include "io/exr_codec.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfThreading.h>
#include <openexr.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "io/deflate_chunks.hpp"
#include "io/file_util.hpp"

namespace orogen::io {
namespace fs = std::filesystem;
namespace {

// OpenEXR's one global pool of worker threads, made once with a thread per core; each file then uses at most
// the threads its caller allows.
int poolThreads(int wanted) {
  static std::once_flag once;
  static int size = 0;
  std::call_once(once, [] {
    size = std::clamp(int(std::thread::hardware_concurrency()), 1, 64);
    Imf::setGlobalThreadCount(size);
  });
  return std::clamp(wanted, 0, size);
}

}  // namespace

namespace {

// OpenEXR's core library reports errors through a callback: the first message of the current call is kept.
thread_local std::string tExrMessage;
extern "C" void onExrError(exr_const_context_t, exr_result_t code, const char* msg) {
  if (tExrMessage.empty()) tExrMessage = msg && *msg ? msg : exr_get_default_error_message(code);
}

// What OpenEXR's ZIP compressor does to a block before deflating it (ImfZip.cpp): bytes split into even and
// odd positions, then each byte replaced by its difference to the previous one (plus 128).
void zipPredict(const unsigned char* raw, std::size_t n, std::vector<unsigned char>& out) {
  out.resize(n);
  unsigned char* t1 = out.data();
  unsigned char* t2 = out.data() + (n + 1) / 2;
  for (std::size_t i = 0; i < n; i += 2) {
    *t1++ = raw[i];
    if (i + 1 < n) *t2++ = raw[i + 1];
  }
  int p = n ? out[0] : 0;
  for (std::size_t i = 1; i < n; ++i) {
    const int d = int(out[i]) - p + (128 + 256);
    p = out[i];
    out[i] = static_cast<unsigned char>(d);
  }
}

constexpr int kZipLines = 16;  // scanlines per ZIP_COMPRESSION block

}  // namespace

// The blocks are compressed here, in parallel with libdeflate (deflate_chunks.hpp), and handed to OpenEXR's
// core library as they are stored (exr_write_scanline_chunk): its own ZIP encoder is serial zlib, ~1 s for a
// 2049^2 map on this machine's cores.
Status writeExr(const fs::path& path, int width, int height, const float* pixels, int threads) {
  const std::size_t rowBytes = std::size_t(width) * sizeof(float);
  const std::size_t chunks = (std::size_t(height) + kZipLines - 1) / kZipLines;
  auto packed = deflateChunks(
      chunks,
      [&](std::size_t i, std::vector<unsigned char>& raw) {
        const std::size_t y0 = i * kZipLines, y1 = std::min<std::size_t>(std::size_t(height), y0 + kZipLines);
        // One float channel, little-endian (OpenEXR's byte order, and this build's): rows as they are.
        zipPredict(reinterpret_cast<const unsigned char*>(pixels) + y0 * rowBytes, (y1 - y0) * rowBytes, raw);
      },
      1, threads, true);
  if (!packed) return Error("cannot write EXR: " + packed.error().message()).inFile(path.string());

  tExrMessage.clear();
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.error_handler_fn = onExrError;
  exr_context_t ctx = nullptr;
  const auto failed = [&](exr_result_t rc) {
    if (ctx) exr_finish(&ctx);
    const std::string why = tExrMessage.empty() ? exr_get_default_error_message(rc) : tExrMessage;
    return Error("cannot write EXR: " + oneLine(why)).inFile(path.string());
  };
  exr_result_t rc = exr_start_write(&ctx, path.c_str(), EXR_WRITE_FILE_DIRECTLY, &init);
  if (rc != EXR_ERR_SUCCESS) return failed(rc);
  int part = 0;
  if ((rc = exr_add_part(ctx, "", EXR_STORAGE_SCANLINE, &part)) != EXR_ERR_SUCCESS) return failed(rc);
  if ((rc = exr_initialize_required_attr_simple(ctx, part, width, height, EXR_COMPRESSION_ZIP)) != EXR_ERR_SUCCESS)
    return failed(rc);
  if ((rc = exr_add_channel(ctx, part, "Y", EXR_PIXEL_FLOAT, EXR_PERCEPTUALLY_LINEAR, 1, 1)) != EXR_ERR_SUCCESS)
    return failed(rc);
  if ((rc = exr_write_header(ctx)) != EXR_ERR_SUCCESS) return failed(rc);
  for (std::size_t i = 0; i < chunks; ++i) {
    const std::vector<unsigned char>& c = (*packed)[i];
    const std::size_t y0 = i * kZipLines, y1 = std::min<std::size_t>(std::size_t(height), y0 + kZipLines);
    // A block that does not shrink is stored as its samples (the reader tells by its size).
    const void* data = c.empty() ? static_cast<const void*>(pixels + y0 * std::size_t(width)) : c.data();
    const std::size_t size = c.empty() ? (y1 - y0) * rowBytes : c.size();
    rc = exr_write_scanline_chunk(ctx, part, int(y0), data, size);
    if (rc != EXR_ERR_SUCCESS) return failed(rc);
  }
  rc = exr_finish(&ctx);
  ctx = nullptr;
  if (rc != EXR_ERR_SUCCESS) return failed(rc);
  return {};
}

Result<DecodedImage> readExr(const fs::path& path, int maxSize, int threads) {
  DecodedImage img;
  try {
    Imf::InputFile file(path.c_str(), poolThreads(threads));
    const Imf::Header& header = file.header();
    const Imath::Box2i dw = header.dataWindow();
    const long long w = (long long)dw.max.x - dw.min.x + 1, h = (long long)dw.max.y - dw.min.y + 1;
    img.width = int(std::clamp<long long>(w, 0, 1 << 30));
    img.height = int(std::clamp<long long>(h, 0, 1 << 30));
    if (w < 1 || h < 1 || w > maxSize || h > maxSize) return img;
    const Imf::ChannelList& channels = header.channels();
    const Imf::Channel* channel = nullptr;
    const char* name = nullptr;
    for (const char* want : {"R", "Y"})
      if (const Imf::Channel* c = channels.findChannel(want); c && !channel) {
        channel = c;
        name = want;
      }
    if (!channel && channels.begin() != channels.end()) {
      channel = &channels.begin().channel();
      name = channels.begin().name();
    }
    if (!channel) return Error("cannot read image: the EXR file has no channels").inFile(path.string());
    if (channel->xSampling != 1 || channel->ySampling != 1)
      return Error(std::string("cannot read image: channel ") + name + " is subsampled").inFile(path.string());
    img.isFloat = channel->type != Imf::UINT;
    img.pixels.assign(std::size_t(w) * std::size_t(h), 0.0f);
    Imf::FrameBuffer fb;
    fb.insert(name, Imf::Slice::Make(Imf::FLOAT, img.pixels.data(), dw, sizeof(float), sizeof(float) * std::size_t(w)));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
  } catch (const std::exception& e) {
    return Error("cannot read image: " + oneLine(e.what())).inFile(path.string());
  }
  if (!img.isFloat)  // 32-bit unsigned integers as 0..1 of their range, as OpenImageIO gives them
    for (float& v : img.pixels) v = float(double(v) / 4294967295.0);
  return img;
}

}  // namespace orogen::io
