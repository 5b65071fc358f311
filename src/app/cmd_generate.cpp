// orogen generate: evaluate a terrain and export heightmaps, normal/colour maps and meshes.
#include <CLI/CLI.hpp>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.hpp"
#include "app/document_args.hpp"
#include "app/geo_args.hpp"
#include "app/memory_check.hpp"
#include "app/progress_line.hpp"
#include "app/tile_resume.hpp"
#include "app/tile_jobs.hpp"
#include "app/version.hpp"
#include "core/evaluator.hpp"
#include "core/materials/materials.hpp"
#include "core/parallel.hpp"
#include "core/paths/path.hpp"
#include "core/terrain_size.hpp"
#include "io/export.hpp"
#include "io/path_export.hpp"
#include "io/project.hpp"
#include "io/result_cache.hpp"
#include "io/splat_export.hpp"

namespace orogen::app {
namespace fs = std::filesystem;
namespace {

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

Result<PortExport> parseExport(const Document& doc, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    return Error::usage("--export " + text + ": expected NODE[:PORT]=FILE");
  auto ref = doc.findOutput(std::string_view(text).substr(0, eq));
  if (!ref) return Error::usage("--export " + text + ": " + ref.error().message());
  if (!doc.findNode(ref->node)->enabled) return Error::usage("--export " + text + ": node '" + ref->node + "' is disabled");
  PortExport e{*ref, text.substr(eq + 1), !ref->port.empty()};
  auto format = io::exportFormatFor(e.file);
  if (!format) return Error::usage("--export " + format.error().message());
  if (e.mask && io::isMeshFormat(*format))
    return Error::usage("--export " + text + ": " + ref->text() + " is a 0..1 mask, not heights: use an image format");
  return e;
}

Status checkWritable(const std::string& flag, const std::string& file) {
  const fs::path p(file);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return Error(flag + " " + file + ": folder " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0) return Error(flag + " " + file + ": folder " + dir.string() + " is not writable");
  if (fs::is_directory(p, ec)) return Error(flag + " " + file + ": is a folder");
  return {};
}

int run(GenerateArgs a) {  // a copy: --tile-naming names the output
  // Check everything that can be checked before spending time on evaluation.
  auto loaded = buildDocument(a.doc);
  if (!loaded) return reportError(loaded.error());
  // --tiles N,M --tile I,J: one tile of a tiled world (app/tile_jobs.hpp).
  std::optional<TileJob> tile;
  if (tilesRequested(a.tiles)) {
    auto t = prepareTileJob(a.tiles, loaded->document, exportOutputs(loaded->document, a.exports));
    if (!t) return reportError(t.error());
    tile = std::move(*t);
    for (const auto& [flag, value] : {std::pair{"--normal-map", a.normalMap}, std::pair{"--color-map", a.colourMap},
                                      std::pair{"--export-paths", a.exportPaths}, std::pair{"--cache", a.cacheDir}})
      if (!value.empty()) return reportError(Error::usage(std::string(flag) + " is not available with --tiles"));
    if (tile->pass != TilePass::Single && !a.splatMaps.empty())
      return reportError(Error::usage("--splat-maps is not available with --pass (the seam pass blends heights only)"));
    if (tile->pass == TilePass::Seam && !a.exports.empty())
      return reportError(Error::usage("--export is not available with --pass seam (the seam pass blends heights only)"));
    if (tile->pass == TilePass::Overlap && (!a.output.empty() || !a.exports.empty()))
      return reportError(Error::usage("--pass overlap writes the tile's overlap to --overlap-dir only: give -o to --pass seam"));
  }
  const bool overlapPass = tile && tile->pass == TilePass::Overlap;
  if (!overlapPass && a.output.empty() && a.normalMap.empty() && a.colourMap.empty() && a.saveProject.empty() &&
      a.exports.empty() && a.exportPaths.empty() && a.splatMaps.empty())
    return reportError(Error::usage("nothing to write: give -o OUT.{png,tif,exr,r16,raw,asc,obj,glb}"));
  io::HeightExportOptions opt;
  opt.bits = a.bits;
  opt.bigEndian = a.bigEndian;
  opt.flipY = a.flipY;
  opt.meshResolution = a.meshResolution;
  opt.pngCompression = a.pngCompression;
  if (loaded->document.terrain.hasSea) opt.seaLevelMetres = loaded->document.terrain.seaLevelMetres;
  opt.sidecar = !a.noSidecar;
  // The sidecars record the document as evaluated, for `orogen verify` (cmd_verify.cpp).
  if (opt.sidecar) opt.document = io::makeExportDocument(loaded->document, loaded->view ? &*loaded->view : nullptr, kVersion);
  if (opt.sidecar && tile) {
    // The sidecar's key is the tile's (a plan's resume compares it), its "tile" where it sits.
    auto d = std::make_shared<io::ExportDocument>(*opt.document);
    d->contentKey = tile->contentKey;
    opt.document = d;
    opt.tile = io::HeightExportOptions::Tile{tile->grid.tilesX, tile->grid.tilesY, tile->i, tile->j,
                                             tile->pass == TilePass::Seam ? "seam" : "single", tile->plan.overlapSamples,
                                             a.tiles.tileSize, tile->rangePassSize};
  }
  // Tiles share one height scale (0..max height), so 16-bit tiles line up; minmax would scale each tile alone.
  const std::string normalise = !a.normalise.empty() ? a.normalise : (tile ? "range" : "minmax");
  if (tile && normalise == "minmax")
    return reportError(Error::usage("--normalise minmax would scale every tile by its own range: tiles use range"));
  // --tile-naming: the engine names the file and sets its encoding; its pack sidecar goes next to it.
  std::string packName;
  if (tile && tile->engine != io::TileEngine::None) {
    if (a.bits != 0 || a.flipY || a.bigEndian || !a.normalise.empty())
      return reportError(Error::usage("--tile-naming " + a.tiles.tileNaming +
                                      " sets the format, bits, byte order and row order: leave out --bits, --flip-y, "
                                      "--big-endian and --normalise"));
    if (a.output.empty()) return reportError(Error::usage("--tile-naming needs -o DIR/NAME (the pack's folder and name)"));
    auto out = engineOutput(*tile, a.output, opt);
    if (!out) return reportError(out.error());
    packName = fs::path(a.output).filename().string();
    a.output = out->file.string();
    opt = out->options;
  }
  if (normalise == "minmax") {
    opt.normalisation = io::Normalisation::MinMax;
  } else if (normalise == "range") {
    opt.normalisation = io::Normalisation::Range;
  } else {
    return reportError(Error::usage("--normalise " + normalise + ": must be minmax or range"));
  }
  if (a.normalConvention != "opengl" && a.normalConvention != "directx")
    return reportError(Error::usage("--normal-convention " + a.normalConvention + ": must be opengl or directx"));
  if (a.pngCompression < 0 || a.pngCompression > 9)
    return reportError(Error::usage("--png-compression " + std::to_string(a.pngCompression) + ": must be between 0 and 9"));
  if (a.cacheMaxMb < 1 || a.cacheMaxMb > (1 << 20))
    return reportError(Error::usage("--cache-max-mb " + std::to_string(a.cacheMaxMb) + ": must be between 1 and " +
                                    std::to_string(1 << 20)));
  if (!a.cacheDir.empty()) {
    std::error_code ec;
    if (fs::exists(a.cacheDir, ec) && !fs::is_directory(a.cacheDir, ec))
      return reportError(Error::usage("--cache " + a.cacheDir + ": is not a folder"));
  }
  if (a.meshResolution < 0 || a.meshResolution == 1 || a.meshResolution > kMaxSize)
    return reportError(Error::usage("--mesh-resolution " + std::to_string(a.meshResolution) +
                                    ": must be 0 (full) or between 2 and " + std::to_string(kMaxSize)));
  if (!a.output.empty()) {
    auto format = io::exportFormatFor(a.output);
    if (!format) return reportError(Error::usage("-o " + format.error().message()));
    const int b = a.bits;
    const auto f = *format;
    const bool bitsOk = b == 0 || io::isMeshFormat(f) ||
                        (f == io::ExportFormat::Png && (b == 8 || b == 16)) ||
                        (f == io::ExportFormat::Tiff && (b == 16 || b == 32)) ||
                        (f == io::ExportFormat::Exr && b == 32) || (f == io::ExportFormat::Raw && b == 16) ||
                        (f == io::ExportFormat::Asc && b == 32);
    if (!bitsOk)
      return reportError(Error::usage("--bits " + std::to_string(b) + ": " + std::string(io::exportFormatName(f)) +
                                      " takes " +
                                      (f == io::ExportFormat::Png    ? "8 or 16"
                                       : f == io::ExportFormat::Tiff ? "16 or 32"
                                       : f == io::ExportFormat::Raw  ? "16"
                                                                     : "32")));
    if (a.bigEndian && f != io::ExportFormat::Raw)
      return reportError(Error::usage("--big-endian applies to .r16/.raw output only"));
    if (auto st = checkWritable("-o", a.output); !st) return reportError(st.error());
  }
  if (auto geo = resolveGeoArgs(a.geo, a.output); !geo) return reportError(geo.error());
  else opt.geo = std::move(*geo);
  for (const auto& [flag, file] : {std::pair{std::string("--normal-map"), a.normalMap},
                                   std::pair{std::string("--color-map"), a.colourMap}}) {
    if (file.empty()) continue;
    if (io::exportFormatFor(file).ok() && *io::exportFormatFor(file) != io::ExportFormat::Png)
      return reportError(Error::usage(flag + " " + file + ": must be a .png file"));
    if (!io::exportFormatFor(file).ok()) return reportError(Error::usage(flag + " " + file + ": must be a .png file"));
    if (auto st = checkWritable(flag, file); !st) return reportError(st.error());
  }
  std::optional<io::PathExportFormat> pathFormat;
  if (!a.exportPaths.empty()) {
    auto f = io::pathExportFormatFor(a.exportPaths);
    if (!f) return reportError(Error::usage("--export-paths " + f.error().message()));
    pathFormat = *f;
    if (auto st = checkWritable("--export-paths", a.exportPaths); !st) return reportError(st.error());
  }
  if (!a.saveProject.empty()) {
    if (auto st = checkWritable("--save-project", a.saveProject); !st) return reportError(st.error());
  }
  if (!a.splatMaps.empty())
    if (auto st = io::checkSplatExport(loaded->document.materials, a.splatMaps); !st) return reportError(st.error());

  const Document& doc = loaded->document;
  std::vector<PortExport> portExports;
  for (const std::string& text : a.exports) {
    auto e = parseExport(doc, text);
    if (!e) return reportError(e.error());
    if (auto st = checkWritable("--export", e->file); !st) return reportError(st.error());
    portExports.push_back(std::move(e).value());
  }
  if (a.doc.size.empty() && !a.output.empty() && !tile) {
    // Sizes an engine would reject matter for the engine formats even when they come from the project.
    const auto f = io::exportFormatFor(a.output);
    if (f && (*f == io::ExportFormat::Png || *f == io::ExportFormat::Raw))
      if (std::string w = engineSizeWarning({doc.terrain.width, doc.terrain.height}); !w.empty())
        loaded->warnings.push_back(w);
  }
  printWarnings(*loaded);

  if (!a.saveProject.empty()) {
    const ViewSettings* view = loaded->view ? &*loaded->view : nullptr;
    if (auto st = io::saveProject(a.saveProject, doc, view); !st) return reportError(st.error());
  }
  if (!overlapPass && a.output.empty() && a.normalMap.empty() && a.colourMap.empty() && portExports.empty() &&
      !pathFormat && a.splatMaps.empty())
    return 0;
  // --export-paths: each enabled path node's bed is computed against that node's own input, requested from the
  // evaluation after the --export outputs (its input link, else a flat map).
  struct PathInput {
    const Node* node;
    PortRef input;  // empty: no input (a flat zero map)
    int output;     // index into result->outputs; -1 for a flat input
  };
  std::vector<PathInput> pathInputs;
  if (pathFormat) {
    int requested = 0;
    for (const Node& n : doc.nodes) {
      if (!n.enabled || n.typeName() != "path") continue;
      const PortRef in = n.link(Slot::Input);
      const int output = in.empty() ? -1 : int(portExports.size()) + requested++;
      pathInputs.push_back({&n, in, output});
    }
  }

  ProgressLine progress("generating");
  EvalOptions eo;
  eo.threads = loaded->threads;
  eo.progress = [&progress](float f) { progress.update(f); };
  eo.nodeStarted = [&progress](const Node& n) { progress.setNode(n.id); };
  for (const PortExport& e : portExports) eo.outputs.push_back(e.ref);
  for (const PathInput& p : pathInputs)
    if (p.output >= 0) eo.outputs.push_back(p.input);
  // The material layers' masks, for the splat maps and the colour map (after the outputs above).
  const bool wantLayers = !doc.materials.empty() && (!a.splatMaps.empty() || !a.colourMap.empty());
  const std::size_t firstMask = eo.outputs.size();
  if (wantLayers)
    for (PortRef& m : materialMaskOutputs(doc)) eo.outputs.push_back(std::move(m));
  // --if-changed: an -o OUT that is current (its sidecar's content key and samples hash) is not evaluated again.
  if (a.ifChanged) {
    if (a.output.empty()) return reportError(Error::usage("--if-changed: give -o OUT (the file it checks)"));
    auto key = tile ? Result<std::uint64_t>(tile->contentKey) : contentKey(doc);
    if (!key) return reportError(key.error());
    auto current = outputIsCurrent(a.output, *key);
    if (!current) return reportError(current.error());
    if (*current) {
      std::cout << "up to date: " << a.output << std::endl;
      return 0;
    }
  }
  // Refuse what this machine cannot hold before any work (the memory the evaluation and the files need).
  {
    double perSample = 0.0;
    for (const std::string* f : {&a.output, &a.normalMap, &a.colourMap})
      if (!f->empty()) perSample += exportBytesPerSample(*f);
    for (const PortExport& e : portExports) perSample += exportBytesPerSample(e.file);
    if (wantLayers) perSample += 4.0 * double(doc.materials.size()) + 8.0;  // layer weights + splat images
    if (tile) {
      EvalOptions window = eo;
      window.window = tile->window;
      if (auto st = checkMemory(tile->world, window, perSample); !st) return reportError(st.error());
    } else if (auto st = checkMemory(doc, eo, perSample); !st) {
      return reportError(st.error());
    }
  }
  const auto t0 = Clock::now();
  // --cache DIR: the final heights by content key (io/result_cache.hpp). Only a run that needs nothing but the
  // final heights uses it (node ports, path beds and layer masks are not part of the key): "bypass".
  const char* cacheState = nullptr;
  std::optional<std::uint64_t> cacheKey;
  Result<EvalResult> result{Error("not evaluated")};
  bool cached = false;
  if (!a.cacheDir.empty()) {
    cacheState = eo.outputs.empty() ? "miss" : "bypass";
    if (auto key = io::resultCacheKey(doc); key && eo.outputs.empty()) cacheKey = *key;
  }
  if (cacheKey) {
    auto hit = io::readCachedResult(a.cacheDir, *cacheKey);
    if (!hit) {
      std::cerr << "warning: --cache: " << hit.error().describe() << "; evaluating again\n";
    } else if (*hit) {
      EvalResult r;
      r.stats = (*hit)->stats;
      r.heightmap = std::make_shared<const Heightmap>(std::move((*hit)->heightmap));
      result = std::move(r);
      cached = true;
      cacheState = "hit";
    }
  }
  std::shared_ptr<const Heightmap> windowMap;  // a tile's evaluated window, before cropping
  std::vector<std::shared_ptr<const Heightmap>> windowOutputs;
  if (tile) {
    auto run = runTileJob(*tile, eo);
    if (run) {
      result = std::move(run->result);
      windowMap = std::move(run->window);
      windowOutputs = std::move(run->windowOutputs);
      if (tile->pass == TilePass::Single && tile->plan.needsSeamPass)
        std::cerr << "warning: node '" << tile->plan.globalNodes.front()
                  << "' reaches the whole world: neighbouring tiles join exactly only through the seam pass "
                     "(--pass overlap for every tile, then --pass seam; orogen plan writes both)\n";
    } else {
      result = std::move(run).error();
    }
  } else if (!cached) {
    result = evaluate(doc, eo);
  }
  const double evaluateMs = msSince(t0);
  if (cacheKey && !cached && result) {
    if (auto st = io::writeCachedResult(a.cacheDir, *cacheKey, *result->heightmap, result->stats); !st)
      std::cerr << "warning: --cache: " << st.error().describe() << "\n";
    else
      (void)io::trimResultCache(a.cacheDir, std::uint64_t(a.cacheMaxMb) << 20, *cacheKey);
  }
  if (!result) {
    progress.clear();
    Error err = std::move(result).error();
    if (err.context().file.empty() && !loaded->source.empty() && !loaded->source.starts_with("preset "))
      err.inFile(loaded->source);
    return reportError(err);
  }
  const Heightmap& map = *result->heightmap;
  if (overlapPass) {
    if (a.stats) {
      nlohmann::ordered_json j;
      j["width"] = map.width();
      j["height"] = map.height();
      j["threads"] = RowRunner(loaded->threads).threads();
      j["evaluate_ms"] = std::round(evaluateMs * 1000.0) / 1000.0;
      j["overlap_file"] = overlapFile(tile->overlapDir, tile->i, tile->j).string();
      std::cout << j.dump() << std::endl;
    }
    return 0;
  }

  progress.setPhase("exporting");
  const auto t1 = Clock::now();
  RowRunner rows(loaded->threads);
  std::vector<std::string> warnings;
  std::vector<fs::path> written;
  const auto fail = [&](const Error& e) {
    progress.clear();
    // An export that fails part-way leaves no file of this run behind (each file is already atomic).
    std::error_code ec;
    for (const fs::path& p : written) fs::remove(p, ec);
    return reportError(e);
  };
  // The encoders run at once (each file is written atomically on its own); their outcomes are then taken in
  // the order a serial run had, so the first failure reported and the warnings' order stay the same. Beyond
  // 8193^2 samples they run one after another, so big worlds need no more memory than before.
  struct Outcome {
    std::optional<Error> error;
    std::vector<fs::path> files;
    std::vector<std::string> warnings;
  };
  std::vector<std::function<Outcome()>> jobs;
  const auto exported = [](const fs::path& file, Result<io::ExportResult> r) {
    Outcome o;
    if (!r) {
      o.error = r.error();
      return o;
    }
    o.files.push_back(file);
    if (!r->sidecar.empty()) o.files.push_back(r->sidecar);
    o.warnings = std::move(r->warnings);
    return o;
  };
  if (!a.output.empty()) jobs.push_back([&] { return exported(a.output, io::exportHeightmap(map, a.output, opt, &rows)); });
  if (!a.normalMap.empty())
    jobs.push_back([&] {
      return exported(a.normalMap, io::exportNormalMap(map, a.normalMap,
                                                       a.normalConvention == "directx" ? io::NormalConvention::DirectX
                                                                                       : io::NormalConvention::OpenGl,
                                                       &rows, opt.sidecar));
    });
  LayerWeights layerWeights;
  if (wantLayers && windowMap) {
    // A tile: the weights over its window (slopes and noise as the whole world has them), cut to the tile.
    const std::vector<const Heightmap*> masks = layerMasks(doc, windowOutputs, firstMask);
    layerWeights = cropWeights(computeLayerWeights(doc.materials, doc.terrain, *windowMap, masks, loaded->threads),
                               tile->rect.x0 - windowMap->originX(), tile->rect.y0 - windowMap->originY(),
                               map.width(), map.height());
  } else if (wantLayers) {
    const std::vector<const Heightmap*> masks = layerMasks(doc, result->outputs, firstMask);
    layerWeights = computeLayerWeights(doc.materials, doc.terrain, map, masks, loaded->threads);
  }
  if (!a.colourMap.empty())
    jobs.push_back([&] {
      const ViewSettings view = loaded->view ? *loaded->view : ViewSettings{};
      std::vector<float> albedo;
      if (wantLayers) albedo = layerAlbedo(doc.materials, layerWeights, doc.terrain.seed, map.spacingMetres(), loaded->threads);
      return exported(a.colourMap,
                      io::exportColourMap(map, a.colourMap, view, a.colourMapLit, &rows, opt.sidecar, opt.seaLevelMetres, albedo));
    });
  if (!a.splatMaps.empty())
    jobs.push_back([&] {
      io::SplatExportOptions so;
      so.flipY = a.flipY;
      auto r = io::exportSplatMaps(doc.materials, layerWeights, map, a.splatMaps, so, &rows);
      Outcome o;
      if (!r) o.error = r.error();
      else o.files = r->files;
      return o;
    });
  for (std::size_t i = 0; i < portExports.size(); ++i)
    jobs.push_back([&, i] {
      const PortExport& e = portExports[i];
      io::HeightExportOptions po = opt;
      po.source = e.ref.text();
      po.mask = e.mask;
      return exported(e.file, io::exportHeightmap(*result->outputs[i], e.file, po, &rows));
    });
  if (pathFormat)
    jobs.push_back([&] {
      Outcome o;
      std::vector<io::PathExport> beds;
      std::optional<Heightmap> flat;  // the input of a path node without one
      for (const PathInput& p : pathInputs) {
        auto bp = paths::pathBedParamsFrom(p.node->params);
        if (!bp) {
          o.error = bp.error().inNode(p.node->id);  // the evaluation has already reported it
          return o;
        }
        io::PathExport e;
        e.node = p.node->id;
        e.widthMetres = p.node->params.get("width");
        e.maxGradePercent = bp->maxGradePercent;
        e.descendOnly = bp->descendOnly;
        if (p.output < 0 && !flat) flat.emplace(map.width(), map.height(), map.extent());
        e.bed = paths::computePathBed(*bp, p.output >= 0 ? *result->outputs[std::size_t(p.output)] : *flat);
        beds.push_back(std::move(e));
      }
      if (auto st = io::writePathExport(a.exportPaths, *pathFormat, beds); !st) o.error = st.error();
      else o.files.push_back(a.exportPaths);
      return o;
    });
  std::vector<Outcome> outcomes(jobs.size());
  if (jobs.size() > 1 && map.sampleCount() <= std::size_t(8193) * 8193) {
    tbb::task_arena arena(rows.threads());
    arena.execute([&] {
      tbb::task_group group;
      for (std::size_t i = 0; i < jobs.size(); ++i) group.run([&, i] { outcomes[i] = jobs[i](); });
      group.wait();
    });
  } else {
    for (std::size_t i = 0; i < jobs.size(); ++i) outcomes[i] = jobs[i]();
  }
  for (Outcome& o : outcomes) {
    written.insert(written.end(), o.files.begin(), o.files.end());
    warnings.insert(warnings.end(), o.warnings.begin(), o.warnings.end());
  }
  for (const Outcome& o : outcomes)
    if (o.error) return fail(*o.error);
  if (!packName.empty()) {
    const fs::path dir = fs::path(a.output).parent_path();
    if (auto st = io::writeTilePackSidecar(dir.empty() ? fs::path(".") : dir, tile->engine, packName, tile->grid,
                                           tile->world.terrain);
        !st)
      return fail(st.error());
  }
  const double exportMs = msSince(t1);
  progress.clear();
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";

  if (a.stats) {
    const double mh = doc.terrain.maxHeightMetres;
    nlohmann::ordered_json j;
    j["width"] = map.width();
    j["height"] = map.height();
    j["threads"] = rows.threads();
    j["evaluate_ms"] = std::round(evaluateMs * 1000.0) / 1000.0;
    j["export_ms"] = std::round(exportMs * 1000.0) / 1000.0;
    if (cacheState) j["cache"] = cacheState;
    j["min"] = double(result->stats.min) * mh;
    j["max"] = double(result->stats.max) * mh;
    j["mean"] = result->stats.mean * mh;
    std::cout << j.dump() << std::endl;
  }
  return 0;
}

}  // namespace

Subcommand addGenerateCommand(CLI::App& root) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* cmd = root.add_subcommand(
      "generate", "Evaluate a terrain and export heightmaps, normal/colour maps and meshes (see docs/export.md)");
  addDocumentOptions(*cmd, args->doc);
  cmd->add_option("-o,--output", args->output, "Output: .png .tif .exr .r16 .raw .asc .obj .glb");
  cmd->add_option("--bits", args->bits, "Sample depth: PNG 16 (or 8), TIFF 16 or 32 (float metres)");
  cmd->add_option("--normalise", args->normalise,
                  "Integer formats: minmax (lowest..highest point, default) or range (0..max height; tiles always)");
  cmd->add_flag("--big-endian", args->bigEndian, "RAW/R16: big-endian bytes (Unity 'Mac')");
  cmd->add_flag("--flip-y", args->flipY, "Write row 0 = south instead of north");
  cmd->add_option("--mesh-resolution", args->meshResolution, "OBJ/GLB: vertices along X (default: full)");
  cmd->add_option("--png-compression", args->pngCompression, "PNG zlib level 0-9 (default 1)");
  cmd->add_option("--normal-map", args->normalMap, "Also write a normal map (.png)");
  cmd->add_option("--normal-convention", args->normalConvention, "opengl (default) or directx");
  cmd->add_option("--color-map,--colour-map", args->colourMap, "Also write a colour map (.png) in the renderer's palette");
  cmd->add_flag("--color-map-lit", args->colourMapLit, "Light the colour map with the view's sun");
  cmd->add_flag("--no-sidecar", args->noSidecar, "Do not write the NAME.json sidecars");
  cmd->add_flag("--stats", args->stats, "Print one JSON line of statistics on stdout");
  cmd->add_option("--save-project", args->saveProject, "Also save the resulting document as a project file");
  cmd->add_option("--export", args->exports,
                  "NODE[:PORT]=FILE: also write a node's output (its height, or a port such as "
                  "stream-power:flow, a 0..1 mask) in any heightmap format, with its sidecar (repeatable)");
  cmd->add_option("--splat-maps", args->splatMaps,
                  "PREFIX: also write the material layers' weights: PREFIX_splat0.png... (RGBA, four layers "
                  "each, Unity), PREFIX_LAYER.png (grayscale, Unreal) and PREFIX.json (see docs/materials.md)");
  cmd->add_option("--export-paths", args->exportPaths,
                  "FILE.geojson or FILE.csv: also write every enabled path node's bed as a polyline in metres "
                  "(x, y, z; see docs/paths.md)");
  cmd->add_option("--cache", args->cacheDir,
                  "DIR: reuse the final heights of an unchanged document from DIR (keyed by its content hash), "
                  "else evaluate and store them there (see docs/export.md)");
  cmd->add_option("--cache-max-mb", args->cacheMaxMb,
                  "Most MiB --cache DIR may hold; the least recently used results go first (default 1024)");
  addGeoArgs(cmd, &args->geo);
  cmd->add_flag("--if-changed", args->ifChanged,
                "Skip the work when -o OUT is current: its sidecar records this document's content key and "
                "the file's samples still match its hash (prints 'up to date: OUT'; see docs/tiles.md)");
  addTileOptions(*cmd, args->tiles);
  return {cmd, [args]() -> int { return run(*args); }};
}

}  // namespace orogen::app
