#include "core/erosion/stream_power.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>

#include "core/erosion/incision.hpp"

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
      {"amount", "-", 0.0, 4.0, 0.3,
       "How far the landscape evolves, as a share of its response time (the time a knickpoint takes from base level "
       "to the divides): 0.2-0.5 weathers the mountains you drew, 1 and more reaches steady state; 0 = run for "
       "`duration`"},
      {"uplift_follows", "-", 0.0, 1.0, 1.0,
       "Where rock rises: 0 = uplift everywhere alike, 1 = in proportion to the uplift map (by default the input's "
       "own heights, so mountains stay where you drew them)"},
      {"evolution_grid", "samples", 0.0, 4097.0, 257.0,
       "Samples along the long side of the grid the landscape evolves on (its change is added to the input at full "
       "resolution, then one hillslope step relaxes the detail): previews and finals share one evolution; 0 = the "
       "map's own grid"},
      {"critical_slope", "°", 0.0, 80.0, 40.0,
       "Hillslope angle at which soil transport runs away (nonlinear transport, Roering et al. 1999): rounded "
       "hilltops, steepening towards this angle; 0 = linear diffusion"},
      {"random_routing", "-", 0.0, 1.0, 1.0,
       "Route each step to a random lower neighbour, weighted by its slope, instead of the steepest: channels "
       "wander freely instead of following the grid's 8 directions"},
      {"channel_width", "m", 0.0, 500.0, 10.0,
       "Width of a river draining 1 km²; rivers widen as the square root of their drainage area and their bed "
       "becomes the valley floor (0 = one sample wide)"},
      {"deposition", "-", 0.0, 10.0, 1.0,
       "Erosion-deposition G (Davy & Lague): rivers lay down G x the sediment they carry over the area they drain; "
       "0 = nothing deposited, about 1 = flat valley floors and fans where steep valleys open out"},
      {"open_edges", "-", 0.0, 1.0, 1.0,
       "The land goes on past the map's edges while it erodes (mirrored), so rivers leave the map as from a crop of "
       "a larger one; off: the edges are a fixed base level, as at a sea shore, and short gullies run to every edge"},
  };
  return t;
}

Status validate(const StreamPowerParams& p) {
  const double v[] = {p.upliftMetresPerYear, p.erodibility,   p.m,           p.n,
                      p.diffusivity,        p.timeStepYears, p.durationYears, p.channelAreaM2,
                      p.amount,             p.upliftFollows, double(p.evolutionGrid), p.criticalSlopeDegrees,
                      p.randomRouting ? 1.0 : 0.0, p.channelWidthMetres, p.deposition, p.openEdges ? 1.0 : 0.0};
  static_assert(sizeof v / sizeof v[0] == 16, "one value per table row");
  const auto& t = streamPowerParamTable();
  for (std::size_t i = 0; i < t.size(); ++i)
    if (!(v[i] >= t[i].min && v[i] <= t[i].max))
      return Error::usage("value " + std::to_string(v[i]) + " is out of range (" + std::to_string(t[i].min) + " to " +
                          std::to_string(t[i].max) + ")")
          .forParameter(t[i].key);
  if (p.evolutionGrid == 1) return Error::usage("an evolution grid of 1 sample is not a grid: 0 or at least 2").forParameter("evolution_grid");
  // Each step costs a full routing pass: 10^9 one-year steps (both in range) would run for days.
  if (const double steps = std::ceil(p.durationYears / p.timeStepYears - 1e-9); p.amount == 0.0 && steps > kMaxStreamPowerSteps)
    return Error::usage("duration " + formatYears(p.durationYears) + " yr / time_step " + formatYears(p.timeStepYears) +
                        " yr = " + formatYears(steps) + " steps: at most " + std::to_string(kMaxStreamPowerSteps) +
                        " (raise time_step or lower duration)")
        .forParameter("duration");
  return {};
}

StreamPowerSolver::StreamPowerSolver(const StreamPowerParams& params, int width, int height, double spacingMetres)
    : p_(params), w_(width), hh_(height), dx_(spacingMetres) {
  h_.assign(std::size_t(w_) * std::size_t(hh_), 0.0);
  configureTimeStep();
  if (p_.criticalSlopeDegrees > 0.0 && p_.diffusivity > 0.0)
    hillslope_ = std::make_unique<NonlinearHillslope>(w_, hh_, dx_);
  powLut_.resize(kIncisionLut);
  const double minCells = p_.channelAreaM2 / (dx_ * dx_);
  for (std::size_t c = 0; c < kIncisionLut; ++c) powLut_[c] = std::pow(std::max(double(c), minCells), p_.m);
}

void StreamPowerSolver::setTimeStep(double years) {
  p_.timeStepYears = years;
  configureTimeStep();
}

void StreamPowerSolver::configureTimeStep() {
  const double r = p_.diffusivity * p_.timeStepYears / (dx_ * dx_);
  // ADI is stable for any r; substeps keep r <= 4 for accuracy (the highest mode still decays by >= 0.6 a
  // substep instead of ringing).
  // Where one explicit FTCS step is stable (r <= 0.25) it is used instead (a third of ADI's cost).
  explicitDiffusion_ = r <= 0.25;
  substeps_ = p_.diffusivity > 0.0 ? (explicitDiffusion_ ? 1 : std::max(1, int(std::ceil(r / 4.0 - 1e-12)))) : 0;
  // A run by amount picks its own step: bound what a long one costs (ADI stays stable; its highest modes are
  // then damped less exactly).
  if (p_.amount > 0.0) substeps_ = std::min(substeps_, kMaxAmountSubsteps);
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
  HugeVector<std::uint32_t>().swap(stackCells_);  // the steps' scratch: give it back before cells_ grows
  OROGEN_TRY(routeFlow(std::span<const double>(h_), w_, hh_, graph_, rows));
  erosion::drainageCells(graph_, cells_, rows);
  if (rows.cancelled()) return Error::cancelled();
  return {};
}

Result<double> StreamPowerSolver::responseTimeYears(RowRunner& rows) {
  OROGEN_TRY(route(rows));
  if (!(p_.erodibility > 0.0)) return std::numeric_limits<double>::infinity();
  const std::size_t n = h_.size();
  // Travel times in stack order (receivers first), serial: one pass of cheap arithmetic (at the evolution
  // grid's size, done once a run).
  std::vector<double> t(n, 0.0);
  const double cellArea = dx_ * dx_;
  const double minCells = std::max(1.0, p_.channelAreaM2 / cellArea);
  for (std::int32_t i : graph_.stack) {
    const std::int32_t r = graph_.receiver[std::size_t(i)];
    if (r == i) continue;
    const double len = dx_ * graph_.receiverDistance(i);
    const double area = std::max(double(cells_[std::size_t(i)]), minCells) * cellArea;
    const double kam = p_.erodibility * std::pow(area, p_.m);
    double c = kam;
    if (p_.n != 1.0) {
      // The celerity at the steady-state slope (U / (K A^m))^(1/n) (the current slope where nothing rises).
      const double u = uplift_.empty() ? p_.upliftMetresPerYear : uplift_[std::size_t(i)];
      const double s = u > 0.0 ? std::pow(u / kam, 1.0 / p_.n) : (h_[std::size_t(i)] - h_[std::size_t(r)]) / len;
      c *= std::pow(std::max(s, 1e-6), p_.n - 1.0);
    }
    const double step = len / c;
    t[std::size_t(i)] = t[std::size_t(r)] + (std::isfinite(step) ? step : 0.0);
  }
  std::vector<std::uint32_t>().swap(cells_);  // only the travel times were wanted
  std::nth_element(t.begin(), t.begin() + std::ptrdiff_t(n * 99 / 100), t.end());
  return t[n * 99 / 100];
}

void StreamPowerSolver::widenChannels() {
  // Serial over the stack: a min of fixed values (the channel heights the incision left, in stack order in
  // tmp_) is the same in any order, and only the few wide channels write.
  const double cellArea = dx_ * dx_;
  const double minCells = std::max(1.0, p_.channelAreaM2 / cellArea);
  // half width in cells: 0.5 w / dx with w = W1 sqrt(A / 1 km²); A in cells: W1 sqrt(cells cellArea / 1e6)
  const double halfPerSqrtCell = 0.5 * p_.channelWidthMetres * std::sqrt(cellArea / 1.0e6) / dx_;
  const double floorRise = kFloorSlope * dx_;  // per cell of distance
  const double* hs = tmp_.data();
  double* h = h_.data();
  const std::int32_t* st = graph_.stack.data();
  const std::size_t n = h_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double cnt = double(stackCells_[k]);
    if (cnt < minCells) continue;
    const double r = halfPerSqrtCell * std::sqrt(cnt);
    if (r < 1.0) continue;
    const int ri = int(std::min(r, 64.0));
    const std::int32_t i = st[k];
    const int x0 = i % w_, y0 = i / w_;
    const double hc = hs[k];
    for (int dy = -ri; dy <= ri; ++dy) {
      const int y = y0 + dy;
      if (y <= 0 || y >= hh_ - 1) continue;
      for (int dx = -ri; dx <= ri; ++dx) {
        const int x = x0 + dx;
        if (x <= 0 || x >= w_ - 1) continue;
        const double d = std::sqrt(double(dx * dx + dy * dy));
        if (d > r) continue;
        double& t = h[std::size_t(y) * std::size_t(w_) + std::size_t(x)];
        t = std::min(t, hc + floorRise * d);
      }
    }
  }
}

Status StreamPowerSolver::step(RowRunner& rows) {
  const double dt = p_.timeStepYears;
  const double uplift = p_.upliftMetresPerYear * dt;
  double* h = h_.data();
  // Uplift first (interior only): routing sees the uplifted surface, as the incision does.
  if (!uplift_.empty())
    rows.forRows(hh_ - 2, [&](int y0, int y1) {
      for (int y = y0 + 1; y < y1 + 1; ++y) {
        double* r = h + std::size_t(y) * std::size_t(w_);
        const double* u = uplift_.data() + std::size_t(y) * std::size_t(w_);
        for (int x = 1; x < w_ - 1; ++x) r[x] += u[x] * dt;
      }
    });
  else if (uplift != 0.0)
    rows.forRows(hh_ - 2, [&](int y0, int y1) {
      for (int y = y0 + 1; y < y1 + 1; ++y) {
        double* r = h + std::size_t(y) * std::size_t(w_);
        for (int x = 1; x < w_ - 1; ++x) r[x] += uplift;
      }
    });
  if (rows.cancelled()) return Error::cancelled();
  RouteOptions route;
  route.randomReceivers = p_.randomRouting;
  route.randomSeed = ++stepsTaken_;
  OROGEN_TRY(routeFlow(std::span<const double>(h_), w_, hh_, graph_, rows, route));

  // Hillslope diffusion (explicit FTCS or Peaceman-Rachford ADI substeps); edges stay at base level. Between
  // routing and incision (operator splitting with the routing of the step's start): the incision pass
  // then fills any pit the diffusion made (the fill rule), so the next step's routing starts without pits.
  // Nonlinear hillslopes come after the incision instead (below): the step ends with walls relaxed.
  if (!hillslope_ && substeps_ > 0) {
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
  if (p_.channelWidthMetres > 0.0) widenChannels();
  if (hillslope_) {
    const HillslopeParams hp{p_.diffusivity, std::tan(p_.criticalSlopeDegrees * std::numbers::pi / 180.0)};
    OROGEN_TRY(hillslope_->step(h_, hp, p_.timeStepYears, rows));
  }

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

}  // namespace orogen::erosion
