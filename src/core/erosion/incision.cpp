#include "core/erosion/incision.hpp"

#include <algorithm>
#include <cmath>

namespace orogen::erosion {
namespace {
constexpr double kFillMetres = 1e-6;   // a filled cell sits this far above its receiver
constexpr double kNewtonTol = 1e-6;    // metres
constexpr std::size_t kLut = kIncisionLut;
constexpr std::int32_t kAhead = 32;    // the stack is known: fetch the heights this many cells ahead
}  // namespace

// Drainage area then implicit incision over stack[b, e) (complete outlet trees). Everything a cell needs of
// its receiver (drainage, new height) is kept in stack order, where the receiver sits a few entries
// earlier: the only scattered access is the cell's own height. Plain locals so the hot loops keep
// everything in registers.
void inciseTrees(const Incision& job, std::int32_t b, std::int32_t e, const RowRunner& rows) {
  // A chunk can hold a basin of a quarter of the map: look for a cancel every 64k cells (the result of a
  // cancelled step is thrown away).
  double* const h = job.h;
  double* const hs = job.hs;
  std::uint32_t* const a = job.a;
  const std::int32_t* const st = job.st;
  const std::int32_t* const rp = job.rp;
  std::fill(a + b, a + e, 0u);
  for (std::int32_t k = e - 1; k >= b; --k) {  // donors (later in the stack) have added theirs already
    if (((e - k) & 0xFFFF) == 0 && rows.cancelled()) return;
    const std::uint32_t ak = a[k] + 1;
    a[k] = ak;
    if (rp[k] != k) a[rp[k]] += ak;
  }
  if (!job.erode) return;
  const double* const lut = job.lut;
  const double fOrth = job.fOrth, fDiag = job.fDiag, m = job.m, nExp = job.n;
  const std::int32_t w = job.w;
  const auto factor = [&](std::int32_t k, std::int32_t i, std::int32_t r) {
    const std::int32_t d = r - i;
    const bool orth = d == 1 || d == -1 || d == w || d == -w;
    const std::uint32_t cnt = a[k];
    const double am = cnt < kLut ? lut[cnt] : std::pow(std::max(double(cnt), job.minCells), m);
    return (orth ? fOrth : fDiag) * am;
  };
  if (job.linear) {
    for (std::int32_t k = b; k < e; ++k) {
      if (((k - b) & 0xFFFF) == 0xFFFF && rows.cancelled()) return;
      if (k + kAhead < e) __builtin_prefetch(h + st[k + kAhead], 1);
      const std::int32_t i = st[k];
      const std::int32_t q = rp[k];
      const double h0 = h[i];
      if (q == k) {
        hs[k] = h0;
        continue;
      }
      // F and 1 / (1 + F) do not depend on the receiver: the division stays off the dependency chain
      // that runs down the stack (h[i] needs h[r], computed just before).
      const double f = factor(k, i, st[q]);
      const double inv = 1.0 / (1.0 + f);
      const double hr = hs[q];
      const double v = h0 <= hr ? hr + kFillMetres  // on a carved path inside a depression: fill
                                : (h0 + f * hr) * inv;
      hs[k] = v;
      h[i] = v;
    }
    return;
  }
  for (std::int32_t k = b; k < e; ++k) {
    if (((k - b) & 0xFFFF) == 0xFFFF && rows.cancelled()) return;
    if (k + kAhead < e) __builtin_prefetch(h + st[k + kAhead], 1);
    const std::int32_t i = st[k];
    const std::int32_t q = rp[k];
    const double h0 = h[i];
    if (q == k) {
      hs[k] = h0;
      continue;
    }
    const double hr = hs[q];
    double v;
    if (h0 <= hr) {
      v = hr + kFillMetres;
    } else {
      const double f = factor(k, i, st[q]);
      const double d0 = h0 - hr;
      double dk = d0;
      for (int it = 0; it < 50; ++it) {
        const double fd = f * std::pow(dk, nExp);
        const double res = dk + fd - d0;
        if (std::abs(res) <= kNewtonTol) break;
        const double next = dk - res / (1.0 + nExp * fd / dk);
        dk = next > 0.0 ? next : 0.5 * dk;
      }
      v = hr + dk;
    }
    hs[k] = v;
    h[i] = v;
  }
}


}  // namespace orogen::erosion

namespace orogen::erosion {
namespace {

// One receivers-first height pass of erosion-deposition: h* + G qin / count in place of h*. Reads qin and
// zeroes it (the flux pass sums into it again). Returns the largest |change| of hs (first pass: meaningless).
double depositionHeights(const Incision& job, double g, const double* ht, double* qin, std::int32_t b,
                         std::int32_t e, const RowRunner& rows) {
  double* const hs = job.hs;
  const std::uint32_t* const a = job.a;
  const std::int32_t* const st = job.st;
  const std::int32_t* const rp = job.rp;
  const double* const lut = job.lut;
  const double fOrth = job.fOrth, fDiag = job.fDiag, m = job.m, nExp = job.n;
  const std::int32_t w = job.w;
  const bool linear = job.linear, erode = job.erode;
  double change = 0.0;
  for (std::int32_t k = b; k < e; ++k) {
    if (((k - b) & 0xFFFF) == 0xFFFF && rows.cancelled()) return 0.0;
    const std::int32_t q = rp[k];
    const double sediment = qin[k];
    qin[k] = 0.0;
    if (q == k) {
      hs[k] = ht[k];
      continue;
    }
    const std::uint32_t cnt = a[k];
    // Never more laid down than arrives (G / count <= 1), so the flux passed on stays >= 0.
    const double e0 = ht[k] + sediment * std::min(g / double(cnt), 1.0);
    const double hr = hs[q];
    double v;
    if (e0 <= hr) {  // the fill rule of inciseTrees
      v = hr + kFillMetres;
    } else if (!erode) {
      v = e0;
    } else {
      const std::int32_t d = st[q] - st[k];
      const bool orth = d == 1 || d == -1 || d == w || d == -w;
      const double am = cnt < kLut ? lut[cnt] : std::pow(std::max(double(cnt), job.minCells), m);
      const double f = (orth ? fOrth : fDiag) * am;
      if (linear) {
        v = (e0 + f * hr) * (1.0 / (1.0 + f));  // as inciseTrees: G -> 0 gives its bits
      } else {
        const double d0 = e0 - hr;
        double dk = d0;
        for (int it = 0; it < 50; ++it) {
          const double fd = f * std::pow(dk, nExp);
          const double res = dk + fd - d0;
          if (std::abs(res) <= kNewtonTol) break;
          const double next = dk - res / (1.0 + nExp * fd / dk);
          dk = next > 0.0 ? next : 0.5 * dk;
        }
        v = hr + dk;
      }
    }
    change = std::max(change, std::abs(v - hs[k]));
    hs[k] = v;
  }
  return change;
}

// Donors-first sediment pass: each cell passes on what reached it plus its net loss to its receiver. A cell
// the fill rule raised above what reached it passes on less than 0: the fill is paid for by the sediment
// downstream, so eroded = deposited + out. qin is zero on entry. Returns what reached the chunk's outlets (metres x cells).
double depositionFlux(const Incision& job, const double* ht, double* qin, std::int32_t b, std::int32_t e,
                      const RowRunner& rows) {
  const double* const hs = job.hs;
  const std::int32_t* const rp = job.rp;
  double out = 0.0;
  for (std::int32_t k = e - 1; k >= b; --k) {
    if (((e - k) & 0xFFFF) == 0 && rows.cancelled()) return 0.0;
    const std::int32_t q = rp[k];
    if (q == k) {
      out += qin[k];
      continue;
    }
    qin[q] += qin[k] + (ht[k] - hs[k]);
  }
  return out;
}

}  // namespace

void depositTrees(const Incision& job, const Deposition& dep, int c, std::int32_t b, std::int32_t e,
                  const RowRunner& rows) {
  double* const h = job.h;
  std::uint32_t* const a = job.a;
  const std::int32_t* const st = job.st;
  const std::int32_t* const rp = job.rp;
  double* const ht = dep.scratch->ht.data();
  double* const qin = dep.scratch->qin.data();
  std::fill(a + b, a + e, 0u);
  for (std::int32_t k = e - 1; k >= b; --k) {  // drainage counts, as inciseTrees
    if (((e - k) & 0xFFFF) == 0 && rows.cancelled()) return;
    const std::uint32_t ak = a[k] + 1;
    a[k] = ak;
    if (rp[k] != k) a[rp[k]] += ak;
  }
  for (std::int32_t k = b; k < e; ++k) {
    if (k + kAhead < e) __builtin_prefetch(h + st[k + kAhead], 0);
    ht[k] = h[st[k]];
    qin[k] = 0.0;
  }
  int passes = 1;
  double out = 0.0;
  depositionHeights(job, dep.g, ht, qin, b, e, rows);  // Qs = 0: detachment-limited
  while (passes < kDepositionMaxIterations) {
    out = depositionFlux(job, ht, qin, b, e, rows);
    ++passes;
    const double change = depositionHeights(job, dep.g, ht, qin, b, e, rows);
    if (rows.cancelled()) return;
    if (change < kDepositionTolMetres) break;
  }
  for (std::int32_t k = b; k < e; ++k) {
    if (k + kAhead < e) __builtin_prefetch(h + st[k + kAhead], 1);
    h[st[k]] = job.hs[k];
  }
  dep.scratch->iterations[std::size_t(c)] = passes;
  dep.scratch->out[std::size_t(c)] = out;
}

}  // namespace orogen::erosion
