// View-mesh (RTIN / grid) tests: no GPU needed.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "render/terrain_mesh.hpp"
#include "render_test_util.hpp"

namespace orogen::render::test {
namespace {

TEST(Mesh, FlatMapNeedsTwoTriangles) {
  Heightmap map(257, 257, WorldExtent{}, 0.3f);
  const MeshData m = buildTerrainMesh(map, MeshOptions{});
  EXPECT_TRUE(m.adaptive);
  EXPECT_EQ(m.triangleCount(), 2u);
  EXPECT_EQ(m.vertexCount(), 4u);
}

TEST(Mesh, FullAndGridSizes) {
  Heightmap map(65, 33, WorldExtent{});
  MeshOptions o;
  o.mode = MeshOptions::Mode::Full;
  EXPECT_EQ(buildTerrainMesh(map, o).triangleCount(), 64u * 32u * 2u);
  o.mode = MeshOptions::Mode::Grid;
  o.gridResolution = 17;
  const MeshData g = buildTerrainMesh(map, o);
  EXPECT_EQ(g.vertexCount(), 17u * 9u);
  EXPECT_EQ(g.triangleCount(), 16u * 8u * 2u);
}

TEST(Mesh, ParseMeshResolution) {
  EXPECT_EQ(parseMeshResolution("full")->mode, MeshOptions::Mode::Full);
  EXPECT_EQ(parseMeshResolution("auto")->mode, MeshOptions::Mode::Adaptive);
  EXPECT_EQ(parseMeshResolution("129")->gridResolution, 129);
  EXPECT_FALSE(parseMeshResolution("1").ok());
  EXPECT_FALSE(parseMeshResolution("lots").ok());
}

// Every sample lies within the error bound of the triangle covering it, and the mesh has no T-junctions
// (no vertex strictly inside another triangle's edge), so it is crack-free.
TEST(Mesh, AdaptiveMeshRespectsTheErrorBoundWithoutCracks) {
  const Heightmap map = syntheticTerrain(65, 1000.0, 500.0);
  MeshOptions o;
  o.maxErrorMetres = 5.0f;
  const MeshData m = buildTerrainMesh(map, o);
  ASSERT_TRUE(m.adaptive);
  EXPECT_LT(m.triangleCount(), 64u * 64u * 2u);
  EXPECT_GT(m.triangleCount(), 2u);
  const float tol = 5.0f / 500.0f + 1e-5f;
  std::vector<int> covered(65 * 65, 0);
  std::set<std::pair<int, int>> vertices;
  for (std::size_t v = 0; v < m.vertexCount(); ++v) vertices.insert({m.vertices[2 * v], m.vertices[2 * v + 1]});
  for (std::size_t t = 0; t < m.triangleCount(); ++t) {
    int px[3], py[3];
    float ph[3];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = m.indices[3 * t + std::size_t(k)];
      px[k] = m.vertices[2 * v];
      py[k] = m.vertices[2 * v + 1];
      ph[k] = map.at(px[k], py[k]);
    }
    const float det = float((py[1] - py[2]) * (px[0] - px[2]) + (px[2] - px[1]) * (py[0] - py[2]));
    ASSERT_NE(det, 0.0f);
    const int x0 = std::min({px[0], px[1], px[2]}), x1 = std::max({px[0], px[1], px[2]});
    const int y0 = std::min({py[0], py[1], py[2]}), y1 = std::max({py[0], py[1], py[2]});
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const float a = float((py[1] - py[2]) * (x - px[2]) + (px[2] - px[1]) * (y - py[2])) / det;
        const float b = float((py[2] - py[0]) * (x - px[2]) + (px[0] - px[2]) * (y - py[2])) / det;
        const float c = 1.0f - a - b;
        if (a < -1e-6f || b < -1e-6f || c < -1e-6f) continue;
        covered[std::size_t(y * 65 + x)]++;
        EXPECT_LE(std::fabs(a * ph[0] + b * ph[1] + c * ph[2] - map.at(x, y)), tol) << x << "," << y;
        const bool onEdge = a < 1e-6f || b < 1e-6f || c < 1e-6f;
        const bool isCorner = (x == px[0] && y == py[0]) || (x == px[1] && y == py[1]) || (x == px[2] && y == py[2]);
        if (onEdge && !isCorner) {
          EXPECT_EQ(vertices.count({x, y}), 0u) << "T-junction at " << x << "," << y;
        }
      }
  }
  for (int i = 0; i < 65 * 65; ++i) ASSERT_GE(covered[std::size_t(i)], 1) << "sample not covered: " << i;
}

}  // namespace
}  // namespace orogen::render::test
