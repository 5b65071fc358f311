// Terrain sizes as users type them: "1025", "2049x1025", or an engine preset ("unreal-2017", "unity-1025").
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"

namespace orogen {

struct TerrainSize {
  int width = 0;
  int height = 0;
};

struct EnginePreset {
  std::string_view name;  // "unreal-2017"
  int size;
};

// Unreal's recommended landscape sizes and Unity's 2^n+1 sizes up to 4097.
std::vector<EnginePreset> enginePresets();

// The tables behind the presets, ascending. Unreal: the "recommended landscape sizes" of Epic's Landscape
// Technical Guide, 127 to 8129 (every one is components x sections x quads + 1 with 7..255 quads per section,
// 1 or 2x2 sections per component). Unity: TerrainData.heightmapResolution's 2^n+1 sizes, 33 to 4097.
std::span<const int> unrealLandscapeSizes();
std::span<const int> unityTerrainSizes();

// Parses N, WxH or a preset name. Errors are usage errors "TEXT: what is allowed" (callers prefix the flag).
Result<TerrainSize> parseTerrainSize(std::string_view text);

// Empty if fine; otherwise a warning such as "2000x2000 is not an Unreal landscape size (nearest: 2017);
// not a Unity size (nearest: 2049)" -- shown for sizes engines reject when they are likely targets.
std::string engineSizeWarning(TerrainSize size);

}  // namespace orogen
