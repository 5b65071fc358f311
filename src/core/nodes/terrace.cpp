// Terracing: a filter that turns slopes into flat steps while keeping the terrain's overall shape.
//
// The input's range [min, max] is split into `steps` bands (even, or unevenly spaced by seed). A sample in
// band k at fraction f of the band becomes  level_k + (level_{k+1} - level_k) * ramp(f), where
// ramp(f) = clamp((f - (1 - smoothness)) / smoothness, 0, 1): a flat plateau at the band's bottom for the
// first (1 - smoothness) of the band, then a straight ramp up to the next level. Smoothness 0 gives hard
// steps (exactly `steps` plateau heights), 1 gives back the input. The result stays within [min, max].
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/hash.hpp"
#include "core/node_builder.hpp"
#include "core/nodes/all_nodes.hpp"
#include "core/noise/subdivision.hpp"
#include "core/parallel.hpp"

namespace orogen::nodes {
namespace {

constexpr int kLutSize = 1024;

}  // namespace

const NodeType& terraceNode() {
  static const auto type = [] {
    NodeTypeBuilder b("terrace", "Terracing", NodeCategory::Filter,
                      "Flat steps with sloped edges, within the input's height range (rice paddies, mesas, strata)");
    const auto stepsH =
        b.intParam("steps", "Steps", 2, 64, 8, "Number of terraces (plateau heights) over the input's range");
    const auto smoothnessH = b.spec<float>(floatParam("smoothness", "Smoothness", 0.0, 1.0, 0.25, "",
                                                      "Share of each step that ramps to the next: 0 = hard steps, 1 = no terracing"));
    const auto unevenH = b.param("uneven", "Uneven spacing", 0.0, 1.0, 0.0, "",
                                 "Randomly varies the step heights (0 = evenly spaced)");
    b.seed();
    b.notes("The input's [min, max] is split into `steps` bands (evenly, or with band edges moved by up to 0.45 band × `uneven`, by seed). A sample at fraction f of band k becomes level_k + (level_{k+1} - level_k) × clamp((f - (1 - `smoothness`)) / `smoothness`, 0, 1): a plateau, then a straight ramp to the next level. With `smoothness` 0 there are at most `steps` plateau heights; with 1 the input passes through. The output is a monotone function of the input and stays within the input's range.");
    b.reach(Reach::Range);
    b.run([=](const NodeRun& r) -> Status {
      Heightmap& out = r.height();
      const Heightmap& in = r.input();
      const int w = out.width(), h = out.height();
      const int steps = r[stepsH];
      const float smooth = r[smoothnessH];
      const double uneven = r[unevenH];

      // Input range (on a tile the world's, so every tile cuts the same bands).
      auto mm = r.inputRange();
      if (!mm) return std::move(mm).error();
      const float mn = mm->first, mx = mm->second;
      const float range = mx - mn;
      if (!(range > 0.0f)) {  // flat input: nothing to terrace
        std::copy(in.data().begin(), in.data().end(), out.data().begin());
        return {};
      }
      // ramp(f) = clamp((f - (1 - s)) / s, 0, 1), 0 for s == 0
      const float rampStart = 1.0f - smooth;
      const float rampScale = smooth > 0.0f ? 1.0f / smooth : 0.0f;

      if (uneven <= 0.0) {
        const float toBand = float(steps) / range;
        const float band = range / float(steps);
        const float top = float(steps - 1);
        if (!r.rows().forRows(h, [&](int y0, int y1) {
              for (int y = y0; y < y1; ++y) {
                const float* src = in.row(y);
                float* dst = out.row(y);
                for (int x = 0; x < w; ++x) {
                  const float t = (src[x] - mn) * toBand;      // >= 0, so truncation is floor
                  const float k = std::min(float(int(t)), top);  // (vectorises; std::floor needs SSE4.1)
                  const float f = t - k;
                  const float r0 = (f - rampStart) * rampScale;
                  const float ramp = r0 < 0.0f ? 0.0f : (r0 > 1.0f ? 1.0f : r0);
                  const float v = mn + (k + ramp) * band;
                  dst[x] = v > mx ? mx : v;
                }
              }
            }))
          return Error::cancelled();
        return {};
      }

      // Uneven levels: interior band edges jittered by up to +-0.45 band (times `uneven`), by seed.
      std::vector<float> level(std::size_t(steps) + 1);
      for (int j = 0; j <= steps; ++j) {
        double pos = double(j);
        if (j > 0 && j < steps)
          pos += 0.45 * uneven * double(noise::latticeRandom(std::uint32_t(j), 0x7e77ace5u, r.seed()));
        level[std::size_t(j)] = float(pos / double(steps));
      }
      std::vector<float> invWidth(static_cast<std::size_t>(steps));
      for (int j = 0; j < steps; ++j)
        invWidth[std::size_t(j)] = 1.0f / (level[std::size_t(j) + 1] - level[std::size_t(j)]);
      // lut[i]: the band holding the start of LUT cell i. Bands are wider than a cell (>= 0.1 / 64 > 1 / 1024
      // of the range), so a cell holds at most one band edge and one comparison finds the band.
      std::vector<int> lut(kLutSize + 1);
      for (int i = 0, k = 0; i <= kLutSize; ++i) {
        const float t = float(i) / float(kLutSize);
        while (k + 1 < steps && level[std::size_t(k) + 1] <= t) ++k;
        lut[std::size_t(i)] = k;
      }
      const float inv = 1.0f / range;
      if (!r.rows().forRows(h, [&](int y0, int y1) {
            for (int y = y0; y < y1; ++y) {
              const float* src = in.row(y);
              float* dst = out.row(y);
              for (int x = 0; x < w; ++x) {
                const float t = std::clamp((src[x] - mn) * inv, 0.0f, 1.0f);
                int k = lut[std::size_t(t * float(kLutSize))];
                if (k + 1 < steps && t >= level[std::size_t(k) + 1]) ++k;
                const float lo = level[std::size_t(k)];
                const float f = (t - lo) * invWidth[std::size_t(k)];
                const float ramp = std::clamp((f - rampStart) * rampScale, 0.0f, 1.0f);
                const float hi = level[std::size_t(k) + 1];
                dst[x] = std::clamp(mn + (lo + (hi - lo) * ramp) * range, mn, mx);
              }
            }
          }))
        return Error::cancelled();
      return {};
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
