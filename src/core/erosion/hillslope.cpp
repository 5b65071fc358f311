#include "core/erosion/hillslope.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace orogen::erosion {
namespace {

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
  inline void eval(double dn, double dtan, double& a, double& c) const {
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
    const double g = s2 > 0.0 ? k + (t - k) * (n2 / s2) : k;
    a = dtOverDx2 * g;
    c = dtOverDx2 * (g - k) * dn;
  }
};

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
  const FaceLaw law = makeLaw(p, dtYears, dx_);
  const std::size_t W = std::size_t(w);
  const double* src = h.data();
  double* u = u_.data();
  double* a = a_.data();
  double* c = c_.data();

  // Pass 1, per row y: x faces (a, c of the row), Thomas along the row into u; then the row's y faces
  // (between y and y + 1, interior columns) into a, c. Row 0 only computes its y faces.
  rows.forRows(hh, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const std::size_t o = std::size_t(y) * W;
      if (y == 0 || y == hh - 1) {
        std::copy(src + o, src + o + W, u + o);
        rowOut_[std::size_t(y)] = 0.0;
      } else {
        const double* hm = src + o - W;
        const double* h0 = src + o;
        const double* hp = src + o + W;
        double* ar = a + o;
        double* cr = c + o;
        for (int x = 0; x < w - 1; ++x)  // face x + 1/2
          law.eval(h0[x + 1] - h0[x], 0.25 * (hp[x] - hm[x] + hp[x + 1] - hm[x + 1]), ar[x], cr[x]);
        const double aFirst = ar[0], cFirst = cr[0];
        // Forward sweep: d' into u, e into cr[x - 1] (no longer needed once cell x has its right-hand side).
        double* ur = u + o;
        ur[0] = h0[0];
        ur[w - 1] = h0[w - 1];
        double dPrev = h0[0], ePrev = 0.0;
        for (int x = 1; x < w - 1; ++x) {
          const double aL = ar[x - 1], aR = ar[x];
          const double rhs = h0[x] + cr[x - 1] - cr[x];
          const double inv = 1.0 / (1.0 + aR + aL * (1.0 - ePrev));
          dPrev = (rhs + aL * dPrev) * inv;
          ePrev = aR * inv;
          ur[x] = dPrev;
          cr[x - 1] = ePrev;
        }
        const double aLast = ar[w - 2], cLast = cr[w - 2];
        double next = h0[w - 1];
        for (int x = w - 2; x >= 1; --x) {
          next = ur[x] + cr[x - 1] * next;
          ur[x] = next;
        }
        rowOut_[std::size_t(y)] = (aFirst * (ur[1] - h0[0]) - cFirst) + (aLast * (ur[w - 2] - h0[w - 1]) + cLast);
      }
      if (y < hh - 1) {  // y faces y + 1/2 of the interior columns (edge columns: unused)
        const double* h0 = src + o;
        const double* hp = src + o + W;
        double* ar = a + o;
        double* cr = c + o;
        ar[0] = cr[0] = ar[w - 1] = cr[w - 1] = 0.0;
        for (int x = 1; x < w - 1; ++x)
          law.eval(hp[x] - h0[x], 0.25 * (h0[x + 1] - h0[x - 1] + hp[x + 1] - hp[x - 1]), ar[x], cr[x]);
      }
    }
  });
  if (rows.cancelled()) return Error::cancelled();

  // Pass 2, per block of columns: Thomas down each column, in place in u (d' then the result); e into
  // a[y - 1] once row y has read it. The y faces' explicit fluxes c stay put.
  constexpr int kBlock = 32;
  const int blocks = (w - 2 + kBlock - 1) / kBlock;
  rows.forRows(blocks, [&](int b0, int b1) {
    for (int b = b0; b < b1; ++b) {
      const int x0 = 1 + b * kBlock, x1 = std::min(w - 1, x0 + kBlock);
      double aTop[kBlock];
      for (int x = x0; x < x1; ++x) aTop[x - x0] = a[std::size_t(x)];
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
        colOut_[X] = (aTop[x - x0] * (u[W + X] - u[X]) - c[X]) + (a[last + X] * (u[last + X] - u[edge + X]) + c[last + X]);
      }
    }
  });
  if (rows.cancelled()) return Error::cancelled();

  // Copy the interior into h (complete even if a cancel arrives now: h is either unchanged or stepped).
  const auto copyRows = [&](int y0, int y1) {
    for (int y = std::max(y0, 1); y < std::min(y1, hh - 1); ++y) {
      const std::size_t o = std::size_t(y) * W;
      std::copy(u + o + 1, u + o + W - 1, h.data() + o + 1);
    }
  };
  if (!rows.forRows(hh, copyRows)) copyRows(0, hh);

  double out = 0.0;
  for (int y = 0; y < hh; ++y) out += rowOut_[std::size_t(y)];
  colOut_[0] = colOut_[W - 1] = 0.0;
  for (int x = 0; x < w; ++x) out += colOut_[std::size_t(x)];
  outflow_ = out * dx_ * dx_;
  iterations_ = 1;
  return {};
}

}  // namespace orogen::erosion
