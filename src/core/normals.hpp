// Surface normals of a heightmap in world space (x east, y up, z south), from central differences of the
// heights in metres. Shared by the normal-map exporter and the renderer's normal texture.
#pragma once

#include <array>
#include <vector>

#include "core/heightmap.hpp"

namespace orogen {

class RowRunner;

using Normal = std::array<float, 3>;  // unit length

// One normal per sample, row-major like the heightmap. `exaggeration` scales heights first.
std::vector<Normal> computeNormals(const Heightmap& map, float exaggeration = 1.0f, RowRunner* rows = nullptr);

// The normal at one sample (edges use one-sided differences).
Normal normalAt(const Heightmap& map, int x, int y, float exaggeration = 1.0f);

// Slope angle in degrees (0 = flat) of a unit normal.
float slopeDegrees(const Normal& n);

}  // namespace orogen
