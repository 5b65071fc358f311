// Thermal erosion (see thermal.hpp for the model, edges and determinism).
//
// One iteration is one streaming pass per block of rows: each source row is copied once into a padded,
// sanitised ring buffer (non-finite cells become walls of height 1e30, the pads outside the map too);
// the "shed" kernel computes every cell's outflow and its share factor f = out / sum(excess) for the row
// below the one being finished, and the "gather" kernel finishes a row from its 3 x 3 neighbourhood of
// heights and factors. Rows carry 64 floats of slack, so the kernels run whole vectors to the end of the
// row without a scalar tail (lanes never mix, every target gives the same bits).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/erosion/thermal.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "core/erosion/port_scale.hpp"
#include "core/erosion/thermal.hpp"

HWY_BEFORE_NAMESPACE();
namespace orogen::erosion::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Padded rows: cell x at p[x + 1]. Writes out[x + 1], f[x + 1] for x in [0, n rounded up to lanes);
// returns the sum of out over [0, n) lanes-wise into movedLanes (float per lane, added).
void ShedRow(const float* up, const float* mid, const float* dn, int n, float ta, float td, float halfStrength,
             float wall, float* out, float* f, float* movedLanes) {
  const hn::ScalableTag<float> d;
  const int N = int(hn::Lanes(d));
  const auto zero = hn::Zero(d), vta = hn::Set(d, ta), vtd = hn::Set(d, td), hs = hn::Set(d, halfStrength),
             vwall = hn::Set(d, wall);
  auto moved = hn::LoadU(d, movedLanes);
  for (int x = 0; x < n; x += N) {
    const auto c = hn::LoadU(d, mid + x + 1);
    auto sum = zero, mx = zero;
#define OROGEN_SHED(ptr, t)                                                   \
  {                                                                           \
    const auto dp = hn::Max(hn::Sub(hn::Sub(c, hn::LoadU(d, ptr)), t), zero); \
    sum = hn::Add(sum, dp);                                                   \
    mx = hn::Max(mx, dp);                                                     \
  }
    OROGEN_SHED(up + x + 1, vta)
    OROGEN_SHED(mid + x, vta)
    OROGEN_SHED(mid + x + 2, vta)
    OROGEN_SHED(dn + x + 1, vta)
    OROGEN_SHED(up + x, vtd)
    OROGEN_SHED(up + x + 2, vtd)
    OROGEN_SHED(dn + x, vtd)
    OROGEN_SHED(dn + x + 2, vtd)
#undef OROGEN_SHED
    const auto live = hn::And(hn::Lt(c, vwall), hn::Gt(sum, zero));
    const auto o = hn::IfThenElseZero(live, hn::Mul(mx, hs));
    hn::StoreU(o, d, out + x + 1);
    hn::StoreU(hn::IfThenElseZero(live, hn::Div(o, sum)), d, f + x + 1);
    // Lanes past n read pads (walls) and shed nothing, so they add 0.
    moved = hn::Add(moved, o);
  }
  hn::StoreU(moved, d, movedLanes);
}

// new[x] = h - out + sum_j f_j * max(0, h_j - h - t_j), written to res[x] for x in [0, n rounded up).
void GatherRow(const float* up, const float* mid, const float* dn, const float* fu, const float* fm, const float* fd,
               const float* out, int n, float ta, float td, float* res) {
  const hn::ScalableTag<float> d;
  const int N = int(hn::Lanes(d));
  const auto zero = hn::Zero(d), vta = hn::Set(d, ta), vtd = hn::Set(d, td);
  for (int x = 0; x < n; x += N) {
    const auto c = hn::LoadU(d, mid + x + 1);
    auto in = zero;
#define OROGEN_GATHER(hp, fp, t)                                                                  \
  in = hn::Add(in, hn::Mul(hn::LoadU(d, fp), hn::Max(hn::Sub(hn::Sub(hn::LoadU(d, hp), c), t), zero)));
    OROGEN_GATHER(up + x + 1, fu + x + 1, vta)
    OROGEN_GATHER(mid + x, fm + x, vta)
    OROGEN_GATHER(mid + x + 2, fm + x + 2, vta)
    OROGEN_GATHER(dn + x + 1, fd + x + 1, vta)
    OROGEN_GATHER(up + x, fu + x, vtd)
    OROGEN_GATHER(up + x + 2, fu + x + 2, vtd)
    OROGEN_GATHER(dn + x, fd + x, vtd)
    OROGEN_GATHER(dn + x + 2, fd + x + 2, vtd)
#undef OROGEN_GATHER
    hn::StoreU(hn::Add(hn::Sub(c, hn::LoadU(d, out + x + 1)), in), d, res + x);
  }
}

// out[x] = |in[x]| < wall ? in[x] : wall (NaN fails the test: a wall), x in [0, n).
void SanitizeRow(const float* HWY_RESTRICT in, int n, float wall, float* HWY_RESTRICT out) {
  const hn::ScalableTag<float> d;
  const int N = int(hn::Lanes(d));
  const auto vw = hn::Set(d, wall);
  int x = 0;
  for (; x + N <= n; x += N) {
    const auto v = hn::LoadU(d, in + x);
    hn::StoreU(hn::IfThenElse(hn::Lt(hn::Abs(v), vw), v, vw), d, out + x);
  }
  for (; x < n; ++x) out[x] = std::fabs(in[x]) < wall ? in[x] : wall;
}

// dst[x] = sanitised[x] < wall ? res[x] : orig[x], x in [0, n).
void FinishRow(const float* HWY_RESTRICT res, const float* HWY_RESTRICT sanitised, const float* HWY_RESTRICT orig,
               int n, float wall, float* HWY_RESTRICT dst) {
  const hn::ScalableTag<float> d;
  const int N = int(hn::Lanes(d));
  const auto vw = hn::Set(d, wall);
  int x = 0;
  for (; x + N <= n; x += N)
    hn::StoreU(hn::IfThenElse(hn::Lt(hn::LoadU(d, sanitised + x), vw), hn::LoadU(d, res + x), hn::LoadU(d, orig + x)),
               d, dst + x);
  for (; x < n; ++x) dst[x] = sanitised[x] < wall ? res[x] : orig[x];
}

int LanesF() { return int(hn::Lanes(hn::ScalableTag<float>())); }

}  // namespace orogen::erosion::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace orogen::erosion {
HWY_EXPORT(ShedRow);
HWY_EXPORT(GatherRow);
HWY_EXPORT(LanesF);
HWY_EXPORT(SanitizeRow);
HWY_EXPORT(FinishRow);

namespace {
constexpr float kWall = 1e30f;
constexpr int kSlack = 64;       // floats after each padded row (>= the widest vector)
constexpr int kChunkRows = 128;  // rows per block
constexpr int kFused = 5;        // iterations per streaming pass (temporal blocking)
}  // namespace

Result<ThermalReport> thermal(const ThermalParams& p, Heightmap& height, Heightmap* talus, RowRunner& rows) {
  const double prm[] = {p.talusDegrees, double(p.iterations), p.strength};
  for (std::size_t i = 0; i < std::size(prm); ++i) {
    const ErosionParamInfo& info = kThermalParamInfo[i];
    if (!(prm[i] >= info.min && prm[i] <= info.max))
      return Error::usage("value " + std::to_string(prm[i]) + " outside [" + std::to_string(info.min) + ", " +
                          std::to_string(info.max) + "]")
          .forParameter(info.key);
  }
  const int W = height.width(), H = height.height();
  if (talus && (talus->width() != W || talus->height() != H))
    return Error("thermal: talus map size differs from the height's");
  if (rows.cancelled()) return Error::cancelled();

  const double s = height.spacingMetres(), Hm = height.extent().maxHeightMetres;
  const double tanT = std::tan(p.talusDegrees * 3.14159265358979323846 / 180.0);
  const float ta = float(tanT * s / Hm), td = float(tanT * s * std::sqrt(2.0) / Hm);
  const float halfStrength = float(0.5 * p.strength);
  const std::size_t count = height.sampleCount();
  if (talus) std::memcpy(talus->data().data(), height.data().data(), count * sizeof(float));

  // The first dispatched call chooses the target; pointers fetched before it would stay on the
  // choosing stub (which queries the CPU on every call).
  const int lanes = HWY_DYNAMIC_DISPATCH(LanesF)();
  const auto shed = HWY_DYNAMIC_DISPATCH(ShedRow);
  const auto gather = HWY_DYNAMIC_DISPATCH(GatherRow);
  const auto sanitize = HWY_DYNAMIC_DISPATCH(SanitizeRow);
  const auto finish = HWY_DYNAMIC_DISPATCH(FinishRow);
  const std::size_t P = std::size_t(W) + 2 + kSlack;
  const int chunks = (H + kChunkRows - 1) / kChunkRows;
  std::vector<float> scratch(count);
  std::vector<double> chunkMoved(static_cast<std::size_t>(chunks));
  float* src = height.data().data();
  float* dst = scratch.data();
  double moved = 0.0;

  // Passes of up to kFused iterations: a block streams its source rows once; iteration j of the pass
  // reads rows from iteration j-1's ring (2 rows of halo per iteration and side are recomputed).
  int done = 0;
  while (done < p.iterations) {
    const int mk = std::min(kFused, p.iterations - done);
    rows.setStage(float(0.98 * done / p.iterations), float(0.98 * (done + mk) / p.iterations));
    const bool ok = rows.forRows(chunks, [&](int c0, int c1) {
      std::vector<float> buf(P * (10 * std::size_t(mk) + 1), 0.0f);
      float* res = buf.data() + P * 10 * std::size_t(mk);
      std::vector<float> lanesMoved(std::size_t(std::max(lanes, 1)) + kSlack, 0.0f);
      auto mod = [](int y, int m) { return ((y % m) + m) % m; };
      auto hrow = [&](int j, int y) { return buf.data() + P * (10 * std::size_t(j) + std::size_t(mod(y, 4))); };
      auto frow = [&](int j, int y) { return buf.data() + P * (10 * std::size_t(j) + 4 + std::size_t(mod(y, 3))); };
      auto orow = [&](int j, int y) { return buf.data() + P * (10 * std::size_t(j) + 7 + std::size_t(mod(y, 3))); };
      int y0 = 0, y1 = 0;
      // Row y of level j's input is in hrow(j, y): shed row y-1, gather row y-2 into level j+1 (or dst).
      std::function<void(int, int)> push = [&](int j, int y) {
        const int a = y0 - 2 * (mk - j);
        if (y >= a + 2) {
          const int r = y - 1;
          float* fr = frow(j, r);
          float* orr = orow(j, r);
          // Rows of the halo belong to the neighbouring blocks: their outflow is not counted here.
          float* ml = (r >= y0 && r < y1) ? lanesMoved.data() : lanesMoved.data() + kSlack / 2;
          shed(hrow(j, r - 1), hrow(j, r), hrow(j, r + 1), W, ta, td, halfStrength, kWall, orr, fr, ml);
          fr[0] = 0.0f;
          orr[0] = 0.0f;
          std::fill(fr + W + 1, fr + P, 0.0f);
          std::fill(orr + W + 1, orr + P, 0.0f);
        }
        if (y < a + 4) return;
        const int g = y - 2;
        if (j + 1 < mk) {
          float* next = hrow(j + 1, g);
          gather(hrow(j, g - 1), hrow(j, g), hrow(j, g + 1), frow(j, g - 1), frow(j, g), frow(j, g + 1), orow(j, g), W,
                 ta, td, next + 1);
          next[0] = kWall;
          std::fill(next + W + 1, next + P, kWall);
          push(j + 1, g);
        } else if (g >= y0 && g < y1) {
          gather(hrow(j, g - 1), hrow(j, g), hrow(j, g + 1), frow(j, g - 1), frow(j, g), frow(j, g + 1), orow(j, g), W,
                 ta, td, res);
          finish(res, hrow(j, g) + 1, src + std::size_t(g) * std::size_t(W), W, kWall,
                 dst + std::size_t(g) * std::size_t(W));  // walls keep their value
        }
      };
      for (int c = c0; c < c1; ++c) {
        y0 = c * kChunkRows;
        y1 = std::min(H, y0 + kChunkRows);
        std::fill(lanesMoved.begin(), lanesMoved.end(), 0.0f);
        for (int y = y0 - 2 * mk; y < y1 + 2 * mk; ++y) {
          float* r = hrow(0, y);
          if (y < 0 || y >= H) {
            std::fill(r, r + P, kWall);  // outside the map: walls
          } else {
            r[0] = kWall;
            sanitize(src + std::size_t(y) * std::size_t(W), W, kWall, r + 1);
            std::fill(r + W + 1, r + P, kWall);
          }
          push(0, y);
        }
        double m = 0.0;
        for (int l = 0; l < lanes; ++l) m += double(lanesMoved[std::size_t(l)]);
        chunkMoved[std::size_t(c)] = m;
        if (rows.cancelled()) return;
      }
    });
    if (!ok || rows.cancelled()) {
      rows.setStage(0.0f, 1.0f);
      return Error::cancelled();
    }
    for (double m : chunkMoved) moved += m;
    std::swap(src, dst);
    done += mk;
  }
  rows.setStage(0.98f, 1.0f);
  float* h = height.data().data();
  if (src != h) {
    const float* from = src;
    rows.forRows(H, [&](int y0, int y1) {
      std::memcpy(h + std::size_t(y0) * W, from + std::size_t(y0) * W, sizeof(float) * std::size_t(W) * std::size_t(y1 - y0));
    });
  }
  if (talus) {  // metres come to rest over a fixed scale (port_scale.hpp)
    float* t = talus->data().data();
    rows.forRows(H, [&](int y0, int y1) {
      for (std::size_t i = std::size_t(y0) * W; i < std::size_t(y1) * W; ++i) {
        const float g = h[i] - t[i];
        t[i] = g > 0.0f && g <= FLT_MAX ? depthPort(double(g) * Hm, kThermalTalusScaleMetres) : 0.0f;
      }
    });
  }
  rows.setStage(0.0f, 1.0f);
  if (rows.cancelled()) return Error::cancelled();
  rows.report(1.0f);
  ThermalReport rep;
  rep.moved = moved * Hm * s * s;
  rep.iterations = p.iterations;
  return rep;
}

}  // namespace orogen::erosion
#endif  // HWY_ONCE
