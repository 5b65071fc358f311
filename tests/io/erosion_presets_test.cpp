// The erosion presets (issue 12): their parameters are in world units, so a coarse preview and a fine
// evaluation of the same project look alike. Each preset is evaluated at 129² and at 513²; the fine result is
// downsampled to 129² (fixtures::tentDownsample, 7 × 7 taps) and compared with the
// coarse result: the RMSE of the heights (metres, and relative to the relief) and the RMSE of the erosion's
// change (eroded − input) relative to the change's own RMS. docs/erosion.md states the figures, measured
// with OROGEN_PRINT_FIGURES=1 (the input's own RMSE is printed too: noise octaves finer than a 129² sample
// alias there, which is not the erosion's doing).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/evaluator.hpp"
#include "core/terrain_fixtures.hpp"
#include "io/presets.hpp"

namespace orogen {
namespace {

struct Figures {
  double heightRmseMetres, relief, changeRatio, inputRmseMetres;
};

// The preset at `size`, with the result of its last node and of the node before the erosion (`before`).
struct Run {
  std::shared_ptr<const Heightmap> eroded, input;
};

Run evaluateAt(const Document& doc, const std::string& before, int size) {
  EvalOptions o;
  o.width = o.height = size;
  o.outputs = {PortRef::parse(before)};
  auto r = evaluate(doc, o);
  EXPECT_TRUE(r) << r.error().describe();
  if (!r) return {};
  return {r->heightmap, r->outputs[0]};
}

Figures compare(const std::string& preset, const std::string& before) {
  auto loaded = io::loadPreset(preset);
  EXPECT_TRUE(loaded) << loaded.error().describe();
  if (!loaded) return {};
  const Document& doc = loaded->document;
  const double mh = doc.terrain.maxHeightMetres;
  // OROGEN_FIGURES_SIZE=513 compares 513² with 2049² instead (the figures in docs/erosion.md; slow).
  const char* sizeEnv = std::getenv("OROGEN_FIGURES_SIZE");
  const int c = sizeEnv ? std::atoi(sizeEnv) : 129, fineSize = (c - 1) * 4 + 1;
  const Run coarse = evaluateAt(doc, before, c), fine = evaluateAt(doc, before, fineSize);
  if (!coarse.eroded || !fine.eroded) return {};
  const Heightmap fineEroded = fixtures::tentDownsample(*fine.eroded, 4),
                  fineInput = fixtures::tentDownsample(*fine.input, 4);
  double se = 0.0, sc = 0.0, cc = 0.0, si = 0.0;
  float lo = INFINITY, hi = -INFINITY;
  for (int y = 0; y < c; ++y)
    for (int x = 0; x < c; ++x) {
      const double a = coarse.eroded->at(x, y), b = fineEroded.at(x, y);
      const double ca = a - coarse.input->at(x, y), cb = b - fineInput.at(x, y);
      se += (a - b) * (a - b);
      si += (coarse.input->at(x, y) - fineInput.at(x, y)) * (coarse.input->at(x, y) - fineInput.at(x, y));
      sc += (ca - cb) * (ca - cb);
      cc += ca * ca;
      lo = std::min(lo, float(a));
      hi = std::max(hi, float(a));
    }
  const double n = double(c) * double(c);
  Figures f{std::sqrt(se / n) * mh, double(hi - lo) * mh, std::sqrt(sc / n) / std::max(std::sqrt(cc / n), 1e-12),
            std::sqrt(si / n) * mh};
  if (std::getenv("OROGEN_PRINT_FIGURES"))
    std::printf("%d vs %d: %s: height RMSE %.2f m of %.0f m relief (%.2f%%; the input alone %.2f m), change RMSE / change RMS "
                "%.3f\n",
                c, fineSize, preset.c_str(), f.heightRmseMetres, f.relief, 100.0 * f.heightRmseMetres / f.relief, f.inputRmseMetres,
                f.changeRatio);
  return f;
}

TEST(ErosionPresets, ErodedAlpsLookAlikeAtEveryResolution) {
  const Figures f = compare("eroded-alps", "foothills");
  // 2.5 % and 0.22 measured (129² evolves on its own grid, 513² on the 257² evolution grid; 513² vs 2049², which
  // share it: 0.83 %, 0.067; before issue 28 5.5 % and 8.5 %).
  EXPECT_LT(f.heightRmseMetres / f.relief, 0.04);
  EXPECT_LT(f.changeRatio, 0.3);
}

TEST(ErosionPresets, BadlandsLookAlikeAtEveryResolution) {
  const Figures f = compare("badlands", "ridged");
  // 3 km at 129² is 23 m a sample for gullies a few samples wide at 513²: the coarse preview is the least
  // alike of the three (docs/erosion.md has the 513² vs 2049² figure).
  EXPECT_LT(f.heightRmseMetres / f.relief, 0.05);  // 3.3 % and 0.18 measured (before issue 28: 18 %, 0.60)
  EXPECT_LT(f.changeRatio, 0.3);
}

TEST(ErosionPresets, RiverValleysLookAlikeAtEveryResolution) {
  const Figures f = compare("river-valleys", "fbm");
  // Stream power routes flow cell by cell (D8): the valleys sit where they do at both sizes, but divides and
  // channel beds move by a cell, which at 129² is 78 m.
  EXPECT_LT(f.heightRmseMetres / f.relief, 0.06);  // 4.0 % and 0.11 measured (before issue 28: 11 %, 0.53)
  EXPECT_LT(f.changeRatio, 0.2);
}

}  // namespace
}  // namespace orogen
