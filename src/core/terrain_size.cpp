#include "core/terrain_size.hpp"

#include <charconv>
#include <cstdlib>

#include "core/heightmap.hpp"

namespace orogen {
namespace {

constexpr int kUnrealSizes[] = {127, 253, 505, 1009, 2017, 4033, 8129};
constexpr int kUnitySizes[] = {33, 65, 129, 257, 513, 1025, 2049, 4097};

bool parseInt(std::string_view s, int& out) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

template <std::size_t N>
std::string nearest(const int (&sizes)[N], int v) {
  int below = 0, above = 0;
  for (int s : sizes) {
    if (s < v) below = s;
    if (s > v && !above) above = s;
  }
  std::string out;
  if (below) out += std::to_string(below);
  if (above) out += (out.empty() ? "" : " or ") + std::to_string(above);
  return out;
}

template <std::size_t N>
bool contains(const int (&sizes)[N], int v) {
  for (int s : sizes)
    if (s == v) return true;
  return false;
}

}  // namespace

std::vector<EnginePreset> enginePresets() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (int s : kUnrealSizes) n.push_back("unreal-" + std::to_string(s));
    for (int s : kUnitySizes) n.push_back("unity-" + std::to_string(s));
    return n;
  }();
  std::vector<EnginePreset> out;
  std::size_t i = 0;
  for (int s : kUnrealSizes) out.push_back({names[i++], s});
  for (int s : kUnitySizes) out.push_back({names[i++], s});
  return out;
}

std::span<const int> unrealLandscapeSizes() { return kUnrealSizes; }
std::span<const int> unityTerrainSizes() { return kUnitySizes; }

Result<TerrainSize> parseTerrainSize(std::string_view text) {
  const auto range = std::to_string(kMinSize) + " and " + std::to_string(kMaxSize);
  const auto bad = [&](const std::string& why) -> Result<TerrainSize> {
    return Error::usage(std::string(text) + ": " + why);
  };
  for (const auto& p : enginePresets())
    if (p.name == text) return TerrainSize{p.size, p.size};
  int w = 0, h = 0;
  const auto x = text.find('x');
  if (x == std::string_view::npos) {
    if (!parseInt(text, w)) return bad("expected N, WxH or an engine preset such as unreal-2017 or unity-1025");
    h = w;
  } else if (!parseInt(text.substr(0, x), w) || !parseInt(text.substr(x + 1), h)) {
    return bad("expected N, WxH or an engine preset such as unreal-2017 or unity-1025");
  }
  if (w < kMinSize || w > kMaxSize || h < kMinSize || h > kMaxSize) return bad("must be between " + range);
  return TerrainSize{w, h};
}

std::string engineSizeWarning(TerrainSize size) {
  if (size.width != size.height)
    return std::to_string(size.width) + "x" + std::to_string(size.height) +
           " is not square: Unreal and Unity landscapes need square heightmaps";
  const int v = size.width;
  if (contains(kUnrealSizes, v) || contains(kUnitySizes, v)) return {};
  // 2^n+1 sizes beyond Unity's range are fine for other tools; only warn below 8193.
  if (v > 8193) return {};
  return std::to_string(v) + " is not an Unreal landscape size (nearest: " + nearest(kUnrealSizes, v) +
         ") nor a Unity terrain size (nearest: " + nearest(kUnitySizes, v) + ")";
}

}  // namespace orogen
