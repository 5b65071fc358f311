// Headless renderer tests on lavapipe with validation on (see render_test_util.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "core/normals.hpp"
#include "core/shading.hpp"
#include "render/context.hpp"
#include "render/headless.hpp"
#include "render/camera.hpp"
#include "render/terrain_renderer.hpp"
#include "render_test_util.hpp"

namespace orogen::render::test {
namespace {

// Looks almost straight down at the terrain's centre from close by, so the terrain fills the frame.
ViewSettings topDownView(float targetY) {
  ViewSettings v;
  v.camera.targetY = targetY;
  v.camera.yawDegrees = 20.0f;
  v.camera.pitchDegrees = 75.0f;
  v.camera.distance = 300.0f;
  v.fogDensity = 0.0f;
  return v;
}

RenderRequest request(const ViewSettings& v, std::uint32_t w = 160, std::uint32_t h = 90) {
  RenderRequest r;
  r.width = w;
  r.height = h;
  r.view = v;
  return r;
}

// A live paint stroke's tint (TerrainRenderer::updateTint): the samples under the mask turn redder, the rest of
// the picture keeps its bits, and clearTint() gives the untinted picture back bit for bit.
TEST(Render, ALivePaintStrokesTintReddensItsMaskAndClearsBitForBit) {
  Heightmap map(65, 65, WorldExtent{1000.0, 500.0}, 0.5f);
  const ViewSettings view = topDownView(250.0f);
  TerrainRenderer r(context());
  r.setTerrain(map, MeshOptions{}, view.exaggeration);
  OffscreenTarget t(context(), 160, 90);
  const auto draw = [&] {
    context().submitAndWait([&](VkCommandBuffer cmd) { r.record(cmd, t.target(), view); });
    return t.readback();
  };
  const std::vector<std::uint8_t> before = draw();
  Heightmap mask(65, 65, map.extent(), 0.0f);
  for (int y = 0; y < 65; ++y)
    for (int x = 0; x < 20; ++x) mask.at(x, y) = 1.0f;
  ASSERT_TRUE(r.updateTint(mask, 0, 0, 30, 65));  // the rectangle only: it holds the whole mask
  EXPECT_TRUE(r.hasTint());
  const std::vector<std::uint8_t> tinted = draw();
  ASSERT_EQ(tinted.size(), before.size());
  int redder = 0, same = 0, other = 0;
  for (std::size_t i = 0; i + 3 < tinted.size(); i += 4) {
    const int dr = int(tinted[i]) - before[i], dg = int(tinted[i + 1]) - before[i + 1];
    if (dr == 0 && dg == 0 && tinted[i + 2] == before[i + 2]) ++same;
    else if (int(tinted[i]) - tinted[i + 1] > int(before[i]) - before[i + 1] + 20) ++redder;
    else ++other;
  }
  EXPECT_GT(redder, 300);
  EXPECT_GT(same, 1000);  // the untinted part
  EXPECT_LT(other, redder / 3) << "pixels changed but not tinted (the mask's edge: bilinear)";
  r.clearTint();
  EXPECT_FALSE(r.hasTint());
  EXPECT_TRUE(draw() == before);
}

TEST(Render, FlatHeightmapIsOneUniformColour) {
  Heightmap map(65, 65, WorldExtent{1000.0, 500.0}, 0.5f);
  const ViewSettings view = topDownView(250.0f);
  const Image img = renderOffscreen(context(), map, request(view)).image;
  maybeSave(img, "flat");
  const auto want = toBytes(shadeSample(view, 0.5f, Normal{0.0f, 1.0f, 0.0f}));
  int bad = 0;
  for (std::uint32_t y = 0; y < img.height; ++y)
    for (std::uint32_t x = 0; x < img.width; ++x) bad += maxDiff(pixel(img, x, y), want) > 1;
  EXPECT_EQ(bad, 0) << "want " << want[0] << "," << want[1] << "," << want[2] << " got at centre "
                    << pixel(img, 80, 45)[0] << "," << pixel(img, 80, 45)[1] << "," << pixel(img, 80, 45)[2];
}

// Where a scene point (world metres, camera.hpp's placement) lands in a picture of `map` seen with `view`.
std::pair<std::uint32_t, std::uint32_t> pixelOf(const Heightmap& map, const ViewSettings& view, const RenderRequest& r,
                                                glm::vec3 scene) {
  const float aspect = float(r.width) / float(r.height);
  const TerrainBounds b = terrainBounds(map, view.exaggeration);
  const CameraMatrices m = cameraMatrices(resolveCamera(view.camera, b, aspect), b, aspect);
  const glm::vec4 c = m.viewProj * glm::vec4(scene, 1.0f);
  return {std::uint32_t((c.x / c.w * 0.5f + 0.5f) * float(r.width)), std::uint32_t((c.y / c.w * 0.5f + 0.5f) * float(r.height))};
}

// A 100 m wall (one sample wide, north to south) on a plane, the sun in the east at 45 degrees: the plane is
// the twin's shadowed colour 50 m west of the wall and its lit colour 150 m west of it and east of it (the
// shadow is 100 m / tan 45 = 100 m long; core/lighting's tests measure it to a sample).
TEST(Render, AWallCastsItsShadowOnThePlane) {
  Heightmap map(129, 129, WorldExtent{1280.0, 200.0}, 0.0f);
  for (int y = 0; y < 129; ++y) map.at(64, y) = 0.5f;
  ViewSettings view = topDownView(0.0f);
  view.camera.pitchDegrees = 89.0f;
  view.camera.yawDegrees = 0.0f;
  view.camera.distance = 900.0f;
  view.sunAzimuthDegrees = 90.0f;
  view.sunElevationDegrees = 45.0f;
  view.ambientOcclusion = false;
  const RenderRequest r = request(view, 160, 120);
  const Image img = renderOffscreen(context(), map, r).image;
  maybeSave(img, "wall_shadow");
  const Normal up{0.0f, 1.0f, 0.0f};
  const auto lit = toBytes(shadeSample(view, 0.0f, up));
  const auto dark = toBytes(shadeSample(view, 0.0f, up, 0.0f));
  ASSERT_GT(maxDiff(lit, dark), 40);
  for (float z : {-150.0f, 0.0f, 150.0f}) {
    const auto [sx, sy] = pixelOf(map, view, r, {-50.0f, 0.0f, z});
    const auto [lx, ly] = pixelOf(map, view, r, {-150.0f, 0.0f, z});
    const auto [ex, ey] = pixelOf(map, view, r, {80.0f, 0.0f, z});
    EXPECT_LE(maxDiff(pixel(img, sx, sy), dark), 2) << "50 m west of the wall at z " << z;
    EXPECT_LE(maxDiff(pixel(img, lx, ly), lit), 2) << "150 m west of the wall at z " << z;
    EXPECT_LE(maxDiff(pixel(img, ex, ey), lit), 2) << "east of the wall at z " << z;
  }
  view.shadows = false;  // off: lit everywhere
  const RenderRequest off = request(view, 160, 120);
  const Image plain = renderOffscreen(context(), map, off).image;
  const auto [sx, sy] = pixelOf(map, view, off, {-50.0f, 0.0f, 0.0f});
  EXPECT_LE(maxDiff(pixel(plain, sx, sy), lit), 2);
}

// Behind the terrain the sky: the twin's skyColour along each pixel's view ray, not the flat background.
TEST(Render, TheSkyBehindTheTerrainIsTheTwinsGradient) {
  Heightmap map(33, 33, WorldExtent{100.0, 50.0}, 0.0f);
  ViewSettings view;
  view.camera.pitchDegrees = 5.0f;  // looking nearly level: the horizon crosses the picture
  view.camera.distance = 400.0f;
  const RenderRequest r = request(view, 160, 90);
  const Image img = renderOffscreen(context(), map, r).image;
  maybeSave(img, "sky");
  const float aspect = float(r.width) / float(r.height);
  const TerrainBounds b = terrainBounds(map, view.exaggeration);
  const CameraMatrices m = cameraMatrices(resolveCamera(view.camera, b, aspect), b, aspect);
  const glm::mat4 inv = glm::inverse(m.viewProj);
  int checked = 0;
  for (std::uint32_t y : {2u, 20u, 40u, 85u})
    for (std::uint32_t x : {3u, 80u, 155u}) {
      const float nx = (float(x) + 0.5f) / float(r.width) * 2.0f - 1.0f, ny = (float(y) + 0.5f) / float(r.height) * 2.0f - 1.0f;
      const glm::vec4 a = inv * glm::vec4(nx, ny, 0.0f, 1.0f), e = inv * glm::vec4(nx, ny, 1.0f, 1.0f);
      const glm::vec3 d = glm::normalize(glm::vec3(e) / e.w - glm::vec3(a) / a.w);
      const auto want = toBytes(skyColour(view, Normal{d.x, d.y, d.z}));
      const auto got = pixel(img, x, y);
      if (maxDiff(got, toBytes(shadeSample(view, 0.0f, Normal{0.0f, 1.0f, 0.0f}))) <= 3) continue;  // the terrain
      EXPECT_LE(maxDiff(got, want), 2) << "pixel " << x << "," << y;
      ++checked;
    }
  EXPECT_GE(checked, 8);
  EXPECT_GT(maxDiff(pixel(img, 80, 2), pixel(img, 80, 40)), 10) << "the sky should be a gradient";
}

// A flat sea floor 10 m under the sea level: the centre pixel (the view ray 75 degrees below the horizon)
// is the CPU twin's water colour, shadeWater(), and differs clearly from the dry terrain.
TEST(Render, SeaOverAFlatFloorIsTheTwinsWaterColour) {
  Heightmap map(65, 65, WorldExtent{1000.0, 500.0}, 0.5f);
  ViewSettings view = topDownView(250.0f);
  view.sunElevationDegrees = 30.0f;  // far from the mirror direction of the view: no glint
  RenderRequest r = request(view);
  r.seaLevelMetres = 260.0;
  const Image wet = renderOffscreen(context(), map, r).image;
  maybeSave(wet, "sea");
  const Rgb lit = shadeSample(view, 0.5f, Normal{0.0f, 1.0f, 0.0f});
  const auto want = toBytes(shadeWater(view, lit, 10.0f, std::sin(75.0f * 3.14159265f / 180.0f), 0.0f));
  const auto got = pixel(wet, 80, 45);
  EXPECT_LE(maxDiff(got, want), 2) << "want " << want[0] << "," << want[1] << "," << want[2] << " got " << got[0]
                                   << "," << got[1] << "," << got[2];
  EXPECT_GT(maxDiff(got, toBytes(lit)), 25) << "the water should not look like the dry floor";
  r.seaLevelMetres = 240.0;  // below the floor: no water
  const Image dry = renderOffscreen(context(), map, r).image;
  EXPECT_LE(maxDiff(pixel(dry, 80, 45), toBytes(lit)), 1);
}

// A lake: the water-level map (RG32F heights texture) 10 m above the same floor in the middle, dry (0) at the
// edges: the centre is the twin's water colour, a dry corner the floor's, and no sea is needed.
TEST(Render, LakeWaterLevelsAreDrawnAsWater) {
  Heightmap map(65, 65, WorldExtent{1000.0, 500.0}, 0.5f);
  auto water = std::make_shared<Heightmap>(65, 65, WorldExtent{1000.0, 500.0}, 0.0f);
  for (int y = 8; y < 57; ++y)
    for (int x = 8; x < 57; ++x) water->at(x, y) = 0.52f;  // 260 m: 10 m over the floor
  ViewSettings view = topDownView(250.0f);
  view.sunElevationDegrees = 30.0f;
  RenderRequest r = request(view);
  r.water = water;
  const Image img = renderOffscreen(context(), map, r).image;
  maybeSave(img, "lake");
  const Rgb lit = shadeSample(view, 0.5f, Normal{0.0f, 1.0f, 0.0f});
  const auto want = toBytes(shadeWater(view, lit, 10.0f, std::sin(75.0f * 3.14159265f / 180.0f), 0.0f));
  EXPECT_LE(maxDiff(pixel(img, 80, 45), want), 2);
  r.water = nullptr;
  const Image dry = renderOffscreen(context(), map, r).image;
  EXPECT_LE(maxDiff(pixel(dry, 80, 45), toBytes(lit)), 1);
  EXPECT_GT(maxDiff(pixel(img, 80, 45), pixel(dry, 80, 45)), 25);
}

TEST(Render, SteepRampRendersTheRockColour) {
  // Heights rise 1732 m over 1000 m: a 60 degree slope, steeper than the rock threshold.
  Heightmap map(65, 65, WorldExtent{1000.0, 1732.05});
  for (int y = 0; y < 65; ++y)
    for (int x = 0; x < 65; ++x) map.at(x, y) = float(x) / 64.0f;
  ViewSettings view = topDownView(866.0f);
  view.camera.yawDegrees = 90.0f;  // from the west, looking east at the face rising to the east
  view.sunAzimuthDegrees = 270.0f;  // lit from the west
  view.camera.pitchDegrees = 35.0f;
  view.camera.distance = 500.0f;
  view.ambientOcclusion = false;  // the ramp's own horizon would darken it: the palette and sun alone here
  view.sky = false;               // a uniform background to tell the terrain from
  const Image img = renderOffscreen(context(), map, request(view)).image;
  maybeSave(img, "ramp");
  const Normal n = normalAt(map, 32, 32);
  ASSERT_GT(normalSlopeDegrees(n), view.thresholds.rockSlopeDegrees);
  const Rgb lit = shadeSample(view, 0.5f, n);
  const Normal sun = sunDirection(view);
  const float light = view.ambient + (1.0f - view.ambient) * std::max(0.0f, n[0] * sun[0] + n[1] * sun[1] + n[2] * sun[2]);
  const Rgb rock = view.palette.rock;
  EXPECT_EQ(toBytes(lit), toBytes(Rgb{rock[0] * light, rock[1] * light, rock[2] * light}));
  const auto want = toBytes(lit);
  int terrain = 0, bad = 0;
  const auto bg = toBytes(view.palette.background);
  for (std::uint32_t y = 0; y < img.height; ++y)
    for (std::uint32_t x = 0; x < img.width; ++x) {
      const auto p = pixel(img, x, y);
      if (maxDiff(p, bg) <= 1) continue;
      ++terrain;
      bad += maxDiff(p, want) > 1;
    }
  EXPECT_GT(terrain, int(img.width * img.height / 3));
  EXPECT_EQ(bad, 0);
}

TEST(Render, NormalsModeOfATiltedPlaneMatchesTheCpuNormal) {
  Heightmap map(33, 33, WorldExtent{1000.0, 400.0});
  for (int y = 0; y < 33; ++y)
    for (int x = 0; x < 33; ++x) map.at(x, y) = 0.2f + 0.5f * float(x) / 32.0f + 0.25f * float(y) / 32.0f;
  for (bool smooth : {false, true}) {
    ViewSettings view = topDownView(200.0f);
    view.shading = ShadingMode::Normals;
    view.smoothNormals = smooth;
    const Image img = renderOffscreen(context(), map, request(view)).image;
    maybeSave(img, smooth ? "normals-smooth" : "normals");
    const auto want = toBytes(shadeSample(view, 0.5f, normalAt(map, 16, 16)));
    const auto bg = toBytes(view.palette.background);
    int terrain = 0, bad = 0;
    for (std::uint32_t y = 0; y < img.height; ++y)
      for (std::uint32_t x = 0; x < img.width; ++x) {
        const auto p = pixel(img, x, y);
        if (maxDiff(p, bg) == 0) continue;
        ++terrain;
        bad += maxDiff(p, want) > 1;
      }
    EXPECT_GT(terrain, int(img.width * img.height / 2));
    EXPECT_EQ(bad, 0) << "smooth=" << smooth;
  }
}

TEST(Render, WireframeDiffersFromSolid) {
  const Heightmap map = syntheticTerrain(65);
  ViewSettings view;
  RenderRequest r = request(view);
  const Image solid = renderOffscreen(context(), map, r).image;
  r.view.wireframe = true;
  const Image wire = renderOffscreen(context(), map, r).image;
  maybeSave(solid, "solid");
  maybeSave(wire, "wireframe");
  EXPECT_GT(rmse(solid, wire), 5.0);
}

TEST(Render, BarycentricWireframeWithoutFillModeNonSolid) {
  // Devices without fillModeNonSolid draw the wireframe from barycentrics (the *_bary shader variants).
  ContextOptions o;
  o.validation = true;
  o.withoutFillModeNonSolid = true;
  o.log = [](const std::string&) {};
  auto made = Context::create(o);
  ASSERT_TRUE(made) << made.error().describe();
  Context& ctx = *made.value();
  ASSERT_FALSE(ctx.deviceInfo().fillModeNonSolid);
  const Heightmap map = syntheticTerrain(65);
  RenderRequest r = request(ViewSettings{});
  const Image solid = renderOffscreen(ctx, map, r).image;
  r.view.wireframe = true;
  const Image bary = renderOffscreen(ctx, map, r).image;
  const Image lines = renderOffscreen(context(), map, r).image;  // polygonMode LINE
  maybeSave(bary, "wireframe-bary");
  EXPECT_EQ(rmse(solid, renderOffscreen(context(), map, request(ViewSettings{})).image), 0.0);
  EXPECT_GT(rmse(solid, bary), 5.0);
  EXPECT_LT(rmse(bary, lines), rmse(solid, lines));  // the same edges drawn either way
}

TEST(Render, OutputHasExactlyTheRequestedSize) {
  const Heightmap map = syntheticTerrain(33);
  const Image img = renderOffscreen(context(), map, request(ViewSettings{}, 123, 77)).image;
  EXPECT_EQ(img.width, 123u);
  EXPECT_EQ(img.height, 77u);
  EXPECT_EQ(img.rgba.size(), 123u * 77u * 4u);
}

// Tiled pictures (orogen render up to 8192 x 8192): drawn in tiles of at most maxTileSize with an off-centre
// projection each, they equal the picture drawn in one pass.
TEST(Render, TiledRenderEqualsTheWholePicture) {
  const Heightmap map = syntheticTerrain(65);
  // Solid; the wireframe overlay (lines); a sea (its shoreline band is sized from screen derivatives).
  for (int variant = 0; variant < 3; ++variant) {
    SCOPED_TRACE(testing::Message() << "variant " << variant);
    ViewSettings view;
    view.wireframe = variant == 1;
    RenderRequest r = request(view, 96, 64);
    if (variant == 2) r.seaLevelMetres = 700.0;
    const RenderResult whole = renderOffscreen(context(), map, r);
    r.maxTileSize = 40;  // 3 x 2 tiles; the last column and row of tiles reach past the picture
    const RenderResult tiled = renderOffscreen(context(), map, r);
    maybeSave(whole.image, "tiles_whole_" + std::to_string(variant));
    maybeSave(tiled.image, "tiles_tiled_" + std::to_string(variant));
    EXPECT_EQ(whole.tiles, 1);
    EXPECT_EQ(tiled.tiles, 6);
    EXPECT_EQ(tiled.triangles, whole.triangles) << "one view mesh, built for the whole picture";
    ASSERT_EQ(tiled.image.width, 96u);
    ASSERT_EQ(tiled.image.height, 64u);
    ASSERT_EQ(tiled.image.rgba.size(), whole.image.rgba.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < whole.image.rgba.size(); i += 4)
      if (whole.image.rgba[i] != tiled.image.rgba[i] || whole.image.rgba[i + 1] != tiled.image.rgba[i + 1] ||
          whole.image.rgba[i + 2] != tiled.image.rgba[i + 2])
        ++differing;
    EXPECT_LT(rmse(whole.image, tiled.image), 1.0) << differing << " pixels differ";
    EXPECT_LE(differing, whole.image.rgba.size() / 4 / 100) << "at most 1 % of the pixels differ (edge rounding)";
    // The terrain is in the picture (not a uniform background), so the comparison means something.
    EXPECT_NE(pixel(whole.image, 48, 32), pixel(whole.image, 0, 0));
  }
}

TEST(Render, AdaptiveMeshIsCloseToTheFullMesh) {
  const Heightmap map = syntheticTerrain(257);
  RenderRequest r = request(ViewSettings{}, 320, 180);
  r.maxErrorPixels = 0.3f;  // pixels are big at this size: the budget of the 1280x720 target, in metres
  const RenderResult adaptive = renderOffscreen(context(), map, r);
  r.mesh.mode = MeshOptions::Mode::Full;
  const RenderResult full = renderOffscreen(context(), map, r);
  maybeSave(adaptive.image, "adaptive");
  maybeSave(full.image, "full");
  EXPECT_LT(adaptive.triangles, full.triangles);
  EXPECT_LT(rmse(adaptive.image, full.image), 3.0);
}

TEST(Render, SplitRenderEqualsOnePassRender) {
  const Heightmap map = syntheticTerrain(129);
  ViewSettings view;
  Context& ctx = context();
  TerrainRenderer renderer(ctx);
  renderer.setTerrain(map, MeshOptions{}, view.exaggeration);
  OffscreenTarget one(ctx, 160, 90), split(ctx, 160, 90);
  ctx.submitAndWait([&](VkCommandBuffer cmd) { renderer.record(cmd, one.target(), view); });
  const std::uint32_t chunk = std::uint32_t(renderer.triangleCount() / 3 + 1);
  for (std::uint32_t first = 0; first < renderer.triangleCount(); first += chunk)
    ctx.submitAndWait([&](VkCommandBuffer cmd) { renderer.record(cmd, split.target(), view, {first, chunk}, first == 0); });
  EXPECT_EQ(one.readback(), split.readback());
}

TEST(Render, HeightOnlyChangeReusesTheMeshBuffers) {
  Context& ctx = context();
  TerrainRenderer renderer(ctx);
  const Heightmap a = syntheticTerrain(65);
  Heightmap b = a;
  for (float& h : b.data()) h *= 0.5f;
  MeshOptions full;
  full.mode = MeshOptions::Mode::Full;
  EXPECT_TRUE(renderer.setTerrain(a, full, 1.0f).meshUploaded);
  EXPECT_FALSE(renderer.setTerrain(b, full, 1.0f).meshUploaded);
}

// The editor's path: textures prepared on another thread, later only the view mesh replaced. Both must
// draw exactly what a plain setTerrain of the same mesh draws.
TEST(Render, PreparedTexturesAndMeshUpdatesMatchAFullUpload) {
  Context& ctx = context();
  const Heightmap map = syntheticTerrain(129);
  const ViewSettings view;
  OffscreenTarget target(ctx, 160, 90);
  const auto draw = [&](TerrainRenderer& r) {
    ctx.submitAndWait([&](VkCommandBuffer cmd) { r.record(cmd, target.target(), view); });
    return Image{160, 90, target.readback()};
  };
  const TerrainBounds b = terrainBounds(map, 1.0f);
  const float aspect = 160.0f / 90.0f;
  const MeshOptions here = viewMeshOptions(resolveCamera(view.camera, b, aspect), b, aspect, 90, 0.5f);
  OrbitCamera elsewhere = resolveCamera(view.camera, b, aspect);
  elsewhere.yawDegrees += 120.0f;
  elsewhere.distance *= 0.5f;
  const MeshOptions there = viewMeshOptions(elsewhere, b, aspect, 90, 0.5f);

  TerrainRenderer plain(ctx), prepared(ctx);
  plain.setTerrain(map, here, 1.0f);
  const TerrainUploadStats p = prepared.setTerrain(map, buildTerrainMesh(map, here), TerrainRenderer::prepareTextures(map));
  EXPECT_EQ(p.triangles, plain.triangleCount());
  EXPECT_EQ(rmse(draw(plain), draw(prepared)), 0.0);

  MeshData other = buildTerrainMesh(map, there);
  ASSERT_NE(other.indices, prepared.mesh().indices);
  const TerrainUploadStats u = prepared.updateMesh(other);
  EXPECT_TRUE(u.meshUploaded);
  EXPECT_EQ(u.triangles, other.triangleCount());
  plain.setTerrain(map, std::move(other));
  EXPECT_EQ(rmse(draw(plain), draw(prepared)), 0.0);
  EXPECT_FALSE(prepared.updateMesh(buildTerrainMesh(syntheticTerrain(65), there)).meshUploaded);  // wrong size
}

}  // namespace
}  // namespace orogen::render::test
