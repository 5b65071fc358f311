// SIMD kernels for fractal noise rows, compiled once per Highway target (foreach_target.h) and chosen at
// run time: one binary uses AVX-512 where present and runs on any x86-64. Same operation order as the
// scalar reference in fractal.cpp (see fractal_kernel.hpp); never MulAdd.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/noise/fractal_simd.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "core/noise/fractal_kernel.hpp"

HWY_BEFORE_NAMESPACE();
namespace orogen::noise::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Gradient (gx, gy) = kGradX/Y[h >> 29], dotted with (dx, dy): gx * dx + gy * dy. Eight-entry tables:
// one permute per table on 8- and 16-lane targets, two half lookups on 4-lane targets, a plain load on
// HWY_SCALAR. The values and the arithmetic are the same everywhere.
template <class DF, class VF = hn::Vec<DF>, class VU = hn::Vec<hn::RebindToUnsigned<DF>>>
HWY_INLINE VF Grad(DF df, VU h, VF dx, VF dy, VF tx, VF ty) {
  const hn::RebindToSigned<DF> di;
  const auto idx = hn::BitCast(di, hn::ShiftRight<29>(h));
  VF gx, gy;
#if HWY_TARGET == HWY_SCALAR
  (void)tx;
  (void)ty;
  const int i = hn::GetLane(idx);
  gx = hn::Set(df, kGradX[i]);
  gy = hn::Set(df, kGradY[i]);
#else
  if constexpr (hn::MaxLanes(DF()) >= 8) {
    const auto ind = hn::IndicesFromVec(df, idx);
    gx = hn::TableLookupLanes(tx, ind);
    gy = hn::TableLookupLanes(ty, ind);
  } else {  // 4 lanes: tx/ty hold entries 0..3; entries 4..7 come from a second table
    const auto lo = hn::IndicesFromVec(df, hn::And(idx, hn::Set(di, 3)));
    const auto high = hn::RebindMask(df, hn::Gt(idx, hn::Set(di, 3)));
    gx = hn::IfThenElse(high, hn::TableLookupLanes(hn::LoadU(df, kGradX + 4), lo), hn::TableLookupLanes(tx, lo));
    gy = hn::IfThenElse(high, hn::TableLookupLanes(hn::LoadU(df, kGradY + 4), lo), hn::TableLookupLanes(ty, lo));
  }
#endif
  return hn::Add(hn::Mul(gx, dx), hn::Mul(gy, dy));
}

// One octave of noise for the lanes at columns vi (as float: vx).
template <class DF, class VF = hn::Vec<DF>, class VI = hn::Vec<hn::RebindToSigned<DF>>>
HWY_INLINE VF NoiseOctave(DF df, const OctaveRow& o, VI vi, VF vx, VF tx, VF ty) {
  const hn::RebindToSigned<DF> di;
  const hn::RebindToUnsigned<DF> du;
  using VU = hn::Vec<decltype(du)>;
  const VF one = hn::Set(df, 1.0f);
  const VU primeX = hn::Set(du, kPrimeX), hashMul = hn::Set(du, kHashMul);
  const VF t = hn::Add(hn::Set(df, o.frac0), hn::Mul(vx, hn::Set(df, o.dfrac)));
  const VF ft = hn::Floor(t);
  const VF fx = hn::Sub(t, ft);
  VU xi = hn::Add(hn::BitCast(du, hn::ConvertTo(di, ft)), hn::Set(du, o.x0));
  if (o.dxInt != 0) xi = hn::Add(xi, hn::Mul(hn::BitCast(du, vi), hn::Set(du, o.dxInt)));
  const VU hx0 = hn::Mul(xi, primeX);
  const VU hx1 = hn::Add(hx0, primeX);
  const VU yh0 = hn::Set(du, o.yh0), yh1 = hn::Set(du, o.yh1);
  const VU h00 = hn::Mul(hn::Xor(hx0, yh0), hashMul);
  const VU h10 = hn::Mul(hn::Xor(hx1, yh0), hashMul);
  const VU h01 = hn::Mul(hn::Xor(hx0, yh1), hashMul);
  const VU h11 = hn::Mul(hn::Xor(hx1, yh1), hashMul);
  const VF fx1 = hn::Sub(fx, one);
  const VF fy = hn::Set(df, o.fy), fy1 = hn::Set(df, o.fy1);
  const VF n00 = Grad(df, h00, fx, fy, tx, ty);
  const VF n10 = Grad(df, h10, fx1, fy, tx, ty);
  const VF n01 = Grad(df, h01, fx, fy1, tx, ty);
  const VF n11 = Grad(df, h11, fx1, fy1, tx, ty);
  // fade(fx) = fx*fx*fx*(fx*(fx*6-15)+10), in the scalar reference's order
  const VF u = hn::Mul(hn::Mul(hn::Mul(fx, fx), fx),
                       hn::Add(hn::Mul(fx, hn::Sub(hn::Mul(fx, hn::Set(df, 6.0f)), hn::Set(df, 15.0f))),
                               hn::Set(df, 10.0f)));
  const VF a = hn::Add(n00, hn::Mul(u, hn::Sub(n10, n00)));
  const VF b = hn::Add(n01, hn::Mul(u, hn::Sub(n11, n01)));
  return hn::Add(a, hn::Mul(hn::Set(df, o.v), hn::Sub(b, a)));
}

// Adds octave value n to the fractal sum (and updates the ridged weight).
template <FractalKind kKind, class DF, class VF = hn::Vec<DF>>
HWY_INLINE void Accumulate(DF df, VF n, float amp, VF offset, VF gain, VF& sum, VF& weight) {
  if constexpr (kKind == FractalKind::Fbm) {
    sum = hn::Add(sum, hn::Mul(n, hn::Set(df, amp)));
  } else {
    VF s = hn::Sub(offset, hn::Abs(n));
    s = hn::Mul(s, s);
    s = hn::Mul(s, weight);
    sum = hn::Add(sum, hn::Mul(s, hn::Set(df, amp)));
    weight = hn::Min(hn::Mul(s, gain), hn::Set(df, 1.0f));  // s >= 0 and gain >= 0: no lower clamp
  }
}

template <FractalKind kKind, bool kScaleRow, bool kBiasRow>
HWY_INLINE void RowT(const RowJob& job) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  using VF = hn::Vec<decltype(df)>;
  const int N = int(hn::Lanes(df));
  const VF one = hn::Set(df, 1.0f), zero = hn::Zero(df);
  // Gradient tables, repeated to fill a vector (only lanes 0..7 are ever indexed).
  constexpr size_t kTable = hn::MaxLanes(df) > 8 ? hn::MaxLanes(df) : 8;
  HWY_ALIGN float gradX[kTable];
  HWY_ALIGN float gradY[kTable];
  for (size_t i = 0; i < kTable; ++i) {
    gradX[i] = kGradX[i % 8];
    gradY[i] = kGradY[i % 8];
  }
  const VF tx = hn::Load(df, gradX), ty = hn::Load(df, gradY);
  const VF offset = hn::Set(df, job.ridgeOffset), gain = hn::Set(df, job.ridgeGain);
  // The scale and bias: constants, or (a varying amplitude) loaded per sample.
  const VF scaleC = hn::Set(df, job.scale), biasC = hn::Set(df, job.bias);
  const auto scaleAt = [&](int i) {
    if constexpr (kScaleRow) return hn::LoadU(df, job.scaleRow + i); else return scaleC;
  };
  const auto biasAt = [&](int i) {
    if constexpr (kBiasRow) return hn::LoadU(df, job.biasRow + i); else return biasC;
  };
  HWY_ALIGN float tail[hn::MaxLanes(df)];

  int x = 0;
  // Two vectors at a time: independent work to overlap (the ridged weight is a chain across octaves).
  for (; x + 2 * N <= job.width; x += 2 * N) {
    const auto vi0 = hn::Iota(di, job.x0 + x), vi1 = hn::Iota(di, job.x0 + x + N);
    const VF vx0 = hn::ConvertTo(df, vi0), vx1 = hn::ConvertTo(df, vi1);
    VF sum0 = zero, sum1 = zero, weight0 = one, weight1 = one;
    for (int k = 0; k < job.octaves; ++k) {
      const OctaveRow& o = job.oct[k];
      const VF n0 = NoiseOctave(df, o, vi0, vx0, tx, ty);
      const VF n1 = NoiseOctave(df, o, vi1, vx1, tx, ty);
      Accumulate<kKind>(df, n0, o.amp, offset, gain, sum0, weight0);
      Accumulate<kKind>(df, n1, o.amp, offset, gain, sum1, weight1);
    }
    hn::StoreU(hn::Add(biasAt(x), hn::Mul(sum0, scaleAt(x))), df, job.out + x);
    hn::StoreU(hn::Add(biasAt(x + N), hn::Mul(sum1, scaleAt(x + N))), df, job.out + x + N);
  }
  for (; x < job.width; x += N) {
    const auto vi = hn::Iota(di, job.x0 + x);
    const VF vx = hn::ConvertTo(df, vi);
    VF sum = zero, weight = one;
    for (int k = 0; k < job.octaves; ++k) {
      const OctaveRow& o = job.oct[k];
      Accumulate<kKind>(df, NoiseOctave(df, o, vi, vx, tx, ty), o.amp, offset, gain, sum, weight);
    }
    const VF r = hn::Add(biasAt(x), hn::Mul(sum, scaleAt(x)));
    if (x + N <= job.width) {
      hn::StoreU(r, df, job.out + x);
    } else {
      hn::Store(r, df, tail);
      for (int i = 0; i < job.width - x; ++i) job.out[x + i] = tail[i];
    }
  }
}

void FractalRowImpl(const RowJob& job) {
  // Inverse ridged differs from ridged only in bias/scale.
  if (job.kind == FractalKind::Fbm)
    job.scaleRow ? RowT<FractalKind::Fbm, true, false>(job) : RowT<FractalKind::Fbm, false, false>(job);
  else if (!job.scaleRow)
    RowT<FractalKind::Ridged, false, false>(job);
  else
    job.biasRow ? RowT<FractalKind::Ridged, true, true>(job) : RowT<FractalKind::Ridged, true, false>(job);
}

// out[x] = float(sign * double(amp[x]) / den): each lane's division is IEEE's (correctly rounded), so the
// result is the scalar expression's, whatever the width.
void ScaleRowImpl(const float* amp, int width, double sign, double den, float* out) {
  const hn::ScalableTag<double> dd;
  const hn::Rebind<float, decltype(dd)> dfh;
  const int N = int(hn::Lanes(dd));
  const auto vs = hn::Set(dd, sign), vden = hn::Set(dd, den);
  int x = 0;
  for (; x + N <= width; x += N) {
    const auto a = hn::PromoteTo(dd, hn::LoadU(dfh, amp + x));
    hn::StoreU(hn::DemoteTo(dfh, hn::Div(hn::Mul(vs, a), vden)), dfh, out + x);
  }
  for (; x < width; ++x) out[x] = float(sign * double(amp[x]) / den);
}

const char* TargetNameImpl() { return hwy::TargetName(HWY_TARGET); }

}  // namespace orogen::noise::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <atomic>

namespace orogen::noise {
namespace detail {

HWY_EXPORT(FractalRowImpl);
HWY_EXPORT(ScaleRowImpl);
HWY_EXPORT(TargetNameImpl);

namespace {
std::atomic<bool> gScalarForced{false};
}

bool scalarForced() { return gScalarForced.load(std::memory_order_relaxed); }

void fractalRowSimd(const RowJob& job) { HWY_DYNAMIC_DISPATCH(FractalRowImpl)(job); }
void scaleRowSimd(const float* amp, int width, double sign, double den, float* out) {
  HWY_DYNAMIC_DISPATCH(ScaleRowImpl)(amp, width, sign, den, out);
}

}  // namespace detail

std::vector<std::string> simdTargets() {
  // Listed once, before any forcing (a forced target would hide the others).
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    // SupportedAndGeneratedTargets lists lowest bit first, which is the best target on x86.
    for (int64_t t : hwy::SupportedAndGeneratedTargets()) n.emplace_back(hwy::TargetName(t));
    n.emplace_back("scalar");
    return n;
  }();
  return names;
}

bool forceSimdTarget(std::string_view name) {
  if (name.empty()) {
    detail::gScalarForced = false;
    hwy::SetSupportedTargetsForTest(0);
    hwy::GetChosenTarget().Update(hwy::SupportedTargets());
    return true;
  }
  if (name == "scalar") {
    detail::gScalarForced = true;
    return true;
  }
  hwy::SetSupportedTargetsForTest(0);
  for (int64_t t : hwy::SupportedAndGeneratedTargets()) {
    if (name == hwy::TargetName(t)) {
      detail::gScalarForced = false;
      hwy::SetSupportedTargetsForTest(t);
      hwy::GetChosenTarget().Update(hwy::SupportedTargets());
      return true;
    }
  }
  hwy::GetChosenTarget().Update(hwy::SupportedTargets());
  return false;
}

std::string activeSimdTarget() {
  if (detail::scalarForced()) return "scalar";
  return HWY_DYNAMIC_DISPATCH(detail::TargetNameImpl)();
}

}  // namespace orogen::noise
#endif  // HWY_ONCE
