// orogen analyze: measure a terrain as geomorphologists do (core/analysis/geomorphometry.hpp) and compare
// each figure with the published ranges for real landscapes.
//
//   orogen analyze [PROJECT.xml | HEIGHTMAP | --preset NAME] [--size N] [--seed N] [--set ...] [--threads N]
//                  [--json] [--size-metres M] [--max-height M] [--raw-size WxH] [--big-endian]
//
// A HEIGHTMAP (.png .tif .exr .asc .r16 .raw: anything io::importHeightmap reads) is imported. When the
// sidecar Orogen wrote beside it (FILE.json, docs/export.md) is there, its units are used: metres per pixel,
// and the heights its normalisation records (an integer sample's metres), flipped back if it was exported
// --flip-y, so the file measures as the terrain that was exported. Without one (or with --no-sidecar),
// integer formats carry no unit: --max-height (default 2000 m) says what their top value stands for, and
// --size-metres (default: the file's, else 10000 m) the X extent. Exit 0 ok, 1 runtime error (an unreadable
// file is named), 2 bad usage (a malformed sidecar is named with its line).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.hpp"
#include "app/export_sidecar.hpp"
#include "app/memory_check.hpp"
#include "app/document_args.hpp"
#include "core/analysis/geomorphometry.hpp"
#include "core/evaluator.hpp"
#include "core/parallel.hpp"
#include "io/export.hpp"
#include "io/image_import.hpp"
#include "tasks/analysis_json.hpp"

namespace orogen::app {
namespace fs = std::filesystem;
namespace {
// The published ranges, the real DEM's figures and the JSON report live in tasks/analysis_json.hpp (the
// Python module's orogen.analyze() gives the same report).
using tasks::kDepressions, tasks::kDrainage, tasks::kHack, tasks::kHypsometry, tasks::kRealDem, tasks::kSlope,
    tasks::kTheta, tasks::Range, tasks::ThetaSource, tasks::thetaSource;

struct AnalyzeArgs {
  DocumentArgs doc;
  bool json = false;
  double sizeMetres = 0.0;      // 0: the file's (or 10000)
  double maxHeight = 2000.0;    // integer heightmap files: metres of their top value
  std::string rawSize;          // WxH
  bool bigEndian = false;
  bool noSidecar = false;       // ignore FILE.json
  bool maxHeightGiven = false, sizeMetresGiven = false;
  std::string reference;        // --reference FILE|PROJECT.xml
  std::string referencePreset;  // --reference-preset NAME
  std::string referenceSeed;    // --reference-seed N (documents)
};

std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

const char* verdict(double v, const Range& r) {
  if (!std::isfinite(v)) return "  ";
  return v >= r.lo && v <= r.hi ? "ok" : (v < r.lo ? "lo" : "hi");
}

std::string bars(const analysis::Histogram& h) {
  static const char* kLevels[] = {" ", "▁", "▂", "▃", "▄", "▅", "▆", "▇", "█"};
  std::uint64_t mx = 1;
  for (auto c : h.counts) mx = std::max(mx, c);
  std::string s;
  for (auto c : h.counts) s += kLevels[c == 0 ? 0 : 1 + int(double(c) / double(mx) * 7.999)];
  return s;
}

// The units FILE's sidecar records, applied to `map` as imported from FILE: the spacing (metres_per_pixel),
// the heights in metres (integer samples: height_at_value_min_m + v * (max - min) with v = value / value_max,
// as the importer reads them; float and text samples are metres already), rows flipped back if the export
// was --flip-y. Returns false if there is no sidecar; usage errors for a malformed one (FILE.json:LINE).
Result<bool> applySidecar(const fs::path& file, Heightmap& map) {
  std::error_code ec;
  if (!fs::is_regular_file(io::sidecarPath(file), ec)) return false;
  auto sc = readSidecar(file);
  if (!sc) return std::move(sc).error();
  const Sidecar& s = *sc;
  auto generator = s.string("", "generator");
  if (!generator) return std::move(generator).error();
  if (*generator != "orogen") return s.malformed("generator is '" + *generator + "', not orogen", "generator");
  auto kind = s.string("", "kind");
  if (!kind) return std::move(kind).error();
  if (*kind != "heightmap")
    return Error::usage(file.string() + ": its sidecar says it is a " + *kind +
                        " export; analyze measures heightmaps (--no-sidecar to measure it anyway)");
  auto w = s.integer("", "width");
  if (!w) return std::move(w).error();
  auto h = s.integer("", "height");
  if (!h) return std::move(h).error();
  if (*w != map.width() || *h != map.height())
    return s.malformed("width/height " + std::to_string(*w) + "x" + std::to_string(*h) + " but the file is " +
                           std::to_string(map.width()) + "x" + std::to_string(map.height()),
                       "width");
  auto spacing = s.number("", "metres_per_pixel");
  if (!spacing) return std::move(spacing).error();
  if (!(*spacing > 0.0) || *spacing > 1e6) return s.malformed("'metres_per_pixel' must be above 0 and at most 1e6", "metres_per_pixel");
  auto type = s.string("", "sample_type");
  if (!type) return std::move(type).error();
  auto mode = s.string("normalisation", "mode");
  if (!mode) return std::move(mode).error();
  double lo = 0.0, hi = 1.0;  // metres at the importer's 0 and 1
  if (*type == "uint8" || *type == "uint16") {
    if (map.extent().maxHeightMetres != 0.0)
      return s.malformed("'sample_type' is " + *type + " but the file holds heights in metres", "sample_type");
    auto vlo = s.number("normalisation", "height_at_value_min_m");
    if (!vlo) return std::move(vlo).error();
    auto vhi = s.number("normalisation", "height_at_value_max_m");
    if (!vhi) return std::move(vhi).error();
    lo = *vlo;
    hi = *vhi;
  } else if (*type != "float32" && *type != "text") {
    return s.malformed("'sample_type' must be uint8, uint16, float32 or text", "sample_type");
  } else if (map.extent().maxHeightMetres != 1.0) {
    return s.malformed("'sample_type' is " + *type + " but the file holds integer samples", "sample_type");
  }
  bool flip = false;
  if (s.json.contains("export")) {
    auto f = s.boolean("export", "flip_y");
    if (!f) return std::move(f).error();
    flip = *f;
  }
  // Heights in metres, stored as a fraction of the largest |height| (the map's unit must be above 0).
  const std::size_t n = map.sampleCount();
  std::vector<double> metres(n);
  double top = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    metres[i] = lo + double(map.data()[i]) * (hi - lo);
    top = std::max(top, std::abs(metres[i]));
  }
  if (auto setting = s.json.find("max_height_setting_m");
      setting != s.json.end() && setting->is_number() && setting->get<double>() >= top)
    top = setting->get<double>();  // the document's unit, when it covers every height
  if (!(top > 0.0)) top = 1.0;
  Heightmap out(map.width(), map.height(), {*spacing * double(map.width() - 1), top});
  for (int y = 0; y < map.height(); ++y) {
    const int sy = flip ? map.height() - 1 - y : y;
    for (int x = 0; x < map.width(); ++x)
      out.at(x, y) = float(metres[std::size_t(sy) * std::size_t(map.width()) + std::size_t(x)] / top);
  }
  map = std::move(out);
  return true;
}

// The realism rows of the text report, each beside the real DEM's figure (kRealDem).
void printRealism(const analysis::RealismReport& q, const ThetaSource& t, double corr, const std::string& ref) {
  std::printf("\n  %-28s %-22s    %s\n", "realism", "value", kRealDem.name);
  const auto row = [](const char* name, const std::string& value, const std::string& real) {
    std::printf("  %-28s %-22s    %s\n", name, value.c_str(), real.c_str());
  };
  row("slope IQR (p25..p75)", fmt("%.1f deg", q.slope.iqr) + fmt(" (%.1f", q.slope.p25) + fmt("..%.1f)", q.slope.p75),
      fmt("%.1f deg", kRealDem.iqr));
  row("share within 2.5 deg of mode", fmt("%.1f %%", q.slope.modeShare * 100.0) + fmt(" (mode %.1f)", q.slope.mode),
      fmt("%.1f %%", kRealDem.modeShare * 100.0));
  row("flats (slope < 2 deg)", fmt("%.2f %%", q.slope.flatShare * 100.0), fmt("%.2f %%", kRealDem.flatShare * 100.0));
  row("walls (slope > 60 deg)", fmt("%.3f %%", q.slope.steepShare * 100.0), fmt("%.3f %%", kRealDem.steepShare * 100.0));
  row("hilltop curvature", fmt("%.2f /km", q.hilltopCurvaturePerKm) + fmt(" (R %.0f m)", q.hilltopRadiusMetres),
      fmt("%.2f /km", kRealDem.hilltop));
  std::string streams;
  for (std::size_t k = 0; k < q.streamsPerOrder.size(); ++k) streams += (k ? "," : "") + std::to_string(q.streamsPerOrder[k]);
  row("bifurcation ratio Rb", fmt("%.2f", q.bifurcationRatio) + " (N " + streams + ")", fmt("%.2f", kRealDem.rb));
  row("spectral slope beta", fmt("%.2f", q.spectrum.beta) + fmt(" (%.0f", q.spectrum.minWavelengthMetres) +
      fmt("..%.0f m)", q.spectrum.maxWavelengthMetres), fmt("%.2f", kRealDem.beta));
  row("grid-aligned channels", fmt("%.1f %%", q.alignment.share * 100.0) + fmt(" (reach %.0f m)", q.alignment.reachMetres),
      fmt("%.1f %% (uniform directions 11.1 %%)", kRealDem.alignment * 100.0));
  if (!ref.empty()) row("low-pass (2 km) correlation", fmt("%.3f", corr), "with " + ref);
  if (t.byParameter)
    std::printf("\n  theta %.3g = stream-power m/n (%s: m %.3g, n %.3g): set by a parameter, not evidence\n", t.m / t.n,
                t.node.c_str(), t.m, t.n);
}

// The analysed (or reference) terrain: a heightmap file with its units, or a document evaluated.
struct Loaded {
  Heightmap map;
  std::string source;
  std::string unitsFrom = "document";  // "document", "flags" or the sidecar's path
  int threads = 0;
  bool isFile = false;
  std::optional<Document> document;
};

Result<Loaded> loadTerrain(const AnalyzeArgs& a, const DocumentArgs& d, int rawW, int rawH) {
  Loaded l;
  l.isFile = !d.project.empty() && fs::path(d.project).extension() != ".xml";
  l.threads = d.threads;
  if (!l.isFile) {
    auto loaded = buildDocument(d);
    if (!loaded) return std::move(loaded).error();
    printWarnings(*loaded);
    EvalOptions eo;
    eo.threads = loaded->threads;
    // memory_check.hpp: the evaluation, then the analysis beside its result
    OROGEN_TRY(checkMemory(loaded->document, eo, analysis::kAnalysisBytesPerSample));
    auto result = evaluate(loaded->document, eo);
    if (!result) return std::move(result).error();
    l.map = *result->heightmap;
    l.map.setExtent(loaded->document.terrain.extent());
    l.source = loaded->source;
    l.threads = loaded->threads;
    l.document = std::move(loaded->document);
    return l;
  }
  if (!d.preset.empty()) return Error::usage("give either a heightmap file or --preset, not both");
  if (!d.size.empty() || !d.seed.empty() || !d.sets.empty() || !d.links.empty())
    return Error::usage(d.project + ": --size, --seed, --set and --link apply to projects and presets, not heightmap files");
  OROGEN_TRY(checkThreads(d.threads));
  ImageLoadRequest req;
  req.path = d.project;
  req.rawWidth = rawW;
  req.rawHeight = rawH;
  req.rawBigEndian = a.bigEndian;
  auto img = io::importHeightmap(req);
  if (!img) {
    Error e = std::move(img).error();
    return e.inFile(d.project);
  }
  l.map = std::move(*img);
  l.unitsFrom.clear();
  if (!a.noSidecar) {
    auto used = applySidecar(d.project, l.map);
    if (!used) return std::move(used).error();
    if (*used && (a.maxHeightGiven || a.sizeMetresGiven))
      return Error::usage(d.project + ": its sidecar " + io::sidecarPath(d.project).filename().string() +
                          " gives its units; --max-height and --size-metres need --no-sidecar");
    l.unitsFrom = *used ? io::sidecarPath(d.project).string() : std::string();
  }
  WorldExtent ext = l.map.extent();
  if (l.unitsFrom.empty()) {
    if (ext.maxHeightMetres == 0.0) ext.maxHeightMetres = a.maxHeight;  // integer formats: 0..1 of the top
    if (a.sizeMetres > 0.0) ext.sizeMetres = a.sizeMetres;
    l.map.setExtent(ext);
    l.unitsFrom = "flags";
  }
  l.source = d.project;
  return l;
}

int run(const AnalyzeArgs& a) {
  const DocumentArgs& d = a.doc;
  const auto number = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  if (!(a.maxHeight > 0.0) || a.maxHeight > 1e5)
    return reportError(Error::usage("--max-height " + number(a.maxHeight) + ": must be above 0 and at most 100000 (metres)"));
  if (!(a.sizeMetres >= 0.0) || a.sizeMetres > 1e7)
    return reportError(Error::usage("--size-metres " + number(a.sizeMetres) + ": must be above 0 and at most 1e7 (0: the file's)"));
  if (!a.reference.empty() && !a.referencePreset.empty())
    return reportError(Error::usage("give either --reference or --reference-preset, not both"));
  if (!a.referenceSeed.empty() && a.reference.empty() == a.referencePreset.empty())
    return reportError(Error::usage("--reference-seed needs --reference PROJECT.xml or --reference-preset"));
  int rawW = 0, rawH = 0;
  if (!a.rawSize.empty()) {
    char tail = 0;
    if (std::sscanf(a.rawSize.c_str(), "%dx%d%c", &rawW, &rawH, &tail) != 2 || rawW < 2 || rawH < 2)
      return reportError(Error::usage("--raw-size " + a.rawSize + ": expected WxH, e.g. 1025x1025"));
  }
  auto loaded = loadTerrain(a, d, rawW, rawH);
  if (!loaded) return reportError(loaded.error());
  const Heightmap& map = loaded->map;
  const std::string& source = loaded->source;
  const std::string& unitsFrom = loaded->unitsFrom;
  const bool isFile = loaded->isFile;
  const int threads = loaded->threads;
  const ThetaSource theta = thetaSource(loaded->document);

  RowRunner rows(threads);
  auto rep = analysis::analyzeTerrain(map, rows);
  if (!rep) return reportError(rep.error().inFile(isFile ? source : std::string()));
  const analysis::TerrainReport& r = *rep;
  double corr = std::numeric_limits<double>::quiet_NaN();
  std::string referenceSource;
  if (!a.reference.empty() || !a.referencePreset.empty()) {
    DocumentArgs rd;
    rd.project = a.reference;
    rd.preset = a.referencePreset;
    rd.threads = threads;
    rd.seed = a.referenceSeed;
    if (rd.project.empty() || fs::path(rd.project).extension() == ".xml")  // evaluated on this map's grid
      rd.size = std::to_string(map.width()) + "x" + std::to_string(map.height());
    AnalyzeArgs ra;  // a reference file: its sidecar's units, else the defaults
    auto ref = loadTerrain(ra, rd, 0, 0);
    if (!ref) {
      if (a.referencePreset.empty()) return reportError(ref.error());
      return reportError(Error::usage("--reference-preset: " + ref.error().message()));
    }
    referenceSource = ref->source;
    auto c = analysis::lowpassCorrelation(map, ref->map, rows);
    if (!c) return reportError(c.error());
    corr = *c;
  }

  if (a.json) {
    const nlohmann::ordered_json j =
        tasks::analysisJson(r, map, theta, corr, {source, unitsFrom, referenceSource});
    std::cout << j.dump(2) << std::endl;
    return 0;
  }

  std::printf("Terrain analysis of %s: %d x %d samples, %.4g m spacing, %.6g m wide, 1.0 = %.6g m\n", source.c_str(),
              r.width, r.height, r.spacingMetres, map.extent().sizeMetres, r.maxHeightMetres);
  if (isFile)
    std::printf("  units from %s\n", unitsFrom == "flags" ? "--max-height / --size-metres (no sidecar read)" : unitsFrom.c_str());
  std::printf("\n");
  std::printf("  %-28s %-22s    %s\n", "measure", "value", "real landscapes (ok / lo / hi: inside, below, above)");
  const auto row = [](const char* name, const std::string& value, const char* v, const char* range) {
    std::printf("  %-28s %-22s %s %s\n", name, value.c_str(), v, range);
  };
  row("height min / mean / max", fmt("%.0f", r.minMetres) + " / " + fmt("%.0f", r.meanMetres) + " / " + fmt("%.0f m", r.maxMetres), "  ", "");
  row("hypsometric integral", fmt("%.3f", r.hypsometricIntegral), verdict(r.hypsometricIntegral, kHypsometry), kHypsometry.text);
  row("mean slope", fmt("%.1f deg", r.meanSlopeDegrees), verdict(r.meanSlopeDegrees, kSlope), kSlope.text);
  row("depressions (area)", fmt("%.3f %%", r.depressionAreaFraction * 100.0) + " (" + std::to_string(r.depressions) + ")",
      verdict(r.depressionAreaFraction, kDepressions), kDepressions.text);
  row("drainage density", fmt("%.2f km/km^2", r.drainageDensityPerKm), verdict(r.drainageDensityPerKm, kDrainage), kDrainage.text);
  row("concavity theta (chi)", fmt("%.3f", r.concavity.theta) + fmt(" (R^2 %.2f)", r.concavity.r2), verdict(r.concavity.theta, kTheta), kTheta.text);
  row("concavity theta (S-A)", fmt("%.3f", r.slopeArea.exponent) + fmt(" (R^2 %.2f)", r.slopeArea.r2), verdict(r.slopeArea.exponent, kTheta),
      fmt("slope over %.0f m downstream", r.slopeReachMetres).c_str());
  row("Hack exponent h", fmt("%.3f", r.hack.exponent) + fmt(" (R^2 %.2f)", r.hack.r2), verdict(r.hack.exponent, kHack), kHack.text);
  std::printf("\n  channels: drainage area >= %.3g km^2 (%llu cells), routed over the filled surface (%d flat cells);"
              " depressions: the deepest %.3g m\n",
              r.channelThresholdM2 * 1e-6, (unsigned long long)r.channelCells, r.flatsResolved, r.deepestDepressionMetres);
  std::printf("  heights %s  %.0f..%.0f m\n", bars(r.heightHistogram).c_str(), r.heightHistogram.min, r.heightHistogram.max);
  std::printf("  slopes  %s  0..90 deg (5 deg bins)\n", bars(r.slopeHistogram).c_str());
  printRealism(r.realism, theta, corr, referenceSource);
  return 0;
}

}  // namespace

Subcommand addAnalyzeCommand(CLI::App& root) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* cmd = root.add_subcommand(
      "analyze", "Measure a terrain (hypsometry, slopes, depressions, drainage density, Flint's and Hack's laws)");
  addDocumentOptions(*cmd, args->doc);
  cmd->get_option("project")->description("Project file (.xml) or heightmap (.png .tif .exr .asc .r16 .raw)");
  cmd->add_flag("--json", args->json, "Print the measures as JSON on stdout");
  CLI::Option* sizeOpt = cmd->add_option("--size-metres", args->sizeMetres,
                                         "Heightmap files without a sidecar: X extent in metres (default: the file's, else 10000)");
  CLI::Option* maxOpt = cmd->add_option("--max-height", args->maxHeight,
                                        "Integer heightmap files without a sidecar: metres of the top value (default 2000)");
  cmd->add_flag("--no-sidecar", args->noSidecar, "Heightmap files: ignore FILE.json (the units Orogen recorded)");
  cmd->add_option("--raw-size", args->rawSize, "RAW/R16 files: WxH (default: a square grid)");
  cmd->add_flag("--big-endian", args->bigEndian, "RAW/R16 files: big-endian bytes");
  cmd->add_option("--reference", args->reference,
                  "A second terrain (heightmap file or project .xml) for the low-pass (2 km) correlation: evaluated at "
                  "this map's size, or resampled onto its grid");
  cmd->add_option("--reference-preset", args->referencePreset, "The reference as a built-in preset (as --reference)");
  cmd->add_option("--reference-seed", args->referenceSeed, "The reference document's seed (default: its own)");
  return {cmd, [args, sizeOpt, maxOpt]() -> int {
            args->sizeMetresGiven = sizeOpt->count() > 0;
            args->maxHeightGiven = maxOpt->count() > 0;
            return run(*args);
          }};
}

}  // namespace orogen::app
