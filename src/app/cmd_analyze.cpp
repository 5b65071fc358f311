// orogen analyze: measure a terrain as geomorphologists do (core/analysis/geomorphometry.hpp) and compare
// each figure with the published ranges for real landscapes.
//
//   orogen analyze [PROJECT.xml | HEIGHTMAP | --preset NAME] [--size N] [--seed N] [--set ...] [--threads N]
//                  [--json] [--size-metres M] [--max-height M] [--raw-size WxH] [--big-endian]
//
// A HEIGHTMAP (.png .tif .exr .asc .r16 .raw: anything io::importHeightmap reads) is imported; integer
// formats carry no unit, so --max-height (default 2000 m) says what their top value stands for, and
// --size-metres (default: the file's, else 10000 m) the X extent. Exit 0 ok, 1 runtime error (an unreadable
// file is named), 2 bad usage.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.hpp"
#include "app/memory_check.hpp"
#include "app/document_args.hpp"
#include "core/analysis/geomorphometry.hpp"
#include "core/evaluator.hpp"
#include "core/parallel.hpp"
#include "io/image_import.hpp"

namespace orogen::app {
namespace fs = std::filesystem;
namespace {

struct AnalyzeArgs {
  DocumentArgs doc;
  bool json = false;
  double sizeMetres = 0.0;      // 0: the file's (or 10000)
  double maxHeight = 2000.0;    // integer heightmap files: metres of their top value
  std::string rawSize;          // WxH
  bool bigEndian = false;
};

// Published ranges (low, high) and where they come from.
struct Range {
  double lo, hi;
  const char* text;
};
constexpr Range kHypsometry{0.35, 0.6, "0.35-0.6 mature relief; >0.6 young, <0.35 old (Strahler 1952)"};
constexpr Range kSlope{5.0, 30.0, "5-30 deg: hills ~5-15, mountain ranges ~20-30 (Montgomery & Brandon 2002)"};
constexpr Range kPits{0.0, 0.001, "~0: natural surfaces drain; pits are DEM artefacts, karst or glacial"};
constexpr Range kDrainage{2.0, 30.0, "~2-30 km/km^2 for this threshold; up to 100s in badlands"};
constexpr Range kTheta{0.4, 0.6, "0.4-0.6 (Flint 1974; Whipple 2004)"};
constexpr Range kHack{0.5, 0.6, "0.5-0.6 (Hack 1957: 0.6; Rigon et al. 1996: 0.57)"};

nlohmann::ordered_json num(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); }

nlohmann::ordered_json histogram(const analysis::Histogram& h) {
  nlohmann::ordered_json j;
  j["min"] = h.min;
  j["max"] = h.max;
  j["counts"] = h.counts;
  return j;
}

nlohmann::ordered_json fit(const analysis::LogFit& f, const char* key, const Range& r) {
  nlohmann::ordered_json j;
  j[key] = num(f.exponent);
  j["r2"] = num(f.r2);
  j["bins"] = f.bins;
  j["cells"] = f.cells;
  j["published"] = {r.lo, r.hi};
  return j;
}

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
  int rawW = 0, rawH = 0;
  if (!a.rawSize.empty()) {
    char tail = 0;
    if (std::sscanf(a.rawSize.c_str(), "%dx%d%c", &rawW, &rawH, &tail) != 2 || rawW < 2 || rawH < 2)
      return reportError(Error::usage("--raw-size " + a.rawSize + ": expected WxH, e.g. 1025x1025"));
  }
  const bool isFile = !d.project.empty() && fs::path(d.project).extension() != ".xml";
  Heightmap map;
  std::string source;
  int threads = d.threads;
  if (isFile) {
    if (!d.preset.empty()) return reportError(Error::usage("give either a heightmap file or --preset, not both"));
    if (!d.size.empty() || !d.seed.empty() || !d.sets.empty())
      return reportError(Error::usage(d.project + ": --size, --seed and --set apply to projects and presets, not heightmap files"));
    if (auto st = checkThreads(d.threads); !st) return reportError(st.error());
    ImageLoadRequest req;
    req.path = d.project;
    req.rawWidth = rawW;
    req.rawHeight = rawH;
    req.rawBigEndian = a.bigEndian;
    auto img = io::importHeightmap(req);
    if (!img) {
      Error e = std::move(img).error();
      return reportError(e.inFile(d.project));
    }
    map = std::move(*img);
    WorldExtent ext = map.extent();
    if (ext.maxHeightMetres == 0.0) ext.maxHeightMetres = a.maxHeight;  // integer formats: 0..1 of the top
    if (a.sizeMetres > 0.0) ext.sizeMetres = a.sizeMetres;
    map.setExtent(ext);
    source = d.project;
  } else {
    auto loaded = buildDocument(d);
    if (!loaded) return reportError(loaded.error());
    printWarnings(*loaded);
    EvalOptions eo;
    eo.threads = loaded->threads;
    if (auto st = checkMemory(loaded->document, eo, 0); !st) return reportError(st.error());  // memory_check.hpp
    auto result = evaluate(loaded->document, eo);
    if (!result) return reportError(result.error());
    map = *result->heightmap;
    map.setExtent(loaded->document.terrain.extent());
    source = loaded->source;
    threads = loaded->threads;
  }

  RowRunner rows(threads);
  auto rep = analysis::analyzeTerrain(map, rows);
  if (!rep) return reportError(rep.error().inFile(isFile ? source : std::string()));
  const analysis::TerrainReport& r = *rep;

  if (a.json) {
    nlohmann::ordered_json j;
    j["source"] = source;
    j["width"] = r.width;
    j["height"] = r.height;
    j["spacing_m"] = r.spacingMetres;
    j["size_m"] = map.extent().sizeMetres;
    j["max_height_m"] = r.maxHeightMetres;
    j["height_m"] = {{"min", r.minMetres}, {"mean", r.meanMetres}, {"max", r.maxMetres},
                     {"histogram", histogram(r.heightHistogram)}};
    j["slope_deg"] = {{"mean", r.meanSlopeDegrees}, {"histogram", histogram(r.slopeHistogram)},
                      {"published", {kSlope.lo, kSlope.hi}}};
    j["hypsometric_integral"] = {{"value", r.hypsometricIntegral}, {"published", {kHypsometry.lo, kHypsometry.hi}}};
    j["pits"] = {{"count", r.pits}, {"fraction", r.pitFraction}, {"published", {kPits.lo, kPits.hi}}};
    j["channels"] = {{"threshold_m2", r.channelThresholdM2}, {"cells", r.channelCells}};
    j["drainage_density_km_per_km2"] = {{"value", r.drainageDensityPerKm}, {"published", {kDrainage.lo, kDrainage.hi}}};
    j["concavity"] = fit(r.concavity, "theta", kTheta);
    j["hack"] = fit(r.hack, "exponent", kHack);
    j["depressions_resolved"] = r.depressionsResolved;
    std::cout << j.dump(2) << std::endl;
    return 0;
  }

  std::printf("Terrain analysis of %s: %d x %d samples, %.4g m spacing, %.6g m wide, 1.0 = %.6g m\n\n", source.c_str(),
              r.width, r.height, r.spacingMetres, map.extent().sizeMetres, r.maxHeightMetres);
  std::printf("  %-28s %-22s    %s\n", "measure", "value", "real landscapes (ok / lo / hi: inside, below, above)");
  const auto row = [](const char* name, const std::string& value, const char* v, const char* range) {
    std::printf("  %-28s %-22s %s %s\n", name, value.c_str(), v, range);
  };
  row("height min / mean / max", fmt("%.0f", r.minMetres) + " / " + fmt("%.0f", r.meanMetres) + " / " + fmt("%.0f m", r.maxMetres), "  ", "");
  row("hypsometric integral", fmt("%.3f", r.hypsometricIntegral), verdict(r.hypsometricIntegral, kHypsometry), kHypsometry.text);
  row("mean slope", fmt("%.1f deg", r.meanSlopeDegrees), verdict(r.meanSlopeDegrees, kSlope), kSlope.text);
  row("closed pits", fmt("%.4f %%", r.pitFraction * 100.0) + " (" + std::to_string(r.pits) + ")", verdict(r.pitFraction, kPits), kPits.text);
  row("drainage density", fmt("%.2f km/km^2", r.drainageDensityPerKm), verdict(r.drainageDensityPerKm, kDrainage), kDrainage.text);
  row("concavity theta (Flint)", fmt("%.3f", r.concavity.exponent) + fmt(" (R^2 %.2f)", r.concavity.r2), verdict(r.concavity.exponent, kTheta), kTheta.text);
  row("Hack exponent h", fmt("%.3f", r.hack.exponent) + fmt(" (R^2 %.2f)", r.hack.r2), verdict(r.hack.exponent, kHack), kHack.text);
  std::printf("\n  channels: drainage area >= %.3g km^2 (%llu cells); %d pits/flats routed through their passes\n",
              r.channelThresholdM2 * 1e-6, (unsigned long long)r.channelCells, r.depressionsResolved);
  std::printf("  heights %s  %.0f..%.0f m\n", bars(r.heightHistogram).c_str(), r.heightHistogram.min, r.heightHistogram.max);
  std::printf("  slopes  %s  0..90 deg (5 deg bins)\n", bars(r.slopeHistogram).c_str());
  return 0;
}

}  // namespace

Subcommand addAnalyzeCommand(CLI::App& root) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* cmd = root.add_subcommand(
      "analyze", "Measure a terrain (hypsometry, slopes, pits, drainage density, Flint's and Hack's laws)");
  addDocumentOptions(*cmd, args->doc);
  cmd->get_option("project")->description("Project file (.xml) or heightmap (.png .tif .exr .asc .r16 .raw)");
  cmd->add_flag("--json", args->json, "Print the measures as JSON on stdout");
  cmd->add_option("--size-metres", args->sizeMetres, "Heightmap files: X extent in metres (default: the file's, else 10000)");
  cmd->add_option("--max-height", args->maxHeight, "Integer heightmap files: metres of the top value (default 2000)");
  cmd->add_option("--raw-size", args->rawSize, "RAW/R16 files: WxH (default: a square grid)");
  cmd->add_flag("--big-endian", args->bigEndian, "RAW/R16 files: big-endian bytes");
  return {cmd, [args]() -> int { return run(*args); }};
}

}  // namespace orogen::app
