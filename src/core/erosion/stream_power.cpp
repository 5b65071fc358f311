#include "core/erosion/stream_power.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/erosion/incision.hpp"
#include "core/erosion/port_scale.hpp"

namespace orogen::erosion {
namespace {
std::string formatYears(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
}  // namespace

const std::vector<ErosionParamInfo>& streamPowerParamTable() {
  static const std::vector<ErosionParamInfo> t = {
      {"uplift", "m/yr", 0.0, 0.1, 5.0e-4, "Rock uplift rate U of every interior cell (edges are base level)"},
      {"erodibility", "m^(1-2m)/yr", 0.0, 1.0e-2, 5.0e-5, "Stream-power coefficient K: higher cuts valleys faster"},
      {"m", "-", 0.0, 2.0, 0.45, "Drainage-area exponent m (steady-state concavity is m/n)"},
      {"n", "-", 0.5, 4.0, 1.0, "Slope exponent n (1 = linear, solved directly; else Newton iterations)"},
      {"diffusivity", "m^2/yr", 0.0, 10.0, 1.0e-3, "Hillslope diffusivity D: rounds ridges and fills small pits"},
      {"time_step", "yr", 1.0, 1.0e7, 2.0e4, "Implicit time step (incision is unconditionally stable)"},
      {"duration", "yr", 0.0, 1.0e9, 1.0e6, "Simulated time; steps = ceil(duration / time_step)"},
      {"channel_area", "m²", 0.0, 1.0e8, 1.0e4,
       "Least drainage area incision uses: below it (near divides) slopes follow this area, so any resolution "
       "whose cells are smaller gives the same valleys"},
      {"deposition", "-", 0.0, 10.0, 0.0,
       "Erosion-deposition G (Davy & Lague): rivers lay down G x the sediment they carry over the area they drain; "
       "0 = nothing deposited, about 1 = flat valley floors and fans where steep valleys open out"},
  };
  return t;
}

Status validate(const StreamPowerParams& p) {
  const double v[] = {p.upliftMetresPerYear, p.erodibility, p.m,           p.n,
                      p.diffusivity,        p.timeStepYears, p.durationYears, p.channelAreaM2,
                      p.deposition};
  const auto& t = streamPowerParamTable();
  for (std::size_t i = 0; i < t.size(); ++i)
    if (!(v[i] >= t[i].min && v[i] <= t[i].max))
      return Error::usage("value " + std::to_string(v[i]) + " is out of range (" + std::to_string(t[i].min) + " to " +
                          std::to_string(t[i].max) + ")")
          .forParameter(t[i].key);
  // Each step costs a full routing pass: 10^9 one-year steps (both in range) would run for days.
  if (const double steps = std::ceil(p.durationYears / p.timeStepYears - 1e-9); steps > kMaxStreamPowerSteps)
    return Error::usage("duration " + formatYears(p.durationYears) + " yr / time_step " + formatYears(p.timeStepYears) +
                        " yr = " + formatYears(steps) + " steps: at most " + std::to_string(kMaxStreamPowerSteps) +
                        " (raise time_step or lower duration)")
        .forParameter("duration");
  return {};
}

StreamPowerSolver::StreamPowerSolver(const StreamPowerParams& params, int width, int height, double spacingMetres)
    : p_(params), w_(width), hh_(height), dx_(spacingMetres) {
  h_.assign(std::size_t(w_) * std::size_t(hh_), 0.0);
  const double r = p_.diffusivity * p_.timeStepYears / (dx_ * dx_);
  // ADI is stable for any r; substeps keep r <= 4 for accuracy (the highest mode still decays by >= 0.6 a
  // substep instead of ringing).
  // Where one explicit FTCS step is stable (r <= 0.25) it is used instead (a third of ADI's cost).
  explicitDiffusion_ = r <= 0.25;
  substeps_ = p_.diffusivity > 0.0 ? (explicitDiffusion_ ? 1 : std::max(1, int(std::ceil(r / 4.0 - 1e-12)))) : 0;
  powLut_.resize(kIncisionLut);
  const double minCells = p_.channelAreaM2 / (dx_ * dx_);
  for (std::size_t c = 0; c < kIncisionLut; ++c) powLut_[c] = std::pow(std::max(double(c), minCells), p_.m);
}

// Thomas-algorithm coefficients for the constant tridiagonal system -q u[i-1] + (1 + 2q) u[i] - q u[i+1] = d[i],
// i = 0..len-1: cPrime[i] and 1 / denominator[i] of the forward sweep.
static void thomasCoefficients(double q, int len, std::vector<double>& cPrime, std::vector<double>& invDen) {
  cPrime.resize(std::size_t(std::max(len, 0)));
  invDen.resize(std::size_t(std::max(len, 0)));
  double prev = 0.0;
  for (int i = 0; i < len; ++i) {
    const double den = (1.0 + 2.0 * q) + q * prev;  // b - a c'_{i-1}, a = c = -q
    invDen[std::size_t(i)] = 1.0 / den;
    prev = -q / den;
    cPrime[std::size_t(i)] = prev;
  }
}

void StreamPowerSolver::diffuseExplicit(RowRunner& rows) {
  // FTCS five-point stencil, r = D dt / dx^2 <= 0.25 (checked by the constructor): h_ -> tmp_, swapped.
  const double r = p_.diffusivity * p_.timeStepYears / (dx_ * dx_);
  const double* src = h_.data();
  double* dst = tmp_.data();
  const std::size_t W = std::size_t(w_);
  rows.forRows(hh_, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const std::size_t o = std::size_t(y) * W;
      if (y == 0 || y == hh_ - 1) {
        std::copy(src + o, src + o + W, dst + o);
        continue;
      }
      dst[o] = src[o];
      dst[o + W - 1] = src[o + W - 1];
      for (std::size_t i = o + 1; i < o + W - 1; ++i) {
        const double lap = src[i - 1] + src[i + 1] + src[i - W] + src[i + W] - 4.0 * src[i];
        dst[i] = src[i] + r * lap;
      }
    }
  });
  if (!rows.cancelled()) h_.swap(tmp_);
}

void StreamPowerSolver::diffuseAdi(RowRunner& rows) {
  // One substep of length dt_sub, q = D dt_sub / (2 dx^2):
  //   (1 - q dxx) u* = (1 + q dyy) u      rows implicit   (h_ -> tmp_)
  //   (1 - q dyy) v  = (1 + q dxx) u*     columns implicit (tmp_ -> h_)
  // Unconditionally stable; edges are fixed (Dirichlet). Rows and column blocks are independent tasks.
  const double q = 0.5 * p_.diffusivity * p_.timeStepYears / double(substeps_) / (dx_ * dx_);
  const int w = w_, hh = h_.size() ? hh_ : 0;
  const std::size_t W = std::size_t(w);
  if (adiCx_.size() != std::size_t(std::max(w - 2, 0)) || adiQ_ != q) {
    thomasCoefficients(q, w - 2, adiCx_, adiInvX_);
    thomasCoefficients(q, hh - 2, adiCy_, adiInvY_);
    adiQ_ = q;
  }
  const double* u = h_.data();
  double* us = tmp_.data();
  const double* cx = adiCx_.data();
  const double* ix = adiInvX_.data();
  rows.forRows(hh, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const std::size_t o = std::size_t(y) * W;
      if (y == 0 || y == hh - 1) {
        std::copy(u + o, u + o + W, us + o);
        continue;
      }
      us[o] = u[o];
      us[o + W - 1] = u[o + W - 1];
      // Forward sweep into us[o + 1 .. o + w - 2], unknowns x = 1..w-2 (index i = x - 1).
      double prev = 0.0;
      for (int x = 1; x < w - 1; ++x) {
        const std::size_t i = o + std::size_t(x);
        double d = u[i] + q * (u[i - W] - 2.0 * u[i] + u[i + W]);
        if (x == 1) d += q * u[o];
        if (x == w - 2) d += q * u[o + W - 1];
        prev = (d + q * prev) * ix[x - 1];
        us[i] = prev;
      }
      for (int x = w - 3; x >= 1; --x) us[o + std::size_t(x)] -= cx[x - 1] * us[o + std::size_t(x) + 1];
    }
  });
  if (rows.cancelled()) return;
  double* v = h_.data();
  const double* cy = adiCy_.data();
  const double* iy = adiInvY_.data();
  constexpr int kBlock = 32;  // columns per task: rows of the block are contiguous in memory
  const int blocks = (w - 2 + kBlock - 1) / kBlock;
  rows.forRows(blocks, [&](int b0, int b1) {
    for (int b = b0; b < b1; ++b) {
      const int x0 = 1 + b * kBlock, x1 = std::min(w - 1, x0 + kBlock);
      for (int y = 1; y < hh - 1; ++y) {
        const std::size_t o = std::size_t(y) * W;
        for (int x = x0; x < x1; ++x) {
          const std::size_t i = o + std::size_t(x);
          double d = us[i] + q * (us[i - 1] - 2.0 * us[i] + us[i + 1]);
          if (y == 1) d += q * us[std::size_t(x)];
          if (y == hh - 2) d += q * us[std::size_t(hh - 1) * W + std::size_t(x)];
          const double prev = y == 1 ? 0.0 : v[i - W];
          v[i] = (d + q * prev) * iy[y - 1];
        }
      }
      for (int y = hh - 3; y >= 1; --y) {
        const std::size_t o = std::size_t(y) * W;
        for (int x = x0; x < x1; ++x) v[o + std::size_t(x)] -= cy[y - 1] * v[o + W + std::size_t(x)];
      }
    }
  });
  // Edge rows and columns of v keep their (fixed) values: they are never written above.
}

Status StreamPowerSolver::route(RowRunner& rows) {
  std::vector<std::uint32_t>().swap(stackCells_);  // the steps' scratch: give it back before cells_ grows
  OROGEN_TRY(routeFlow(std::span<const double>(h_), w_, hh_, graph_, rows));
  erosion::drainageCells(graph_, cells_, rows);
  if (rows.cancelled()) return Error::cancelled();
  return {};
}

Status StreamPowerSolver::step(RowRunner& rows) {
  const double dt = p_.timeStepYears;
  const double uplift = p_.upliftMetresPerYear * dt;
  double* h = h_.data();
  // Uplift first (interior only): routing sees the uplifted surface, as the incision does.
  if (uplift != 0.0)
    rows.forRows(hh_ - 2, [&](int y0, int y1) {
      for (int y = y0 + 1; y < y1 + 1; ++y) {
        double* r = h + std::size_t(y) * std::size_t(w_);
        for (int x = 1; x < w_ - 1; ++x) r[x] += uplift;
      }
    });
  if (rows.cancelled()) return Error::cancelled();
  OROGEN_TRY(routeFlow(std::span<const double>(h_), w_, hh_, graph_, rows));

  // Hillslope diffusion (explicit FTCS or Peaceman-Rachford ADI substeps); edges stay at base level. Between
  // routing and incision (operator splitting with the routing of the step's start): the incision pass
  // then fills any pit the diffusion made (the fill rule), so the next step's routing starts without pits.
  if (substeps_ > 0) {
    tmp_.resize(h_.size());
    for (int s = 0; s < substeps_; ++s) {
      if (explicitDiffusion_) diffuseExplicit(rows);
      else diffuseAdi(rows);
      if (rows.cancelled()) return Error::cancelled();
    }
  }
  // Drainage area and incision per chunk (complete outlet trees), in stack order.
  h = h_.data();  // diffusion swapped the buffers
  tmp_.resize(h_.size());  // free after the diffusion: the new heights in stack order
  stackCells_.resize(h_.size());
  const double cellArea = dx_ * dx_;
  const double kdtAm = p_.erodibility * dt * std::pow(cellArea, p_.m);  // K dt (cellArea)^m
  const Incision job{h,
                     tmp_.data(),
                     stackCells_.data(),
                     graph_.stack.data(),
                     graph_.receiverPos.data(),
                     powLut_.data(),
                     p_.channelAreaM2 / cellArea,
                     kdtAm / std::pow(dx_, p_.n),
                     kdtAm / std::pow(dx_ * std::sqrt(2.0), p_.n),
                     p_.m,
                     p_.n,
                     w_,
                     p_.n == 1.0,
                     p_.erodibility > 0.0};
  if (p_.deposition > 0.0) {
    dep_.resize(h_.size(), graph_.chunkCount(), job.linear);
    const Deposition dj{p_.deposition, &dep_};
    forEachChunk(graph_.chunkOrder, rows, [&](int c) {
      depositTrees(job, dj, c, graph_.chunkStart[std::size_t(c)], graph_.chunkStart[std::size_t(c) + 1], rows);
    });
  } else {
    forEachChunk(graph_.chunkOrder, rows, [&](int c) {
      inciseTrees(job, graph_.chunkStart[std::size_t(c)], graph_.chunkStart[std::size_t(c) + 1], rows);
    });
  }
  if (rows.cancelled()) return Error::cancelled();

  return {};
}

int StreamPowerSolver::depositionIterationsLastStep() const {
  int most = 0;
  for (const int n : dep_.iterations) most = std::max(most, n);
  return most;
}

double StreamPowerSolver::sedimentOutLastStepM3() const {
  double sum = 0.0;
  for (const double v : dep_.out) sum += v;  // chunk order: fixed
  return sum * dx_ * dx_;
}

Result<StreamPowerReport> streamPower(const StreamPowerParams& params, Heightmap& height, const StreamPowerMaps& maps,
                                      RowRunner& rows) {
  OROGEN_TRY(validate(params));
  const int w = height.width(), hh = height.height();
  if ((maps.flow && (maps.flow->width() != w || maps.flow->height() != hh)) ||
      (maps.erosion && (maps.erosion->width() != w || maps.erosion->height() != hh)) ||
      (maps.deposition && (maps.deposition->width() != w || maps.deposition->height() != hh)))
    return Error("stream power: output maps must match the height map's size");
  const double zScale = height.extent().maxHeightMetres;
  if (!(zScale > 0.0)) return Error("stream power: the terrain's maximum height must be above 0 m");
  const double dx = height.spacingMetres();
  StreamPowerSolver solver(params, w, hh, dx);
  std::vector<double>& hm = solver.metres();
  const float* in = height.data().data();
  rows.setStage(0.0f, 0.0f);  // set-up reports nothing
  rows.forRows(hh, [&](int y0, int y1) {
    for (std::size_t i = std::size_t(y0) * std::size_t(w); i < std::size_t(y1) * std::size_t(w); ++i) hm[i] = double(in[i]) * zScale;
  });
  if (rows.cancelled()) return Error::cancelled();

  StreamPowerReport rep;
  rep.steps = params.durationYears > 0.0 ? int(std::ceil(params.durationYears / params.timeStepYears - 1e-9)) : 0;
  rep.diffusionSubsteps = solver.diffusionSubsteps();
  for (int s = 0; s < rep.steps; ++s) {
    if (rows.cancelled()) return Error::cancelled();
    // The step's parallel passes report within its slice; the step's end reports (s + 1) / steps.
    rows.setStage(float(s) / float(rep.steps), float(s + 1) / float(rep.steps));
    OROGEN_TRY(solver.step(rows));
    rows.report(float(s + 1) / float(rep.steps));
    rep.depositionIterationsMax = std::max(rep.depositionIterationsMax, solver.depositionIterationsLastStep());
  }
  rows.setStage(1.0f, 1.0f);  // the output passes below add nothing
  rep.years = double(rep.steps) * params.timeStepYears;
  rep.pitsResolvedLastStep = solver.pitsResolvedLastStep();

  // Outputs. Erosion: h_start + U t - h_end on interior cells (max per row, then in row order).
  const double upliftTotal = params.upliftMetresPerYear * rep.years;
  const auto eroded = [&](std::size_t i) { return std::max(0.0, double(in[i]) * zScale + upliftTotal - hm[i]); };
  std::vector<double> rowMax(std::size_t(hh), 0.0), rowSum(std::size_t(hh), 0.0);
  rows.forRows(hh, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      double mx = 0.0, sum = 0.0;
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
        sum += hm[i] - double(in[i]) * zScale;
        if (x > 0 && y > 0 && x < w - 1 && y < hh - 1) mx = std::max(mx, eroded(i));
      }
      rowMax[std::size_t(y)] = mx;
      rowSum[std::size_t(y)] = sum;
    }
  });
  if (rows.cancelled()) return Error::cancelled();
  double total = 0.0;
  for (int y = 0; y < hh; ++y) {  // fixed order
    rep.maxErosionMetres = std::max(rep.maxErosionMetres, rowMax[std::size_t(y)]);
    total += rowSum[std::size_t(y)];
  }
  rep.meanHeightChangeMetres = total / double(hm.size());
  if (maps.erosion) {
    float* out = maps.erosion->data().data();  // metres over a fixed scale (port_scale.hpp)
    rows.forRows(hh, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < w; ++x) {
          const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
          const bool interior = x > 0 && y > 0 && x < w - 1 && y < hh - 1;
          out[i] = interior ? depthPort(eroded(i), kStreamPowerErosionScaleMetres) : 0.0f;
        }
    });
  }
  if (maps.deposition) {
    float* out = maps.deposition->data().data();  // metres over a fixed scale (port_scale.hpp)
    rows.forRows(hh, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < w; ++x) {
          const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
          const bool interior = x > 0 && y > 0 && x < w - 1 && y < hh - 1;
          const double laid = hm[i] - double(in[i]) * zScale - upliftTotal;
          out[i] = interior ? depthPort(laid, kStreamPowerDepositionScaleMetres) : 0.0f;
        }
    });
  }
  if (maps.flow) {
    OROGEN_TRY(solver.route(rows));
    const std::vector<std::uint32_t>& cells = solver.drainageCells();
    const double cellArea = dx * dx;  // drainage area in m² (port_scale.hpp)
    float* out = maps.flow->data().data();
    rows.forRows(hh, [&](int y0, int y1) {
      for (std::size_t i = std::size_t(y0) * std::size_t(w); i < std::size_t(y1) * std::size_t(w); ++i)
        out[i] = flowPort(double(cells[i]) * cellArea, kStreamPowerFlowLowM2, kStreamPowerFlowHighM2);
    });
  }
  if (rows.cancelled()) return Error::cancelled();
  // Serial so a cancel cannot leave `height` half written.
  float* outH = height.data().data();
  const double inv = 1.0 / zScale;
  for (std::size_t i = 0; i < hm.size(); ++i) outH[i] = float(hm[i] * inv);
  return rep;
}

}  // namespace orogen::erosion
