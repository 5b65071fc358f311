// The water-and-paths presets (docs/water-and-paths.md): what each promises holds on the preset itself.
#include <gtest/gtest.h>

#include "core/evaluator.hpp"
#include "core/paths/path.hpp"
#include "io/presets.hpp"

namespace orogen::io {
namespace {

// ski-resort: three descend-only runs; each bed, computed against the node's actual input, never climbs and
// never drops faster than its maximum grade, at the preview size and at the preset's own.
TEST(WaterPathsPresets, SkiRunsNeverClimbAndKeepTheirGrade) {
  auto p = loadPreset("ski-resort");
  ASSERT_TRUE(p) << p.error().describe();
  for (int size : {257, 1025}) {
    SCOPED_TRACE(size);
    EvalOptions o;
    o.width = o.height = size;
    std::vector<const Node*> runs;
    for (std::size_t i = 0; i < p->document.nodes.size(); ++i)
      if (p->document.nodes[i].typeName() == "path") {
        runs.push_back(&p->document.nodes[i]);
        o.outputs.push_back(PortRef::parse(p->document.nodes[i - 1].id));  // each run's input: the node above
      }
    ASSERT_EQ(runs.size(), 3u);
    auto r = evaluate(p->document, o);
    ASSERT_TRUE(r) << r.error().describe();
    for (std::size_t k = 0; k < runs.size(); ++k) {
      SCOPED_TRACE(runs[k]->id);
      auto params = paths::pathBedParamsFrom(runs[k]->params);
      ASSERT_TRUE(params) << params.error().describe();
      EXPECT_TRUE(params->descendOnly);
      const paths::PathBed bed = paths::computePathBed(*params, *r->outputs[k]);
      ASSERT_GT(bed.z.size(), 100u);
      const double grade = params->maxGradePercent / 100.0;
      for (std::size_t i = 1; i < bed.z.size(); ++i) {
        ASSERT_LE(bed.z[i], bed.z[i - 1]) << "climbs at sample " << i;
        ASSERT_GE(bed.z[i], bed.z[i - 1] - grade * (bed.s[i] - bed.s[i - 1]) - 1e-9) << "too steep at sample " << i;
      }
      EXPECT_GT(bed.z.front() - bed.z.back(), 300.0) << "a run should descend the mountain";
    }
  }
}

// Evaluates a preset at `size` with its water ports; returns {terrain, water surface}.
std::pair<std::shared_ptr<const Heightmap>, std::shared_ptr<const Heightmap>> terrainAndWater(const Document& d, int size) {
  EvalOptions o;
  o.width = o.height = size;
  o.outputs = d.waterSources();
  auto r = evaluate(d, o);
  EXPECT_TRUE(r) << r.error().describe();
  if (!r) return {};
  return {r->heightmap, waterSurface(r->outputs)};
}

// lake-district: lakes (the fill node's water surface over the original beds, restored by the min node) cover
// a good part of the map and are deep, the sea is there, and rivers carry water too.
TEST(WaterPathsPresets, LakeDistrictHasDeepLakesRiversAndSea) {
  auto p = loadPreset("lake-district");
  ASSERT_TRUE(p) << p.error().describe();
  const Document& d = p->document;
  ASSERT_TRUE(d.terrain.hasSea);
  ASSERT_EQ(d.waterSources().size(), 2u);
  auto [h, w] = terrainAndWater(d, 257);
  ASSERT_TRUE(h && w);
  const double mh = d.terrain.maxHeightMetres, sea = d.terrain.seaLevelMetres / mh;
  std::size_t lake = 0, deep = 0, sea_ = 0;
  for (std::size_t i = 0; i < h->sampleCount(); ++i) {
    const double depth = (double(w->data()[i]) - double(h->data()[i])) * mh;
    if (w->data()[i] > 0.0f && depth > 0.0) ++lake;
    if (depth > 10.0) ++deep;
    if (double(h->data()[i]) < sea) ++sea_;
  }
  const double n = double(h->sampleCount());
  EXPECT_GT(lake / n, 0.05) << "lakes should cover a good part of a lake district";
  EXPECT_LT(lake / n, 0.5);
  EXPECT_GT(deep, 0.3 * double(lake)) << "the lakes keep their beds: most of them are deeper than 10 m";
  EXPECT_GT(sea_, 0u);
}

// river-coast: drowned river valleys (the sea floods the low valleys) fed by river channels that carry water.
TEST(WaterPathsPresets, RiverCoastHasRiversReachingTheSea) {
  auto p = loadPreset("river-coast");
  ASSERT_TRUE(p) << p.error().describe();
  const Document& d = p->document;
  ASSERT_TRUE(d.terrain.hasSea);
  auto [h, w] = terrainAndWater(d, 257);
  ASSERT_TRUE(h && w);
  const double mh = d.terrain.maxHeightMetres, sea = d.terrain.seaLevelMetres / mh;
  std::size_t river = 0, sea_ = 0, riverBySea = 0;
  for (int y = 1; y < 256; ++y)
    for (int x = 1; x < 256; ++x) {
      const float hv = h->at(x, y);
      if (double(hv) < sea) ++sea_;
      if (w->at(x, y) > hv && double(hv) >= sea) {
        ++river;
        bool nearSea = false;
        for (int k = -1; k <= 1; ++k)
          for (int j = -1; j <= 1; ++j) nearSea |= double(h->at(x + j, y + k)) < sea;
        riverBySea += nearSea ? 1 : 0;
      }
    }
  const double n = 255.0 * 255.0;
  EXPECT_GT(sea_ / n, 0.01);
  EXPECT_LT(sea_ / n, 0.3);
  EXPECT_GT(river, 200u) << "river channels with water above their beds";
  EXPECT_GT(riverBySea, 0u) << "a river should reach the sea";
}

}  // namespace
}  // namespace orogen::io
