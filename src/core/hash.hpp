// Small, fast, platform-independent hashing used for seeds and cache keys.
#pragma once

#include <cstdint>
#include <cstring>
#include <string_view>

namespace orogen {

// splitmix64 finaliser: a good 64-bit mix, identical on every platform.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Combines a document's global seed with a node's own seed: changing either changes the node's noise.
constexpr std::uint64_t mixSeed(std::uint64_t globalSeed, std::uint64_t nodeSeed) {
  return mix64(mix64(globalSeed) ^ (nodeSeed * 0xd6e8feb86659fd93ull));
}

// Incremental hash for cache keys (order-sensitive).
class Hasher {
 public:
  Hasher& add(std::uint64_t v) {
    h_ = mix64(h_ ^ v);
    return *this;
  }
  Hasher& add(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    return add(bits);
  }
  Hasher& add(std::string_view s) {
    add(std::uint64_t(s.size()));
    for (unsigned char c : s) h_ = (h_ ^ c) * 0x100000001b3ull;
    return add(std::uint64_t(0));
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace orogen
