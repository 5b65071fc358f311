#include "io/sample_hash.hpp"

#include <xxhash.h>

#include <bit>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <new>
#include <vector>

namespace orogen::io {

static_assert(std::endian::native == std::endian::little,
              "sample hashes store samples little-endian: this build assumes a little-endian host");

std::string_view sampleTypeName(SampleType t) {
  switch (t) {
    case SampleType::UInt8:
      return "uint8";
    case SampleType::UInt16:
      return "uint16";
    case SampleType::Float32:
      return "float32";
  }
  return "?";
}

std::size_t sampleBytes(SampleType t) {
  switch (t) {
    case SampleType::UInt8:
      return 1;
    case SampleType::UInt16:
      return 2;
    case SampleType::Float32:
      return 4;
  }
  return 1;
}

double EncodedSamples::value(std::size_t i) const {
  assert(i < count() && bytes.size() == count() * sampleBytes(type));
  switch (type) {
    case SampleType::UInt8:
      return double(bytes[i]);
    case SampleType::UInt16: {
      std::uint16_t v;
      std::memcpy(&v, bytes.data() + i * 2, 2);
      return double(v);
    }
    case SampleType::Float32: {
      float v;
      std::memcpy(&v, bytes.data() + i * 4, 4);
      return double(v);
    }
  }
  return 0.0;
}

void EncodedSamples::setValue(std::size_t i, double v) {
  assert(i < count() && bytes.size() == count() * sampleBytes(type));
  switch (type) {
    case SampleType::UInt8:
      bytes[i] = std::uint8_t(v);
      break;
    case SampleType::UInt16: {
      const auto u = std::uint16_t(v);
      std::memcpy(bytes.data() + i * 2, &u, 2);
      break;
    }
    case SampleType::Float32: {
      const auto f = float(v);
      std::memcpy(bytes.data() + i * 4, &f, 4);
      break;
    }
  }
}

std::string sampleHashHeader(const EncodedSamples& s) {
  return "orogen-samples 1 " + s.format + " " + std::to_string(s.width) + "x" + std::to_string(s.height) +
         " " + std::string(sampleTypeName(s.type)) + "\n";
}

XxhStream::XxhStream(const EncodedSamples& header) : state_(XXH64_createState()) {
  if (!state_) throw std::bad_alloc();
  auto* st = static_cast<XXH64_state_t*>(state_);
  XXH64_reset(st, 0);
  const std::string text = sampleHashHeader(header);
  XXH64_update(st, text.data(), text.size());
}

XxhStream::~XxhStream() { XXH64_freeState(static_cast<XXH64_state_t*>(state_)); }

void XxhStream::update(const void* data, std::size_t bytes) {
  XXH64_update(static_cast<XXH64_state_t*>(state_), data, bytes);
}

std::uint64_t XxhStream::digest() const { return XXH64_digest(static_cast<const XXH64_state_t*>(state_)); }

std::uint64_t sampleHash(const EncodedSamples& s) {
  XxhStream h(s);
  h.update(s.bytes.data(), s.bytes.size());
  return h.digest();
}

std::uint64_t xxh64(std::string_view bytes) { return XXH64(bytes.data(), bytes.size(), 0); }

std::optional<FileDigest> fileDigest(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::unique_ptr<XXH64_state_t, decltype(&XXH64_freeState)> st(XXH64_createState(), XXH64_freeState);
  XXH64_reset(st.get(), 0);
  std::vector<char> buf(std::size_t(1) << 20);
  FileDigest d;
  while (in) {
    in.read(buf.data(), std::streamsize(buf.size()));
    const auto n = std::size_t(in.gcount());
    XXH64_update(st.get(), buf.data(), n);
    d.bytes += n;
  }
  if (in.bad()) return std::nullopt;
  d.hash = XXH64_digest(st.get());
  return d;
}

std::string hashHex(std::uint64_t h) {
  char buf[17];
  for (int i = 15; i >= 0; --i, h >>= 4) buf[i] = "0123456789abcdef"[h & 15];
  buf[16] = 0;
  return buf;
}

bool parseHashHex(std::string_view text, std::uint64_t& out) {
  if (text.size() != 16) return false;
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v, 16);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) return false;
  out = v;
  return true;
}

}  // namespace orogen::io
