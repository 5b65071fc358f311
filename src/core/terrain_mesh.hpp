// The view mesh of a heightmap (CPU side, no Vulkan): which grid samples become vertices and how they are
// triangulated. Vertices are grid coordinates (x, y) as uint16 pairs; the vertex shader fetches the height
// from the height texture, so a height-only change with unchanged topology needs no mesh upload at all.
//
// Modes:
//   Adaptive: an RTIN (right-triangulated irregular network, as in mapbox/martini) over the 2^n+1 grid with a
//             bounded vertical error; heightmaps that are not square 2^n+1 fall back to a Grid of <= 257².
//   Grid:     a regular grid of N samples along X (Z follows the aspect), strided over the heightmap.
//   Full:     every sample (what exports and `--mesh-resolution full` use).
// Every cell's diagonal joins its (odd, odd) corner to its (even, even) corner in grid units of the mesh, the
// RTIN's finest pattern, so the full mesh and the RTIN agree where they meet.
//
// Thread safety: buildTerrainMesh is a pure function; run it on any thread.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/heightmap.hpp"

namespace orogen::render {

struct MeshOptions {
  enum class Mode { Adaptive, Grid, Full };
  Mode mode = Mode::Adaptive;
  int gridResolution = 0;       // Grid: samples along X, in [2, width]
  // Adaptive: max vertical error in displayed metres; <= 0: kDefaultMaxErrorMetres. viewMeshOptions()
  // (camera.hpp) picks it from the view so the error stays below a fraction of a pixel.
  float maxErrorMetres = 0.0f;
  // Adaptive, view-dependent when viewErrorPerMetre > 0 (viewMeshOptions() in camera.hpp fills these): the
  // bound at a sample is viewErrorPerMetre times its distance from the eye (world metres, camera.hpp), so it
  // projects to the same number of pixels everywhere and distant terrain gets far fewer triangles; it is
  // never below maxErrorMetres. Distances are conservative (see terrain_mesh.cpp), so the mesh stays
  // crack-free. Such a mesh belongs to one view: rebuild it when the camera moves.
  float viewErrorPerMetre = 0.0f;
  float eyeX = 0.0f, eyeY = 0.0f, eyeZ = 0.0f;
  bool operator==(const MeshOptions&) const = default;
};

// Adaptive error bound used when none is given, in metres of displayed height.
inline constexpr float kDefaultMaxErrorMetres = 4.0f;
// Default screen-space bound for viewMeshOptions(): the mesh deviates by at most this many pixels (0.5 keeps
// the default 1280x720 view within RMSE 3/255 of the full mesh, docs/rendering.md).
inline constexpr float kDefaultMaxErrorPixels = 0.5f;

// Parses "--mesh-resolution" values: "auto" (Adaptive), "full", or N (Grid, N >= 2).
Result<MeshOptions> parseMeshResolution(const std::string& text);

struct MeshData {
  std::vector<std::uint16_t> vertices;  // x0, y0, x1, y1, ... in heightmap samples
  std::vector<std::uint32_t> indices;   // triangles (winding unspecified: drawn without culling)
  int mapWidth = 0, mapHeight = 0;      // heightmap size the mesh was built for
  bool adaptive = false;                // true when the RTIN was used
  std::size_t triangleCount() const { return indices.size() / 3; }
  std::size_t vertexCount() const { return vertices.size() / 2; }
};

// Builds the mesh for `map` viewed with vertical `exaggeration`.
MeshData buildTerrainMesh(const Heightmap& map, const MeshOptions& options, float exaggeration = 1.0f);

// True when w == h == 2^n + 1 (the RTIN's grid).
bool isRtinSize(int width, int height);

}  // namespace orogen::render
