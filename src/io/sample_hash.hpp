// Content hashes for exports (sidecar "samples" and "document", `orogen verify`; docs/export.md
// "Verifying exports").
//
// The samples hash is xxh64 (libxxhash, seed 0) over a one-line ASCII header followed by the samples exactly
// as the file stores them, in the file's row order (after --flip-y), each sample as little-endian bytes:
//
//   "orogen-samples 1 FORMAT WIDTHxHEIGHT TYPE\n"   e.g. "orogen-samples 1 png 2017x2017 uint16\n"
//
// FORMAT is exportFormatName() ("png", "tiff", "exr", "raw", "asc"), TYPE "uint8", "uint16" or "float32"
// (IEEE-754 bits; .asc stores each float32 as its shortest exact decimal, so it hashes as float32). The byte
// order of a RAW file does not enter: values are hashed, always little-endian.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace orogen::io {

inline constexpr std::string_view kSampleHashAlgorithm = "xxh64";

enum class SampleType { UInt8, UInt16, Float32 };
std::string_view sampleTypeName(SampleType t);  // "uint8", "uint16", "float32"
std::size_t sampleBytes(SampleType t);          // 1, 2, 4

// The samples of one exported raster as its file stores them (see above).
struct EncodedSamples {
  std::string format;  // exportFormatName(): "png", "tiff", ...
  int width = 0, height = 0;
  SampleType type = SampleType::UInt16;
  std::vector<std::uint8_t> bytes;  // width * height samples, little-endian, rows in file order
  // What a file unit stands for: metres = metresAtZero + value * metresPerUnit (integer formats: the
  // normalisation's range; float formats 0 and 1; masks: 0..1 mask values instead of metres).
  double metresAtZero = 0.0, metresPerUnit = 1.0;

  std::size_t count() const { return std::size_t(width) * std::size_t(height); }
  // Sample i in file units: 0..255, 0..65535, or the float's value.
  double value(std::size_t i) const;
  void setValue(std::size_t i, double v);  // the inverse (integers: v must be in range and whole)
  void resize() { bytes.assign(count() * sampleBytes(type), 0); }
};

// "orogen-samples 1 png 33x33 uint16\n"
std::string sampleHashHeader(const EncodedSamples& s);
// xxh64 of sampleHashHeader(s) followed by s.bytes.
std::uint64_t sampleHash(const EncodedSamples& s);
// The same over samples that arrive in pieces, in file order: `header` describes them (its own bytes are
// not used), then update() with each piece, then digest().
class XxhStream {
 public:
  explicit XxhStream(const EncodedSamples& header);
  ~XxhStream();
  XxhStream(const XxhStream&) = delete;
  XxhStream& operator=(const XxhStream&) = delete;
  void update(const void* data, std::size_t bytes);
  std::uint64_t digest() const;

 private:
  void* state_;  // XXH64_state_t (libxxhash), kept out of this header
};
// xxh64 (seed 0) of any bytes: the sidecar's document text hash.
std::uint64_t xxh64(std::string_view bytes);
// A file's size and xxh64 (seed 0) of its bytes, read in 1 MiB pieces: what a sidecar records of each file
// the document read (ExportDocument::inputs). nullopt when the file cannot be read.
struct FileDigest {
  std::uint64_t bytes = 0;
  std::uint64_t hash = 0;
  bool operator==(const FileDigest&) const = default;
};
std::optional<FileDigest> fileDigest(const std::filesystem::path& file);
// 16 lowercase hex digits, and back (nullopt-like: false when `text` is not 16 hex digits).
std::string hashHex(std::uint64_t h);
bool parseHashHex(std::string_view text, std::uint64_t& out);

}  // namespace orogen::io
