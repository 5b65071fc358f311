// orogen generate's steps (cmd_generate.cpp): validate the flags into a GeneratePlan, evaluate it, write every
// output (generate_outputs.cpp), then commit them together (io::WriteBatch: a run that fails anywhere leaves
// every earlier file as it was).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/document_args.hpp"
#include "app/geo_args.hpp"
#include "app/tile_jobs.hpp"
#include "core/evaluator.hpp"
#include "core/port_ref.hpp"
#include "io/export.hpp"
#include "io/path_export.hpp"

namespace orogen::app {

struct GenerateArgs {
  DocumentArgs doc;
  std::string output;
  std::string normalMap;
  std::string normalConvention = "opengl";
  std::string colourMap;
  bool colourMapLit = false;
  int bits = 0;
  std::string normalise;  // minmax, or range; default: minmax, range for tiles
  TileArgs tiles;
  bool bigEndian = false;
  bool flipY = false;
  int meshResolution = 0;
  double meshError = 0.0;            // --mesh-error METRES (0: the full grid)
  int pngCompression = 1;
  bool noSidecar = false;
  bool stats = false;
  std::string saveProject;
  std::vector<std::string> exports;  // --export NODE[:PORT]=FILE
  std::string exportPaths;           // --export-paths FILE.{geojson,csv}
  std::string splatMaps;             // --splat-maps PREFIX
  std::string cacheDir;              // --cache DIR (io/result_cache.hpp)
  int cacheMaxMb = 1024;             // --cache-max-mb N
  GeoArgs geo;                       // --crs, --origin, --nodata, --cog, --geotiff (geo_args.hpp)
  bool ifChanged = false;            // --if-changed (app/tile_resume.hpp)
};

// One --export: a node's output (resolved to its id) and the file it goes to.
struct PortExport {
  PortRef ref;
  std::string file;
  bool mask = false;  // not the height port
};

// An enabled path node of --export-paths: its bed is computed against its own input, requested from the
// evaluation after the --export outputs (its input link, else a flat map).
struct PathInput {
  const Node* node;
  PortRef input;  // empty: no input (a flat zero map)
  int output;     // index into EvalResult::outputs; -1 for a flat input
};

// The validated run: what is evaluated and what is written where.
struct GeneratePlan {
  LoadedDocument loaded;
  std::optional<TileJob> tile;
  io::HeightExportOptions options;  // -o's (the --export outputs start from it)
  std::string packName;             // --tile-naming: the pack's name
  std::vector<PortExport> portExports;
  std::optional<io::PathExportFormat> pathFormat;
  std::vector<PathInput> pathInputs;
  EvalOptions eval;                 // its outputs: portExports, then path inputs, then layer masks
  bool wantLayers = false;          // the material layers' weights are needed (splat or colour maps)
  std::size_t firstMask = 0;        // where the layer masks start in eval.outputs

  const Document& document() const { return loaded.document; }
  // The options an --export file is written with: -o's, for its source and as a mask when it is a port.
  io::HeightExportOptions exportOptions(const PortExport& e) const {
    io::HeightExportOptions o = options;
    o.source = e.ref.text();
    o.mask = e.mask;
    return o;
  }
  bool overlapPass() const { return tile && tile->pass == TilePass::Overlap; }
};

// The heights of the run, evaluated (or from --cache).
struct Evaluated {
  EvalResult result;
  std::shared_ptr<const Heightmap> window;  // a tile's evaluated window, before cropping
  std::vector<std::shared_ptr<const Heightmap>> windowOutputs;
  const char* cacheState = nullptr;  // --cache: "hit", "miss" or "bypass"
  double evaluateMs = 0.0;
};

// Writes every output of the plan (the encoders at once, their outcomes in a fixed order), appending the
// encoders' warnings. The files land in the open io::WriteBatch.
Status writeOutputs(const GenerateArgs& args, const GeneratePlan& plan, const Evaluated& evaluated,
                    std::vector<std::string>& warnings);

}  // namespace orogen::app
