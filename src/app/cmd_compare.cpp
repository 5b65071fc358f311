// orogen compare: the signed height difference B - A of two terrains, headless (docs/compare.md).
//
//   orogen compare A B [-o DIFF.png] [--stats] [--range M] [--size N] [--seed N] [--set NODE.KEY=VALUE]...
//                  [--set-a NODE.KEY=VALUE]... [--set-b NODE.KEY=VALUE]... [--threads N]
//
// A and B are project files (.xml, or any path with a '/') or built-in preset names. --size and --seed apply to
// both, --set to both, --set-a / --set-b to one. Both are evaluated; when their resolutions differ B is
// resampled bilinearly onto A's grid (said on stderr and as "b_resampled" in --stats). Terrains of different
// sizes in metres or maximum heights are refused (exit 2). -o writes the difference coloured blue (below)
// - white (0) - red (above) with a legend in metres (core/compare/diff_image.hpp); --stats prints one JSON
// line on stdout. Exit 0 ok, 1 runtime error, 2 bad usage.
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
#include "core/compare/compare.hpp"
#include "core/compare/diff_image.hpp"
#include "core/evaluator.hpp"
#include "io/export.hpp"
#include "tasks/compare_json.hpp"

namespace orogen::app {
namespace fs = std::filesystem;
namespace {

struct CompareArgs {
  std::string a, b;
  std::string output;
  bool stats = false;
  double range = 0.0;  // 0: max |d| rounded up to a nice number
  std::string size, seed;
  std::vector<std::string> sets, setsA, setsB;
  int threads = 0;
};

// "A"/"B" as a project file or a preset name, with the shared flags.
DocumentArgs documentArgs(const CompareArgs& c, const std::string& which, const std::vector<std::string>& own) {
  DocumentArgs d;
  const std::string& src = which == "A" ? c.a : c.b;
  if (fs::path(src).extension() == ".xml" || src.find('/') != std::string::npos)
    d.project = src;
  else
    d.preset = src;
  d.size = c.size;
  d.seed = c.seed;
  d.sets = c.sets;
  d.sets.insert(d.sets.end(), own.begin(), own.end());
  d.threads = c.threads;
  return d;
}

Error named(const std::string& which, const Error& e) { return Error(which + ": " + e.describe(), e.kind()); }

struct Side {
  LoadedDocument doc;
  std::shared_ptr<const Heightmap> map;
};

Result<Side> load(const CompareArgs& c, const std::string& which, const std::vector<std::string>& own) {
  DocumentArgs d = documentArgs(c, which, own);
  auto loaded = buildDocument(d);
  if (!loaded) {
    Error e = std::move(loaded).error();
    // buildDocument words a bad preset as the --preset flag's; here it is the positional argument.
    const std::string prefix = "--preset ";
    if (!d.preset.empty() && e.message().rfind(prefix, 0) == 0)
      return Error::usage(which + ": " + d.preset + ": " + e.message().substr(prefix.size()));
    return named(which, e);
  }
  printWarnings(*loaded);
  Side s;
  s.doc = std::move(*loaded);
  return s;
}

Status evaluateSide(Side& s, const std::string& which) {
  EvalOptions eo;
  eo.threads = s.doc.threads;
  if (auto st = checkMemory(s.doc.document, eo, 0); !st) return named(which, st.error());  // memory_check.hpp
  auto result = evaluate(s.doc.document, eo);
  if (!result) return named(which, result.error());
  s.map = result->heightmap;
  return {};
}

std::string rangeText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

int run(const CompareArgs& c) {
  if (c.output.empty() && !c.stats)
    return reportError(Error::usage("nothing to write: give -o DIFF.png and/or --stats"));
  if (!c.output.empty() && fs::path(c.output).extension() != ".png")
    return reportError(Error::usage("-o " + c.output + ": the difference image is a PNG (.png)"));
  for (const auto& [which, src] : {std::pair{"A", &c.a}, std::pair{"B", &c.b}})
    if (src->empty()) return reportError(Error::usage(std::string(which) + ": empty: give a project file (.xml) or a preset name"));
  if (!std::isfinite(c.range) || c.range < 0.0 || c.range > 1e6 || (c.range == 0.0 && std::signbit(c.range)))
    return reportError(Error::usage("--range " + rangeText(c.range) +
                                    ": must be above 0 and at most 1000000 (metres; 0 or absent: automatic)"));

  auto a = load(c, "A", c.setsA);
  if (!a) return reportError(a.error());
  auto b = load(c, "B", c.setsB);
  if (!b) return reportError(b.error());
  const TerrainSettings& ta = a->doc.document.terrain;
  if (auto st = compare::checkComparable(ta, b->doc.document.terrain); !st) return reportError(st.error());
  if (auto st = evaluateSide(*a, "A"); !st) return reportError(st.error());
  if (auto st = evaluateSide(*b, "B"); !st) return reportError(st.error());
  auto onto = compare::resampleOnto(*a->map, *b->map);
  if (!onto) return reportError(onto.error());
  const bool resampled = onto->width() != b->map->width() || onto->height() != b->map->height();
  if (resampled)
    std::cerr << "note: B (" << b->map->width() << "x" << b->map->height() << ") resampled bilinearly onto A's "
              << a->map->width() << "x" << a->map->height() << " grid\n";
  auto stats = compare::differenceStats(*a->map, *onto, ta.maxHeightMetres);
  if (!stats) return reportError(stats.error());
  const double range = c.range > 0.0 ? c.range : compare::niceRange(stats->maxAbsMetres);

  if (!c.output.empty()) {
    auto diff = compare::differenceMetres(*a->map, *onto, ta.maxHeightMetres);
    if (!diff) return reportError(diff.error());
    const compare::RgbaImage im = compare::renderDifferenceImage(*diff, range);
    if (auto st = io::writeRgbaPng(c.output, im.width, im.height, im.rgba); !st) return reportError(st.error());
  }
  if (c.stats) {
    const nlohmann::ordered_json j = tasks::compareStatsJson(*stats, range, resampled);
    std::cout << j.dump() << std::endl;
  }
  return 0;
}

}  // namespace

Subcommand addCompareCommand(CLI::App& root) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = root.add_subcommand("compare", "Difference B - A of two terrains: a coloured image with a legend, JSON stats");
  cmd->add_option("a", args->a, "Terrain A: project file (.xml) or preset name")->required();
  cmd->add_option("b", args->b, "Terrain B: project file (.xml) or preset name")->required();
  cmd->add_option("-o,--output", args->output, "Difference image (.png): blue below, white 0, red above, legend in metres");
  cmd->add_flag("--stats", args->stats, "Print the statistics of B - A (metres) as one JSON line on stdout");
  cmd->add_option("--range", args->range, "Legend range +-M metres (default: max |B - A| rounded up to 1, 2, 2.5, 5 x 10^k)");
  cmd->add_option("--size", args->size, "N, WxH or an engine preset, for both terrains");
  cmd->add_option("--seed", args->seed, "Global seed for both terrains (0-4294967295)");
  cmd->add_option("--set", args->sets, "NODE.KEY=VALUE on both terrains; repeatable")->allow_extra_args(false);
  cmd->add_option("--set-a", args->setsA, "NODE.KEY=VALUE on A only; repeatable")->allow_extra_args(false);
  cmd->add_option("--set-b", args->setsB, "NODE.KEY=VALUE on B only; repeatable")->allow_extra_args(false);
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)");
  return {cmd, [args]() -> int { return run(*args); }};
}

}  // namespace orogen::app
