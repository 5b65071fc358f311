#include "core/erosion/hillslope.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace orogen::erosion {

// The flux law, evaluated per face from the height differences (metres) across (dn) and along (dt4: the
// sum of the two cells' central differences, / 4 to make a one-spacing difference) the face.
struct FaceLaw {
  double dtOverDx2;   // dt / dx^2
  double invScDx2;    // 1 / (Sc dx)^2: r^2 = (dn^2 + dt^2) * invScDx2
  double d;           // D
  double r02;         // r0^2: the law's regular part ends at S0 = r0 Sc
  double f0Dx;        // F(S0) * dx (K = F / S = F dx / (S dx))
  double s0Dx;        // S0 * dx
  double t0;          // T0 = kMaxTangentRatio * D

  // Implicit coefficient a = dt G / dx^2 and explicit flux c = dt (G - K) / dx^2 * dn.
  inline void eval(double dn, double dtan, bool newton, double& a, double& c) const {
    const double n2 = dn * dn, s2 = n2 + dtan * dtan;
    const double r2 = s2 * invScDx2;
    double k, t;
    if (r2 <= r02) {
      const double inv = 1.0 / (1.0 - r2);
      k = d * inv;
      t = k * (1.0 + r2) * inv;
    } else {
      // F = F0 + T0 (S - S0); K = F / S with S dx = sqrt(s2).
      const double sdx = std::sqrt(s2);
      k = (f0Dx + t0 * (sdx - s0Dx)) / sdx;
      t = t0;
    }
    if (!newton) {
      a = dtOverDx2 * k;
      return;
    }
    const double g = s2 > 0.0 ? k + (t - k) * (n2 / s2) : k;
    a = dtOverDx2 * g;
    c = dtOverDx2 * (g - k) * dn;
  }
};

namespace {

FaceLaw makeLaw(const HillslopeParams& p, double dt, double dx) {
  // (1 + r^2) / (1 - r^2)^2 = R with v = 1 - r^2:  R v^2 + v - 2 = 0.
  const double v0 = (-1.0 + std::sqrt(1.0 + 8.0 * kMaxTangentRatio)) / (2.0 * kMaxTangentRatio);
  FaceLaw l{};
  l.dtOverDx2 = dt / (dx * dx);
  l.invScDx2 = 1.0 / (p.criticalSlope * p.criticalSlope * dx * dx);
  l.d = p.diffusivity;
  l.r02 = 1.0 - v0;
  const double s0 = std::sqrt(l.r02) * p.criticalSlope;
  l.s0Dx = s0 * dx;
  l.f0Dx = p.diffusivity * s0 / v0 * dx;
  l.t0 = kMaxTangentRatio * p.diffusivity;
  return l;
}

// A grid line: cells base + k stride, k = 0..n-1 (both ends fixed); face k + 1/2 is stored at cell k's index
// in the face arrays a (dt G / dx^2) and c (explicit flux).
struct Line {
  std::size_t base, stride;
  int n;
  std::size_t at(int k) const { return base + std::size_t(k) * stride; }
};
struct RowLine {  // stride 1
  std::size_t base;
  int n;
  std::size_t at(int k) const { return base + std::size_t(k); }
};

// Backward-Euler tridiagonal solve along a line (Thomas): (1 + a_k-1/2 + a_k+1/2) v_k - a_k-1/2 v_k-1 -
// a_k+1/2 v_k+1 = r_k + c_k-1/2 - c_k+1/2, ends v = r. e overwrites a of the face k - 1/2 once read; r may
// alias v. Returns the outflow into the two ends (height units: times dx^2 for m^3).
template <class L>
double solveLine(const L& l, const double* r, double* v, double* a, const double* c) {
  const int n = l.n;
  const double aFirst = a[l.at(0)], aLast = a[l.at(n - 2)], cFirst = c[l.at(0)], cLast = c[l.at(n - 2)];
  const double rFirst = r[l.at(0)], rLast = r[l.at(n - 1)];
  v[l.at(0)] = rFirst;
  v[l.at(n - 1)] = rLast;
  double dPrev = rFirst, ePrev = 0.0;
  for (int k = 1; k < n - 1; ++k) {
    const std::size_t i = l.at(k), im = l.at(k - 1);
    const double aL = a[im], aR = a[i];
    const double inv = 1.0 / (1.0 + aR + aL * (1.0 - ePrev));
    dPrev = (r[i] + c[im] - c[i] + aL * dPrev) * inv;
    ePrev = aR * inv;
    v[i] = dPrev;
    a[im] = ePrev;
  }
  double next = rLast;
  for (int k = n - 2; k >= 1; --k) {
    next = v[l.at(k)] + a[l.at(k - 1)] * next;
    v[l.at(k)] = next;
  }
  return (aFirst * (v[l.at(1)] - rFirst) - cFirst) + (aLast * (v[l.at(n - 2)] - rLast) + cLast);
}

// Max-principle limiter, used on a line whose Newton solve left the range [lo, hi] of its input r. The
// explicit part (G - K) Sn(old) is anti-diffusive: it can put a right-hand side outside [lo, hi]. Such a
// cell's two faces fall back to Picard (a = dt K / dx^2, no explicit flux), repeated until every right-hand
// side lies in [lo, hi] (each round only adds Picard faces; after kLimiterRounds all of an offending cell's
// faces are set again, Picard). With every right-hand side in range, the tridiagonal M-matrix solve (unit
// row sums, ends in range) gives values within [lo, hi]: no new extrema, sweep by sweep.
constexpr int kLimiterRounds = 8;
template <class L, class Face>
void limitLine(const L& l, const double* r, double lo, double hi, const double* c, const Face& picard) {
  for (int round = 0;; ++round) {
    bool changed = false;
    for (int k = 1; k < l.n - 1; ++k) {
      const double rhs = r[l.at(k)] + c[l.at(k - 1)] - c[l.at(k)];
      if (rhs >= lo && rhs <= hi) continue;
      for (const int f : {k - 1, k})
        if (c[l.at(f)] != 0.0 || round >= kLimiterRounds) {
          picard(l.at(f));  // sets a, and c = 0
          changed = true;
        }
    }
    if (!changed || round > kLimiterRounds) break;
  }
}

template <class L>
bool outside(const L& l, const double* v, double lo, double hi) {
  for (int k = 1; k < l.n - 1; ++k)
    if (v[l.at(k)] < lo || v[l.at(k)] > hi) return true;
  return false;
}

// Row sweep of one interior row (cells o..o+w-1) of the old surface s into u; face arrays a, c.
double sweepRow(const FaceLaw& law, const double* s, double* u, double* a, double* c, std::size_t o, int w) {
  const std::size_t W = std::size_t(w);
  const auto face = [&](std::size_t i, bool newton) {  // face between i and i + 1
    law.eval(s[i + 1] - s[i], 0.25 * (s[i + W] - s[i - W] + s[i + W + 1] - s[i - W + 1]), newton, a[i], c[i]);
    if (!newton) c[i] = 0.0;
  };
  const RowLine l{o, w};
  for (int x = 0; x < w - 1; ++x) face(o + std::size_t(x), true);
  const double out = solveLine(l, s, u, a, c);
  const auto [loIt, hiIt] = std::minmax_element(s + o, s + o + W);
  if (!outside(l, u, *loIt, *hiIt)) return out;
  for (int x = 0; x < w - 1; ++x) face(o + std::size_t(x), true);
  limitLine(l, s, *loIt, *hiIt, c, [&](std::size_t i) { face(i, false); });
  return solveLine(l, s, u, a, c);
}

// Column sweep of the interior columns [x0, x1) (x1 - x0 <= kBlock), in place in u (the row sweep's
// result); a and c hold the y faces' coefficients and explicit fluxes from the old surface s (row y: the
// face y + 1/2). A column whose result leaves its input's range has its input rebuilt from the result (the
// same equations), is limited and solved again on its own.
constexpr int kBlock = 32;
void sweepColumns(const FaceLaw& law, const double* s, double* u, double* a, double* c, int w, int hh, int x0, int x1,
                  double* colOut) {
  const std::size_t W = std::size_t(w);
  double lo[kBlock], hi[kBlock], aTop[kBlock];
  for (int x = x0; x < x1; ++x) {
    lo[x - x0] = hi[x - x0] = u[std::size_t(x)];
    aTop[x - x0] = a[std::size_t(x)];
  }
  for (int y = 1; y < hh; ++y)
    for (int x = x0; x < x1; ++x) {
      const double v = u[std::size_t(y) * W + std::size_t(x)];
      lo[x - x0] = std::min(lo[x - x0], v);
      hi[x - x0] = std::max(hi[x - x0], v);
    }
  for (int y = 1; y < hh - 1; ++y) {
    const std::size_t o = std::size_t(y) * W;
    for (int x = x0; x < x1; ++x) {
      const std::size_t i = o + std::size_t(x);
      const double aL = a[i - W], aR = a[i];
      const double ePrev = y == 1 ? 0.0 : a[i - 2 * W];
      const double rhs = u[i] + c[i - W] - c[i];
      const double inv = 1.0 / (1.0 + aR + aL * (1.0 - ePrev));
      u[i] = (rhs + aL * u[i - W]) * inv;
      a[i - W] = aR * inv;
    }
  }
  for (int y = hh - 2; y >= 1; --y) {
    const std::size_t o = std::size_t(y) * W;
    for (int x = x0; x < x1; ++x) u[o + std::size_t(x)] += a[o - W + std::size_t(x)] * u[o + W + std::size_t(x)];
  }
  const std::size_t last = std::size_t(hh - 2) * W, edge = std::size_t(hh - 1) * W;
  for (int x = x0; x < x1; ++x) {
    const std::size_t X = std::size_t(x);
    colOut[X] = (aTop[x - x0] * (u[W + X] - u[X]) - c[X]) + (a[last + X] * (u[last + X] - u[edge + X]) + c[last + X]);
    const Line l{X, W, hh};
    if (!outside(l, u, lo[x - x0], hi[x - x0])) continue;
    const auto face = [&](std::size_t i, bool newton) {  // the y face below cell i
      law.eval(s[i + W] - s[i], 0.25 * (s[i + 1] - s[i - 1] + s[i + W + 1] - s[i + W - 1]), newton, a[i], c[i]);
      if (!newton) c[i] = 0.0;
    };
    for (int y = 0; y < hh - 1; ++y) face(l.at(y), true);
    double prev = u[X];  // rebuild the input: r_k = (1 + aL + aR) v_k - aL v_k-1 - aR v_k+1 - c_k-1/2 + c_k+1/2
    for (int y = 1; y < hh - 1; ++y) {
      const std::size_t i = l.at(y);
      const double aL = a[i - W], aR = a[i], v = u[i];
      u[i] = (1.0 + aL + aR) * v - aL * prev - aR * u[i + W] - c[i - W] + c[i];
      prev = v;
    }
    limitLine(l, u, lo[x - x0], hi[x - x0], c, [&](std::size_t i) { face(i, false); });
    colOut[X] = solveLine(l, u, u, a, c);
  }
}

constexpr double kCapSlack = 1.0 + 1e-6;  // (on squares) faces within this of the cap are left alone
// relaxSteepFaces() leaves faces within 1 % of the cap: closer, it creeps on (each visit halves an excess).
constexpr double kRelaxSlack = 1.01;

// Which directions of a line are steeper than the caps somewhere: bit 1 for sign +1 (v_k - v_k+1 > cap),
// bit 2 for sign -1. The caps are at least floor2 (on squares), so most faces need no cap.
template <class L, class CapSq>
int steepSigns(const L& l, const double* v, double floor2, const CapSq& capSq) {
  int signs = 0;
  const double pre = floor2 * kCapSlack;
  for (int k = 0; k + 1 < l.n; ++k) {
    const double d = v[l.at(k)] - v[l.at(k + 1)];
    if (d * d > pre && d * d > capSq(k) * kCapSlack) signs |= d > 0.0 ? 1 : 2;
  }
  return signs;
}

// Critical-slope projection of one grid line (cells base + k stride, k = 0..n-1, both ends fixed): the
// mass-conserving L2 projection (isotonic regression, pool-adjacent-violators) onto
// sign (v_k - v_k+1) <= cap_k, i.e. g_k = sign v_k + sum_{j<k} cap_j non-decreasing, clipped to the fixed
// ends' g (which is the bounded projection). Each pooled block becomes a ramp at exactly the cap, within the
// range of its old values (no new extrema). Returns the interior volume lost to the ends (height units).
// Scratch: cum[cell] = sum of caps, sums[cell] = a block's sum of g at its first cell, and the block's link
// (the previous block's first k) in v at its first cell (v_k is consumed once pushed).
template <class L, class CapSq>
double projectLine(const L& l, double* v, double* cum, double* sums, double sign, const CapSq& capSq) {
  const int n = l.n;
  const auto at = [&](int k) { return l.at(k); };
  double before = 0.0;
  for (int k = 1; k < n - 1; ++k) before += v[at(k)];
  const double gLo = sign * v[at(0)];
  double cumK = 0.0, topSum = 0.0;
  int top = -1;
  for (int k = 1; k < n - 1; ++k) {
    cumK += std::sqrt(capSq(k - 1));
    cum[at(k)] = cumK;
    const double g = sign * v[at(k)] + cumK;
    if (top >= 0) sums[at(top)] = topSum;
    v[at(k)] = double(top);
    top = k;
    topSum = g;
    for (;;) {  // pool while the top block's mean is below the previous block's
      const int prev = int(v[at(top)]);
      if (prev < 0) break;
      const double prevSum = sums[at(prev)];
      if (topSum * double(top - prev) >= prevSum * double(k + 1 - top)) break;
      topSum += prevSum;
      top = prev;
    }
  }
  const double gHi = sign * v[at(n - 1)] + cumK + std::sqrt(capSq(n - 2));
  double after = 0.0;
  for (int end = n - 2, p = top; p >= 1;) {
    const int link = int(v[at(p)]);
    const double m = std::min(std::max(topSum / double(end - p + 1), gLo), gHi);
    for (int k = p; k <= end; ++k) {
      v[at(k)] = sign * (m - cum[at(k)]);
      after += v[at(k)];
    }
    end = p - 1;
    p = link;
    if (p >= 1) topSum = sums[at(p)];
  }
  return before - after;
}

// Both directions of one line; returns the volume lost to its ends (height units).
template <class L, class CapSq>
double projectBothWays(const L& l, double* v, double* cum, double* sums, double floor2, const CapSq& capSq) {
  const int signs = steepSigns(l, v, floor2, capSq);
  if (signs == 0) return 0.0;
  double out = (signs & 1) ? projectLine(l, v, cum, sums, 1.0, capSq) : 0.0;
  if ((signs & 2) || ((signs & 1) && (steepSigns(l, v, floor2, capSq) & 2))) out += projectLine(l, v, cum, sums, -1.0, capSq);
  return out;
}

}  // namespace

NonlinearHillslope::NonlinearHillslope(int width, int height, double spacingMetres)
    : w_(std::max(width, 0)), hh_(std::max(height, 0)), dx_(spacingMetres) {
  const std::size_t n = std::size_t(w_) * std::size_t(hh_);
  u_.resize(n);
  a_.resize(n);
  c_.resize(n);
  rowOut_.resize(std::size_t(hh_));
  colOut_.resize(std::size_t(w_));
}

bool NonlinearHillslope::zeroScratch(RowRunner& rows) {
  if (zeroed_) return true;
  const std::size_t W = std::size_t(w_);
  zeroed_ = rows.forRows(hh_, [&](int y0, int y1) {
    const std::size_t a = std::size_t(y0) * W, b = std::size_t(y1) * W;
    for (Scratch* v : {&u_, &a_, &c_}) std::fill(v->begin() + std::ptrdiff_t(a), v->begin() + std::ptrdiff_t(b), 0.0);
  });
  return zeroed_;
}

bool NonlinearHillslope::implicitStep(const FaceLaw& law, const double* s, RowRunner& rows) {
  const int w = w_, hh = hh_;
  const std::size_t W = std::size_t(w);
  double* u = u_.data();
  double* a = a_.data();
  double* c = c_.data();
  // Pass 1, per row y: x faces, Thomas along the row into u; then the row's y faces (between y and y + 1,
  // interior columns) into a, c. Edge rows are copied.
  const bool done = rows.forRows(hh, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const std::size_t o = std::size_t(y) * W;
      if (y == 0 || y == hh - 1) {
        std::copy(s + o, s + o + W, u + o);
        rowOut_[std::size_t(y)] = 0.0;
      } else {
        rowOut_[std::size_t(y)] = sweepRow(law, s, u, a, c, o, w);
      }
      if (y < hh - 1) {
        const double* s0 = s + o;
        const double* sp = s + o + W;
        double* ar = a + o;
        double* cr = c + o;
        ar[0] = cr[0] = ar[w - 1] = cr[w - 1] = 0.0;
        for (int x = 1; x < w - 1; ++x)
          law.eval(sp[x] - s0[x], 0.25 * (s0[x + 1] - s0[x - 1] + sp[x + 1] - sp[x - 1]), true, ar[x], cr[x]);
      }
    }
  });
  if (!done || rows.cancelled()) return false;
  const int blocks = (w - 2 + kBlock - 1) / kBlock;
  return rows.forRows(blocks, [&](int b0, int b1) {
    for (int b = b0; b < b1; ++b) {
      const int x0 = 1 + b * kBlock;
      sweepColumns(law, s, u, a, c, w, hh, x0, std::min(w - 1, x0 + kBlock), colOut_.data());
    }
  }) && !rows.cancelled();
}

// Rows, then columns, each in two colours (odd lines, then even ones): a line's caps read only its
// neighbouring lines, which the other colour owns, so the result does not depend on the order of the tasks.
bool NonlinearHillslope::projectSteepSlopes(double sc, RowRunner& rows) {
  const int w = w_, hh = hh_;
  const std::size_t W = std::size_t(w);
  double* u = u_.data();
  double* cum = a_.data();
  double* sums = c_.data();
  const double cap2 = sc * sc * dx_ * dx_, floor2 = kMinCapFraction * kMinCapFraction * cap2;
  for (const int first : {1, 2}) {
    const int lines = first > hh - 2 ? 0 : (hh - 2 - first) / 2 + 1;
    if (!rows.forRows(lines, [&](int j0, int j1) {
          for (int j = j0; j < j1; ++j) {
            const std::size_t o = std::size_t(first + 2 * j) * W;
            const auto capSq = [&](int x) {  // face x + 1/2 of this row
              const std::size_t i = o + std::size_t(x);
              const double t = 0.25 * (u[i + W] - u[i - W] + u[i + W + 1] - u[i - W + 1]);
              return std::max(cap2 - t * t, floor2);
            };
            rowOut_[std::size_t(first + 2 * j)] += projectBothWays(RowLine{o, w}, u, cum, sums, floor2, capSq);
          }
        }))
      return false;
  }
  for (const int first : {1, 2}) {
    const int lines = first > w - 2 ? 0 : (w - 2 - first) / 2 + 1;
    if (!rows.forRows(lines, [&](int j0, int j1) {
          for (int j = j0; j < j1; ++j) {
            const std::size_t x = std::size_t(first + 2 * j);
            const auto capSq = [&](int y) {  // face y + 1/2 of this column
              const std::size_t i = std::size_t(y) * W + x;
              const double t = 0.25 * (u[i + 1] - u[i - 1] + u[i + W + 1] - u[i + W - 1]);
              return std::max(cap2 - t * t, floor2);
            };
            colOut_[x] += projectBothWays(Line{x, W, hh}, u, cum, sums, floor2, capSq);
          }
        }))
      return false;
  }
  return !rows.cancelled();
}

Status NonlinearHillslope::step(std::span<double> h, const HillslopeParams& p, double dtYears, RowRunner& rows) {
  iterations_ = 0;
  outflow_ = 0.0;
  if (h.size() != u_.size()) return Error::usage("hillslope: the height span does not match the grid");
  if (!(p.diffusivity >= 0.0) || !std::isfinite(p.diffusivity))
    return Error::usage("hillslope: diffusivity must be finite and >= 0").forParameter("diffusivity");
  if (!(p.criticalSlope > 0.0) || !std::isfinite(p.criticalSlope))
    return Error::usage("hillslope: critical slope must be finite and > 0").forParameter("critical_slope");
  if (!(dtYears >= 0.0) || !std::isfinite(dtYears)) return Error::usage("hillslope: time step must be finite and >= 0");
  if (!(dx_ > 0.0) || !std::isfinite(dx_)) return Error::usage("hillslope: spacing must be finite and > 0");
  if (rows.cancelled()) return Error::cancelled();
  const int w = w_, hh = hh_;
  if (w < 3 || hh < 3 || dtYears == 0.0 || p.diffusivity == 0.0) return {};
  if (!zeroScratch(rows)) return Error::cancelled();
  const std::size_t W = std::size_t(w);
  if (!implicitStep(makeLaw(p, dtYears, dx_), h.data(), rows)) return Error::cancelled();
  if (!projectSteepSlopes(p.criticalSlope, rows)) return Error::cancelled();

  // Copy the interior into h (complete even if a cancel arrives now: h is either unchanged or stepped).
  const double* u = u_.data();
  const auto copyRows = [&](int y0, int y1) {
    for (int y = std::max(y0, 1); y < std::min(y1, hh - 1); ++y) {
      const std::size_t o = std::size_t(y) * W;
      std::copy(u + o + 1, u + o + W - 1, h.data() + o + 1);
    }
  };
  if (!rows.forRows(hh, copyRows)) copyRows(0, hh);

  outflow_ = sumOutflow();
  iterations_ = 1;
  return {};
}

double NonlinearHillslope::sumOutflow() {
  double out = 0.0;
  for (int y = 0; y < hh_; ++y) out += rowOut_[std::size_t(y)];
  colOut_[0] = colOut_[std::size_t(w_) - 1] = 0.0;
  for (int x = 0; x < w_; ++x) out += colOut_[std::size_t(x)];
  return out * dx_ * dx_;
}

Result<std::size_t> NonlinearHillslope::relaxSteepFaces(std::span<double> h, double criticalSlope,
                                                        std::size_t maxVisits, RowRunner& rows) {
  outflow_ = 0.0;
  if (h.size() != u_.size()) return Error::usage("hillslope: the height span does not match the grid");
  if (!(criticalSlope > 0.0) || !std::isfinite(criticalSlope))
    return Error::usage("hillslope: critical slope must be finite and > 0").forParameter("critical_slope");
  const int w = w_, hh = hh_;
  if (w < 3 || hh < 3) return std::size_t(0);
  if (!zeroScratch(rows)) return Error::cancelled();
  const std::size_t W = std::size_t(w);
  const double cap = criticalSlope * dx_, limit = cap * kRelaxSlack;
  const auto interior = [&](std::size_t i) {
    const std::size_t x = i % W, y = i / W;
    return x > 0 && y > 0 && x + 1 < W && y + 1 < std::size_t(hh);
  };
  // A cell is steep if a face to a 4-neighbour drops more than the cap, either way (interior cells only).
  const auto steep = [&](std::size_t i) {
    const double v = h[i];
    for (const std::size_t n : {i - W, i - 1, i + 1, i + W})
      if (std::abs(v - h[n]) > limit && interior(n)) return true;
    return false;
  };
  // The worklist: a ring of cell indices in c_ (each cell at most once in it: a_ marks queued cells with 1.0), so
  // the relaxation allocates nothing. The first scan marks the steep cells in parallel; they join in row order.
  double* queued = a_.data();
  double* ring = c_.data();
  const std::size_t capacity = c_.size();
  if (!rows.forRows(hh, [&](int y0, int y1) {
        for (int y = std::max(y0, 1); y < std::min(y1, hh - 1); ++y)
          for (int x = 1; x < w - 1; ++x) {
            const std::size_t i = std::size_t(y) * W + std::size_t(x);
            queued[i] = steep(i) ? 1.0 : 0.0;
          }
      }))
    return Error::cancelled();
  std::size_t head = 0, size = 0;
  for (int y = 1; y < hh - 1; ++y)
    for (int x = 1; x < w - 1; ++x) {
      const std::size_t i = std::size_t(y) * W + std::size_t(x);
      if (queued[i] != 0.0) ring[size++] = double(i);
    }
  const auto push = [&](std::size_t i) {
    if (!interior(i) || queued[i] != 0.0) return;
    queued[i] = 1.0;
    ring[(head + size++) % capacity] = double(i);
  };
  for (std::size_t visits = 0; size > 0 && visits < maxVisits; ++visits) {
    if ((visits & 0xffff) == 0 && rows.cancelled()) return Error::cancelled();
    const std::size_t i = std::size_t(ring[head]);
    head = (head + 1) % capacity;
    --size;
    queued[i] = 0.0;
    for (const std::size_t n : {i - W, i - 1, i + 1, i + W}) {
      const double d = h[i] - h[n];
      if (std::abs(d) <= limit) continue;
      if (!interior(n)) continue;  // a fixed edge would feed its neighbour without end: the caller moves edges
      const std::size_t hi = d > 0.0 ? i : n, lo = d > 0.0 ? n : i;
      const double excess = std::abs(d) - cap;
      h[hi] -= 0.5 * excess;
      h[lo] += 0.5 * excess;
      push(hi);  // a visit looks at all four faces of the cell: its changed neighbours' too
      push(lo);
    }
  }
  std::size_t left = 0;
  for (std::size_t k = 0; k < size; ++k)
    if (steep(std::size_t(ring[(head + k) % capacity]))) ++left;
  return left;
}

}  // namespace orogen::erosion
