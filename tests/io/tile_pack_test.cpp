#include "io/tile_pack.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "core/heightmap.hpp"
#include "io/export.hpp"
#include "io/image_import.hpp"
#include "io/io_test_util.hpp"

namespace orogen::io {
namespace {
namespace fs = std::filesystem;
using test::slurp;

// N x M tiles of `size` samples (the grid makeTileGrid makes with --tile-size).
TileGrid grid(int n, int m, int size) { return TileGrid{n, m, n * (size - 1) + 1, m * (size - 1) + 1}; }

std::vector<std::string> names(TileEngine e, const TileGrid& g) {
  std::vector<std::string> out;
  for (int j = 0; j < g.tilesY; ++j)
    for (int i = 0; i < g.tilesX; ++i) {
      auto f = engineTileFile(e, "alps", g, i, j, HeightExportOptions{});
      EXPECT_TRUE(f) << f.error().message();
      out.push_back(f ? f->fileName : "?");
    }
  return out;
}

TEST(TilePack, ParsesEngineNames) {
  for (TileEngine e : {TileEngine::None, TileEngine::Unreal, TileEngine::Unity, TileEngine::Godot}) {
    auto p = parseTileEngine(tileEngineName(e));
    ASSERT_TRUE(p);
    EXPECT_EQ(*p, e);
  }
  EXPECT_EQ(tileEngineName(TileEngine::Unreal), "unreal");
  auto bad = parseTileEngine("cryengine");
  ASSERT_FALSE(bad);
  EXPECT_TRUE(bad.error().kind() == Error::Kind::Usage);
  EXPECT_EQ(bad.error().message(), "--tile-naming cryengine: expected unreal, unity, godot or none");
}

// Row-major (j then i): (0,0) (1,0) (0,1) (1,1); j grows southwards.
TEST(TilePack, UnrealNamesAreXthenY) {
  EXPECT_EQ(names(TileEngine::Unreal, grid(2, 2, 505)),
            (std::vector<std::string>{"alps_x0_y0.png", "alps_x1_y0.png", "alps_x0_y1.png", "alps_x1_y1.png"}));
}

// Unity's z points north: the northern row j = 0 is z = 1.
TEST(TilePack, UnityNamesFlipTheRowIndex) {
  EXPECT_EQ(names(TileEngine::Unity, grid(2, 2, 513)),
            (std::vector<std::string>{"alps_0_1.raw", "alps_1_1.raw", "alps_0_0.raw", "alps_1_0.raw"}));
  auto k = engineTileIndex(TileEngine::Unity, grid(3, 4, 33), 2, 0);
  ASSERT_TRUE(k);
  EXPECT_EQ(*k, (EngineTileIndex{2, 3}));
}

// Terrain3D region locations centred on the origin, written as Terrain3D names its region files.
TEST(TilePack, GodotNamesAreTerrain3DRegionLocations) {
  EXPECT_EQ(names(TileEngine::Godot, grid(2, 2, 257)),
            (std::vector<std::string>{"alps-01-01.exr", "alps_00-01.exr", "alps-01_00.exr", "alps_00_00.exr"}));
  auto k = engineTileIndex(TileEngine::Godot, grid(32, 3, 65), 31, 2);
  ASSERT_TRUE(k);
  EXPECT_EQ(*k, (EngineTileIndex{15, 1}));
  auto f = engineTileFile(TileEngine::Godot, "w", grid(32, 32, 65), 0, 31, {});
  ASSERT_TRUE(f);
  EXPECT_EQ(f->fileName, "w-16_15.exr");
}

TEST(TilePack, RefusesTilesOutsideTheGridAndBadNames) {
  const TileGrid g = grid(2, 2, 505);
  auto out = engineTileFile(TileEngine::Unreal, "alps", g, 2, 0, {});
  ASSERT_FALSE(out);
  EXPECT_TRUE(out.error().kind() == Error::Kind::Usage);
  auto slash = engineTileFile(TileEngine::Unreal, "a/b", g, 0, 0, {});
  ASSERT_FALSE(slash);
  EXPECT_TRUE(slash.error().kind() == Error::Kind::Usage);
  EXPECT_FALSE(engineTileFile(TileEngine::Unreal, "", g, 0, 0, {}));
  EXPECT_FALSE(engineTileFile(TileEngine::None, "alps", g, 0, 0, {}));
}

TEST(TilePack, SizeTables) {
  EXPECT_EQ(engineTileSizes(TileEngine::Unreal), (std::vector<int>{127, 253, 505, 1009, 2017, 4033, 8129}));
  EXPECT_EQ(engineTileSizes(TileEngine::Unity), (std::vector<int>{33, 65, 129, 257, 513, 1025, 2049, 4097}));
  EXPECT_EQ(engineTileSizes(TileEngine::Godot), (std::vector<int>{65, 129, 257, 513, 1025, 2049}));
  EXPECT_TRUE(engineTileSizes(TileEngine::None).empty());
}

TEST(TilePack, AcceptsTheEnginesSizes) {
  for (TileEngine e : {TileEngine::Unreal, TileEngine::Unity, TileEngine::Godot})
    for (int s : engineTileSizes(e)) EXPECT_TRUE(checkEngineTileSize(e, s)) << tileEngineName(e) << " " << s;
  EXPECT_TRUE(checkEngineTileSize(TileEngine::None, 1000));
}

TEST(TilePack, RefusesOtherSizesNamingTheAllowedOnes) {
  auto u = checkEngineTileSize(TileEngine::Unreal, 1000);
  ASSERT_FALSE(u);
  EXPECT_TRUE(u.error().kind() == Error::Kind::Usage);
  EXPECT_EQ(u.error().message(), "--tile-size 1000: Unreal tiles must be one of 127, 253, 505, 1009, 2017, 4033, 8129");
  auto y = checkEngineTileSize(TileEngine::Unity, 1024);
  ASSERT_FALSE(y);
  EXPECT_EQ(y.error().message(), "--tile-size 1024: Unity tiles must be one of 33, 65, 129, 257, 513, 1025, 2049, 4097");
  auto g = checkEngineTileSize(TileEngine::Godot, 1024);
  ASSERT_FALSE(g);
  EXPECT_EQ(g.error().message(),
            "--tile-size 1024: Godot (Terrain3D) tiles must be one of 65, 129, 257, 513, 1025, 2049 (a Terrain3D "
            "region size 64..2048 plus the shared edge)");
  // Unity's 4097 is not an Unreal size, nor Unreal's 1009 a Unity one, nor Unity's 33 a Terrain3D one.
  EXPECT_FALSE(checkEngineTileSize(TileEngine::Unreal, 4097));
  EXPECT_FALSE(checkEngineTileSize(TileEngine::Unity, 1009));
  EXPECT_FALSE(checkEngineTileSize(TileEngine::Godot, 33));
}

TEST(TilePack, PackRefusesUnevenTilesAndGodotLimits) {
  TerrainSettings t;
  t.sizeMetres = 8064.0;
  // A 1000-sample world in 2x2 tiles: tiles of 500 and 501 samples.
  const TileGrid uneven{2, 2, 1000, 1000};
  EXPECT_EQ(uniformTileSize(uneven), 0);
  auto st = checkEnginePack(TileEngine::Unreal, uneven, t);
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().message(),
            "--tiles 2,2 of a 1000x1000 world: Unreal tiles must all be square and the same size: give --tile-size "
            "(one of 127, 253, 505, 1009, 2017, 4033, 8129)");
  EXPECT_FALSE(engineTileFile(TileEngine::Unreal, "alps", uneven, 0, 0, {}));
  // A grid of an allowed size passes; one of a refused size names the sizes.
  EXPECT_EQ(uniformTileSize(grid(4, 4, 1009)), 1009);
  EXPECT_TRUE(checkEnginePack(TileEngine::Unreal, grid(4, 4, 1009), t));
  auto wrong = checkEnginePack(TileEngine::Unity, grid(4, 4, 1009), t);
  ASSERT_FALSE(wrong);
  EXPECT_EQ(wrong.error().message(),
            "--tile-size 1009: Unity tiles must be one of 33, 65, 129, 257, 513, 1025, 2049, 4097");
  // Terrain3D: 32x32 regions at most, vertex_spacing 0.25..100 m.
  auto many = checkEnginePack(TileEngine::Godot, grid(33, 1, 65), t);
  ASSERT_FALSE(many);
  EXPECT_EQ(many.error().message(), "--tiles 33,1: Terrain3D holds at most 32x32 regions (one per tile); use larger tiles");
  t.sizeMetres = 10.0;  // 4x4 tiles of 65: 256 quads over 10 m
  auto fine = checkEnginePack(TileEngine::Godot, grid(4, 4, 65), t);
  ASSERT_FALSE(fine);
  EXPECT_EQ(fine.error().message(),
            "a 10 m world of 257 samples has 0.0390625 m between samples: Terrain3D's vertex_spacing must be 0.25 "
            "to 100 m");
  t.sizeMetres = 256.0;
  EXPECT_TRUE(checkEnginePack(TileEngine::Godot, grid(4, 4, 65), t));
}

TEST(TilePack, OptionsPerEngine) {
  HeightExportOptions base;
  base.pngCompression = 6;
  base.sidecar = false;
  base.bigEndian = true;  // never what a pack wants
  base.source = "erode";
  const TileGrid g = grid(2, 2, 1025);

  auto u = engineTileFile(TileEngine::Unreal, "alps", grid(2, 2, 1009), 1, 0, base);
  ASSERT_TRUE(u);
  EXPECT_EQ(u->options.bits, 16);
  EXPECT_EQ(u->options.normalisation, Normalisation::Range);
  EXPECT_FALSE(u->options.flipY);
  EXPECT_FALSE(u->options.bigEndian);
  EXPECT_EQ(u->options.pngCompression, 6);
  EXPECT_FALSE(u->options.sidecar);
  EXPECT_EQ(u->options.source, "erode");

  auto y = engineTileFile(TileEngine::Unity, "alps", g, 0, 1, base);
  ASSERT_TRUE(y);
  EXPECT_EQ(y->fileName, "alps_0_0.raw");
  EXPECT_EQ(y->options.bits, 16);
  EXPECT_EQ(y->options.normalisation, Normalisation::Range);
  EXPECT_TRUE(y->options.flipY);
  EXPECT_FALSE(y->options.bigEndian);

  auto d = engineTileFile(TileEngine::Godot, "alps", g, 1, 1, base);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->fileName, "alps_00_00.exr");
  EXPECT_EQ(d->options.bits, 32);
  EXPECT_FALSE(d->options.flipY);
  EXPECT_EQ(exportFormatFor(d->fileName).value(), ExportFormat::Exr);
  EXPECT_EQ(exportFormatFor(y->fileName).value(), ExportFormat::Raw);
  EXPECT_EQ(exportFormatFor(u->fileName).value(), ExportFormat::Png);
}

struct TilePackFiles : test::TempDirTest {};

// A Unity tile written with the pack's options: row 0 of the file is the south row, and every tile uses the
// world's 0..maxHeight scale (not its own min..max).
TEST_F(TilePackFiles, UnityTileIsFlippedAndOnTheWorldScale) {
  Heightmap m(33, 33, WorldExtent{320.0, 1000.0});
  for (int y = 0; y < 33; ++y)
    for (int x = 0; x < 33; ++x) m.at(x, y) = 0.25f + 0.5f * float(y) / 32.0f;  // 250 m north .. 750 m south
  auto f = engineTileFile(TileEngine::Unity, "t", grid(1, 1, 33), 0, 0, {});
  ASSERT_TRUE(f);
  HeightExportOptions o = f->options;
  o.sidecar = false;
  ASSERT_TRUE(exportHeightmap(m, dir / f->fileName, o));
  const std::string bytes = slurp(dir / f->fileName);
  ASSERT_EQ(bytes.size(), 33u * 33u * 2u);
  const auto sample = [&](int x, int row) {
    const std::size_t k = (std::size_t(row) * 33 + std::size_t(x)) * 2;
    return int(std::uint8_t(bytes[k])) | int(std::uint8_t(bytes[k + 1])) << 8;  // little-endian
  };
  EXPECT_EQ(sample(0, 0), int(0.75 * 65535 + 0.5));   // file row 0 = the map's south row
  EXPECT_EQ(sample(5, 32), int(0.25 * 65535 + 0.5));  // last file row = north
}

// Godot: float metres, row 0 north (Terrain3D's -z); Unreal: 16-bit on 0..maxHeight, row 0 north.
TEST_F(TilePackFiles, GodotTileIsMetresAndUnrealTileIsOnTheWorldScale) {
  Heightmap m(65, 65, WorldExtent{640.0, 800.0});
  for (int y = 0; y < 65; ++y)
    for (int x = 0; x < 65; ++x) m.at(x, y) = 0.5f + 0.25f * float(y) / 64.0f;  // 400 m north .. 600 m south
  auto g = engineTileFile(TileEngine::Godot, "t", grid(1, 1, 65), 0, 0, {});
  ASSERT_TRUE(g);
  HeightExportOptions o = g->options;
  o.sidecar = false;
  ASSERT_TRUE(exportHeightmap(m, dir / g->fileName, o));
  ImageLoadRequest req;
  req.path = (dir / g->fileName).string();
  auto back = importHeightmap(req);
  ASSERT_TRUE(back) << back.error().describe();
  EXPECT_EQ(back->extent().maxHeightMetres, 1.0);  // metres
  EXPECT_EQ(back->at(3, 0), 400.0f);
  EXPECT_EQ(back->at(3, 64), 600.0f);

  auto u = engineTileFile(TileEngine::Unreal, "t", grid(1, 1, 65), 0, 0, {});
  ASSERT_FALSE(u);  // 65 is no Unreal size
  Heightmap big(127, 127, WorldExtent{1260.0, 800.0});
  for (int y = 0; y < 127; ++y)
    for (int x = 0; x < 127; ++x) big.at(x, y) = 0.5f + 0.25f * float(y) / 126.0f;
  u = engineTileFile(TileEngine::Unreal, "t", grid(1, 1, 127), 0, 0, {});
  ASSERT_TRUE(u);
  o = u->options;
  o.sidecar = false;
  ASSERT_TRUE(exportHeightmap(big, dir / u->fileName, o));
  req.path = (dir / u->fileName).string();
  back = importHeightmap(req);
  ASSERT_TRUE(back) << back.error().describe();
  // 0.5 and 0.75 of the world's range, not the tile's own 0..1.
  EXPECT_EQ(std::lround(double(back->at(0, 0)) * 65535.0), std::lround(0.5 * 65535.0));
  EXPECT_EQ(std::lround(double(back->at(0, 126)) * 65535.0), std::lround(0.75 * 65535.0));
}

TEST_F(TilePackFiles, UnrealSidecar) {
  TerrainSettings t;
  t.sizeMetres = 8064.0;  // 4x4 tiles of 1009: a 4033-sample world, 2 m between samples
  t.maxHeightMetres = 2560.0;
  ASSERT_TRUE(writeTilePackSidecar(dir, TileEngine::Unreal, "alps", grid(4, 4, 1009), t));
  const auto j = nlohmann::json::parse(slurp(dir / "alps.pack.json"));
  EXPECT_EQ(j["engine"], "unreal");
  EXPECT_EQ(j["tiles"]["count"], 16);
  EXPECT_EQ(j["tiles"]["x"], 4);
  EXPECT_EQ(j["tile_size"], 1009);
  EXPECT_EQ(j["world_samples"]["x"], 4033);
  EXPECT_DOUBLE_EQ(j["metres_per_sample"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["tile_size_m"].get<double>(), 2016.0);
  EXPECT_DOUBLE_EQ(j["world_size_m"]["x"].get<double>(), 8064.0);
  EXPECT_DOUBLE_EQ(j["world_size_m"]["z"].get<double>(), 8064.0);
  EXPECT_DOUBLE_EQ(j["max_height_m"].get<double>(), 2560.0);
  EXPECT_TRUE(j["sea_level_m"].is_null());
  const auto& u = j["unreal"];
  EXPECT_DOUBLE_EQ(u["scale"]["x"].get<double>(), 200.0);
  EXPECT_DOUBLE_EQ(u["scale"]["y"].get<double>(), 200.0);
  // 65535 steps span 2560 m: 2560 * 100 * 128 / 65535 (the guide's rounder 2560 * 100 / 512 = 500 is 1/65536 off).
  EXPECT_DOUBLE_EQ(u["scale"]["z"].get<double>(), 2560.0 * 12800.0 / 65535.0);
  // v = 0 at 0 cm: location z = 32768 * scale z / 128.
  EXPECT_DOUBLE_EQ(u["location_cm"]["z"].get<double>(), 32768.0 * 2560.0 * 100.0 / 65535.0);
  EXPECT_EQ(u["section_size_quads"], 63);
  EXPECT_EQ(u["sections_per_component"], "2x2");
  EXPECT_EQ(u["components_per_tile"], "8x8");
  EXPECT_DOUBLE_EQ(u["tile_offset_cm"].get<double>(), 201600.0);
  ASSERT_EQ(j["tile_files"].size(), 16u);
  const auto& last = j["tile_files"][15];
  EXPECT_EQ(last["file"], "alps_x3_y3.png");
  EXPECT_EQ(last["i"], 3);
  EXPECT_EQ(last["j"], 3);
  EXPECT_DOUBLE_EQ(last["location_cm"]["x"].get<double>(), 3 * 201600.0);
  EXPECT_EQ(j["tile_files"][1]["file"], "alps_x1_y0.png");
}

TEST_F(TilePackFiles, UnitySidecar) {
  TerrainSettings t;
  t.sizeMetres = 3072.0;  // 3x2 tiles of 513: 1537 x 1025 samples, 2 m apart
  t.maxHeightMetres = 1200.0;
  t.hasSea = true;
  t.seaLevelMetres = 40.0;
  ASSERT_TRUE(writeTilePackSidecar(dir, TileEngine::Unity, "isle", grid(3, 2, 513), t));
  const auto j = nlohmann::json::parse(slurp(dir / "isle.pack.json"));
  EXPECT_EQ(j["tiles"]["count"], 6);
  EXPECT_DOUBLE_EQ(j["world_size_m"]["z"].get<double>(), 2048.0);
  EXPECT_DOUBLE_EQ(j["sea_level_m"].get<double>(), 40.0);
  const auto& u = j["unity"];
  EXPECT_DOUBLE_EQ(u["terrain_width_m"].get<double>(), 1024.0);
  EXPECT_DOUBLE_EQ(u["terrain_length_m"].get<double>(), 1024.0);
  EXPECT_DOUBLE_EQ(u["terrain_height_m"].get<double>(), 1200.0);
  EXPECT_EQ(u["heightmap_resolution"], 513);
  // The north-west tile (0, 0) is Unity's (0, 1): 1024 m north of the origin.
  const auto& nw = j["tile_files"][0];
  EXPECT_EQ(nw["file"], "isle_0_1.raw");
  EXPECT_EQ(nw["z"], 1);
  EXPECT_DOUBLE_EQ(nw["position_m"]["z"].get<double>(), 1024.0);
  const auto& se = j["tile_files"][5];
  EXPECT_EQ(se["file"], "isle_2_0.raw");
  EXPECT_DOUBLE_EQ(se["position_m"]["x"].get<double>(), 2048.0);
  EXPECT_DOUBLE_EQ(se["position_m"]["z"].get<double>(), 0.0);
}

TEST_F(TilePackFiles, GodotSidecar) {
  TerrainSettings t;
  t.sizeMetres = 1024.0;  // 2x2 tiles of 257: 513 samples, 2 m apart
  t.maxHeightMetres = 900.0;
  ASSERT_TRUE(writeTilePackSidecar(dir, TileEngine::Godot, "dune", grid(2, 2, 257), t));
  const auto j = nlohmann::json::parse(slurp(dir / "dune.pack.json"));
  const auto& g = j["godot"];
  EXPECT_EQ(g["region_size"], 256);
  EXPECT_DOUBLE_EQ(g["vertex_spacing"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(g["height_offset"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(g["import_scale"].get<double>(), 1.0);
  EXPECT_EQ(g["crop"]["width"], 256);
  const auto& nw = j["tile_files"][0];
  EXPECT_EQ(nw["file"], "dune-01-01.exr");
  EXPECT_EQ(nw["region_location"], nlohmann::json::array({-1, -1}));
  EXPECT_DOUBLE_EQ(nw["import_position"]["x"].get<double>(), -512.0);
  EXPECT_DOUBLE_EQ(nw["import_position"]["z"].get<double>(), -512.0);
  const auto& se = j["tile_files"][3];
  EXPECT_EQ(se["file"], "dune_00_00.exr");
  EXPECT_DOUBLE_EQ(se["import_position"]["x"].get<double>(), 0.0);
}

TEST_F(TilePackFiles, SidecarRefusedWritesNothing) {
  TerrainSettings t;
  auto st = writeTilePackSidecar(dir, TileEngine::Unity, "alps", grid(2, 2, 1009), t);
  ASSERT_FALSE(st);
  EXPECT_TRUE(st.error().kind() == Error::Kind::Usage);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace orogen::io
