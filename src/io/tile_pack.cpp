#include "io/tile_pack.hpp"

#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "core/terrain_size.hpp"
#include "io/atomic_file.hpp"

namespace orogen::io {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// Terrain3D: region sizes 64..2048 (Terrain3D::RegionSize), a 32 x 32 region map (Terrain3DData::
// REGION_MAP_SIZE, locations -16..15), vertex_spacing clamped to 0.25..100 (Terrain3D::set_vertex_spacing).
constexpr int kTerrain3DRegionSizes[] = {64, 128, 256, 512, 1024, 2048};
constexpr int kTerrain3DRegionMap = 32;
constexpr double kTerrain3DMinSpacing = 0.25, kTerrain3DMaxSpacing = 100.0;

// Unreal's per-section quads (FLandscapeConfig::SubsectionSizeQuadsValues) and at most 32 components per side
// in one World Composition tile (STiledLandscapeImportDlg).
constexpr int kUnrealSectionQuads[] = {63, 127, 255, 31, 15, 7};  // preference order: the guide's table first

std::string joined(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s;
}

std::string_view engineTitle(TileEngine e) {
  switch (e) {
    case TileEngine::Unreal: return "Unreal";
    case TileEngine::Unity: return "Unity";
    case TileEngine::Godot: return "Godot (Terrain3D)";
    case TileEngine::None: break;
  }
  return "none";
}

// Terrain3D's Util::location_to_string: "_%02d" for x >= 0, "%03d" (sign and two digits) below.
std::string terrain3dLocation(int v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, v >= 0 ? "_%02d" : "%03d", v);
  return buf;
}

// The guide's component layout for a landscape of `size` samples: quads per section, sections per component
// (1 or 2 on a side), components on a side.
struct UnrealLayout {
  int sectionQuads = 0, sections = 0, components = 0;
};
UnrealLayout unrealLayout(int size) {
  for (int q : kUnrealSectionQuads)
    for (int s : {2, 1}) {
      const int perComponent = q * s;
      if ((size - 1) % perComponent == 0 && (size - 1) / perComponent <= 32)
        return {q, s, (size - 1) / perComponent};
    }
  return {};
}

Status checkGrid(TileEngine e, const TileGrid& grid) {
  if (e == TileEngine::None) return Error::usage("--tile-naming none: no engine tile pack to write");
  const int s = uniformTileSize(grid);
  if (s == 0)
    return Error::usage("--tiles " + std::to_string(grid.tilesX) + "," + std::to_string(grid.tilesY) + " of a " +
                        std::to_string(grid.worldWidth) + "x" + std::to_string(grid.worldHeight) + " world: " +
                        std::string(engineTitle(e)) +
                        " tiles must all be square and the same size: give --tile-size (one of " +
                        joined(engineTileSizes(e)) + ")");
  if (Status st = checkEngineTileSize(e, s); !st) return st;
  if (e == TileEngine::Godot && (grid.tilesX > kTerrain3DRegionMap || grid.tilesY > kTerrain3DRegionMap))
    return Error::usage("--tiles " + std::to_string(grid.tilesX) + "," + std::to_string(grid.tilesY) +
                        ": Terrain3D holds at most 32x32 regions (one per tile); use larger tiles");
  return {};
}

double spacingOf(const TileGrid& grid, const TerrainSettings& terrain) {
  return terrain.sizeMetres / double(grid.worldWidth - 1);
}

}  // namespace

Result<TileEngine> parseTileEngine(std::string_view text) {
  if (text == "unreal") return TileEngine::Unreal;
  if (text == "unity") return TileEngine::Unity;
  if (text == "godot") return TileEngine::Godot;
  if (text == "none") return TileEngine::None;
  return Error::usage("--tile-naming " + std::string(text) + ": expected unreal, unity, godot or none");
}

std::string_view tileEngineName(TileEngine e) {
  switch (e) {
    case TileEngine::Unreal: return "unreal";
    case TileEngine::Unity: return "unity";
    case TileEngine::Godot: return "godot";
    case TileEngine::None: break;
  }
  return "none";
}

std::vector<int> engineTileSizes(TileEngine e) {
  switch (e) {
    case TileEngine::Unreal: {
      const auto t = unrealLandscapeSizes();
      return {t.begin(), t.end()};
    }
    case TileEngine::Unity: {
      const auto t = unityTerrainSizes();
      return {t.begin(), t.end()};
    }
    case TileEngine::Godot: {
      std::vector<int> v;
      for (int r : kTerrain3DRegionSizes) v.push_back(r + 1);
      return v;
    }
    case TileEngine::None: break;
  }
  return {};
}

Status checkEngineTileSize(TileEngine e, int tileSize) {
  if (e == TileEngine::None) return {};
  const std::vector<int> sizes = engineTileSizes(e);
  for (int s : sizes)
    if (s == tileSize) return {};
  std::string why = std::string(engineTitle(e)) + " tiles must be one of " + joined(sizes);
  if (e == TileEngine::Godot) why += " (a Terrain3D region size 64..2048 plus the shared edge)";
  return Error::usage("--tile-size " + std::to_string(tileSize) + ": " + why);
}

int uniformTileSize(const TileGrid& grid) {
  if (grid.tilesX < 1 || grid.tilesY < 1 || grid.worldWidth < 2 || grid.worldHeight < 2) return 0;
  const int qx = grid.worldWidth - 1, qy = grid.worldHeight - 1;
  if (qx % grid.tilesX != 0 || qy % grid.tilesY != 0) return 0;
  if (qx / grid.tilesX != qy / grid.tilesY) return 0;
  return qx / grid.tilesX + 1;
}

Status checkEnginePack(TileEngine e, const TileGrid& grid, const TerrainSettings& terrain) {
  if (Status st = checkGrid(e, grid); !st) return st;
  if (e == TileEngine::Godot) {
    const double sp = spacingOf(grid, terrain);
    if (!(sp >= kTerrain3DMinSpacing && sp <= kTerrain3DMaxSpacing)) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "a %g m world of %d samples has %g m between samples: Terrain3D's vertex_spacing must be "
                    "0.25 to 100 m",
                    terrain.sizeMetres, grid.worldWidth, sp);
      return Error::usage(buf);
    }
  }
  return {};
}

Result<EngineTileIndex> engineTileIndex(TileEngine e, const TileGrid& grid, int i, int j) {
  if (auto r = tileRect(grid, i, j); !r) return r.error();
  switch (e) {
    case TileEngine::Unity: return EngineTileIndex{i, grid.tilesY - 1 - j};
    case TileEngine::Godot: return EngineTileIndex{i - grid.tilesX / 2, j - grid.tilesY / 2};
    case TileEngine::Unreal:
    case TileEngine::None: break;
  }
  return EngineTileIndex{i, j};
}

Result<EngineTileFile> engineTileFile(TileEngine e, std::string_view name, const TileGrid& grid, int i, int j,
                                      const HeightExportOptions& base) {
  if (name.empty() || name.find_first_of("/\\") != std::string_view::npos)
    return Error::usage("tile pack name '" + std::string(name) + "': expected a file name without folders");
  if (Status st = checkGrid(e, grid); !st) return st.error();
  auto index = engineTileIndex(e, grid, i, j);
  if (!index) return index.error();
  const EngineTileIndex k = *index;
  EngineTileFile f;
  f.options = base;
  f.options.bigEndian = false;
  f.options.normalisation = Normalisation::Range;
  switch (e) {
    case TileEngine::Unreal:
      // LandscapeImportHelper / World Composition: "<tilename>_x<number>_y<number>".
      f.fileName = std::string(name) + "_x" + std::to_string(k.x) + "_y" + std::to_string(k.y) + ".png";
      f.options.bits = 16;
      f.options.flipY = false;
      break;
    case TileEngine::Unity:
      // Terrain Toolbox batch import: the name ends with the tile's X index and Z index.
      f.fileName = std::string(name) + "_" + std::to_string(k.x) + "_" + std::to_string(k.y) + ".raw";
      f.options.bits = 16;
      f.options.flipY = true;
      break;
    case TileEngine::Godot:
      f.fileName = std::string(name) + terrain3dLocation(k.x) + terrain3dLocation(k.y) + ".exr";
      f.options.bits = 32;
      f.options.flipY = false;
      break;
    case TileEngine::None: break;
  }
  return f;
}

Status writeTilePackSidecar(const fs::path& dir, TileEngine e, std::string_view name, const TileGrid& grid,
                            const TerrainSettings& terrain) {
  if (Status st = checkEnginePack(e, grid, terrain); !st) return st;
  const int s = uniformTileSize(grid);
  const double sp = spacingOf(grid, terrain);
  const double tileM = sp * double(s - 1);
  const double mh = terrain.maxHeightMetres;

  Json j;
  j["generator"] = "orogen";
  j["kind"] = "engine-tile-pack";
  j["engine"] = tileEngineName(e);
  j["name"] = name;
  j["tiles"] = {{"x", grid.tilesX}, {"y", grid.tilesY}, {"count", grid.tilesX * grid.tilesY}};
  j["tile_size"] = s;
  j["shared_edges"] = true;
  j["world_samples"] = {{"x", grid.worldWidth}, {"y", grid.worldHeight}};
  j["metres_per_sample"] = sp;
  j["tile_size_m"] = tileM;
  j["world_size_m"] = {{"x", terrain.sizeMetres}, {"z", sp * double(grid.worldHeight - 1)}};
  j["max_height_m"] = mh;
  j["sea_level_m"] = terrain.hasSea ? Json(terrain.seaLevelMetres) : Json(nullptr);
  j["orientation"] = {{"i", "west to east"}, {"j", "north to south"}, {"tile_row0", e == TileEngine::Unity ? "south" : "north"}};

  Json files = Json::array();
  for (int tj = 0; tj < grid.tilesY; ++tj)
    for (int ti = 0; ti < grid.tilesX; ++ti) {
      auto f = engineTileFile(e, name, grid, ti, tj, HeightExportOptions{});
      if (!f) return f.error();
      const EngineTileIndex k = *engineTileIndex(e, grid, ti, tj);
      Json t;
      t["i"] = ti;
      t["j"] = tj;
      t["file"] = f->fileName;
      switch (e) {
        case TileEngine::Unreal:
          t["x"] = k.x;
          t["y"] = k.y;
          t["location_cm"] = {{"x", double(ti) * tileM * 100.0}, {"y", double(tj) * tileM * 100.0}};
          break;
        case TileEngine::Unity:
          t["x"] = k.x;
          t["z"] = k.y;
          t["position_m"] = {{"x", double(k.x) * tileM}, {"y", 0.0}, {"z", double(k.y) * tileM}};
          break;
        case TileEngine::Godot:
          t["region_location"] = {k.x, k.y};
          t["import_position"] = {{"x", double(k.x) * tileM}, {"y", 0.0}, {"z", double(k.y) * tileM}};
          break;
        case TileEngine::None: break;
      }
      files.push_back(std::move(t));
    }

  switch (e) {
    case TileEngine::Unreal: {
      // 16-bit v: height_cm = location_z + (v - 32768) * scale_z / 128 (export.cpp's addEngineScales); tiles
      // use 0..65535 = 0..max_height_m, so v = 0 is 0 m and v = 65535 is max_height_m.
      const double zScale = mh * 12800.0 / 65535.0;
      const UnrealLayout l = unrealLayout(s);
      j["format"] = {{"file", "png"}, {"bits", 16}, {"heights", "0..65535 = 0..max_height_m, the same in every tile"}};
      j["unreal"] = {
          {"scale", {{"x", sp * 100.0}, {"y", sp * 100.0}, {"z", zScale}}},
          {"location_cm", {{"x", 0.0}, {"y", 0.0}, {"z", 32768.0 * zScale / 128.0}}},
          {"section_size_quads", l.sectionQuads},
          {"sections_per_component", std::to_string(l.sections) + "x" + std::to_string(l.sections)},
          {"components_per_tile", std::to_string(l.components) + "x" + std::to_string(l.components)},
          {"tile_offset_cm", tileM * 100.0},
          {"import",
           "World Composition: Levels > Import Tiled Landscape, select every NAME_x*_y*.png, the tile "
           "configuration above, Scale = unreal.scale; each tile's landscape proxy sits at its location_cm (+ "
           "location_cm.z). Tiles share their edge samples. UE5 World Partition's Import from File places "
           "tile files side by side without shared edges: see docs/engine-tiles.md"}};
      break;
    }
    case TileEngine::Unity:
      j["format"] = {{"file", "raw"}, {"bits", 16}, {"byte_order", "little-endian (Windows)"},
                     {"row0", "south (already flipped: do not tick Flip Vertically)"},
                     {"heights", "0..65535 = 0..max_height_m, the same in every tile"}};
      j["unity"] = {{"terrain_width_m", tileM},
                    {"terrain_length_m", tileM},
                    {"terrain_height_m", mh},
                    {"heightmap_resolution", s},
                    {"position_y_m", 0.0},
                    {"import",
                     "Terrain Toolbox > Create New Terrain: Tiles X = tiles.x, Z = tiles.y, width/length/height "
                     "and heightmap resolution from here; Import Heightmap, Batch mode, the pack's folder; "
                     "Height Remap 0..terrain_height_m. Tile (x, z) sits at position_m"}};
      break;
    case TileEngine::Godot:
      j["format"] = {{"file", "exr"}, {"bits", 32}, {"heights", "metres (float): import scale 1, offset 0"}};
      j["godot"] = {{"plugin", "Terrain3D"},
                    {"region_size", s - 1},
                    {"vertex_spacing", sp},
                    {"height_offset", 0.0},
                    {"import_scale", 1.0},
                    {"crop", {{"width", s - 1}, {"height", s - 1}}},
                    {"import",
                     "Terrain3D: set region_size and vertex_spacing, then for each tile load the EXR, crop it to "
                     "crop.width x crop.height from its top-left corner (Image.get_region; the last row and "
                     "column are the neighbour's first) and call Terrain3DData.import_images([img, null, null], "
                     "import_position, 0, 1); docs/engine-tiles.md has the script"}};
      break;
    case TileEngine::None: break;
  }
  j["tile_files"] = std::move(files);

  const fs::path path = dir / (std::string(name) + ".pack.json");
  const std::string text = j.dump(2) + "\n";
  return writeFileAtomically(path, [&](std::ostream& out) -> Status {
    out.write(text.data(), std::streamsize(text.size()));
    return {};
  });
}

}  // namespace orogen::io
