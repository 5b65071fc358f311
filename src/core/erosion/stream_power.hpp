// Landscape evolution by detachment-limited stream power and hillslope diffusion:
//
//   dh/dt = U - K A^m S^n + D lap(h)
//
// Scheme (per time step dt): uplift every interior cell by U dt (the edges are base level and stay put);
// route flow (flow_routing.hpp: D8, depressions carved through their passes); drainage area A in m^2;
// incision solved implicitly in stack order, receivers first (Braun & Willett 2013, eq. 21-23):
//   n == 1:  h_i = (h_i* + F h_r) / (1 + F),  F = K dt A_i^m / L_ir^n
//   n != 1:  Newton iterations on d = h_i - h_r:  d + F d^n = h_i* - h_r  (|residual| < 1e-6 m)
// where h_r is the receiver's new height and L_ir the distance to it. A cell whose receiver is not lower
// (inside a depression on its carved path to the pass) is filled to just above it (h_r + 1e-6 m): lakes fill
// (as with sediment) instead of persisting. Linear diffusion D lap(h) runs after routing and before
// incision (so incision fills the pits diffusion makes, and routing never meets more than a few):
// Peaceman-Rachford ADI (rows implicit, then columns implicit; Thomas algorithm), unconditionally
// stable, in ceil(D dt / (4 spacing^2)) substeps so each has D dt_sub / spacing^2 <= 4 (accuracy: the
// highest mode is damped, not ringing). Edges fixed (Dirichlet). Where D dt / spacing^2 <= 0.25 one
// explicit five-point FTCS step is stable and replaces ADI (a third of the cost; the defaults at 1025^2).
//
// Units: metres and years internally, in double precision (height * maxHeightMetres); the spacing is the
// Heightmap's (sizeMetres / (width - 1)).
//
// Determinism: routing is deterministic (flow_routing.hpp); drainage area is an integer count; incision
// runs per stack chunk (complete outlet trees, written only by their own task); diffusion writes each cell
// from the previous substep. Bit-identical for any thread count.
//
// Memory beyond the in/out heightmap: buffers of 49 bytes a cell: double heights (8) and diffusion buffer
// (8), receivers (4), stack (4) and receiver positions (4) and their per-chunk copies (8, grown by doubling:
// up to 8 more allocated), drainage counts in grid and stack order (8), basin labels (4), donor masks (1).
// 59 bytes a cell allocated at 513² (EvaluatorMemory.DeclaredScratchCoversWhatEachNodeAllocates; the node
// declares 60). The flow and erosion maps reuse these buffers.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/erosion/param_info.hpp"
#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/huge_pages.hpp"
#include "core/erosion/flow_routing.hpp"
#include "core/erosion/hillslope.hpp"
#include "core/erosion/incision.hpp"
#include "core/parallel.hpp"

namespace orogen::erosion {

struct StreamPowerParams {
  double upliftMetresPerYear = 5.0e-4;  // U
  double erodibility = 5.0e-5;          // K, in m^(1-2m) / yr for n == 1
  double m = 0.45;                      // area exponent
  double n = 1.0;                       // slope exponent
  double diffusivity = 1.0e-3;          // D, m^2 / yr
  double timeStepYears = 2.0e4;
  double durationYears = 1.0e6;         // steps = ceil(duration / timeStep)
  // Incision sees a drainage area of at least this (m²): where less drains (hillslopes near divides) the
  // slope is set by this area, not by the cell area, so the result does not depend on the resolution
  // once this is at least the coarsest cell's area (e.g. 6,000 m² for 129² on 10 km).
  double channelAreaM2 = 1.0e4;
  // The fields below default to the behaviour from before they existed (and so does a project file that
  // lacks them, ParamSpec::absentInFile); the node's defaults (the table) are the new behaviour.
  // How far: > 0 runs for amount × the response time (responseTimeYears(): the time a knickpoint from base
  // level takes to reach the divides), in at most kMaxAmountSteps steps; 0 runs for durationYears.
  double amount = 0.0;
  // Where rock rises: U at a cell is U × ((1 − f) + f × p), p the uplift pattern (streamPower()'s
  // `upliftPattern`: the input's own normalised heights, or a map) clamped to 0..1. 0 = uniform.
  // The patterned uplift tapers to 0 over the 4 % of the long side next to the base-level edges.
  double upliftFollows = 0.0;
  // Samples along the long side of the grid the evolution runs on (0 = the map's own): the map is area-
  // averaged onto it, evolved, and the change is added back at full resolution by bicubic interpolation
  // (multiscale.hpp), then one nonlinear hillslope step of the time step relaxes the full-resolution detail
  // (critical slope: criticalSlopeDegrees, or 40° where the run's hillslopes are linear).
  int evolutionGrid = 0;
  // Hillslopes: 0 = linear diffusion D∇²h (ADI or FTCS, before the incision); > 0: nonlinear transport
  // q = D∇h / (1 − (|∇h| / Sc)²) with Sc = tan(this) (hillslope.hpp), after the incision.
  double criticalSlopeDegrees = 0.0;
  // Each step routes to a random lower neighbour, weighted by the slope to it (flow_routing.hpp, a new seed a
  // step), instead of the steepest: channels no longer lock onto the 8 grid directions.
  bool randomRouting = false;
  // Channel width from discharge (hydraulic geometry, w ∝ A^0.5): the width in metres of a river draining
  // 1 km²; after each incision the ground within half its width of a channel cell comes down to the channel's
  // height (plus kFloorSlope per metre, so the floor drains to it): a river spans several cells and its valley
  // has a floor. 0 = one cell.
  double channelWidthMetres = 0.0;
  // G of the erosion-deposition law (Davy & Lague 2009): + (G / A) Qs, Qs the sediment from upstream
  // (incision.hpp). 0 = detachment-limited (nothing is deposited); ~1 = flat valley floors and fans.
  double deposition = 0.0;
  // The land continues past the map's edges while it evolves: the evolution grid gets kOpenEdgePad (6 %) of its
  // long side of mirrored land on every side, cropped after the run (the uplift taper lies in that band). Off: the
  // map's edges are base level.
  bool openEdges = false;
};

// The cross slope of a widened channel's floor towards the channel (m/m).
inline constexpr double kFloorSlope = 0.005;

// With StreamPowerParams::amount the run takes this many time steps at least (the step shrinks) and at most
// (the step grows): enough for hillslopes and channels to respond to each other, at a bounded cost.
inline constexpr int kMinAmountSteps = 20;
inline constexpr int kMaxAmountSteps = 60;
// ... and at most this many linear-diffusion substeps a step.
inline constexpr int kMaxAmountSubsteps = 64;

// The most time steps one run may take (ceil(duration / time_step)); more is refused by validate().
inline constexpr int kMaxStreamPowerSteps = 10000;

// The parameter table (for the node's ParamSpec): key, unit, range, default, help. The first eight rows'
// defaults equal StreamPowerParams{}; the later rows' are the node's (StreamPowerParams{} keeps the behaviour
// from before they existed, as does a file that lacks them).
const std::vector<ErosionParamInfo>& streamPowerParamTable();
// Checks every value against the table; errors name the parameter (Error::usage, forParameter(key)).
Status validate(const StreamPowerParams& p);

// Optional extra outputs, sized like the height map (the caller allocates; nullptr = not wanted).
struct StreamPowerMaps {
  // Drainage area A of the final surface in m², log-scaled to 0..1 between fixed bounds (port_scale.hpp):
  // log10(A / 1 ha) / 4, clamped: 0 = a hectare or less drains here, 1 = 100 km² or more.
  Heightmap* flow = nullptr;
  // Material removed over the run, (h_start + U t - h_end) in metres, clamped at 0, over 2000 m (clamped
  // to 1; all zero when nothing was eroded). Edges are 0.
  Heightmap* erosion = nullptr;
  // Material laid down over the run, (h_end - h_start - U t) in metres, clamped at 0, over 22 m (clamped to
  // 1). Edges are 0. Deposition by rivers (G > 0), also lakes filled and valleys filled by diffusion.
  Heightmap* deposition = nullptr;
};

struct StreamPowerReport {
  int steps = 0;
  double years = 0.0;
  double responseTimeYears = 0.0;  // when run by amount (0 otherwise)
  int evolutionWidth = 0, evolutionHeight = 0;  // the grid the evolution ran on
  int diffusionSubsteps = 0;      // per step
  double maxErosionMetres = 0.0;  // the maximum behind the erosion map
  double meanHeightChangeMetres = 0.0;
  int pitsResolvedLastStep = 0;
  int depositionIterationsMax = 0;  // erosion-deposition: most Gauss-Seidel passes one chunk took (0: G = 0)
};

// Evolves `height` in place (normalised heights; extent() gives sizeMetres and maxHeightMetres). Reports
// progress per step (rows.report(step / steps)); returns Error::cancelled() within one step (a forRows block
// inside a step). `height` is unchanged when cancelled or invalid.
// `upliftPattern` (0..1 where rock rises, sized like `height`; nullptr = the input heights themselves) is
// used where params.upliftFollows > 0.
Result<StreamPowerReport> streamPower(const StreamPowerParams& params, Heightmap& height, const StreamPowerMaps& maps,
                                      RowRunner& rows, const Heightmap* upliftPattern = nullptr);

// The pieces, for benchmarks and tests: state for repeated steps on one grid.
class StreamPowerSolver {
 public:
  StreamPowerSolver(const StreamPowerParams& params, int width, int height, double spacingMetres);
  StreamPowerSolver(const StreamPowerSolver&) = delete;
  StreamPowerSolver& operator=(const StreamPowerSolver&) = delete;
  HugeVector<double>& metres() { return h_; }  // current heights in metres, row-major
  // Uplift rate per cell in m/yr (row-major; edges are ignored); empty = params.upliftMetresPerYear everywhere.
  HugeVector<double>& upliftRates() { return uplift_; }
  // Sets the time step of the following steps (the constructor's is params.timeStepYears).
  void setTimeStep(double years);
  double timeStep() const { return p_.timeStepYears; }
  // The response time of the current surface (years): routed as it stands, the time a knickpoint from base
  // level takes to climb each cell's flow path at the stream-power celerity K A^m S^(n-1) (n = 1: K A^m),
  // summed from the outlet; the 99th percentile over the cells.
  Result<double> responseTimeYears(RowRunner& rows);
  // One time step: uplift, routing, diffusion, drainage area, incision.
  Status step(RowRunner& rows);
  // Routes the current heights and counts their drainage area (drainageCells()), without a step.
  Status route(RowRunner& rows);
  const std::vector<std::uint32_t>& drainageCells() const { return cells_; }  // as of the last route()
  int diffusionSubsteps() const { return substeps_; }
  int pitsResolvedLastStep() const { return graph_.pitsResolved; }
  const FlowGraph& graph() const { return graph_; }
  // Erosion-deposition (G > 0) in the last step: most Gauss-Seidel passes of a chunk, and the sediment
  // volume (m³) that left through the outlets (0 when G = 0).
  int depositionIterationsLastStep() const;
  double sedimentOutLastStepM3() const;

 private:
  StreamPowerParams p_;
  int w_, hh_;
  double dx_;
  int substeps_;
  // Full-size buffers on huge pages (core/huge_pages.hpp): their first touch is otherwise a large share of a run.
  HugeVector<double> h_, tmp_, uplift_;
  std::vector<std::uint32_t> cells_;       // drainage cells in grid order (route())
  HugeVector<std::uint32_t> stackCells_;  // drainage cells in stack order (step(), scratch)
  std::vector<double> powLut_;  // count^m for small counts
  void configureTimeStep();
  void widenChannels();
  void diffuseAdi(RowRunner& rows);
  void diffuseExplicit(RowRunner& rows);
  bool explicitDiffusion_ = false;
  std::vector<double> adiCx_, adiInvX_, adiCy_, adiInvY_;  // Thomas coefficients along rows and columns
  double adiQ_ = -1.0;
  FlowGraph graph_;
  std::unique_ptr<NonlinearHillslope> hillslope_;  // with a critical slope
  std::uint64_t stepsTaken_ = 0;  // seeds the random routing
  DepositionScratch dep_;
};

}  // namespace orogen::erosion
