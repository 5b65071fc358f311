#include "core/erosion/incision.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace orogen::erosion {
namespace {
constexpr double kFillMetres = 1e-6;   // a filled cell sits this far above its receiver
constexpr double kNewtonTol = 1e-6;    // metres
constexpr std::size_t kLut = kIncisionLut;
constexpr std::int32_t kAhead = 32;    // the stack is known: fetch the heights this many cells ahead

// F = K dt A^m / L^n of a cell: the job's constants copied into a local, so the hot loops keep them in
// registers (writes through the height pointers cannot alias them).
struct Factor {
  const std::uint32_t* a;  // drainage cells in stack order
  const double* lut;
  double minCells, fOrth, fDiag, m;
  std::int32_t w;
  explicit Factor(const Incision& job)
      : a(job.a), lut(job.lut), minCells(job.minCells), fOrth(job.fOrth), fDiag(job.fDiag), m(job.m), w(job.w) {}
  // Stack entry k, grid cell i, draining to grid cell r.
  double operator()(std::int32_t k, std::int32_t i, std::int32_t r) const {
    const std::int32_t d = r - i;
    const bool orth = d == 1 || d == -1 || d == w || d == -w;
    const std::uint32_t cnt = a[k];
    const double am = cnt < kLut ? lut[cnt] : std::pow(std::max(double(cnt), minCells), m);
    return (orth ? fOrth : fDiag) * am;
  }
};

// The drop d to the receiver solving d + F d^n = d0 (n != 1): Newton iterations to |residual| <= kNewtonTol.
double newtonDrop(double f, double d0, double n) {
  double dk = d0;
  for (int it = 0; it < 50; ++it) {
    const double fd = f * std::pow(dk, n);
    const double res = dk + fd - d0;
    if (std::abs(res) <= kNewtonTol) break;
    const double next = dk - res / (1.0 + n * fd / dk);
    dk = next > 0.0 ? next : 0.5 * dk;
  }
  return dk;
}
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
  const Factor factor(job);
  const double nExp = job.n;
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
      v = hr + newtonDrop(factor(k, i, st[q]), h0 - hr, nExp);
    }
    hs[k] = v;
    h[i] = v;
  }
}

namespace {

// One receivers-first height pass of erosion-deposition: h* + G qin / count in place of h*. Reads qin and
// zeroes it (the flux pass sums into it again). Returns the largest |change| of hs (first pass: meaningless).
double depositionHeights(const Incision& job, double g, const double* ht, double* qin, std::int32_t b,
                         std::int32_t e, const RowRunner& rows) {
  double* const hs = job.hs;
  const std::uint32_t* const a = job.a;
  const std::int32_t* const st = job.st;
  const std::int32_t* const rp = job.rp;
  const Factor factor(job);
  const double nExp = job.n;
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
      const double f = factor(k, st[k], st[q]);
      v = linear ? (e0 + f * hr) * (1.0 / (1.0 + f))  // as inciseTrees: G -> 0 gives its bits
                 : hr + newtonDrop(f, e0 - hr, nExp);
    }
    change = std::max(change, std::abs(v - hs[k]));
    hs[k] = v;
  }
  return change;
}

// Donors-first sediment pass: each cell passes on what reached it plus its net loss to its receiver. A cell
// the fill rule raised above what reached it passes on less than 0: the fill is paid for by the sediment
// downstream, so eroded = deposited + out. qin is zero on entry.
void depositionFlux(const Incision& job, const double* ht, double* qin, std::int32_t b, std::int32_t e,
                      const RowRunner& rows) {
  const double* const hs = job.hs;
  const std::int32_t* const rp = job.rp;
  for (std::int32_t k = e - 1; k >= b; --k) {
    if (((e - k) & 0xFFFF) == 0 && rows.cancelled()) return;
    const std::int32_t q = rp[k];
    if (q != k) qin[q] += qin[k] + (ht[k] - hs[k]);
  }
}

// F of cell k draining to stack entry q (0 without erosion), as inciseTrees computes it.
inline double incisionFactor(const Incision& job, std::int32_t k, std::int32_t q) {
  return job.erode ? Factor(job)(k, job.st[k], job.st[q]) : 0.0;
}

// Affine pass (n == 1), donors first. With qin = qc + qd h (qc, qd summed from the donors' outgoing fluxes)
// a cell solves to h = alpha + beta h_receiver, alpha = (h* + c qc) / (1 + F - c qd), beta = F / (1 + F - c qd)
// (filled: alpha = kFillMetres, beta = 1), and passes on qin + h* - h = (qc + h* + (qd - 1) alpha) +
// (qd - 1) beta h_receiver. Leaves P = h* + c qc in qc and c qd in dq for the substitution. qc and dq are zero on
// entry. First: also the drainage counts (job.a, zero on entry), the stack-order copy of h* and the guess of
// the filled set (the cells filled last step, by grid index).
template <bool First>
void depositionAffine(const Incision& job, double g, DepositionScratch& s, std::int32_t b, std::int32_t e,
                      const RowRunner& rows) {
  const double* const h = job.h;
  std::uint32_t* const a = job.a;
  const std::int32_t* const st = job.st;
  const std::int32_t* const rp = job.rp;
  double* const ht = s.ht.data();
  double* const qc = s.qin.data();
  double* const dq = s.dq.data();
  std::uint8_t* const filled = s.filled.data();
  const std::uint8_t* const lastFilled = s.filledGrid.data();
  for (std::int32_t k = e - 1; k >= b; --k) {
    if (((e - k) & 0xFFFF) == 0 && rows.cancelled()) return;
    const std::int32_t q = rp[k];
    if constexpr (First) {
      if (k - kAhead >= b) {
        __builtin_prefetch(h + st[k - kAhead], 0);
        __builtin_prefetch(lastFilled + st[k - kAhead], 0);
      }
      const std::uint32_t ak = a[k] + 1;
      a[k] = ak;
      if (q != k) a[q] += ak;
      ht[k] = h[st[k]];
      filled[k] = q != k && lastFilled[st[k]];
    }
    if (q == k) continue;
    const double c = std::min(g / double(a[k]), 1.0);
    const double gk = qc[k], dk = dq[k];
    const double p = ht[k] + c * gk, cd = c * dk;
    double alpha = kFillMetres, beta = 1.0;
    if (!filled[k]) {
      const double f = incisionFactor(job, k, q);
      const double inv = 1.0 / (1.0 + f - cd);
      alpha = p * inv;
      beta = f * inv;
    }
    qc[q] += gk + ht[k] + (dk - 1.0) * alpha;
    dq[q] += (dk - 1.0) * beta;
    qc[k] = p;
    dq[k] = cd;
  }
}

struct Substituted {
  double bound;   // about the most a height is off for the cells found on the other side of the fill rule
  double change;  // largest |change| of hs (first pass: meaningless)
  double out;     // what the chunk lost (= what left through its outlets), metres x cells
};

// Substitution (n == 1), receivers first: h = (P + F h_r) / (1 + F - c qd), or h_r + kFillMetres where
// P + c qd h_r (h* + c qin at h = h_r) is not above h_r; writes job.h and the filled set (stack and grid
// order). The arithmetic of inciseTrees when c qc and c qd vanish (G -> 0 gives its bits). Zeroes qc, dq.
// A cell found on the other side of the fill rule than its affine pass assumed passes on a flux off by
// (1 - qd) |h_fill - h_linear| (at the final h_r); that moves its receiver by c_r / (1 + F_r - c_r qd_r)
// times as much at most, and every height downstream (c falls downstream) or upstream of there (beta <= 1)
// by no more: bound sums that over such cells (to first order: not what further cells crossing adds).
Substituted depositionSubstitute(const Incision& job, double g, DepositionScratch& s, std::int32_t b,
                                 std::int32_t e, const RowRunner& rows) {
  double* const h = job.h;
  double* const hs = job.hs;
  const std::uint32_t* const a = job.a;
  const std::int32_t* const st = job.st;
  const std::int32_t* const rp = job.rp;
  const double* const ht = s.ht.data();
  double* const qc = s.qin.data();
  double* const dq = s.dq.data();
  std::uint8_t* const filled = s.filled.data();
  std::uint8_t* const filledGrid = s.filledGrid.data();
  Substituted r{0.0, 0.0, 0.0};
  for (std::int32_t k = b; k < e; ++k) {
    if (((k - b) & 0xFFFF) == 0xFFFF && rows.cancelled()) return r;
    if (k + kAhead < e) {
      __builtin_prefetch(h + st[k + kAhead], 1);
      __builtin_prefetch(filledGrid + st[k + kAhead], 1);
    }
    const std::int32_t q = rp[k];
    const std::int32_t i = st[k];
    const double p = qc[k], cd = dq[k];
    qc[k] = 0.0;
    dq[k] = 0.0;
    if (q == k) {
      hs[k] = ht[k];
      filledGrid[i] = 0;
      continue;
    }
    const double hr = hs[q];
    const bool fill = p + cd * hr <= hr;
    const double f = fill ? 0.0 : incisionFactor(job, k, q);
    const double v = fill ? hr + kFillMetres : (p + f * hr) * (1.0 / (1.0 + f - cd));
    if (fill != bool(filled[k])) {
      const double other = fill ? (p + incisionFactor(job, k, q) * hr) / (1.0 + incisionFactor(job, k, q) - cd)
                                : hr + kFillMetres;
      const double dk = cd / std::min(g / double(a[k]), 1.0);
      r.bound += std::min(g / double(a[q]), 1.0) * (1.0 - dk) * std::abs(v - other);
      filled[k] = fill;
    }
    filledGrid[i] = fill;
    r.change = std::max(r.change, std::abs(v - hs[k]));
    r.out += ht[k] - v;
    hs[k] = v;
    h[i] = v;
  }
  return r;
}

// n == 1: the exact solve for a guessed filled set, then again from the set found while that moved a height
// by kDepositionTolMetres or more.
void depositTreesLinear(const Incision& job, const Deposition& dep, int c, std::int32_t b, std::int32_t e,
                        const RowRunner& rows) {
  DepositionScratch& s = *dep.scratch;
  std::fill(job.a + b, job.a + e, 0u);
  std::fill(s.qin.data() + b, s.qin.data() + e, 0.0);
  std::fill(s.dq.data() + b, s.dq.data() + e, 0.0);
  depositionAffine<true>(job, dep.g, s, b, e, rows);
  int passes = 1;
  Substituted r = depositionSubstitute(job, dep.g, s, b, e, rows);
  while (r.bound >= kDepositionTolMetres && passes < kDepositionMaxIterations) {
    if (rows.cancelled()) return;
    depositionAffine<false>(job, dep.g, s, b, e, rows);
    ++passes;
    r = depositionSubstitute(job, dep.g, s, b, e, rows);
    if (r.change < kDepositionTolMetres) break;
  }
  s.iterations[std::size_t(c)] = passes;
  s.out[std::size_t(c)] = r.out;
}

}  // namespace

void DepositionScratch::resize(std::size_t cells, int chunks, bool linear) {
  ht.resize(cells);
  qin.resize(cells);
  if (linear) {
    dq.resize(cells);
    filled.resize(cells);
    filledGrid.resize(cells, 0);  // kept from step to step: the next step's guess
  }
  iterations.assign(std::size_t(chunks), 0);
  out.assign(std::size_t(chunks), 0.0);
}

void depositTrees(const Incision& job, const Deposition& dep, int c, std::int32_t b, std::int32_t e,
                  const RowRunner& rows) {
  if (job.linear) {
    depositTreesLinear(job, dep, c, b, e, rows);
    return;
  }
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
  depositionHeights(job, dep.g, ht, qin, b, e, rows);  // qin = 0: detachment-limited
  while (passes < kDepositionMaxIterations) {
    depositionFlux(job, ht, qin, b, e, rows);
    ++passes;
    const double change = depositionHeights(job, dep.g, ht, qin, b, e, rows);
    if (rows.cancelled()) return;
    if (change < kDepositionTolMetres) break;
  }
  // What left through the outlets: everything the chunk lost (each cell passes on what reached it plus its
  // net loss, so the sum telescopes), in stack order.
  double out = 0.0;
  for (std::int32_t k = b; k < e; ++k) {
    if (k + kAhead < e) __builtin_prefetch(h + st[k + kAhead], 1);
    out += ht[k] - job.hs[k];
    h[st[k]] = job.hs[k];
  }
  dep.scratch->iterations[std::size_t(c)] = passes;
  dep.scratch->out[std::size_t(c)] = out;
}

}  // namespace orogen::erosion
