// core/terrain_mesh.hpp beyond the renderer's view-mesh tests (tests/render/mesh_test.cpp): the measured
// surface error and the error-bounded mesh of the mesh exports.
#include "core/terrain_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/parallel.hpp"

namespace orogen::mesh {
namespace {

TEST(TerrainMesh, MaxErrorIsTheLargestDistanceFromTheSurface) {
  // 5x5, flat at 0.2 except (1, 2) at 0.7 (100 m high: 50 m above the plane) and (3, 3) at 0.1 (10 m below).
  Heightmap map(5, 5, WorldExtent{400.0, 100.0}, 0.2f);
  map.at(1, 2) = 0.7f;
  map.at(3, 3) = 0.1f;
  MeshData corners;  // two triangles over the four corners
  corners.vertices = {0, 0, 4, 0, 0, 4, 4, 4};
  corners.indices = {0, 1, 3, 0, 3, 2};
  EXPECT_NEAR(meshMaxErrorMetres(map, corners), 50.0, 1e-4);
  map.at(1, 2) = 0.2f;
  EXPECT_NEAR(meshMaxErrorMetres(map, corners), 10.0, 1e-4);
  MeshOptions full;
  full.mode = MeshOptions::Mode::Full;
  EXPECT_EQ(meshMaxErrorMetres(map, buildTerrainMesh(map, full)), 0.0) << "every sample a vertex: exact";
  RowRunner rows(2);
  EXPECT_NEAR(meshMaxErrorMetres(map, corners, &rows), 10.0, 1e-4);
}

Heightmap roughMap(int n) {
  Heightmap m(n, n, WorldExtent{2000.0, 500.0});
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const unsigned k = unsigned(x) * 73856093u ^ unsigned(y) * 19349663u;
      const double noise = double((k * 2654435761u) >> 8 & 0xffff) / 65535.0;
      m.at(x, y) = float(0.4 + 0.3 * std::sin(x * 0.13) * std::cos(y * 0.05) + 0.01 * noise);
    }
  return m;
}

TEST(TerrainMesh, ErrorBoundedMeshKeepsEverySampleWithinTheBound) {
  const Heightmap map = roughMap(129);
  RowRunner rows(2);
  std::size_t previous = map.sampleCount() + 1;
  for (const double bound : {0.25, 2.0, 16.0}) {
    double measured = -1.0;
    const MeshData m = buildErrorBoundedMesh(map, bound, &rows, &measured);
    EXPECT_LE(measured, bound);
    EXPECT_EQ(measured, meshMaxErrorMetres(map, m));
    EXPECT_LT(m.vertexCount(), previous) << bound << " m: a looser bound keeps fewer vertices";
    previous = m.vertexCount();
  }
  EXPECT_LT(previous, map.sampleCount() / 10);
}

}  // namespace
}  // namespace orogen::mesh
