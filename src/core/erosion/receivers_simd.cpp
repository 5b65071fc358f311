// Highway implementation of receiversRow (see receivers_simd.hpp).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/erosion/receivers_simd.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "core/erosion/receivers_simd.hpp"

#include <algorithm>
#include <type_traits>

HWY_BEFORE_NAMESPACE();
namespace orogen::erosion::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Heights as double lanes: double loaded as is, float promoted lane by lane (the scalar rule's exact double
// subtractions).
template <class D, class T>
HWY_INLINE hn::Vec<D> LoadDoubles(D d, const T* p) {
  if constexpr (std::is_same_v<T, double>) {
    return hn::LoadU(d, p);
  } else {
    return hn::PromoteTo(d, hn::LoadU(hn::Rebind<float, D>(), p));
  }
}

// T: double or float (LoadDoubles).
template <class T>
std::int32_t ReceiversRowT(const T* h, int w, int y, std::int32_t* rcv) {
  constexpr double kInvSqrt2 = 0.70710678118654752440;
  const std::int32_t off[8] = {-w, w, -1, 1, -w - 1, -w + 1, w - 1, w + 1};
  const std::int32_t base = std::int32_t(y) * w;
  std::int32_t pits = 0;
  int x = 1;
  const hn::ScalableTag<double> d;
  const int N = int(hn::Lanes(d));
  HWY_ALIGN double chosen[HWY_MAX_BYTES / sizeof(double)];
  const auto zero = hn::Zero(d), invSqrt2 = hn::Set(d, kInvSqrt2);
  const auto load = [&](const T* p) { return LoadDoubles(d, p); };
  for (; x + N <= w - 1; x += N) {
    const std::int32_t i = base + x;
    const auto hi = load(h + i);
    auto best = zero;
    auto bestOff = zero;  // offsets are small integers: exact in a double
    for (int k = 0; k < 8; ++k) {
      const auto drop = hn::Sub(hi, load(h + i + off[k]));
      const auto s = k < 4 ? drop : hn::Mul(drop, invSqrt2);
      const auto better = hn::Gt(s, best);
      best = hn::IfThenElse(better, s, best);
      bestOff = hn::IfThenElse(better, hn::Set(d, double(off[k])), bestOff);
    }
    hn::Store(bestOff, d, chosen);
    for (int j = 0; j < N; ++j) {
      const std::int32_t o = std::int32_t(chosen[j]);
      rcv[i + j] = i + j + o;
      pits += o == 0 ? 1 : 0;
    }
  }
  for (; x < w - 1; ++x) {  // the same rule, scalar
    const std::int32_t i = base + x;
    const double hi = double(h[i]);
    double best = 0.0;
    std::int32_t r = i;
    for (int k = 0; k < 8; ++k) {
      const double drop = hi - double(h[i + off[k]]);
      const double s = k < 4 ? drop : drop * kInvSqrt2;
      const bool better = s > best;
      best = better ? s : best;
      r = better ? i + off[k] : r;
    }
    rcv[i] = r;
    pits += r == i ? 1 : 0;
  }
  return pits;
}

// Randomised receivers, slope^1 weights (flow_routing.hpp): weights w_k = max(slope_k, 0) (NaN: 0), cumulative
// c_k in neighbour order, pick = min(#{k: c_k <= u * c_7}, last k with w_k > 0); no weight: the cell itself.
template <class T>
std::int32_t RandomReceiversRowT(const T* h, int w, int y, const double* u, std::int32_t* rcv) {
  constexpr double kInvSqrt2 = 0.70710678118654752440;
  const std::int32_t off[9] = {-w, w, -1, 1, -w - 1, -w + 1, w - 1, w + 1, 0};  // 8: no lower neighbour
  const std::int32_t base = std::int32_t(y) * w;
  std::int32_t pits = 0;
  int x = 1;
  const hn::ScalableTag<double> d;
  const int N = int(hn::Lanes(d));
  HWY_ALIGN double chosen[HWY_MAX_BYTES / sizeof(double)];
  HWY_ALIGN double cum[8 * HWY_MAX_BYTES / sizeof(double)];  // cumulative weights, one vector per neighbour
  const auto zero = hn::Zero(d), invSqrt2 = hn::Set(d, kInvSqrt2), one = hn::Set(d, 1.0), none = hn::Set(d, 8.0);
  const auto load = [&](const T* p) { return LoadDoubles(d, p); };
  for (; x + N <= w - 1; x += N) {
    const std::int32_t i = base + x;
    const auto hi = load(h + i);
    auto acc = zero, last = zero;
    for (int k = 0; k < 8; ++k) {
      const auto drop = hn::Sub(hi, load(h + i + off[k]));
      const auto s = k < 4 ? drop : hn::Mul(drop, invSqrt2);
      const auto lower = hn::Gt(s, zero);
      acc = hn::Add(acc, hn::IfThenElseZero(lower, s));
      hn::Store(acc, d, cum + k * N);
      last = hn::IfThenElse(lower, hn::Set(d, double(k)), last);
    }
    const auto target = hn::Mul(hn::LoadU(d, u + x), acc);
    auto count = zero;
    for (int k = 0; k < 8; ++k)
      count = hn::Add(count, hn::IfThenElseZero(hn::Le(hn::Load(d, cum + k * N), target), one));
    const auto pick = hn::IfThenElse(hn::Gt(acc, zero), hn::Min(count, last), none);
    hn::Store(pick, d, chosen);
    for (int j = 0; j < N; ++j) {
      const int k = int(chosen[j]);
      rcv[i + j] = i + j + off[k];
      pits += k == 8 ? 1 : 0;
    }
  }
  for (; x < w - 1; ++x) {  // the same rule, scalar
    const std::int32_t i = base + x;
    const double hi = double(h[i]);
    double c[8], acc = 0.0;
    int last = 0;
    for (int k = 0; k < 8; ++k) {
      const double drop = hi - double(h[i + off[k]]);
      const double s = k < 4 ? drop : drop * kInvSqrt2;
      const bool lower = s > 0.0;
      acc += lower ? s : 0.0;
      c[k] = acc;
      last = lower ? k : last;
    }
    const double target = u[x] * acc;
    int count = 0;
    for (int k = 0; k < 8; ++k) count += c[k] <= target ? 1 : 0;
    const int k = acc > 0.0 ? std::min(count, last) : 8;
    rcv[i] = i + off[k];
    pits += k == 8 ? 1 : 0;
  }
  return pits;
}

std::int32_t RandomReceiversRow(const double* h, int w, int y, const double* u, std::int32_t* rcv) {
  return RandomReceiversRowT(h, w, y, u, rcv);
}
std::int32_t RandomReceiversRowF(const float* h, int w, int y, const double* u, std::int32_t* rcv) {
  return RandomReceiversRowT(h, w, y, u, rcv);
}

std::int32_t ReceiversRow(const double* h, int w, int y, std::int32_t* rcv) { return ReceiversRowT(h, w, y, rcv); }
std::int32_t ReceiversRowF(const float* h, int w, int y, std::int32_t* rcv) { return ReceiversRowT(h, w, y, rcv); }

}  // namespace orogen::erosion::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace orogen::erosion {
HWY_EXPORT(ReceiversRow);
HWY_EXPORT(ReceiversRowF);
HWY_EXPORT(RandomReceiversRow);
HWY_EXPORT(RandomReceiversRowF);

std::int32_t randomReceiversRow(const double* h, int w, int y, const double* u, std::int32_t* rcv) {
  return HWY_DYNAMIC_DISPATCH(RandomReceiversRow)(h, w, y, u, rcv);
}

std::int32_t randomReceiversRow(const float* h, int w, int y, const double* u, std::int32_t* rcv) {
  return HWY_DYNAMIC_DISPATCH(RandomReceiversRowF)(h, w, y, u, rcv);
}

std::int32_t receiversRow(const double* h, int w, int y, std::int32_t* rcv) {
  return HWY_DYNAMIC_DISPATCH(ReceiversRow)(h, w, y, rcv);
}

std::int32_t receiversRow(const float* h, int w, int y, std::int32_t* rcv) {
  return HWY_DYNAMIC_DISPATCH(ReceiversRowF)(h, w, y, rcv);
}

}  // namespace orogen::erosion
#endif  // HWY_ONCE
