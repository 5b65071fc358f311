// orogen generate's writing step: every requested file from the evaluated heights (generate_steps.hpp).
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <filesystem>
#include <functional>

#include "app/generate_steps.hpp"
#include "core/materials/materials.hpp"
#include "core/parallel.hpp"
#include "core/paths/path.hpp"
#include "io/splat_export.hpp"
#include "io/tile_pack.hpp"

namespace orogen::app {
namespace fs = std::filesystem;
namespace {

struct Outcome {
  std::optional<Error> error;
  std::vector<std::string> warnings;
};

Outcome exported(Result<io::ExportResult> r) {
  Outcome o;
  if (!r) o.error = r.error();
  else o.warnings = std::move(r->warnings);
  return o;
}

Outcome fromStatus(const Status& st) {
  Outcome o;
  if (!st) o.error = st.error();
  return o;
}

// --export-paths: each path node's bed against its own input.
Status writePaths(const GenerateArgs& a, const GeneratePlan& plan, const EvalResult& result) {
  const Heightmap& map = *result.heightmap;
  std::vector<io::PathExport> beds;
  std::optional<Heightmap> flat;  // the input of a path node without one
  for (const PathInput& p : plan.pathInputs) {
    auto bp = paths::pathBedParamsFrom(p.node->params);
    if (!bp) return bp.error().inNode(p.node->id);  // the evaluation has already reported it
    io::PathExport e;
    e.node = p.node->id;
    e.widthMetres = p.node->params.get("width");
    e.maxGradePercent = bp->maxGradePercent;
    e.descendOnly = bp->descendOnly;
    if (p.output < 0 && !flat) flat.emplace(map.width(), map.height(), map.extent());
    e.bed = paths::computePathBed(*bp, p.output >= 0 ? *result.outputs[std::size_t(p.output)] : *flat);
    beds.push_back(std::move(e));
  }
  return io::writePathExport(a.exportPaths, *plan.pathFormat, beds);
}

// The material layers' weights for the splat and colour maps: a tile's over its window (slopes and noise as
// the whole world has them), cut to the tile.
LayerWeights layerWeightsOf(const GeneratePlan& plan, const Evaluated& ev) {
  const Document& doc = plan.document();
  const Heightmap& map = *ev.result.heightmap;
  const int threads = plan.loaded.threads;
  if (!plan.wantLayers) return {};
  if (ev.window) {
    const std::vector<const Heightmap*> masks = layerMasks(doc, ev.windowOutputs, plan.firstMask);
    return cropWeights(computeLayerWeights(doc.materials, doc.terrain, *ev.window, masks, threads),
                       plan.tile->rect.x0 - ev.window->originX(), plan.tile->rect.y0 - ev.window->originY(),
                       map.width(), map.height());
  }
  const std::vector<const Heightmap*> masks = layerMasks(doc, ev.result.outputs, plan.firstMask);
  return computeLayerWeights(doc.materials, doc.terrain, map, masks, threads);
}

}  // namespace

Status writeOutputs(const GenerateArgs& a, const GeneratePlan& plan, const Evaluated& ev,
                    std::vector<std::string>& warnings) {
  const Document& doc = plan.document();
  const EvalResult& result = ev.result;
  const Heightmap& map = *result.heightmap;
  const io::HeightExportOptions& opt = plan.options;
  RowRunner rows(plan.loaded.threads);
  // The encoders run at once; their outcomes are then taken in the order a serial run had, so the first
  // failure reported and the warnings' order stay the same. Beyond 8193^2 samples they run one after another,
  // so big worlds need no more memory than before.
  std::vector<std::function<Outcome()>> jobs;
  if (!a.output.empty()) jobs.push_back([&] { return exported(io::exportHeightmap(map, a.output, opt, &rows)); });
  if (!a.normalMap.empty())
    jobs.push_back([&] {
      const auto convention = a.normalConvention == "directx" ? io::NormalConvention::DirectX : io::NormalConvention::OpenGl;
      return exported(io::exportNormalMap(map, a.normalMap, convention, &rows, opt.sidecar));
    });
  const LayerWeights layerWeights = layerWeightsOf(plan, ev);
  if (!a.colourMap.empty())
    jobs.push_back([&] {
      const ViewSettings view = plan.loaded.view ? *plan.loaded.view : ViewSettings{};
      std::vector<float> albedo;
      if (plan.wantLayers)
        albedo = layerAlbedo(doc.materials, layerWeights, doc.terrain.seed, map.spacingMetres(), plan.loaded.threads,
                             map.originX(), map.originY());
      return exported(io::exportColourMap(map, a.colourMap, view, a.colourMapLit, &rows, opt.sidecar,
                                          opt.seaLevelMetres, albedo));
    });
  if (!a.splatMaps.empty())
    jobs.push_back([&] {
      io::SplatExportOptions so;
      so.flipY = a.flipY;
      auto r = io::exportSplatMaps(doc.materials, layerWeights, map, a.splatMaps, so, &rows);
      return r ? Outcome{} : Outcome{r.error(), {}};
    });
  for (std::size_t i = 0; i < plan.portExports.size(); ++i)
    jobs.push_back([&, i] {
      const PortExport& e = plan.portExports[i];
      return exported(io::exportHeightmap(*result.outputs[i], e.file, plan.exportOptions(e), &rows));
    });
  if (plan.pathFormat) jobs.push_back([&] { return fromStatus(writePaths(a, plan, result)); });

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
  for (Outcome& o : outcomes) warnings.insert(warnings.end(), o.warnings.begin(), o.warnings.end());
  for (const Outcome& o : outcomes)
    if (o.error) return *o.error;
  if (!plan.packName.empty()) {
    const fs::path dir = fs::path(a.output).parent_path();
    OROGEN_TRY(io::writeTilePackSidecar(dir.empty() ? fs::path(".") : dir, plan.tile->engine, plan.packName,
                                        plan.tile->grid, plan.tile->world.terrain));
  }
  return {};
}

}  // namespace orogen::app
