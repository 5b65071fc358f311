// Engine tile packs (orogen generate/plan --tile-naming unreal|unity|godot): the names, sizes and formats an
// engine's tiled landscape import expects, and one sidecar for the whole pack with the engine's scale
// settings. See docs/engine-tiles.md (what each engine's import expects, and how to import a pack).
//
// Tiles share their edge samples (core/tiling.hpp): tile (i, j) of a grid made with tile size S starts at world
// sample (i (S - 1), j (S - 1)). Unreal's World Composition tiled import and Unity's tiled terrains take such
// tiles as they are; Terrain3D's regions do not share edges, so the Godot import script crops each tile to
// its region (S - 1 samples) before importing it.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/tiling.hpp"
#include "io/export.hpp"

namespace orogen::io {

enum class TileEngine { None, Unreal, Unity, Godot };

// "unreal", "unity", "godot" (and "none"); usage error naming them otherwise.
Result<TileEngine> parseTileEngine(std::string_view text);
std::string_view tileEngineName(TileEngine e);

// The tile sizes (samples on a side) the engine imports, ascending: Unreal's recommended landscape sizes
// (core/terrain_size.hpp, 127..8129), Unity's heightmap resolutions 2^n+1 (33..4097), Terrain3D's region sizes
// plus the shared edge (65..2049). Empty for None (any size).
std::vector<int> engineTileSizes(TileEngine e);

// Usage error (one line, allowed sizes named) when `tileSize` samples on a side is not a tile size the
// engine imports, e.g. "--tile-size 1000: Unreal tiles must be one of 127, 253, 505, 1009, 2017, 4033, 8129".
Status checkEngineTileSize(TileEngine e, int tileSize);

// The whole pack: every tile S x S (a grid made with a tile size, or a world of N (S - 1) + 1 by
// M (S - 1) + 1 samples) with S allowed by checkEngineTileSize; Godot also at most 32 x 32 tiles (Terrain3D's
// region map) and a sample spacing Terrain3D's vertex_spacing takes (0.25 to 100 m). Usage error, one line,
// naming what is allowed. writeTilePackSidecar and engineTileFile check it.
Status checkEnginePack(TileEngine e, const TileGrid& grid, const TerrainSettings& terrain);

// The tile's samples on a side when every tile of `grid` has the same square size, else 0.
int uniformTileSize(const TileGrid& grid);

// Tile (i, j)'s index in the engine's naming: Unreal (i, j) (its y grows with image rows, southwards here);
// Unity (i, M - 1 - j) (Unity's z axis points north); Godot Terrain3D's region location
// (i - N / 2, j - M / 2), the world centred on the origin (Terrain3D's regions run from -16 to 15).
struct EngineTileIndex {
  int x = 0, y = 0;
  bool operator==(const EngineTileIndex&) const = default;
};
Result<EngineTileIndex> engineTileIndex(TileEngine e, const TileGrid& grid, int i, int j);

// What the engine's import wants for tile (i, j) of `grid` (i west to east, j north to south):
// file name without folder (Unreal "NAME_x{i}_y{j}.png"; Unity "NAME_{i}_{M-1-j}.raw"; Godot
// "NAME_{X}_{Z}.exr" with Terrain3D's region location written as Terrain3D names its region files, e.g.
// "NAME_00_00.exr", "NAME-01_00.exr"), format and the export options that go with it (bits, byte order, flip,
// normalisation over the world's fixed range 0..maxHeightMetres so every tile uses the same height scale).
// Unreal: 16-bit PNG, Normalisation::Range, row 0 north. Unity: 16-bit little-endian RAW, Range, flipY (Unity
// reads the first row as its south edge). Godot: 32-bit float EXR in metres, row 0 north (Terrain3D's +z).
// Other fields of `base` (sidecar, source, mask, document, sea level, PNG compression) are kept. Usage error
// for a tile outside the grid, an empty name or one with a path separator, and what checkEnginePack refuses
// of the grid's tile size.
struct EngineTileFile {
  std::string fileName;
  HeightExportOptions options;
};
Result<EngineTileFile> engineTileFile(TileEngine e, std::string_view name, const TileGrid& grid, int i, int j,
                                      const HeightExportOptions& base);

// The pack's one sidecar (DIR/NAME.pack.json): engine, tile count and size, world size in metres, and the
// engine's scale settings (Unreal: Location/Scale X Y Z in cm; Unity: terrain width, length, height and
// heightmap resolution; Godot Terrain3D: region size, vertex spacing, height offset and range), plus every
// tile's file name and index.
Status writeTilePackSidecar(const std::filesystem::path& dir, TileEngine e, std::string_view name,
                            const TileGrid& grid, const TerrainSettings& terrain);

}  // namespace orogen::io
