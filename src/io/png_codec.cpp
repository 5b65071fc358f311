#include "io/png_codec.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace orogen::io {
namespace {

struct PngError {
  std::jmp_buf jump;
  char message[256] = {};
};

extern "C" void onPngError(png_structp png, png_const_charp msg) {
  auto* e = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(e->message, sizeof e->message, "%s", msg ? msg : "libpng error");
  std::longjmp(e->jump, 1);
}
extern "C" void onPngWarning(png_structp, png_const_charp) {}

// C-style on purpose: no object with a destructor lives across setjmp/longjmp.
bool writeRows(std::FILE* file, int w, int h, int channels, int bits, const unsigned char* data, int level,
               PngError* err) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, err, onPngError, onPngWarning);
  if (!png) {
    std::snprintf(err->message, sizeof err->message, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(err->message, sizeof err->message, "out of memory");
    return false;
  }
  if (setjmp(err->jump)) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_compression_level(png, level);
  // Heightmaps are smooth: the Up filter makes neighbouring rows cheap to code, and skipping the adaptive
  // filter search keeps a 2049x2049 16-bit map well under a second.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, level == 0 ? PNG_FILTER_NONE : PNG_FILTER_UP);
  png_set_IHDR(png, info, png_uint_32(w), png_uint_32(h), bits, channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (bits == 16) png_set_swap(png);  // PNG is big-endian; our samples are in host (little-endian) order
  const std::size_t stride = std::size_t(w) * std::size_t(channels) * std::size_t(bits / 8);
  for (int y = 0; y < h; ++y) png_write_row(png, data + std::size_t(y) * stride);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

Status writePng(const std::filesystem::path& path, int width, int height, int channels, int bits,
                const void* pixels, const PngWriteOptions& options) {
  if ((channels != 1 && channels != 3) || (bits != 8 && bits != 16))
    return Error("PNG writer: unsupported layout").inFile(path.string());
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return Error(std::string("cannot create file: ") + std::strerror(errno)).inFile(path.string());
  PngError err;
  const bool ok = writeRows(file, width, height, channels, bits, static_cast<const unsigned char*>(pixels),
                            options.compression, &err);
  const bool flushed = std::fflush(file) == 0;
  const bool closed = std::fclose(file) == 0;
  if (!ok) return Error(std::string("cannot write PNG: ") + err.message).inFile(path.string());
  if (!flushed || !closed) return Error("write failed (disk full?)").inFile(path.string());
  return {};
}

}  // namespace orogen::io
