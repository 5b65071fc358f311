// Gaussian blur and sharpen (unsharp mask), radius in metres; and the toolbox's other SIMD row kernels
// (toolbox_simd.hpp).
//
// Separable: each output row is the vertical pass over 2R+1 input rows (into a row buffer), then the
// horizontal pass over that buffer with clamped edges. No full-size intermediate image; rows are
// independent, so any thread count gives the same result. The kernel is symmetric, so each pass adds the
// mirrored taps first and multiplies once: sum = w[R]*c + sum_k w[k]*(a_k + b_k), in a fixed order.
//
// SIMD: Google Highway with runtime dispatch (foreach_target). Only separate Mul and Add are used (no
// MulAdd) and lanes never mix, so every target, and the scalar tail, give bit-identical results.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/nodes/filters_blur.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "core/nodes/toolbox_simd.hpp"
#include "core/nodes/toolbox_util.hpp"

// ---- per-target kernels ------------------------------------------------------------------------------
HWY_BEFORE_NAMESPACE();
namespace orogen::nodes::toolbox::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// acc[x] = w[R]*rows[R][x] + sum_{k<R} w[k]*(rows[k][x] + rows[2R-k][x]) for x in [0, n).
void VerticalPass(const float* const* rows, const float* w, int R, float* acc, int n) {
  const hn::ScalableTag<float> d;
  const int N = int(hn::Lanes(d));
  int x = 0;
  for (; x + N <= n; x += N) {
    auto sum = hn::Mul(hn::Set(d, w[R]), hn::LoadU(d, rows[R] + x));
    for (int k = 0; k < R; ++k)
      sum = hn::Add(sum, hn::Mul(hn::Set(d, w[k]), hn::Add(hn::LoadU(d, rows[k] + x), hn::LoadU(d, rows[2 * R - k] + x))));
    hn::StoreU(sum, d, acc + x);
  }
  for (; x < n; ++x) {
    float sum = w[R] * rows[R][x];
    for (int k = 0; k < R; ++k) sum = sum + w[k] * (rows[k][x] + rows[2 * R - k][x]);
    acc[x] = sum;
  }
}

// out[x] = w[R]*p[x+R] + sum_{k<R} w[k]*(p[x+k] + p[x+2R-k]) for x in [0, n); p has n + 2R entries.
void HorizontalPass(const float* p, const float* w, int R, float* out, int n) {
  const hn::ScalableTag<float> d;
  const int N = int(hn::Lanes(d));
  int x = 0;
  for (; x + N <= n; x += N) {
    auto sum = hn::Mul(hn::Set(d, w[R]), hn::LoadU(d, p + x + R));
    for (int k = 0; k < R; ++k)
      sum = hn::Add(sum, hn::Mul(hn::Set(d, w[k]), hn::Add(hn::LoadU(d, p + x + k), hn::LoadU(d, p + x + 2 * R - k))));
    hn::StoreU(sum, d, out + x);
  }
  for (; x < n; ++x) {
    float sum = w[R] * p[x + R];
    for (int k = 0; k < R; ++k) sum = sum + w[k] * (p[x + k] + p[x + 2 * R - k]);
    out[x] = sum;
  }
}

// out[x] = atan(sqrt(s[x])) in degrees, s >= 0 (the slope selector's angle from rise^2 + run^2).
// Polynomial atan on [0, 1] (|error| < 0.001 degrees) and atan(t) = pi/2 - atan(1/t) above 1.
template <class D, class V>
HWY_INLINE V AtanDegreesOfSqrtV(D d, V s) {
  const V t = hn::Sqrt(s);
  const V one = hn::Set(d, 1.0f);
  const auto big = hn::Gt(t, one);
  const V z = hn::IfThenElse(big, hn::Div(one, t), t);
  const V z2 = hn::Mul(z, z);
  V p = hn::Set(d, 0.0028662257f);
  p = hn::Sub(hn::Mul(p, z2), hn::Set(d, 0.0161657367f));
  p = hn::Add(hn::Mul(p, z2), hn::Set(d, 0.0429096138f));
  p = hn::Sub(hn::Mul(p, z2), hn::Set(d, 0.0752896400f));
  p = hn::Add(hn::Mul(p, z2), hn::Set(d, 0.1065626393f));
  p = hn::Sub(hn::Mul(p, z2), hn::Set(d, 0.1420889944f));
  p = hn::Add(hn::Mul(p, z2), hn::Set(d, 0.1999355085f));
  p = hn::Sub(hn::Mul(p, z2), hn::Set(d, 0.3333314528f));
  const V a = hn::Add(z, hn::Mul(hn::Mul(z, z2), p));
  const V r = hn::IfThenElse(big, hn::Sub(hn::Set(d, 1.5707963268f), a), a);
  return hn::Mul(r, hn::Set(d, 57.295779513f));
}

void AtanDegreesOfSqrt(const float* s, float* out, int n) {
  const hn::ScalableTag<float> d;
  const int N = int(hn::Lanes(d));
  int x = 0;
  for (; x + N <= n; x += N) hn::StoreU(AtanDegreesOfSqrtV(d, hn::LoadU(d, s + x)), d, out + x);
  if (x < n) {  // tail through a padded vector: the same lane operations as the body
    HWY_ALIGN float in[hn::MaxLanes(d)] = {};
    HWY_ALIGN float res[hn::MaxLanes(d)];
    for (int i = 0; i < n - x; ++i) in[i] = s[x + i];
    hn::Store(AtanDegreesOfSqrtV(d, hn::Load(d, in)), d, res);
    for (int i = 0; i < n - x; ++i) out[x + i] = res[i];
  }
}

}  // namespace orogen::nodes::toolbox::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace orogen::nodes {
namespace toolbox {
HWY_EXPORT(VerticalPass);
HWY_EXPORT(HorizontalPass);
HWY_EXPORT(AtanDegreesOfSqrt);

void atanDegreesOfSqrt(const float* s, float* out, int n) { HWY_DYNAMIC_DISPATCH(AtanDegreesOfSqrt)(s, out, n); }

// Gaussian weights for a kernel of half-width R reaching `radiusPx` (= 3 sigma), normalised to sum 1.
std::vector<float> gaussianWeights(double radiusPx, int R) {
  const double sigma = radiusPx / 3.0;
  std::vector<double> wd(std::size_t(2 * R + 1));
  double sum = 0.0;
  for (int k = -R; k <= R; ++k) sum += wd[std::size_t(k + R)] = std::exp(-0.5 * double(k * k) / (sigma * sigma));
  std::vector<float> w(wd.size());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = float(wd[i] / sum);
  return w;
}

// Blurs `in` into `out` (same size). radius in metres; below half a sample it copies.
Status gaussianBlur(const NodeRun& r, const Heightmap& in, Heightmap& out, double radiusMetres) {
  const int W = in.width(), H = in.height();
  const double radiusPx = radiusMetres / in.spacingMetres();
  const int R = std::min(int(std::ceil(radiusPx)), std::max(in.worldWidth(), in.worldHeight()));
  if (radiusPx < 0.5 || R < 1) {
    return forRows(r, H, [&](int y0, int y1) {
      std::memcpy(out.row(y0), in.row(y0), sizeof(float) * std::size_t(W) * std::size_t(y1 - y0));
    });
  }
  const std::vector<float> w = gaussianWeights(radiusPx, R);
  const auto vertical = HWY_DYNAMIC_DISPATCH(VerticalPass);
  const auto horizontal = HWY_DYNAMIC_DISPATCH(HorizontalPass);
  return forRows(r, H, [&](int y0, int y1) {
    std::vector<const float*> rows(std::size_t(2 * R + 1));
    std::vector<float> padded(std::size_t(W + 2 * R));
    for (int y = y0; y < y1; ++y) {
      for (int k = -R; k <= R; ++k) rows[std::size_t(k + R)] = in.row(std::clamp(y + k, 0, H - 1));
      float* mid = padded.data() + R;
      vertical(rows.data(), w.data(), R, mid, W);
      for (int k = 0; k < R; ++k) {
        padded[std::size_t(k)] = mid[0];
        padded[std::size_t(W + R + k)] = mid[W - 1];
      }
      horizontal(padded.data(), w.data(), R, out.row(y), W);
    }
  });
}

}  // namespace toolbox

namespace {

// The blur radius, and the kernel's half-width in samples it gives (gaussianBlur's R): the types' reach.
ParamSpec radiusParam(double def, std::string_view help) {
  return floatParam("radius", "Radius", 0.0, 10000.0, def, "m", help);
}
NodeTypeBuilder::ReachFn blurReach(ParamHandle<double> radius) {
  return [=](const NodeValues& v, double spacingMetres) {
    return int(std::min(std::ceil(v[radius] / spacingMetres), double(kMaxSize)));
  };
}

}  // namespace

const NodeType& blurNode() {
  static const auto type = [] {
    NodeTypeBuilder b("blur", "Gaussian blur", NodeCategory::Filter,
                      "Smooths the terrain with a Gaussian kernel (radius in metres)");
    const auto radius = b.spec<double>(radiusParam(
        100.0, "Reach of the kernel (3 standard deviations); detail smaller than this is smoothed away"));
    b.notes("Separable Gaussian with σ = `radius` / 3 (the kernel reaches `radius`, converted to samples "
            "with the terrain's spacing, so the result does not depend on the resolution), weights "
            "normalised to sum 1, edges clamped. A flat field stays flat and the mean is kept (up to edge "
            "effects). Highway SIMD, bit-identical on every target.");
    b.reach(Reach::Radius, blurReach(radius));
    b.run([=](const NodeRun& r) { return toolbox::gaussianBlur(r, r.input(), r.height(), r[radius]); });
    return b.build();
  }();
  return *type;
}

const NodeType& sharpenNode() {
  static const auto type = [] {
    NodeTypeBuilder b("sharpen", "Sharpen", NodeCategory::Filter,
                      "Exaggerates detail smaller than a radius (unsharp mask)");
    const auto radius = b.spec<double>(radiusParam(50.0, "Size of the detail to exaggerate"));
    const auto amount =
        b.spec<float>(floatParam("amount", "Amount", 0.0, 10.0, 1.0, "", "0 = no change; 1 doubles the fine detail"));
    b.notes("Unsharp mask: out = h + `amount` × (h - blur(h, `radius`)). Flat areas are unchanged.");
    b.reach(Reach::Radius, blurReach(radius));
    b.run([=](const NodeRun& r) -> Status {
      const float a = r[amount];
      const Heightmap& in = r.input();
      Heightmap& out = r.height();
      OROGEN_TRY(toolbox::gaussianBlur(r, in, out, r[radius]));
      const int w = out.width();
      return toolbox::forRows(r, out.height(), [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const float* s = in.row(y);
          float* o = out.row(y);
          for (int x = 0; x < w; ++x) o[x] = s[x] + a * (s[x] - o[x]);
        }
      });
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
#endif  // HWY_ONCE
