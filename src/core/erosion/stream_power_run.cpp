// streamPower(): a run of the stream-power solver (stream_power.hpp) as a landscape tool: the evolution grid
// (coarse, or the map's own) and its open edges' mirrored band, the uplift rates and their taper, the "how far"
// amount, the steps, the full-resolution finish (one nonlinear hillslope step, the steep faces relaxed, the edges
// capped) and the outputs (heights, erosion, deposition and flow ports, the report).
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "core/erosion/flow_routing.hpp"
#include "core/erosion/hillslope.hpp"
#include "core/erosion/multiscale.hpp"
#include "core/erosion/port_scale.hpp"
#include "core/erosion/stream_power.hpp"

namespace orogen::erosion {

namespace {
// The most cells the full-resolution finish relaxes (NonlinearHillslope::relaxSteepFaces), per sample.
constexpr std::size_t kFinishRelaxVisitsPerSample = 1;
// The critical slope of the full-resolution finish when the run's hillslopes are linear.
constexpr double kFinishCriticalSlopeDegrees = 40.0;

// Runs `steps` steps, reporting over [from, to] of the node's span.
Status runSteps(StreamPowerSolver& solver, int steps, RowRunner& rows, float from, float to, StreamPowerReport& rep) {
  for (int s = 0; s < steps; ++s) {
    if (rows.cancelled()) return Error::cancelled();
    const float a = from + (to - from) * float(s) / float(steps), b = from + (to - from) * float(s + 1) / float(steps);
    rows.setStage(a, b);  // the step's parallel passes report within its slice; its end reports b
    OROGEN_TRY(solver.step(rows));
    rows.report(b);
    rep.depositionIterationsMax = std::max(rep.depositionIterationsMax, solver.depositionIterationsLastStep());
  }
  return {};
}

// Uplift rates (m/yr) of a w x h grid from its pattern samples: U ((1 − f) + f clamp(p, 0, 1)), tapered to 0 towards the base-level edges over kUpliftTaper of the long side (smoothstep): a
// mountain rising beside a fixed edge would otherwise end in a cliff there. Open edges: the taper is left to
// taperUplift() on the padded grid.
constexpr double kUpliftTaper = 0.04;
void taperUplift(std::span<double> out, int w, int h) {
  const double band = kUpliftTaper * double(std::max(w, h) - 1);
  const auto ramp = [&](int d) {
    const double t = std::clamp(double(d) / band, 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
  };
  for (int y = 0; y < h; ++y) {
    const double ry = ramp(std::min(y, h - 1 - y));
    for (int x = 0; x < w; ++x) {
      double& v = out[std::size_t(y) * std::size_t(w) + std::size_t(x)];
      v = v * ry * ramp(std::min(x, w - 1 - x));
    }
  }
}
// The pattern `src` (w x h, non-finite samples as 0) into `out`, in row blocks. False if cancelled.
bool upliftRates(const StreamPowerParams& p, const float* src, int w, int h, HugeVector<double>& out, bool taper,
                 RowRunner& rows) {
  out.resize(std::size_t(w) * std::size_t(h));
  const double f = p.upliftFollows;
  const bool done = rows.forRows(h, [&](int y0, int y1) {
    for (std::size_t i = std::size_t(y0) * std::size_t(w); i < std::size_t(y1) * std::size_t(w); ++i) {
      const double v = std::isfinite(src[i]) ? double(src[i]) : 0.0;
      out[i] = p.upliftMetresPerYear * ((1.0 - f) + f * std::clamp(v, 0.0, 1.0));
    }
  });
  if (done && taper) taperUplift(out, w, h);
  return done;
}

// Open edges: the evolution grid g gets kOpenEdgePad of its long side of mirrored land on every side (at least
// the uplift taper's band, so the taper and the gullies that base level cuts lie outside the map).
constexpr double kOpenEdgePad = 0.06;
int openEdgePad(GridSize g) { return std::max(2, int(std::ceil(kOpenEdgePad * double(std::max(g.width, g.height) - 1)))); }
// `src` (g) into the middle of `dst` (g + 2 pad each way), the pad mirrored about the edge samples.
void padMirrored(std::span<const double> src, GridSize g, int pad, HugeVector<double>& dst) {
  const int pw = g.width + 2 * pad, ph = g.height + 2 * pad;
  dst.resize(std::size_t(pw) * std::size_t(ph));
  const auto reflect = [](int i, int n) {
    if (n == 1) return 0;
    while (i < 0 || i >= n) i = i < 0 ? -i : 2 * (n - 1) - i;
    return i;
  };
  for (int y = 0; y < ph; ++y) {
    const int sy = reflect(y - pad, g.height);
    for (int x = 0; x < pw; ++x)
      dst[std::size_t(y) * std::size_t(pw) + std::size_t(x)] =
          src[std::size_t(sy) * std::size_t(g.width) + std::size_t(reflect(x - pad, g.width))];
  }
}
// The middle g of a padded grid.
void cropPad(std::span<const double> src, GridSize g, int pad, HugeVector<double>& dst) {
  const std::size_t pw = std::size_t(g.width + 2 * pad);
  dst.resize(std::size_t(g.width) * std::size_t(g.height));
  for (int y = 0; y < g.height; ++y) {
    const double* row = src.data() + (std::size_t(y + pad) * pw + std::size_t(pad));
    std::copy(row, row + g.width, dst.data() + std::size_t(y) * std::size_t(g.width));
  }
}

// Clamps each edge cell to within `maxDrop` metres of its inner neighbour (the diagonal one at the corners).
void capEdgeSlopes(std::span<double> h, int w, int hh, double maxDrop) {
  if (w < 3 || hh < 3) return;
  const std::size_t W = std::size_t(w);
  const auto clampTo = [&](int x, int y, int nx, int ny) {
    const double n = h[std::size_t(ny) * W + std::size_t(nx)];
    double& e = h[std::size_t(y) * W + std::size_t(x)];
    e = std::clamp(e, n - maxDrop, n + maxDrop);
  };
  for (int x = 0; x < w; ++x) {
    const int nx = std::clamp(x, 1, w - 2);
    clampTo(x, 0, nx, 1);
    clampTo(x, hh - 1, nx, hh - 2);
  }
  for (int y = 1; y < hh - 1; ++y) {
    clampTo(0, y, 1, y);
    clampTo(w - 1, y, w - 2, y);
  }
}

// The outputs of a run: `hm` (metres) into `height`, the erosion and flow maps, the report's figures.
// Erosion: h_start + U t − h_end on interior cells (max per row, then in row order).
Result<StreamPowerReport> finishStreamPower(const StreamPowerParams& params, StreamPowerReport rep,
                                            std::span<const double> hm, std::span<const double> rates,
                                            Heightmap& height, const StreamPowerMaps& maps, RowRunner& rows) {
  const int w = height.width(), hh = height.height();
  const double zScale = height.extent().maxHeightMetres, dx = height.spacingMetres();
  const float* in = height.data().data();
  const double upliftTotal = params.upliftMetresPerYear * rep.years;
  const auto uplifted = [&](std::size_t i) { return rates.empty() ? upliftTotal : rates[i] * rep.years; };
  const auto eroded = [&](std::size_t i) { return std::max(0.0, double(in[i]) * zScale + uplifted(i) - hm[i]); };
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
  // A port of metres per cell over its fixed scale (port_scale.hpp); the edges are 0.
  const auto depthMap = [&](Heightmap* map, const auto& metres, double scale) {
    if (!map) return;
    float* out = map->data().data();
    rows.forRows(hh, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < w; ++x) {
          const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
          const bool interior = x > 0 && y > 0 && x < w - 1 && y < hh - 1;
          out[i] = interior ? depthPort(metres(i), scale) : 0.0f;
        }
    });
  };
  depthMap(maps.erosion, eroded, kStreamPowerErosionScaleMetres);
  depthMap(maps.deposition, [&](std::size_t i) { return hm[i] - double(in[i]) * zScale - uplifted(i); },
           kStreamPowerDepositionScaleMetres);
  if (maps.flow) {
    FlowGraphLease graph;
    OROGEN_TRY(routeFlow(std::span<const double>(hm), w, hh, *graph, rows));
    std::vector<std::uint32_t> cells;
    erosion::drainageCells(*graph, cells, rows);
    if (rows.cancelled()) return Error::cancelled();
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
}  // namespace

Result<StreamPowerReport> streamPower(const StreamPowerParams& params, Heightmap& height, const StreamPowerMaps& maps,
                                      RowRunner& rows, const Heightmap* upliftPattern) {
  OROGEN_TRY(validate(params));
  const int w = height.width(), hh = height.height();
  if ((maps.flow && (maps.flow->width() != w || maps.flow->height() != hh)) ||
      (maps.erosion && (maps.erosion->width() != w || maps.erosion->height() != hh)) ||
      (maps.deposition && (maps.deposition->width() != w || maps.deposition->height() != hh)) ||
      (upliftPattern && (upliftPattern->width() != w || upliftPattern->height() != hh)))
    return Error("stream power: output and uplift maps must match the height map's size");
  const double zScale = height.extent().maxHeightMetres;
  if (!(zScale > 0.0)) return Error("stream power: the terrain's maximum height must be above 0 m");
  const double dx = height.spacingMetres();
  const std::size_t count = std::size_t(w) * std::size_t(hh);
  const float* in = height.data().data();
  rows.setStage(0.0f, 0.0f);  // set-up reports nothing
  HugeVector<double> full(count);
  rows.forRows(hh, [&](int y0, int y1) {
    for (std::size_t i = std::size_t(y0) * std::size_t(w); i < std::size_t(y1) * std::size_t(w); ++i) full[i] = double(in[i]) * zScale;
  });
  if (rows.cancelled()) return Error::cancelled();
  // Uplift rates at full resolution from the pattern (the map, else the input's normalised heights).
  const bool patterned = params.upliftFollows > 0.0;
  const auto fullRates = [&](HugeVector<double>& out) {
    return upliftRates(params, upliftPattern ? upliftPattern->data().data() : in, w, hh, out, !params.openEdges, rows);
  };

  const GridSize g = params.evolutionGrid > 0 ? evolutionGridSize(w, hh, params.evolutionGrid) : GridSize{w, hh};
  const bool coarse = g.width != w || g.height != hh;
  const double dxEvolution = coarse ? dx * double(std::max(w, hh) - 1) / double(std::max(g.width, g.height) - 1) : dx;
  StreamPowerReport rep;
  rep.evolutionWidth = g.width;
  rep.evolutionHeight = g.height;
  const int pad = params.openEdges ? openEdgePad(g) : 0;
  const GridSize pg{g.width + 2 * pad, g.height + 2 * pad};  // the grid the land evolves on
  HugeVector<double> coarseStart, rates;  // rates: the final grid's uplift rates (empty: uniform)
  int steps = 0;
  double dt = params.timeStepYears;
  {
    auto evoSolver = std::make_unique<StreamPowerSolver>(params, pg.width, pg.height, dxEvolution);
    StreamPowerSolver& evo = *evoSolver;
    // A map of the grid g onto the evolution grid: mirrored into its open edges' band, or as it is (moved
    // unless `keep`).
    const auto place = [&](HugeVector<double>& src, HugeVector<double>& dst, bool keep) {
      if (pad > 0) padMirrored(src, g, pad, dst);
      else if (keep) dst = src;
      else dst.swap(src);
    };
    HugeVector<double> grid;  // uplift rates on g
    if (coarse) {
      coarseStart.resize(std::size_t(g.width) * std::size_t(g.height));
      downsampleGrid(full, w, hh, coarseStart, g, rows);
      place(coarseStart, evo.metres(), true);
      if (patterned) {  // kept for the outputs: the finish below holds it anyway, so the peak is the same
        if (!fullRates(rates)) return Error::cancelled();
        grid.resize(std::size_t(g.width) * std::size_t(g.height));
        downsampleGrid(rates, w, hh, grid, g, rows);
      }
    } else {
      place(full, evo.metres(), false);  // the input stays in `height` for the outputs
      HugeVector<double>().swap(full);
      if (patterned && !fullRates(grid)) return Error::cancelled();
    }
    if (patterned) place(grid, evo.upliftRates(), false);
    HugeVector<double>().swap(grid);
    if (pad > 0 && patterned) taperUplift(evo.upliftRates(), pg.width, pg.height);
    if (rows.cancelled()) return Error::cancelled();
    if (params.amount > 0.0) {
      auto tau = evo.responseTimeYears(rows);
      if (!tau) return std::move(tau).error();
      rep.responseTimeYears = *tau;
      const double years = std::isfinite(*tau) ? params.amount * *tau : 0.0;
      steps = years > 0.0 ? std::clamp(int(std::ceil(years / params.timeStepYears - 1e-9)), kMinAmountSteps, kMaxAmountSteps) : 0;
      if (steps > 0) dt = years / double(steps);
      evo.setTimeStep(dt);
    } else {
      steps = params.durationYears > 0.0 ? int(std::ceil(params.durationYears / params.timeStepYears - 1e-9)) : 0;
    }
    // Progress by work: cells times steps on the evolution grid, then one step's worth at full resolution.
    const double evoWork = double(steps) * double(pg.width) * double(pg.height);
    const double total = evoWork + (coarse ? double(count) : 0.0);
    const float split = total > 0.0 ? float(evoWork / total) : 1.0f;
    OROGEN_TRY(runSteps(evo, steps, rows, 0.0f, split, rep));
    rep.diffusionSubsteps = evo.diffusionSubsteps();
    rep.pitsResolvedLastStep = evo.pitsResolvedLastStep();
    HugeVector<double> evolved;  // the map's part of the evolution grid
    if (pad > 0) cropPad(evo.metres(), g, pad, evolved);
    else evolved.swap(evo.metres());
    if (coarse) {
      for (std::size_t i = 0; i < coarseStart.size(); ++i) coarseStart[i] = evolved[i] - coarseStart[i];
      addUpsampledGrid(coarseStart, g, full, w, hh, rows);  // the evolution's change, at full resolution
      HugeVector<double>().swap(coarseStart);
    } else {
      full.swap(evolved);
      if (pad > 0 && patterned) cropPad(evo.upliftRates(), g, pad, rates);
      else rates.swap(evo.upliftRates());
    }
    evoSolver.reset();  // freed before the full-resolution finish
    rows.setStage(split, split);
    if (rows.cancelled()) return Error::cancelled();
    if (coarse && steps > 0) {
      // At full resolution one nonlinear hillslope step of the run's time step finishes the surface: it
      // relaxes the input's detail onto the evolved valleys and hillslopes and caps every slope at the
      // critical slope. An incision step here (tried: the run's last step at full resolution) cut one-sample
      // slots with walls over 60° into the valley floors and cost 2-3x as much (eroded-alps at 513² and 1025²).
      if (params.diffusivity > 0.0) {
        NonlinearHillslope finish(w, hh, dx);
        const double sc = params.criticalSlopeDegrees > 0.0 ? params.criticalSlopeDegrees : kFinishCriticalSlopeDegrees;
        const HillslopeParams hp{params.diffusivity, std::tan(sc * std::numbers::pi / 180.0)};
        OROGEN_TRY(finish.step(full, hp, dt, rows));
        // One step's projection leaves faces near 2 Sc where the input's detail is steep across the grid's
        // diagonals (0.06-0.3 % of eroded-alps' cells over 60° at 1025²): those are relaxed cell by cell.
        auto left = finish.relaxSteepFaces(full, hp.criticalSlope, count * kFinishRelaxVisitsPerSample, rows);
        if (!left) return std::move(left).error();
      }
    }
  }
  // The edges are held at their input heights through the run while the cells inside them erode (rivers
  // along the edge, no uplift there): the output's edges follow their inner neighbours to within the critical
  // slope instead of standing as a one-cell wall around the map.
  const double edgeSc = params.criticalSlopeDegrees > 0.0 ? params.criticalSlopeDegrees : kFinishCriticalSlopeDegrees;
  if (steps > 0 && (coarse || params.criticalSlopeDegrees > 0.0))
    capEdgeSlopes(full, w, hh, std::tan(edgeSc * std::numbers::pi / 180.0) * dx);
  rep.steps = steps;
  rows.setStage(1.0f, 1.0f);  // the output passes below add nothing
  rep.years = double(rep.steps) * dt;
  return finishStreamPower(params, rep, full, rates, height, maps, rows);
}

}  // namespace orogen::erosion
