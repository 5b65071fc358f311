#include "io/png_codec.hpp"

#include "core/huge_pages.hpp"

#include <fcntl.h>
#include <libdeflate.h>
#include <sys/stat.h>
#include <unistd.h>
#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <vector>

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

// The fast path for the PNGs heightmaps come in (every file Orogen writes): non-interlaced, 8 or 16 bits,
// grey, grey+alpha, RGB or RGBA. The file is read whole, every chunk's CRC checked, the IDAT stream inflated
// by libdeflate (about three times zlib's speed, and it checks the stream's Adler-32 and exact length) and
// unfiltered here, straight into the caller's memory. Anything else — another layout, an unknown critical
// chunk, and any damage at all — returns false before `destination` is called, and libpng reads the file
// (and words the error) as before.
std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

bool readPngFast(const std::filesystem::path& path, png_uint_32 maxSize,
                 const std::function<float*(int, int)>& destination, PngSize& size) {
  // The file, read whole into memory that is not zero-filled first (fresh pages are what costs here).
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  struct stat st {};
  struct FreeBytes {
    std::size_t n = 0;
    void operator()(unsigned char* p) const { HugePageAllocator<unsigned char>().deallocate(p, n); }
  };
  std::unique_ptr<unsigned char[], FreeBytes> bytes(nullptr, FreeBytes{});
  std::size_t n = 0;
  if (::fstat(fd, &st) == 0 && st.st_size > 0 && st.st_size < (off_t(1) << 40)) {
    n = std::size_t(st.st_size);
    try {  // on huge pages when large (core/huge_pages.hpp): a fault per 2 MiB, not per 4 KiB
      bytes = std::unique_ptr<unsigned char[], FreeBytes>(HugePageAllocator<unsigned char>().allocate(n), FreeBytes{n});
    } catch (const std::bad_alloc&) {
    }
    for (std::size_t got = 0; bytes && got < n;) {
      const ssize_t r = ::read(fd, bytes.get() + got, n - got);
      if (r <= 0) {
        bytes.reset();
        break;
      }
      got += std::size_t(r);
    }
  }
  ::close(fd);
  static const unsigned char kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (!bytes || n < 8 + 25 || std::memcmp(bytes.get(), kSignature, 8) != 0) return false;
  png_uint_32 w = 0, h = 0;
  int depth = 0, colour = -1;
  std::size_t idat = 0;  // the IDAT payloads, moved together at the start of `bytes` as they are met
  bool header = false, end = false;
  for (std::size_t at = 8; at + 12 <= n && !end;) {
    const std::uint32_t len = be32(&bytes[at]);
    if (len > n - at - 12) return false;  // truncated
    unsigned char* type = &bytes[at + 4];
    unsigned char* data = type + 4;
    const bool critical = (type[0] & 0x20) == 0;
    if (libdeflate_crc32(0, type, std::size_t(len) + 4) != be32(data + len)) {
      if (critical) return false;
    } else if (!header) {
      if (std::memcmp(type, "IHDR", 4) != 0 || len != 13) return false;
      w = be32(data);
      h = be32(data + 4);
      depth = data[8];
      colour = data[9];
      if (w == 0 || h == 0 || data[10] != 0 || data[11] != 0) return false;
      if (w > maxSize || h > maxSize) {  // the caller reports the size; nothing is decoded
        size = {int(std::min<png_uint_32>(w, 1u << 30)), int(std::min<png_uint_32>(h, 1u << 30))};
        return true;
      }
      if (data[12] != 0 || (depth != 8 && depth != 16) || (colour != 0 && colour != 2 && colour != 4 && colour != 6))
        return false;  // interlaced, palette or fewer than 8 bits: libpng
      header = true;
    } else if (std::memcmp(type, "IDAT", 4) == 0) {
      std::memmove(&bytes[idat], data, len);  // idat <= at: the payloads only ever move towards the start
      idat += len;
    } else if (std::memcmp(type, "IEND", 4) == 0) {
      end = true;
    } else if (critical && std::memcmp(type, "PLTE", 4) != 0) {
      return false;  // an unknown critical chunk
    }
    at += std::size_t(len) + 12;
  }
  if (!header || !end || idat == 0) return false;
  const std::size_t channels = colour == 0 ? 1 : colour == 4 ? 2 : colour == 2 ? 3 : 4;
  const std::size_t bpp = channels * std::size_t(depth / 8);  // bytes per pixel
  const std::size_t rowBytes = std::size_t(w) * bpp;
  const std::size_t stride = rowBytes + 1;  // each row starts with its filter type
  const std::size_t samples = std::size_t(w) * std::size_t(h);
  // The stream inflates into the end of the caller's float buffer when it fits there (grey and grey+alpha
  // 8-bit, grey 16-bit: stride <= 4 w), else into a buffer of its own; either way before the caller's memory
  // is asked for, so a damaged stream still goes to libpng with nothing written.
  const bool inPlace = stride <= 4 * std::size_t(w);
  std::unique_ptr<unsigned char[]> own;
  float* out = nullptr;
  unsigned char* raw = nullptr;
  struct Free {
    void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
  };
  std::unique_ptr<libdeflate_decompressor, Free> inflater(libdeflate_alloc_decompressor());
  if (!inflater) return false;
  if (!inPlace) {
    own.reset(new (std::nothrow) unsigned char[stride * h]);
    if (!own) return false;
    raw = own.get();
    if (libdeflate_zlib_decompress(inflater.get(), bytes.get(), idat, raw, stride * h, nullptr) != LIBDEFLATE_SUCCESS)
      return false;  // damaged, or not exactly the image's size
    for (png_uint_32 y = 0; y < h; ++y)
      if (raw[std::size_t(y) * stride] > 4) return false;  // an unknown filter
  }
  try {
    out = destination(int(w), int(h));
  } catch (...) {
    out = nullptr;
  }
  if (!out) return false;
  if (inPlace) {
    raw = reinterpret_cast<unsigned char*>(out) + samples * sizeof(float) - stride * h;
    if (libdeflate_zlib_decompress(inflater.get(), bytes.get(), idat, raw, stride * h, nullptr) != LIBDEFLATE_SUCCESS)
      return false;  // libpng then reads the file again, into memory asked for again
    for (png_uint_32 y = 0; y < h; ++y)
      if (raw[std::size_t(y) * stride] > 4) return false;
  }
  bytes.reset();
  // Unfiltered one row at a time into `cur` (the previous row kept in `prev`), then converted: writing
  // output row y never reaches raw row y + 1 when the stream sits at the buffer's end (stride <= 4 w).
  std::vector<unsigned char> cur(rowBytes), prev(rowBytes, 0);
  for (png_uint_32 y = 0; y < h; ++y) {
    const unsigned char* in = raw + std::size_t(y) * stride;
    const int filter = in[0];
    ++in;
    for (std::size_t i = 0; i < rowBytes; ++i) {
      const int a = i >= bpp ? cur[i - bpp] : 0, b = prev[i], c = i >= bpp ? prev[i - bpp] : 0;
      int v = in[i];
      switch (filter) {
        case 1: v += a; break;
        case 2: v += b; break;
        case 3: v += (a + b) >> 1; break;
        case 4: v += paeth(a, b, c); break;
        default: break;
      }
      cur[i] = static_cast<unsigned char>(v);
    }
    float* dst = out + std::size_t(y) * w;
    if (depth == 16) {
      for (png_uint_32 x = 0; x < w; ++x) {
        const unsigned char* p = cur.data() + std::size_t(x) * bpp;
        dst[x] = float(double((unsigned(p[0]) << 8) | p[1]) / 65535.0);
      }
    } else {
      for (png_uint_32 x = 0; x < w; ++x) dst[x] = float(double(cur[std::size_t(x) * bpp]) / 255.0);
    }
    cur.swap(prev);
  }
  size = {int(w), int(h)};
  return true;
}

}  // namespace

Result<PngSize> readPngInto(const std::filesystem::path& path, int maxSize,
                            const std::function<float*(int width, int height)>& destination) {
  if (PngSize size; readPngFast(path, png_uint_32(maxSize), destination, size)) return size;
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
