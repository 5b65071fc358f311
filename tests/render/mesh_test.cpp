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

// Samples lie within the error bound `tolMetres(x, y)` of the triangle covering them (all but a fraction
// `allowedOver` of them, and those within twice the bound), and the mesh has no T-junctions (no vertex
// strictly inside another triangle's edge), so it is crack-free.
template <class Tol>
void expectBoundedAndCrackFree(const Heightmap& map, const MeshData& m, Tol tolMetres, double allowedOver = 0.0) {
  const int n = map.width();
  const float metresPerUnit = float(map.extent().maxHeightMetres);
  std::vector<int> covered(std::size_t(n * n), 0);
  std::set<std::pair<int, int>> vertices;
  for (std::size_t v = 0; v < m.vertexCount(); ++v) vertices.insert({m.vertices[2 * v], m.vertices[2 * v + 1]});
  int bad = 0, over = 0, junctions = 0;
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
        covered[std::size_t(y * n + x)]++;
        const float err = std::fabs(a * ph[0] + b * ph[1] + c * ph[2] - map.at(x, y)) * metresPerUnit;
        const float tol = tolMetres(x, y) * 1.0001f + 1e-4f;
        over += err > tol;
        if (err > (allowedOver > 0.0 ? 2.0f : 1.0f) * tol && ++bad < 5)
          ADD_FAILURE() << "error " << err << " m > " << tolMetres(x, y) << " m at " << x << "," << y;
        const bool onEdge = a < 1e-6f || b < 1e-6f || c < 1e-6f;
        const bool isCorner = (x == px[0] && y == py[0]) || (x == px[1] && y == py[1]) || (x == px[2] && y == py[2]);
        if (onEdge && !isCorner && vertices.count({x, y}) && ++junctions < 5) ADD_FAILURE() << "T-junction at " << x << "," << y;
      }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_LE(double(over), allowedOver * double(n) * double(n));
  EXPECT_EQ(junctions, 0);
  for (int i = 0; i < n * n; ++i) ASSERT_GE(covered[std::size_t(i)], 1) << "sample not covered: " << i;
}

TEST(Mesh, AdaptiveMeshRespectsTheErrorBoundWithoutCracks) {
  const Heightmap map = syntheticTerrain(65, 1000.0, 500.0);
  MeshOptions o;
  o.maxErrorMetres = 5.0f;
  const MeshData m = buildTerrainMesh(map, o);
  ASSERT_TRUE(m.adaptive);
  EXPECT_LT(m.triangleCount(), 64u * 64u * 2u);
  EXPECT_GT(m.triangleCount(), 2u);
  expectBoundedAndCrackFree(map, m, [](int, int) { return 5.0f; });
}

// The view-dependent bound grows with the distance from the eye: far fewer triangles than one global bound
// equal to the nearest point's, each sample within its own distance's bound, still crack-free.
TEST(Mesh, ViewDependentMeshGrowsTheBoundWithDistance) {
  const Heightmap map = syntheticTerrain(257, 10000.0, 2000.0);
  const float ex = 1.5f;
  MeshOptions o;
  o.maxErrorMetres = 2.0f;
  o.viewErrorPerMetre = 0.002f;
  o.eyeX = 6000.0f;  // beyond the south-east corner, above the terrain
  o.eyeY = 4000.0f;
  o.eyeZ = 5500.0f;
  const MeshData view = buildTerrainMesh(map, o, ex);
  MeshOptions global;
  global.maxErrorMetres = o.maxErrorMetres;
  const MeshData uniform = buildTerrainMesh(map, global, ex);
  ASSERT_TRUE(view.adaptive);
  EXPECT_LT(view.triangleCount() * 3, uniform.triangleCount());
  expectBoundedAndCrackFree(map, uniform, [&](int, int) { return 2.0f / ex; });
  const float spacing = float(map.spacingMetres());
  // Bounds in displayed metres; the check works in map metres (exaggeration 1), so divide by ex.
  expectBoundedAndCrackFree(map, view, [&](int x, int y) {
    const float wx = float(x) * spacing - 5000.0f, wz = float(y) * spacing - 5000.0f, wy = map.at(x, y) * 2000.0f * ex;
    const float d = std::sqrt((wx - o.eyeX) * (wx - o.eyeX) + (wy - o.eyeY) * (wy - o.eyeY) + (wz - o.eyeZ) * (wz - o.eyeZ));
    return std::max(o.maxErrorMetres, o.viewErrorPerMetre * d) / ex;
  },
  // RTIN errors (as in martini) measure each midpoint against its parent's hypotenuse, not the final
  // triangle's plane, so where several levels add up in a large triangle a few samples exceed their bound.
  0.005);
  // Moving the eye changes the mesh; the same eye gives the same mesh.
  EXPECT_EQ(buildTerrainMesh(map, o, ex).indices, view.indices);
  o.eyeX = -6000.0f;
  EXPECT_NE(buildTerrainMesh(map, o, ex).indices, view.indices);
}

}  // namespace
}  // namespace orogen::render::test
