// Engine tile packs (orogen generate/plan --tile-naming unreal|unity|godot): the names, sizes and formats an
// engine's tiled landscape import expects, and one sidecar for the whole pack with the engine's scale
// settings. See docs/tiles.md#engine-tile-packs.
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

// Usage error (one line, allowed sizes named) when `tileSize` samples on a side is not a tile size the
// engine imports, e.g. "--tile-size 1000: Unreal tiles must be one of 127, 253, 505, 1009, 2017, 4033, 8129".
Status checkEngineTileSize(TileEngine e, int tileSize);

// What the engine's import wants for tile (i, j) of `grid` (i west to east, j north to south):
// file name without folder (Unreal "NAME_x{i}_y{j}.png", Unity "NAME_{x}_{z}.raw", Godot ...), format and
// the export options that go with it (bits, byte order, flip, normalisation over the world's fixed range so
// every tile uses the same height scale).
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
