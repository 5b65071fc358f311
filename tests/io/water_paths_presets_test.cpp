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

}  // namespace
}  // namespace orogen::io
