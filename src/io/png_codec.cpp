#include "io/png_codec.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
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
  png_set_IHDR(png, info, png_uint_32(w), png_uint_32(h), bits,
               channels == 1 ? PNG_COLOR_TYPE_GRAY : channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (bits == 16) png_set_swap(png);  // PNG is big-endian; our samples are in host (little-endian) order
  const std::size_t stride = std::size_t(w) * std::size_t(channels) * std::size_t(bits / 8);
  for (int y = 0; y < h; ++y) png_write_row(png, data + std::size_t(y) * stride);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// The state of one read, outside the frame that calls setjmp (so nothing in it is indeterminate after a
// longjmp). C-style like writeRows.
struct PngRead {
  PngError err;
  std::FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  unsigned char* pixels = nullptr;  // malloc'd: one row, or the whole image when interlaced
  png_bytep* rows = nullptr;        // malloc'd (interlaced only)
  png_uint_32 width = 0, height = 0;
  int channels = 0, bits = 0;
  std::size_t rowBytes = 0;
  const std::function<float*(int, int)>* destination = nullptr;
  float* out = nullptr;
};

// The first channel of one decoded row as 0..1 of the sample range.
void convertRow(const PngRead* r, const unsigned char* row, float* out) {
  const std::size_t step = std::size_t(r->channels) * std::size_t(r->bits / 8);
  if (r->bits == 16) {
    for (png_uint_32 x = 0; x < r->width; ++x) {
      std::uint16_t v;
      std::memcpy(&v, row + x * step, 2);
      out[x] = float(double(v) / 65535.0);
    }
  } else {
    for (png_uint_32 x = 0; x < r->width; ++x) out[x] = float(double(row[x * step]) / 255.0);
  }
}

bool readRows(PngRead* r, png_uint_32 maxSize) {
  r->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r->err, onPngError, onPngWarning);
  if (!r->png) {
    std::snprintf(r->err.message, sizeof r->err.message, "out of memory");
    return false;
  }
  r->info = png_create_info_struct(r->png);
  if (!r->info) {
    std::snprintf(r->err.message, sizeof r->err.message, "out of memory");
    return false;
  }
  if (setjmp(r->err.jump)) return false;  // the caller frees everything
  png_init_io(r->png, r->file);
  png_read_info(r->png, r->info);
  r->width = png_get_image_width(r->png, r->info);
  r->height = png_get_image_height(r->png, r->info);
  if (r->width > maxSize || r->height > maxSize) return true;  // the caller reports the size, reads no pixel
  const int colour = png_get_color_type(r->png, r->info);
  const int depth = png_get_bit_depth(r->png, r->info);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(r->png);
  if (colour == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(r->png);
  png_set_strip_alpha(r->png);
  if (depth == 16) png_set_swap(r->png);  // to host (little-endian) order
  const int passes = png_set_interlace_handling(r->png);
  png_read_update_info(r->png, r->info);
  r->channels = png_get_channels(r->png, r->info);
  r->bits = png_get_bit_depth(r->png, r->info);
  r->rowBytes = png_get_rowbytes(r->png, r->info);
  try {
    r->out = (*r->destination)(int(r->width), int(r->height));
  } catch (...) {
    r->out = nullptr;
  }
  const bool interlaced = passes > 1;
  r->pixels = static_cast<unsigned char*>(std::malloc(r->rowBytes * (interlaced ? r->height : 1)));
  if (interlaced) r->rows = static_cast<png_bytep*>(std::malloc(sizeof(png_bytep) * r->height));
  if (!r->out || !r->pixels || (interlaced && !r->rows)) {
    std::snprintf(r->err.message, sizeof r->err.message, "out of memory");
    return false;
  }
  if (interlaced) {
    for (png_uint_32 y = 0; y < r->height; ++y) r->rows[y] = r->pixels + std::size_t(y) * r->rowBytes;
    png_read_image(r->png, r->rows);
    for (png_uint_32 y = 0; y < r->height; ++y) convertRow(r, r->rows[y], r->out + std::size_t(y) * r->width);
  } else {
    // Row by row into the caller's memory: no copy of the whole image.
    for (png_uint_32 y = 0; y < r->height; ++y) {
      png_read_row(r->png, r->pixels, nullptr);
      convertRow(r, r->pixels, r->out + std::size_t(y) * r->width);
    }
  }
  png_read_end(r->png, nullptr);
  return true;
}

}  // namespace

Result<PngSize> readPngInto(const std::filesystem::path& path, int maxSize,
                            const std::function<float*(int width, int height)>& destination) {
  PngRead r;
  r.destination = &destination;
  r.file = std::fopen(path.c_str(), "rb");
  if (!r.file) return Error(std::string("cannot open file: ") + std::strerror(errno)).inFile(path.string());
  const bool ok = readRows(&r, png_uint_32(maxSize));
  png_destroy_read_struct(r.png ? &r.png : nullptr, r.info ? &r.info : nullptr, nullptr);
  std::free(r.rows);
  std::free(r.pixels);
  std::fclose(r.file);
  if (!ok) return Error(std::string("cannot read image: ") + r.err.message).inFile(path.string());
  return PngSize{int(r.width), int(r.height)};
}

Result<PngImage> readPng(const std::filesystem::path& path, int maxSize) {
  PngImage img;
  auto size = readPngInto(path, maxSize, [&](int w, int h) {
    img.pixels.resize(std::size_t(w) * std::size_t(h));
    return img.pixels.data();
  });
  if (!size) return std::move(size).error();
  img.width = size->width;
  img.height = size->height;
  return img;
}

Status writePng(const std::filesystem::path& path, int width, int height, int channels, int bits,
                const void* pixels, const PngWriteOptions& options) {
  if ((channels != 1 && channels != 3 && channels != 4) || (bits != 8 && bits != 16))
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

namespace orogen::io {

Result<PngBytes> readPngBytes(const std::filesystem::path& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str()))
    return Error(std::string("cannot read image: ") + image.message).inFile(path.string());
  PngBytes out;
  out.width = int(image.width);
  out.height = int(image.height);
  const bool grey = (image.format & PNG_FORMAT_FLAG_COLOR) == 0;
  const bool alpha = (image.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  image.format = grey ? (alpha ? PNG_FORMAT_GA : PNG_FORMAT_GRAY) : (alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB);
  out.channels = int(PNG_IMAGE_SAMPLE_CHANNELS(image.format));
  out.pixels.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.pixels.data(), 0, nullptr)) {
    Error e = Error(std::string("cannot read image: ") + image.message).inFile(path.string());
    png_image_free(&image);
    return e;
  }
  return out;
}

}  // namespace orogen::io
