// Heightmap, normal-map, colour-map and mesh export. Every file is written atomically (a failed export leaves
// no partial file and keeps any previous file) and gets a JSON sidecar PATH.json ("x.png" -> "x.png.json")
// describing size, scale, height range and how to reproduce the terrain at true scale in Unreal and Unity.
// The user-facing guide is docs/export.md; orientation and units are:
//
//   - raster files: row 0 is the north edge (world -Z), column 0 the west edge (world -X), unless flipY;
//   - integer heights (PNG, 16-bit TIFF, RAW): 0..65535 (or 0..255) spans the terrain's lowest..highest point
//     (Normalisation::MinMax, the default: full precision) or 0..maxHeightMetres (Normalisation::Range);
//   - float heights (32-bit TIFF, EXR) and .asc: metres;
//   - meshes: metres, +Y up, +X east, +Z south, centred on the origin; counter-clockwise front faces seen from
//     above; UV (0,0) at the north-west corner in glTF (v down) and (0,1) in OBJ (v up); written in blocks
//     formatted in parallel (mesh_export.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/document.hpp"
#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/view_settings.hpp"
#include "io/sample_hash.hpp"

namespace orogen {
class RowRunner;
}

namespace orogen::io {

enum class ExportFormat { Png, Tiff, Exr, Raw, Asc, Obj, Glb };

// From the file extension: .png .tif/.tiff .exr .r16/.raw .asc .obj .glb (case-insensitive). Unknown
// extensions give a usage error listing the known ones.
Result<ExportFormat> exportFormatFor(const std::filesystem::path& path);
std::string_view exportFormatName(ExportFormat f);  // "png", "tiff", ...
bool isMeshFormat(ExportFormat f);

enum class Normalisation { MinMax, Range };

// The document an export came from, recorded in its sidecar ("document") so that `orogen verify` can
// recompute the heights from the sidecar alone.
struct ExportDocument {
  std::string projectText;        // io::projectToXml() of the document as evaluated (after --size/--seed/--set)
  std::uint64_t contentKey = 0;   // core contentKey(document, width, height)
  std::string baseDir;            // absolute folder relative image paths resolve against (Document::baseDir)
  std::string generatorVersion;   // e.g. "0.9.0"
  // Each file the document read (Document::inputFiles()) as it was at export: sidecar "document"."inputs",
  // so `generate --if-changed` sees an edited input and `orogen verify` names the one that changed.
  struct Input {
    std::string node, parameter, path;  // path: canonical
    std::optional<FileDigest> digest;   // nullopt: the file could not be read
    bool operator==(const Input&) const = default;
  };
  std::vector<Input> inputs;
};
// The inputs of `document` as they are now (their files read and hashed).
std::vector<ExportDocument::Input> exportInputs(const Document& document);
// The record of `document` as it is evaluated (export_document.cpp). `view` (optional) goes into the text.
std::shared_ptr<const ExportDocument> makeExportDocument(const Document& document, const ViewSettings* view,
                                                         std::string generatorVersion);

// A georeferenced GeoTIFF (docs/gis.md), written through GDAL (io/gdal_plugin.hpp, loaded on first use): float32
// metres, north-up, each pixel the area centred on its sample, so tiles that share their edge samples overlap by
// exactly one pixel in a mosaic. The geotransform of a map whose sample (0, 0) is world column/row (ox, oy)
// (Heightmap::originX/Y; 0, 0 for a whole world) with spacing s:
//   [originX + (ox - 0.5) * s, s, 0, originY - (oy - 0.5) * s, 0, -s], AREA_OR_POINT=Area.
struct GeoTiffOptions {
  std::string crs;           // as given, e.g. "EPSG:32633"; empty: no CRS (a local grid in metres)
  std::string crsName;       // GDAL's name for it, for the sidecar ("WGS 84 / UTM zone 33N")
  double originX = 0.0;      // world metres (CRS units) of the world's north-west sample
  double originY = 0.0;
  std::optional<double> nodata;
  bool cog = false;          // Cloud-Optimised GeoTIFF (GDAL's COG driver: tiled, overviews)
};

// The GDAL geotransform of `map` under `geo` (see GeoTiffOptions).
std::array<double, 6> geoTransformOf(const Heightmap& map, const GeoTiffOptions& geo);

struct HeightExportOptions {
  int bits = 0;  // 0: the format's default. PNG: 16 (or 8); TIFF: 16 (or 32 = float metres); EXR: 32; RAW: 16
  Normalisation normalisation = Normalisation::MinMax;  // integer formats only
  bool bigEndian = false;     // RAW only (Unity "Mac" byte order)
  bool flipY = false;         // raster formats: write row 0 = south instead of north
  int meshResolution = 0;     // meshes: vertices along X (0 = one per sample); Z follows the aspect ratio
  // Meshes: > 0: instead of the full grid, an error-bounded RTIN mesh (core/terrain_mesh.hpp, the renderer's
  // triangulation) whose surface lies within this many metres of every sample of the (meshResolution) grid,
  // which must then be square with 2^n + 1 samples (65, 129, ..., 4097). 0: the full grid.
  double meshErrorMetres = 0.0;
  // Progress of this export in [0, 1], called from worker threads (keep it cheap and thread-safe). Meshes
  // report it a block at a time; other formats do not call it yet.
  std::function<void(float)> progress;
  int pngCompression = 1;     // zlib level 0-9 (1: fast, and heightmaps barely shrink at higher levels)
  bool sidecar = true;        // write PATH.json
  std::string source;         // what is written, "NODE" or "NODE:PORT" (sidecar "source"); empty: the terrain
  // A 0..1 mask (a node port such as erosion flow) rather than heights: float formats store 0..1, integer
  // formats map 0..1 onto their full range, the sidecar's kind is "mask". Not for meshes.
  bool mask = false;
  // The terrain's sea level in metres (sidecar "sea_level_m"; null when the terrain has no sea).
  std::optional<double> seaLevelMetres;
  // Raster sidecars always carry the samples' hash ("samples", sample_hash.hpp); with a document also
  // "document" (its project text, text hash and content key) for `orogen verify`.
  std::shared_ptr<const ExportDocument> document;
  // .tif only: a georeferenced float32 GeoTIFF through GDAL instead of libtiff's plain TIFF (bits must be 0 or
  // 32, no flipY). Other formats ignore it.
  std::optional<GeoTiffOptions> geo;
  // A tile of a tiled world (orogen generate --tiles, core/tiling.hpp): recorded in the sidecar ("tile"), whose
  // document content key is then the tile's.
  struct Tile {
    int tilesX = 1, tilesY = 1, i = 0, j = 0;
    std::string pass;  // "single" (exact) or "seam" (blended over `overlap` samples)
    int overlap = 0;
    int tileSize = 0;        // --tile-size (0: the document's size is the world's)
    int rangePassSize = 0;   // --range-pass-size
  };
  std::optional<Tile> tile;
};

struct ExportResult {
  std::filesystem::path sidecar;      // empty if none written
  std::vector<std::string> warnings;  // e.g. samples clipped by Normalisation::Range
};

// Writes `map` (heights normalised, 1.0 == map.extent().maxHeightMetres) to `path` in the format its
// extension names. `rows` (optional) parallelises the conversion.
Result<ExportResult> exportHeightmap(const Heightmap& map, const std::filesystem::path& path,
                                     const HeightExportOptions& options = {}, RowRunner* rows = nullptr);

enum class NormalConvention { OpenGl, DirectX };  // green = north (OpenGL, +Y up) or south (DirectX)

// 8-bit RGB PNG of world-space normals: R = east, G = north (OpenGL) or south (DirectX), B = up,
// each mapped from [-1, 1] to [0, 255].
Result<ExportResult> exportNormalMap(const Heightmap& map, const std::filesystem::path& path,
                                     NormalConvention convention = NormalConvention::OpenGl,
                                     RowRunner* rows = nullptr, bool sidecar = true);

// 8-bit RGB PNG with the renderer's palette (core/shading.hpp): unlit surface colour, or lit by the view's
// sun and ambient when `lit`. With `albedo` (the material layers' colours, core/materials layerAlbedo: 3
// floats per sample, row-major) the surface colour is the albedo instead of the palette (lit by
// shadeAlbedo); the sidecar's "shading" is then "materials".
Result<ExportResult> exportColourMap(const Heightmap& map, const std::filesystem::path& path,
                                     const ViewSettings& view, bool lit = false, RowRunner* rows = nullptr,
                                     bool sidecar = true, std::optional<double> seaLevelMetres = std::nullopt,
                                     std::span<const float> albedo = {});

// Writes an 8-bit RGB PNG atomically from RGBA pixels (row-major, top row first, alpha ignored): screenshots
// and renders. libpng, so writing a picture does not load OpenImageIO.
Status writeRgbaPng(const std::filesystem::path& path, int width, int height,
                    const std::vector<std::uint8_t>& rgba);

// The samples a raster export of `map` with `options` stores (heightmaps and masks; not meshes), encoded
// exactly as exportHeightmap() encodes them, in the file's row order: what the sidecar's samples hash covers
// and what `orogen verify` compares a file with.
Result<EncodedSamples> encodeHeightSamples(const Heightmap& map, ExportFormat format,
                                           const HeightExportOptions& options, RowRunner* rows = nullptr);

// Sidecars written before sample hashes have no "samples" (sidecar_version 1); this build writes 2.
inline constexpr int kSidecarVersion = 2;

// The hash of every export option that shapes a raster file's bytes in `format` (bits as written, scaling,
// row and byte order, PNG compression, mask and source, sea level, georeferencing, the tile's place and pass):
// sidecar "export"."options_key", which `generate --if-changed` compares with the options it was given.
std::uint64_t exportOptionsKey(ExportFormat format, const HeightExportOptions& options);

// The sidecar path for an export: "x.png" -> "x.png.json".
std::filesystem::path sidecarPath(const std::filesystem::path& path);

}  // namespace orogen::io
