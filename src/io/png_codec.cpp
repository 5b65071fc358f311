#include "io/png_codec.hpp"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "core/parallel.hpp"

namespace orogen::io {
namespace {

// A PNG is IHDR, IDAT (one zlib stream of filtered rows), IEND. The zlib stream is built from strips of
// rows compressed independently (each ends with a full flush, so the strips simply concatenate, as pigz
// does) on all threads; the Up filter only needs the previous row's raw bytes, which are at hand.
constexpr int kStripRows = 32;

void put32(std::vector<unsigned char>& out, std::uint32_t v) {
  out.push_back((v >> 24) & 0xff);
  out.push_back((v >> 16) & 0xff);
  out.push_back((v >> 8) & 0xff);
  out.push_back(v & 0xff);
}

void chunk(std::vector<unsigned char>& out, const char* type, const unsigned char* data, std::size_t size) {
  put32(out, std::uint32_t(size));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  put32(out, std::uint32_t(crc32(0L, out.data() + start, uInt(out.size() - start))));
}

struct Strip {
  std::vector<unsigned char> compressed;
  std::uint32_t adler = 1;
  std::size_t rawBytes = 0;
  bool ok = true;
};

// Filters rows [y0, y1) (Up filter; none at level 0) in PNG byte order and deflates them.
void compressStrip(const unsigned char* pixels, int w, int y0, int y1, int channels, int bits, int level, bool last,
                   Strip& s) {
  const std::size_t rowBytes = std::size_t(w) * std::size_t(channels) * std::size_t(bits / 8);
  std::vector<unsigned char> raw((rowBytes + 1) * std::size_t(y1 - y0));
  std::vector<unsigned char> cur(rowBytes), prev(rowBytes, 0);
  const auto bigEndianRow = [&](int y, std::vector<unsigned char>& dst) {
    const unsigned char* src = pixels + std::size_t(y) * rowBytes;
    if (bits == 8) {
      std::memcpy(dst.data(), src, rowBytes);
    } else {
      for (std::size_t i = 0; i < rowBytes; i += 2) {  // host (little-endian) -> PNG (big-endian)
        dst[i] = src[i + 1];
        dst[i + 1] = src[i];
      }
    }
  };
  if (y0 > 0) bigEndianRow(y0 - 1, prev);
  const bool up = level > 0;
  for (int y = y0; y < y1; ++y) {
    bigEndianRow(y, cur);
    unsigned char* dst = raw.data() + std::size_t(y - y0) * (rowBytes + 1);
    dst[0] = up ? 2 : 0;
    if (up)
      for (std::size_t i = 0; i < rowBytes; ++i) dst[1 + i] = (unsigned char)(cur[i] - prev[i]);
    else
      std::memcpy(dst + 1, cur.data(), rowBytes);
    std::swap(cur, prev);
  }
  s.rawBytes = raw.size();
  s.adler = std::uint32_t(adler32(1L, raw.data(), uInt(raw.size())));
  z_stream z{};
  if (deflateInit2(&z, level, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    s.ok = false;
    return;
  }
  s.compressed.resize(deflateBound(&z, uLong(raw.size())) + 16);
  z.next_in = raw.data();
  z.avail_in = uInt(raw.size());
  z.next_out = s.compressed.data();
  z.avail_out = uInt(s.compressed.size());
  const int rc = deflate(&z, last ? Z_FINISH : Z_FULL_FLUSH);
  s.ok = last ? rc == Z_STREAM_END : rc == Z_OK && z.avail_in == 0;
  s.compressed.resize(s.compressed.size() - z.avail_out);
  deflateEnd(&z);
}

}  // namespace

Status writePng(const std::filesystem::path& path, int width, int height, int channels, int bits,
                const void* pixels, const PngWriteOptions& options) {
  if ((channels != 1 && channels != 3) || (bits != 8 && bits != 16) || width < 1 || height < 1)
    return Error("PNG writer: unsupported layout").inFile(path.string());
  const int level = std::clamp(options.compression, 0, 9);
  const int strips = (height + kStripRows - 1) / kStripRows;
  std::vector<Strip> parts(static_cast<std::size_t>(strips));
  const auto* px = static_cast<const unsigned char*>(pixels);
  const auto work = [&](int s0, int s1) {
    for (int s = s0; s < s1; ++s)
      compressStrip(px, width, s * kStripRows, std::min(height, (s + 1) * kStripRows), channels, bits, level,
                    s == strips - 1, parts[std::size_t(s)]);
  };
  if (options.rows)
    options.rows->forRows(strips, work);
  else
    work(0, strips);

  for (const Strip& p : parts)
    if (!p.ok) return Error("cannot compress PNG data").inFile(path.string());
  std::uint32_t adler = 1;
  for (const Strip& p : parts) adler = std::uint32_t(adler32_combine(adler, p.adler, z_off_t(p.rawBytes)));

  std::vector<unsigned char> head = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<unsigned char> ihdr;
  put32(ihdr, std::uint32_t(width));
  put32(ihdr, std::uint32_t(height));
  ihdr.push_back((unsigned char)bits);
  ihdr.push_back(channels == 1 ? 0 : 2);  // greyscale or RGB
  ihdr.push_back(0);                      // deflate
  ihdr.push_back(0);                      // adaptive filtering (per-row filter bytes)
  ihdr.push_back(0);                      // no interlace
  chunk(head, "IHDR", ihdr.data(), ihdr.size());

  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return Error(std::string("cannot create file: ") + std::strerror(errno)).inFile(path.string());
  bool written = std::fwrite(head.data(), 1, head.size(), f) == head.size();
  // One IDAT chunk per strip; the zlib header opens the first, the Adler-32 closes the last.
  for (std::size_t i = 0; i < parts.size() && written; ++i) {
    const std::vector<unsigned char>& data = parts[i].compressed;
    std::vector<unsigned char> pre, post;
    put32(pre, 0);  // length, filled below
    pre.insert(pre.end(), {'I', 'D', 'A', 'T'});
    if (i == 0) pre.insert(pre.end(), {0x78, 0x01});  // zlib header: deflate, 32 KiB window
    if (i + 1 == parts.size()) put32(post, adler);
    const std::uint32_t length = std::uint32_t(pre.size() - 8 + data.size() + post.size());
    pre[0] = (length >> 24) & 0xff, pre[1] = (length >> 16) & 0xff, pre[2] = (length >> 8) & 0xff, pre[3] = length & 0xff;
    uLong crc = crc32(0L, pre.data() + 4, uInt(pre.size() - 4));
    crc = crc32(crc, data.data(), uInt(data.size()));
    crc = crc32(crc, post.data(), uInt(post.size()));
    put32(post, std::uint32_t(crc));
    written = std::fwrite(pre.data(), 1, pre.size(), f) == pre.size() &&
              std::fwrite(data.data(), 1, data.size(), f) == data.size() &&
              std::fwrite(post.data(), 1, post.size(), f) == post.size();
  }
  std::vector<unsigned char> tail;
  chunk(tail, "IEND", nullptr, 0);
  written = written && std::fwrite(tail.data(), 1, tail.size(), f) == tail.size();
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) return Error("write failed (disk full?)").inFile(path.string());
  return {};
}

}  // namespace orogen::io
