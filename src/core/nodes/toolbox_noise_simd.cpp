// Basis kernels (value, simplex, Worley) per Highway target, their scalar reference, and the fractal
// driver shared by the toolbox noise nodes. See toolbox_noise.hpp for the contract.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/nodes/toolbox_noise_simd.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/nodes/toolbox_noise.hpp"

#ifndef OROGEN_TOOLBOX_NOISE_CONSTANTS
#define OROGEN_TOOLBOX_NOISE_CONSTANTS
namespace orogen::nodes::toolbox::detail {
inline constexpr std::uint32_t kP1 = 0x8da6b343u;  // lattice hash: ((X*P1) ^ (Y*P2) ^ seed) * M1, mixed
inline constexpr std::uint32_t kP2 = 0xd8163841u;
inline constexpr std::uint32_t kM1 = 0x7feb352du;
inline constexpr std::uint32_t kM2 = 0x846ca68bu;
inline constexpr float kF2 = 0.36602540378f;  // simplex skew (sqrt(3) - 1) / 2
inline constexpr float kG2 = 0.21132486540f;  // simplex unskew (3 - sqrt(3)) / 6
inline constexpr float kSimplexScale = 70.0f;
// Worley scale so the usual range maps onto [0, 1] (then clamped): per value, and for Manhattan.
inline constexpr float kWorleyScale[3] = {1.0f, 0.75f, 1.0f};
inline constexpr float kManhattanScale = 0.7f;

inline std::uint32_t latticeHash(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
  std::uint32_t h = ((x * kP1) ^ (y * kP2) ^ seed) * kM1;
  h ^= h >> 15;
  return h * kM2;
}
}  // namespace orogen::nodes::toolbox::detail
#endif

HWY_BEFORE_NAMESPACE();
namespace orogen::nodes::toolbox::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
using namespace orogen::nodes::toolbox::detail;

template <class DU, class VU = hn::Vec<DU>>
HWY_INLINE VU Hash(DU du, VU x, VU y, VU seed) {
  VU h = hn::Mul(hn::Xor(hn::Xor(hn::Mul(x, hn::Set(du, kP1)), hn::Mul(y, hn::Set(du, kP2))), seed), hn::Set(du, kM1));
  h = hn::Xor(h, hn::ShiftRight<15>(h));
  return hn::Mul(h, hn::Set(du, kM2));
}

// Gradient dot product with one of 8 directions (4 diagonals, 4 axes) chosen by the hash's top bits.
template <class DF, class VF = hn::Vec<DF>, class VU = hn::Vec<hn::RebindToUnsigned<DF>>>
HWY_INLINE VF Grad(DF df, VU h, VF dx, VF dy) {
  const hn::RebindToUnsigned<DF> du;
  const VU sign = hn::Set(du, 0x80000000u);
  const VF a = hn::Xor(dx, hn::BitCast(df, hn::And(h, sign)));
  const VF b = hn::Xor(dy, hn::BitCast(df, hn::And(hn::ShiftLeft<1>(h), sign)));
  // Bit tests through integer compares (Highway 1.0.3's float IfNegativeThenElse is wrong on SSSE3).
  const hn::RebindToSigned<DF> di;
  const auto useAxis = hn::RebindMask(df, hn::Lt(hn::BitCast(di, hn::ShiftLeft<2>(h)), hn::Zero(di)));
  const auto useB = hn::RebindMask(df, hn::Lt(hn::BitCast(di, hn::ShiftLeft<3>(h)), hn::Zero(di)));
  const VF axis = hn::IfThenElse(useB, b, a);
  return hn::IfThenElse(useAxis, axis, hn::Add(a, b));
}

template <class DF, class VF = hn::Vec<DF>>
HWY_INLINE VF Fade(DF df, VF t, Interp interp) {
  if (interp == Interp::Smoothstep) return hn::Mul(hn::Mul(t, t), hn::Sub(hn::Set(df, 3.0f), hn::Add(t, t)));
  return hn::Mul(hn::Mul(hn::Mul(t, t), t),
                 hn::Add(hn::Mul(t, hn::Sub(hn::Mul(t, hn::Set(df, 6.0f)), hn::Set(df, 15.0f))), hn::Set(df, 10.0f)));
}

template <class DF, class VF = hn::Vec<DF>, class VU = hn::Vec<hn::RebindToUnsigned<DF>>>
HWY_INLINE VF ValueV(DF df, const BasisJob& job, VF u, VF v, VU bx, VU by, VU seed) {
  const hn::RebindToSigned<DF> di;
  const hn::RebindToUnsigned<DF> du;
  const VF fu = hn::Floor(u), fv = hn::Floor(v);
  const VU xi = hn::Add(bx, hn::BitCast(du, hn::ConvertTo(di, fu)));
  const VU yi = hn::Add(by, hn::BitCast(du, hn::ConvertTo(di, fv)));
  const VU one = hn::Set(du, 1u);
  const VF k = hn::Set(df, 1.0f / 2147483648.0f);
  const auto val = [&](VU h) { return hn::Mul(hn::ConvertTo(df, hn::BitCast(di, h)), k); };
  const VF v00 = val(Hash(du, xi, yi, seed)), v10 = val(Hash(du, hn::Add(xi, one), yi, seed));
  const VF v01 = val(Hash(du, xi, hn::Add(yi, one), seed)), v11 = val(Hash(du, hn::Add(xi, one), hn::Add(yi, one), seed));
  const VF a = Fade(df, hn::Sub(u, fu), job.s->interp), b = Fade(df, hn::Sub(v, fv), job.s->interp);
  const VF top = hn::Add(v00, hn::Mul(a, hn::Sub(v10, v00)));
  const VF bot = hn::Add(v01, hn::Mul(a, hn::Sub(v11, v01)));
  return hn::Add(top, hn::Mul(b, hn::Sub(bot, top)));
}

template <class DF, class VF = hn::Vec<DF>, class VU = hn::Vec<hn::RebindToUnsigned<DF>>>
HWY_INLINE VF SimplexV(DF df, VF us, VF vs, VU bx, VU by, VU seed) {
  const hn::RebindToSigned<DF> di;
  const hn::RebindToUnsigned<DF> du;
  const VF fu = hn::Floor(us), fv = hn::Floor(vs);
  const VU i = hn::Add(bx, hn::BitCast(du, hn::ConvertTo(di, fu)));
  const VU j = hn::Add(by, hn::BitCast(du, hn::ConvertTo(di, fv)));
  const VF a = hn::Sub(us, fu), b = hn::Sub(vs, fv);
  const VF g2 = hn::Set(df, kG2), one = hn::Set(df, 1.0f), zero = hn::Zero(df), half = hn::Set(df, 0.5f);
  const VF t = hn::Mul(hn::Add(a, b), g2);
  const VF x0 = hn::Sub(a, t), y0 = hn::Sub(b, t);
  const auto upper = hn::Gt(a, b);  // lower triangle steps x first
  const VF i1 = hn::IfThenElseZero(upper, one), j1 = hn::Sub(one, i1);
  const VF x1 = hn::Add(hn::Sub(x0, i1), g2), y1 = hn::Add(hn::Sub(y0, j1), g2);
  const VF g22 = hn::Add(g2, g2);
  const VF x2 = hn::Add(hn::Sub(x0, one), g22), y2 = hn::Add(hn::Sub(y0, one), g22);
  const VU ui1 = hn::BitCast(du, hn::ConvertTo(di, i1)), uj1 = hn::BitCast(du, hn::ConvertTo(di, j1));
  const VU uone = hn::Set(du, 1u);
  const auto corner = [&](VF x, VF y, VU h) {
    VF r = hn::Sub(hn::Sub(half, hn::Mul(x, x)), hn::Mul(y, y));
    r = hn::Max(r, zero);
    r = hn::Mul(r, r);
    return hn::Mul(hn::Mul(r, r), Grad(df, h, x, y));
  };
  const VF n0 = corner(x0, y0, Hash(du, i, j, seed));
  const VF n1 = corner(x1, y1, Hash(du, hn::Add(i, ui1), hn::Add(j, uj1), seed));
  const VF n2 = corner(x2, y2, Hash(du, hn::Add(i, uone), hn::Add(j, uone), seed));
  const VF s = hn::Mul(hn::Add(hn::Add(n0, n1), n2), hn::Set(df, kSimplexScale));
  return hn::Min(hn::Max(s, hn::Neg(one)), one);
}

template <Metric kMetric, class DF, class VF = hn::Vec<DF>, class VU = hn::Vec<hn::RebindToUnsigned<DF>>>
HWY_INLINE VF WorleyV(DF df, const BasisJob& job, VF u, VF v, VU bx, VU by, VU seed) {
  const hn::RebindToSigned<DF> di;
  const hn::RebindToUnsigned<DF> du;
  const VF fu = hn::Floor(u), fv = hn::Floor(v);
  const VU xi = hn::Add(bx, hn::BitCast(du, hn::ConvertTo(di, fu)));
  const VU yi = hn::Add(by, hn::BitCast(du, hn::ConvertTo(di, fv)));
  const VF fx = hn::Sub(u, fu), fy = hn::Sub(v, fv);
  const VF jitter = hn::Set(df, job.s->jitter), half = hn::Set(df, 0.5f), k16 = hn::Set(df, 1.0f / 65536.0f);
  const VU lo16 = hn::Set(du, 0xffffu);
  VF f1 = hn::Set(df, 1e30f), f2 = f1;
  for (int dy = -1; dy <= 1; ++dy) {
    const VU cy = hn::Add(yi, hn::Set(du, std::uint32_t(dy)));
    const VF oy = hn::Sub(hn::Set(df, float(dy)), fy);
    for (int dx = -1; dx <= 1; ++dx) {
      const VU h = Hash(du, hn::Add(xi, hn::Set(du, std::uint32_t(dx))), cy, seed);
      const VF r1 = hn::Mul(hn::ConvertTo(df, hn::BitCast(di, hn::And(h, lo16))), k16);
      const VF r2 = hn::Mul(hn::ConvertTo(df, hn::BitCast(di, hn::ShiftRight<16>(h))), k16);
      const VF px = hn::Add(hn::Sub(hn::Set(df, float(dx)), fx), hn::Add(half, hn::Mul(jitter, hn::Sub(r1, half))));
      const VF py = hn::Add(oy, hn::Add(half, hn::Mul(jitter, hn::Sub(r2, half))));
      VF d;
      if constexpr (kMetric == Metric::Euclidean) d = hn::Add(hn::Mul(px, px), hn::Mul(py, py));
      else if constexpr (kMetric == Metric::Manhattan) d = hn::Add(hn::Abs(px), hn::Abs(py));
      else d = hn::Max(hn::Abs(px), hn::Abs(py));
      f2 = hn::Min(f2, hn::Max(f1, d));
      f1 = hn::Min(f1, d);
    }
  }
  if constexpr (kMetric == Metric::Euclidean) {
    f1 = hn::Sqrt(f1);
    f2 = hn::Sqrt(f2);
  }
  VF r = job.s->cell == CellValue::F1 ? f1 : (job.s->cell == CellValue::F2 ? f2 : hn::Sub(f2, f1));
  float scale = kWorleyScale[int(job.s->cell)];
  if constexpr (kMetric == Metric::Manhattan) scale = scale * kManhattanScale;
  r = hn::Mul(r, hn::Set(df, scale));
  return hn::Min(r, hn::Set(df, 1.0f));
}

template <class Fn>
HWY_INLINE void ForChunk(const BasisJob& job, Fn fn) {
  const hn::ScalableTag<float> df;
  const hn::RebindToUnsigned<decltype(df)> du;
  const int N = int(hn::Lanes(df));
  const auto bx = hn::Set(du, job.baseX), by = hn::Set(du, job.baseY), seed = hn::Set(du, job.seed);
  int x = 0;
  for (; x + N <= job.n; x += N) hn::StoreU(fn(df, hn::LoadU(df, job.u + x), hn::LoadU(df, job.v + x), bx, by, seed), df, job.out + x);
  if (x < job.n) {
    HWY_ALIGN float tu[hn::MaxLanes(df)] = {}, tv[hn::MaxLanes(df)] = {}, to[hn::MaxLanes(df)];
    for (int i = 0; i < job.n - x; ++i) {
      tu[i] = job.u[x + i];
      tv[i] = job.v[x + i];
    }
    hn::Store(fn(df, hn::Load(df, tu), hn::Load(df, tv), bx, by, seed), df, to);
    for (int i = 0; i < job.n - x; ++i) job.out[x + i] = to[i];
  }
}

void BasisImpl(const BasisJob& job) {
  switch (job.s->basis) {
    case Basis::Value:
      ForChunk(job, [&](auto df, auto u, auto v, auto bx, auto by, auto seed) { return ValueV(df, job, u, v, bx, by, seed); });
      break;
    case Basis::Simplex:
      ForChunk(job, [&](auto df, auto u, auto v, auto bx, auto by, auto seed) { return SimplexV(df, u, v, bx, by, seed); });
      break;
    case Basis::Worley:
      switch (job.s->metric) {
        case Metric::Euclidean:
          ForChunk(job, [&](auto df, auto u, auto v, auto bx, auto by, auto seed) {
            return WorleyV<Metric::Euclidean>(df, job, u, v, bx, by, seed);
          });
          break;
        case Metric::Manhattan:
          ForChunk(job, [&](auto df, auto u, auto v, auto bx, auto by, auto seed) {
            return WorleyV<Metric::Manhattan>(df, job, u, v, bx, by, seed);
          });
          break;
        case Metric::Chebyshev:
          ForChunk(job, [&](auto df, auto u, auto v, auto bx, auto by, auto seed) {
            return WorleyV<Metric::Chebyshev>(df, job, u, v, bx, by, seed);
          });
          break;
      }
      break;
  }
}

}  // namespace orogen::nodes::toolbox::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "core/hash.hpp"
#include "core/noise/fractal.hpp"
#include "core/parallel.hpp"

namespace orogen::nodes::toolbox {
HWY_EXPORT(BasisImpl);

void basisSimd(const BasisJob& job) { HWY_DYNAMIC_DISPATCH(BasisImpl)(job); }

// ---- scalar reference (same operations, same order) --------------------------------------------------
namespace {
using namespace detail;

inline float bitsToFloat(std::uint32_t b) {
  float f;
  std::memcpy(&f, &b, sizeof f);
  return f;
}
inline std::uint32_t floatToBits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}
inline float gradS(std::uint32_t h, float dx, float dy) {
  const float a = bitsToFloat(floatToBits(dx) ^ (h & 0x80000000u));
  const float b = bitsToFloat(floatToBits(dy) ^ ((h << 1) & 0x80000000u));
  const float axis = ((h << 3) & 0x80000000u) ? b : a;
  return ((h << 2) & 0x80000000u) ? axis : a + b;
}
inline float fadeS(float t, Interp interp) {
  if (interp == Interp::Smoothstep) return (t * t) * (3.0f - (t + t));
  return ((t * t) * t) * (t * (t * 6.0f - 15.0f) + 10.0f);
}
inline float valueS(const BasisJob& job, float u, float v) {
  const float fu = std::floor(u), fv = std::floor(v);
  const std::uint32_t xi = job.baseX + std::uint32_t(std::int32_t(fu)), yi = job.baseY + std::uint32_t(std::int32_t(fv));
  const auto val = [](std::uint32_t h) { return float(std::int32_t(h)) * (1.0f / 2147483648.0f); };
  const float v00 = val(latticeHash(xi, yi, job.seed)), v10 = val(latticeHash(xi + 1, yi, job.seed));
  const float v01 = val(latticeHash(xi, yi + 1, job.seed)), v11 = val(latticeHash(xi + 1, yi + 1, job.seed));
  const float a = fadeS(u - fu, job.s->interp), b = fadeS(v - fv, job.s->interp);
  const float top = v00 + a * (v10 - v00), bot = v01 + a * (v11 - v01);
  return top + b * (bot - top);
}
inline float simplexS(const BasisJob& job, float us, float vs) {
  const float fu = std::floor(us), fv = std::floor(vs);
  const std::uint32_t i = job.baseX + std::uint32_t(std::int32_t(fu)), j = job.baseY + std::uint32_t(std::int32_t(fv));
  const float a = us - fu, b = vs - fv;
  const float t = (a + b) * kG2;
  const float x0 = a - t, y0 = b - t;
  const float i1 = a > b ? 1.0f : 0.0f, j1 = 1.0f - i1;
  const float x1 = (x0 - i1) + kG2, y1 = (y0 - j1) + kG2;
  const float g22 = kG2 + kG2;
  const float x2 = (x0 - 1.0f) + g22, y2 = (y0 - 1.0f) + g22;
  const auto corner = [](float x, float y, std::uint32_t h) {
    float r = (0.5f - x * x) - y * y;
    r = std::max(r, 0.0f);
    r = r * r;
    return (r * r) * gradS(h, x, y);
  };
  const float n0 = corner(x0, y0, latticeHash(i, j, job.seed));
  const float n1 = corner(x1, y1, latticeHash(i + std::uint32_t(i1), j + std::uint32_t(j1), job.seed));
  const float n2 = corner(x2, y2, latticeHash(i + 1, j + 1, job.seed));
  const float s = ((n0 + n1) + n2) * kSimplexScale;
  return std::min(std::max(s, -1.0f), 1.0f);
}
inline float worleyS(const BasisJob& job, float u, float v) {
  const float fu = std::floor(u), fv = std::floor(v);
  const std::uint32_t xi = job.baseX + std::uint32_t(std::int32_t(fu)), yi = job.baseY + std::uint32_t(std::int32_t(fv));
  const float fx = u - fu, fy = v - fv;
  const float jitter = job.s->jitter;
  float f1 = 1e30f, f2 = 1e30f;
  for (int dy = -1; dy <= 1; ++dy) {
    const std::uint32_t cy = yi + std::uint32_t(dy);
    const float oy = float(dy) - fy;
    for (int dx = -1; dx <= 1; ++dx) {
      const std::uint32_t h = latticeHash(xi + std::uint32_t(dx), cy, job.seed);
      const float r1 = float(std::int32_t(h & 0xffffu)) * (1.0f / 65536.0f);
      const float r2 = float(std::int32_t(h >> 16)) * (1.0f / 65536.0f);
      const float px = (float(dx) - fx) + (0.5f + jitter * (r1 - 0.5f));
      const float py = oy + (0.5f + jitter * (r2 - 0.5f));
      float d;
      switch (job.s->metric) {
        case Metric::Euclidean: d = px * px + py * py; break;
        case Metric::Manhattan: d = std::abs(px) + std::abs(py); break;
        default: d = std::max(std::abs(px), std::abs(py)); break;
      }
      f2 = std::min(f2, std::max(f1, d));
      f1 = std::min(f1, d);
    }
  }
  if (job.s->metric == Metric::Euclidean) {
    f1 = std::sqrt(f1);
    f2 = std::sqrt(f2);
  }
  float r = job.s->cell == CellValue::F1 ? f1 : (job.s->cell == CellValue::F2 ? f2 : f2 - f1);
  float scale = kWorleyScale[int(job.s->cell)];
  if (job.s->metric == Metric::Manhattan) scale = scale * kManhattanScale;
  return std::min(r * scale, 1.0f);
}
}  // namespace

void basisScalar(const BasisJob& job) {
  for (int i = 0; i < job.n; ++i) {
    switch (job.s->basis) {
      case Basis::Value: job.out[i] = valueS(job, job.u[i], job.v[i]); break;
      case Basis::Simplex: job.out[i] = simplexS(job, job.u[i], job.v[i]); break;
      case Basis::Worley: job.out[i] = worleyS(job, job.u[i], job.v[i]); break;
    }
  }
}

void worleyFeature(std::uint32_t cx, std::uint32_t cy, std::uint32_t seed, float jitter, float& px, float& py) {
  const std::uint32_t h = latticeHash(cx, cy, seed);
  const float r1 = float(std::int32_t(h & 0xffffu)) * (1.0f / 65536.0f);
  const float r2 = float(std::int32_t(h >> 16)) * (1.0f / 65536.0f);
  px = float(std::int32_t(cx)) + (0.5f + jitter * (r1 - 0.5f));
  py = float(std::int32_t(cy)) + (0.5f + jitter * (r2 - 0.5f));
}

// ---- fractal driver ----------------------------------------------------------------------------------
Status runNoise(const NodeRunContext& ctx, const NoiseSettings& s, Heightmap& out) {
  const int W = out.width(), H = out.height(), ox = out.originX(), oy = out.originY();
  const double sp = out.spacingMetres();
  const bool warp = s.warpStrengthMetres > 0.0;
  const bool skew = s.basis == Basis::Simplex;
  const bool unsignedBasis = s.basis == Basis::Worley;
  std::vector<float> amps(std::size_t(s.octaves));
  std::vector<double> freqs(std::size_t(s.octaves));
  std::vector<std::uint32_t> seeds(std::size_t(s.octaves));
  double ampSum = 0.0;
  for (int k = 0; k < s.octaves; ++k) {
    amps[std::size_t(k)] = float(std::pow(s.persistence, k));
    ampSum += amps[std::size_t(k)];
    freqs[std::size_t(k)] = s.frequencyPerKm / 1000.0 * std::pow(s.lacunarity, k);
    const std::uint64_t h = mix64(s.seed + std::uint64_t(k) * 0x9e3779b97f4a7c15ull);
    seeds[std::size_t(k)] = std::uint32_t(h ^ (h >> 32));
  }
  const float scale = float(s.amplitude / ampSum), bias = float(s.elevation);
  noise::FractalSettings warpX, warpY;
  warpX.kind = warpY.kind = noise::FractalKind::Fbm;
  warpX.octaves = warpY.octaves = 3;
  warpX.frequencyPerKm = warpY.frequencyPerKm = s.warpFrequencyPerKm;
  warpX.amplitude = warpY.amplitude = 1.0;
  warpX.elevation = warpY.elevation = 0.0;
  warpX.offsetXMetres = warpY.offsetXMetres = s.offsetXMetres;
  warpX.offsetYMetres = warpY.offsetYMetres = s.offsetYMetres;
  warpX.seed = mix64(s.seed ^ 0x5741525058ull);
  warpY.seed = mix64(s.seed ^ 0x5741525059ull);
  const float strength = float(s.warpStrengthMetres);

  if (!ctx.rows.forRows(H, [&](int y0, int y1) {
        std::vector<float> wx, wy;
        if (warp) {
          wx.resize(std::size_t(W));
          wy.resize(std::size_t(W));
        }
        std::vector<float> acc(static_cast<std::size_t>(W)), u(kChunk), v(kChunk), n(kChunk);
        for (int y = y0; y < y1; ++y) {
          if (warp) {
            noise::fractalRow(warpX, sp, oy + y, W, wx.data(), ox);
            noise::fractalRow(warpY, sp, oy + y, W, wy.data(), ox);
            for (int x = 0; x < W; ++x) {
              wx[std::size_t(x)] = wx[std::size_t(x)] * strength;
              wy[std::size_t(x)] = wy[std::size_t(x)] * strength;
            }
          }
          std::fill(acc.begin(), acc.end(), 0.0f);
          for (int k = 0; k < s.octaves; ++k) {
            const double f = freqs[std::size_t(k)];
            const float amp = amps[std::size_t(k)];
            BasisJob job{&s, u.data(), v.data(), 0, 0, seeds[std::size_t(k)], 0, n.data()};
            const double Y = (double(oy + y) * sp + s.offsetYMetres) * f;
            const float step = float(sp * f), ff = float(f);
            // Keep in-chunk lattice offsets small (< ~2^20 cells) even for absurdly fine octaves, so the
            // float coordinates stay exact enough and their floor fits an int32.
            const int chunk = int(std::clamp(1048576.0 / std::max(sp * f, 1e-9), 1.0, double(kChunk)));
            // Chunks start at world columns that are multiples of `chunk`, so a window of the world (a tile)
            // computes every sample exactly as the whole world does.
            for (int c0 = (ox / chunk) * chunk; c0 < ox + W; c0 += chunk) {
              const int first = std::max(c0, ox), skip = first - c0, x0 = first - ox;  // x0: map column
              const int cn = std::min(c0 + chunk, ox + W) - first;
              const double X = (double(c0) * sp + s.offsetXMetres) * f;
              job.n = cn;
              if (!skew) {
                const double bx = std::floor(X), by = std::floor(Y);
                job.baseX = std::uint32_t(std::int64_t(bx));
                job.baseY = std::uint32_t(std::int64_t(by));
                const float u0 = float(X - bx), v0 = float(Y - by);
                for (int i = 0; i < cn; ++i) {
                  u[std::size_t(i)] = u0 + float(skip + i) * step;
                  v[std::size_t(i)] = v0;
                }
                if (warp)
                  for (int i = 0; i < cn; ++i) {
                    u[std::size_t(i)] = u[std::size_t(i)] + wx[std::size_t(x0 + i)] * ff;
                    v[std::size_t(i)] = v[std::size_t(i)] + wy[std::size_t(x0 + i)] * ff;
                  }
              } else {
                const double sk = (X + Y) * double(kF2);
                const double XS = X + sk, YS = Y + sk;
                const double bx = std::floor(XS), by = std::floor(YS);
                job.baseX = std::uint32_t(std::int64_t(bx));
                job.baseY = std::uint32_t(std::int64_t(by));
                const float u0 = float(XS - bx), v0 = float(YS - by);
                const float su = step + step * kF2, sv = step * kF2;
                for (int i = 0; i < cn; ++i) {
                  u[std::size_t(i)] = u0 + float(skip + i) * su;
                  v[std::size_t(i)] = v0 + float(skip + i) * sv;
                }
                if (warp)
                  for (int i = 0; i < cn; ++i) {
                    const float a = wx[std::size_t(x0 + i)] * ff, b = wy[std::size_t(x0 + i)] * ff;
                    const float t = (a + b) * kF2;
                    u[std::size_t(i)] = u[std::size_t(i)] + (a + t);
                    v[std::size_t(i)] = v[std::size_t(i)] + (b + t);
                  }
              }
              basisSimd(job);
              float* a = acc.data() + x0;
              const float* nv = n.data();
              if (unsignedBasis || s.fractal == Fractal::Fbm) {
                for (int i = 0; i < cn; ++i) a[i] = a[i] + nv[i] * amp;
              } else if (s.fractal == Fractal::Billow) {
                for (int i = 0; i < cn; ++i) a[i] = a[i] + (2.0f * std::abs(nv[i]) - 1.0f) * amp;
              } else {
                for (int i = 0; i < cn; ++i) {
                  const float r = 1.0f - std::abs(nv[i]);
                  a[i] = a[i] + (2.0f * (r * r) - 1.0f) * amp;
                }
              }
            }
          }
          float* o = out.row(y);
          for (int x = 0; x < W; ++x) o[x] = bias + acc[std::size_t(x)] * scale;
        }
      }))
    return Error::cancelled();
  return {};
}

}  // namespace orogen::nodes::toolbox
#endif  // HWY_ONCE
