// orogen generate: evaluate a terrain and export heightmaps, normal/colour maps and meshes. A run is four
// steps (generate_steps.hpp): validate the flags into a plan, evaluate it, write the outputs
// (generate_outputs.cpp), and commit them all at once (io::WriteBatch).
#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.hpp"
#include "app/generate_steps.hpp"
#include "app/memory_check.hpp"
#include "app/progress_line.hpp"
#include "app/tile_resume.hpp"
#include "app/version.hpp"
#include "core/materials/materials.hpp"
#include "core/parallel.hpp"
#include "core/terrain_size.hpp"
#include "io/atomic_file.hpp"
#include "io/project.hpp"
#include "io/result_cache.hpp"
#include "io/splat_export.hpp"
#include "tasks/export_options.hpp"

namespace orogen::app {
namespace fs = std::filesystem;
namespace {

Result<PortExport> parseExport(const Document& doc, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    return Error::usage("--export " + text + ": expected NODE[:PORT]=FILE or outputs.NAME=FILE");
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

// Anything to evaluate and write, beyond --save-project.
bool writesOutputs(const GenerateArgs& a, const GeneratePlan& plan) {
  return plan.overlapPass() || !a.output.empty() || !a.normalMap.empty() || !a.colourMap.empty() ||
         !a.exports.empty() || !a.exportPaths.empty() || !a.splatMaps.empty();
}

// --tiles: the job, and the flags a tile cannot take.
Status prepareTile(const GenerateArgs& a, GeneratePlan& plan) {
  if (!tilesRequested(a.tiles)) return {};
  // Planned from every output the run writes (the --export ports and the material masks), not only the terrain.
  std::vector<PortRef> outputs;
  for (const PortExport& e : plan.portExports) outputs.push_back(e.ref);
  auto t = prepareTileJob(a.tiles, plan.document(), outputs);
  if (!t) return std::move(t).error();
  plan.tile = std::move(*t);
  const TilePass pass = plan.tile->pass;
  for (const auto& [flag, value] : {std::pair{"--normal-map", a.normalMap}, std::pair{"--color-map", a.colourMap},
                                    std::pair{"--export-paths", a.exportPaths}, std::pair{"--cache", a.cacheDir}})
    if (!value.empty()) return Error::usage(std::string(flag) + " is not available with --tiles");
  if (pass != TilePass::Single && !a.splatMaps.empty())
    return Error::usage("--splat-maps is not available with --pass (the seam pass blends heights only)");
  if (pass == TilePass::Seam && !a.exports.empty())
    return Error::usage("--export is not available with --pass seam (the seam pass blends heights only)");
  if (pass == TilePass::Overlap && (!a.output.empty() || !a.exports.empty()))
    return Error::usage("--pass overlap writes the tile's overlap to --overlap-dir only: give -o to --pass seam");
  return {};
}

// -o's export options (the sidecar's document and tile, --tile-naming's engine settings, --normalise); may
// rename -o (--tile-naming names the file).
Status resolveExportOptions(GenerateArgs& a, GeneratePlan& plan) {
  const auto& tile = plan.tile;
  io::HeightExportOptions& opt = plan.options;
  opt.bits = a.bits;
  opt.bigEndian = a.bigEndian;
  opt.flipY = a.flipY;
  opt.meshResolution = a.meshResolution;
  opt.meshErrorMetres = a.meshError;
  opt.pngCompression = a.pngCompression;
  const Document& doc = plan.document();
  {  // the sea level and the sidecar's record of the document (shared with the Python module's export)
    const io::HeightExportOptions d =
        tasks::documentExportOptions(doc, plan.loaded.view ? &*plan.loaded.view : nullptr, kVersion, !a.noSidecar);
    opt.seaLevelMetres = d.seaLevelMetres;
    opt.sidecar = d.sidecar;
    opt.document = d.document;
  }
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
    return Error::usage("--normalise minmax would scale every tile by its own range: tiles use range");
  // --tile-naming: the engine names the file and sets its encoding; its pack sidecar goes next to it.
  if (tile && tile->engine != io::TileEngine::None) {
    if (a.bits != 0 || a.flipY || a.bigEndian || !a.normalise.empty())
      return Error::usage("--tile-naming " + a.tiles.tileNaming +
                          " sets the format, bits, byte order and row order: leave out --bits, --flip-y, "
                          "--big-endian and --normalise");
    if (a.output.empty()) return Error::usage("--tile-naming needs -o DIR/NAME (the pack's folder and name)");
    auto out = engineOutput(*tile, a.output, opt);
    if (!out) return std::move(out).error();
    plan.packName = fs::path(a.output).filename().string();
    a.output = out->file.string();
    opt = out->options;
  }
  auto mode = tasks::parseNormalisation(normalise);
  if (!mode) return std::move(mode).error();
  opt.normalisation = *mode;
  return {};
}

// -o: its format takes the bits and byte order asked for, and its folder is writable.
Status checkOutputFile(const GenerateArgs& a) {
  if (a.output.empty()) return {};
  auto format = io::exportFormatFor(a.output);
  if (!format) return Error::usage("-o " + format.error().message());
  OROGEN_TRY(tasks::checkExportFormatOptions(*format, a.bits, a.bigEndian, a.meshError));
  return checkWritable("-o", a.output);
}

// The flags that need no document: ranges and choices.
Status checkFlagValues(const GenerateArgs& a) {
  if (a.normalConvention != "opengl" && a.normalConvention != "directx")
    return Error::usage("--normal-convention " + a.normalConvention + ": must be opengl or directx");
  if (a.cacheMaxMb < 1 || a.cacheMaxMb > (1 << 20))
    return Error::usage("--cache-max-mb " + std::to_string(a.cacheMaxMb) + ": must be between 1 and " +
                        std::to_string(1 << 20));
  if (!a.cacheDir.empty()) {
    std::error_code ec;
    if (fs::exists(a.cacheDir, ec) && !fs::is_directory(a.cacheDir, ec))
      return Error::usage("--cache " + a.cacheDir + ": is not a folder");
  }
  return tasks::checkExportValues(a.pngCompression, a.meshError, a.meshResolution);
}

// The other files: normal and colour maps, paths, the saved project, splat maps, --export.
Status checkOtherOutputs(const GenerateArgs& a, GeneratePlan& plan) {
  for (const auto& [flag, file] : {std::pair{std::string("--normal-map"), a.normalMap},
                                   std::pair{std::string("--color-map"), a.colourMap}}) {
    if (file.empty()) continue;
    auto format = io::exportFormatFor(file);
    if (!format || *format != io::ExportFormat::Png) return Error::usage(flag + " " + file + ": must be a .png file");
    OROGEN_TRY(checkWritable(flag, file));
  }
  if (!a.exportPaths.empty()) {
    auto f = io::pathExportFormatFor(a.exportPaths);
    if (!f) return Error::usage("--export-paths " + f.error().message());
    plan.pathFormat = *f;
    OROGEN_TRY(checkWritable("--export-paths", a.exportPaths));
  }
  if (!a.saveProject.empty()) OROGEN_TRY(checkWritable("--save-project", a.saveProject));
  if (!a.splatMaps.empty()) OROGEN_TRY(io::checkSplatExport(plan.document().materials, a.splatMaps));
  for (const PortExport& e : plan.portExports) OROGEN_TRY(checkWritable("--export", e.file));
  return {};
}

// Step 1: every flag checked against the document before any time is spent on evaluation.
Result<GeneratePlan> validate(GenerateArgs& a) {
  auto loaded = buildDocument(a.doc);
  if (!loaded) return std::move(loaded).error();
  GeneratePlan plan;
  plan.loaded = std::move(*loaded);
  // The --export outputs first: a tile job is planned from them too.
  for (const std::string& text : a.exports) {
    auto e = parseExport(plan.document(), text);
    if (!e) return std::move(e).error();
    plan.portExports.push_back(std::move(e).value());
  }
  OROGEN_TRY(prepareTile(a, plan));
  if (!writesOutputs(a, plan) && a.saveProject.empty())
    return Error::usage("nothing to write: give -o OUT.{png,tif,exr,r16,raw,asc,obj,glb}");
  OROGEN_TRY(resolveExportOptions(a, plan));
  OROGEN_TRY(checkFlagValues(a));
  OROGEN_TRY(checkOutputFile(a));
  auto geo = resolveGeoArgs(a.geo, a.output);
  if (!geo) return std::move(geo).error();
  plan.options.geo = std::move(*geo);
  OROGEN_TRY(checkOtherOutputs(a, plan));
  if (a.ifChanged && a.output.empty()) return Error::usage("--if-changed: give -o OUT (the file it checks)");
  if (a.meshError > 0.0 && a.meshResolution == 0) {
    // The error-bounded mesh needs a square grid of 2^n + 1 samples: say so before evaluating.
    const TerrainSettings& t = plan.tile ? plan.tile->world.terrain : plan.document().terrain;
    const int w = plan.tile ? plan.tile->rect.width : t.width, h = plan.tile ? plan.tile->rect.height : t.height;
    if (w != h || w < 3 || ((w - 1) & (w - 2)) != 0)
      return Error::usage("--mesh-error needs a square grid of 2^n + 1 samples (65, 129, ..., 4097), not " +
                          std::to_string(w) + "x" + std::to_string(h) + ": give --size or --mesh-resolution");
  }
  if (a.doc.size.empty() && !a.output.empty() && !plan.tile) {
    // Sizes an engine would reject matter for the engine formats even when they come from the project.
    const auto f = io::exportFormatFor(a.output);
    const Document& doc = plan.document();
    if (f && (*f == io::ExportFormat::Png || *f == io::ExportFormat::Raw))
      if (std::string w = engineSizeWarning({doc.terrain.width, doc.terrain.height}); !w.empty())
        plan.loaded.warnings.push_back(w);
  }
  return plan;
}

// Step 2: what the evaluation must hand back besides the terrain.
void planOutputs(const GenerateArgs& a, GeneratePlan& plan) {
  const Document& doc = plan.document();
  EvalOptions& eo = plan.eval;
  eo.threads = plan.loaded.threads;
  for (const PortExport& e : plan.portExports) eo.outputs.push_back(e.ref);
  if (plan.pathFormat) {
    for (const Node& n : doc.nodes) {
      if (!n.enabled || n.typeName() != "path") continue;
      const PortRef in = n.link(kInputKey);
      const int output = in.empty() ? -1 : int(eo.outputs.size());
      if (!in.empty()) eo.outputs.push_back(in);
      plan.pathInputs.push_back({&n, in, output});
    }
  }
  // The material layers' masks, for the splat maps and the colour map (after the outputs above).
  plan.wantLayers = !doc.materials.empty() && (!a.splatMaps.empty() || !a.colourMap.empty());
  plan.firstMask = eo.outputs.size();
  if (plan.wantLayers)
    for (PortRef& m : materialMaskOutputs(doc)) eo.outputs.push_back(std::move(m));
}

// --if-changed: the run is skipped when every file it would write is current (tile_resume.hpp). Only -o and
// --export heightmaps carry what that takes (a samples hash and the keys); with any other output the run
// goes ahead. Says on stderr why the first stale file is stale, or on stdout "up to date: OUT".
Result<bool> upToDate(const GenerateArgs& a, const GeneratePlan& plan) {
  if (!a.ifChanged) return false;
  if (!a.normalMap.empty() || !a.colourMap.empty() || !a.exportPaths.empty() || !a.splatMaps.empty()) {
    std::cerr << "--if-changed: not checked (it checks heightmaps only: -o, --export); writing everything again\n";
    return false;
  }
  OutputKeys keys;
  if (plan.tile) {
    keys.contentKey = plan.tile->contentKey;
  } else {
    auto key = contentKey(plan.document());
    if (!key) return std::move(key).error();
    keys.contentKey = *key;
  }
  keys.inputs = plan.options.document ? plan.options.document->inputs : io::exportInputs(plan.document());
  std::vector<std::pair<std::string, io::HeightExportOptions>> files{{a.output, plan.options}};
  for (const PortExport& e : plan.portExports) files.emplace_back(e.file, plan.exportOptions(e));
  for (const auto& [file, options] : files) {
    auto format = io::exportFormatFor(file);
    if (!format) return std::move(format).error();
    keys.optionsKey = io::exportOptionsKey(*format, options);
    auto why = whyNotCurrent(file, keys);
    if (!why) return std::move(why).error();
    if (!why->empty()) {
      std::cerr << "--if-changed: " << file << " is out of date (" << *why << "); writing it again\n";
      return false;
    }
  }
  std::cout << "up to date: " << a.output << std::endl;
  return true;
}

// Refuses what this machine cannot hold before any work: the memory the evaluation and the files need.
Status checkRunMemory(const GenerateArgs& a, const GeneratePlan& plan) {
  double perSample = 0.0;
  for (const std::string* f : {&a.output, &a.normalMap, &a.colourMap})
    if (!f->empty()) perSample += exportBytesPerSample(*f);
  for (const PortExport& e : plan.portExports) perSample += exportBytesPerSample(e.file);
  if (plan.wantLayers) perSample += 4.0 * double(plan.document().materials.size()) + 8.0;  // weights + splat images
  if (plan.tile) {
    EvalOptions window = plan.eval;
    window.window = plan.tile->window;
    return checkMemory(plan.tile->world, window, perSample);
  }
  return checkMemory(plan.document(), plan.eval, perSample);
}

// Step 3: the heights, from --cache, a tile job or the document. --cache DIR keeps the final heights by
// content key (io/result_cache.hpp); only a run that needs nothing but them uses it (node ports, path beds
// and layer masks are not part of the key): "bypass".
Result<Evaluated> evaluateTerrain(const GenerateArgs& a, const GeneratePlan& plan, EvalOptions eo) {
  const auto t0 = Clock::now();
  Evaluated ev;
  std::optional<std::uint64_t> cacheKey;
  if (!a.cacheDir.empty()) {
    ev.cacheState = eo.outputs.empty() ? "miss" : "bypass";
    if (auto key = io::resultCacheKey(plan.document()); key && eo.outputs.empty()) cacheKey = *key;
  }
  if (cacheKey) {
    auto hit = io::readCachedResult(a.cacheDir, *cacheKey);
    if (!hit) {
      std::cerr << "warning: --cache: " << hit.error().describe() << "; evaluating again\n";
    } else if (*hit) {
      ev.result.stats = (*hit)->stats;
      ev.result.heightmap = std::make_shared<const Heightmap>(std::move((*hit)->heightmap));
      ev.cacheState = "hit";
      ev.evaluateMs = msSince(t0);
      return ev;
    }
  }
  if (plan.tile) {
    auto run = runTileJob(*plan.tile, eo);
    if (!run) return std::move(run).error();
    ev.result = std::move(run->result);
    ev.window = std::move(run->window);
    ev.windowOutputs = std::move(run->windowOutputs);
    if (plan.tile->pass == TilePass::Single && plan.tile->plan.needsSeamPass)
      std::cerr << "warning: node '" << plan.tile->plan.globalNodes.front()
                << "' reaches the whole world: neighbouring tiles join exactly only through the seam pass "
                   "(--pass overlap for every tile, then --pass seam; orogen plan writes both)\n";
  } else {
    auto r = evaluate(plan.document(), eo);
    if (!r) return std::move(r).error();
    ev.result = std::move(*r);
  }
  ev.evaluateMs = msSince(t0);
  if (cacheKey) {
    if (auto st = io::writeCachedResult(a.cacheDir, *cacheKey, *ev.result.heightmap, ev.result.stats); !st)
      std::cerr << "warning: --cache: " << st.error().describe() << "\n";
    else
      (void)io::trimResultCache(a.cacheDir, std::uint64_t(a.cacheMaxMb) << 20, *cacheKey);
  }
  return ev;
}

void printStats(const GeneratePlan& plan, const Evaluated& ev, double exportMs) {
  const Heightmap& map = *ev.result.heightmap;
  nlohmann::ordered_json j;
  j["width"] = map.width();
  j["height"] = map.height();
  j["threads"] = RowRunner(plan.loaded.threads).threads();
  j["evaluate_ms"] = std::round(ev.evaluateMs * 1000.0) / 1000.0;
  if (plan.overlapPass()) {
    j["overlap_file"] = overlapFile(plan.tile->overlapDir, plan.tile->i, plan.tile->j).string();
  } else {
    const double mh = plan.document().terrain.maxHeightMetres;
    j["export_ms"] = std::round(exportMs * 1000.0) / 1000.0;
    if (ev.cacheState) j["cache"] = ev.cacheState;
    j["min"] = double(ev.result.stats.min) * mh;
    j["max"] = double(ev.result.stats.max) * mh;
    j["mean"] = ev.result.stats.mean * mh;
  }
  std::cout << j.dump() << std::endl;
}

int run(GenerateArgs a) {  // a copy: --tile-naming names the output
  // Every file of the run lands at the end, together, or none does: a failure anywhere (a full disk on the
  // last export) leaves every earlier file as it was.
  io::WriteBatch batch;
  auto validated = validate(a);
  if (!validated) return reportError(validated.error());
  GeneratePlan& plan = *validated;
  planOutputs(a, plan);
  printWarnings(plan.loaded);
  if (!a.saveProject.empty())
    if (auto st = io::saveProject(a.saveProject, plan.document(), plan.loaded.view ? &*plan.loaded.view : nullptr); !st)
      return reportError(st.error());
  if (writesOutputs(a, plan)) {
    auto current = upToDate(a, plan);
    if (!current) return reportError(current.error());
    if (*current) return 0;
    if (auto st = checkRunMemory(a, plan); !st) return reportError(st.error());

    ProgressLine progress("generating");
    EvalOptions eo = plan.eval;
    eo.progress = [&progress](float f) { progress.update(f); };
    eo.nodeStarted = [&progress](const Node& n) { progress.setNode(n.id); };
    auto ev = evaluateTerrain(a, plan, std::move(eo));
    if (!ev) {
      progress.clear();
      Error err = std::move(ev).error();
      const std::string& source = plan.loaded.source;
      if (err.context().file.empty() && !source.empty() && !source.starts_with("preset ")) err.inFile(source);
      return reportError(err);
    }
    double exportMs = 0.0;
    std::vector<std::string> warnings;
    if (!plan.overlapPass()) {
      progress.setPhase("exporting");
      plan.options.progress = [&progress](float f) { progress.update(f); };  // meshes report it
      const auto t1 = Clock::now();
      if (auto st = writeOutputs(a, plan, *ev, warnings); !st) {
        progress.clear();
        return reportError(st.error());
      }
      exportMs = msSince(t1);
    }
    progress.clear();
    if (auto st = batch.commit(); !st) return reportError(st.error());
    for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
    if (a.stats) printStats(plan, *ev, exportMs);
    return 0;
  }
  if (auto st = batch.commit(); !st) return reportError(st.error());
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
  cmd->add_option("--mesh-error", args->meshError,
                  "OBJ/GLB: METRES: an error-bounded RTIN mesh within METRES of every sample (a square grid "
                  "of 2^n+1 samples; default 0: every sample)");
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
                  "stream-power:flow, a 0..1 mask) in any heightmap format, with its sidecar (repeatable); "
                  "outputs.NAME=FILE: the project's named output NAME");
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
