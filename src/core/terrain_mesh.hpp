// The triangulation of a heightmap (CPU only, no Vulkan): which grid samples become vertices and how they are
// triangulated. Vertices are grid coordinates (x, y) as uint16 pairs. The renderer's view mesh
// (render/terrain_mesh.hpp names these in orogen::render) fetches the heights in its vertex shader, so a
// height-only change with unchanged topology needs no mesh upload at all; mesh exports (io/export.hpp) use
// the same builder, and buildErrorBoundedMesh() for HeightExportOptions::meshErrorMetres.
//
// Modes:
//   Adaptive: an RTIN (right-triangulated irregular network, as in mapbox/martini) over the 2^n+1 grid with a
//             bounded vertical error; heightmaps that are not square 2^n+1 fall back to a Grid of <= 257².
//   Grid:     a regular grid of N samples along X (Z follows the aspect), strided over the heightmap.
//   Full:     every sample (what exports and `--mesh-resolution full` use).
// The RTIN's bound (as martini's) is on each midpoint's error against its parent's hypotenuse, which lets a
// sample inside a kept triangle deviate from that triangle's plane by somewhat more than the bound (errors
// of nested levels add up); buildErrorBoundedMesh() checks every sample and tightens until none does.
// Every cell's diagonal joins its (odd, odd) corner to its (even, even) corner in grid units of the mesh, the
// RTIN's finest pattern, so the full mesh and the RTIN agree where they meet.
//
// Thread safety: every function here is a pure function of its arguments; run them on any thread.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/heightmap.hpp"

namespace orogen {
class RowRunner;
}

namespace orogen::mesh {

struct MeshOptions {
  enum class Mode { Adaptive, Grid, Full };
  Mode mode = Mode::Adaptive;
  int gridResolution = 0;       // Grid: samples along X, in [2, width]
  // Adaptive: max vertical error in displayed metres; <= 0: kDefaultMaxErrorMetres. viewMeshOptions()
  // (render/camera.hpp) picks it from the view so the error stays below a fraction of a pixel.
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

// The largest vertical distance, in metres (exaggeration 1), between a sample of `map` and the mesh's
// surface above it (the linear interpolation over the triangle that holds the sample), over every sample.
// `rows` (optional) parallelises it over triangles.
double meshMaxErrorMetres(const Heightmap& map, const MeshData& mesh, RowRunner* rows = nullptr);

// An RTIN mesh of `map` (square, 2^n + 1 samples: isRtinSize) whose surface lies within maxErrorMetres
// (> 0) of every sample, by meshMaxErrorMetres(): built as buildTerrainMesh(Adaptive) and, while a sample is
// further away than the bound, rebuilt with half the RTIN threshold, then bisected twice towards the last
// threshold that failed (fewer vertices); at worst the full grid, which is exact. `measuredMetres` (optional) gets the final mesh's meshMaxErrorMetres().
MeshData buildErrorBoundedMesh(const Heightmap& map, double maxErrorMetres, RowRunner* rows = nullptr,
                               double* measuredMetres = nullptr);

}  // namespace orogen::mesh
