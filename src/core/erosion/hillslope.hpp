// Nonlinear hillslope transport (Roering, Kirchner & Dietrich 1999):
//
//   dh/dt = -div q,   q = -K(S) grad h,   K(S) = D / (1 - (S / Sc)^2),   S = |grad h|
//
// so the flux F(S) = K(S) S rises sharply as the slope S nears the critical slope Sc: hilltops are convex
// (curvature -U/D at a divide under uplift U), lower slopes straight, approaching Sc.
//
// Regularised law. Beyond S0 = r0 Sc the flux continues as its tangent line, F(S) = F(S0) + T0 (S - S0),
// where r0 is chosen so the tangent there is T0 = dF/dS = kMaxTangentRatio * D (1000 D: r0 = 0.9776), so
// the law is C1, finite for any slope and both conductances below are bounded by 1000 D. What is left above
// Sc after the implicit part is removed by the critical-slope projection (3. below): the law's own limit.
//
// A step of dt (heights in metres) has three parts.
// 1. Newton-linearised backward Euler, split by direction. On each cell face f (between cells i and j, j the
//    +x or +y side), from the surface at the start of the step:
//      Sn = (h_j - h_i) / dx (across the face), St = the face-parallel gradient (central differences of the
//      two cells, averaged), S^2 = Sn^2 + St^2; K = F(S) / S (secant), T = dF/dS (tangent);
//      G_f = K + (T - K) Sn^2 / S^2   the derivative of the face flux with respect to Sn (Newton).
//    The face flux is linearised as  F_f(new) = G_f Sn(new) - (G_f - K) Sn(old), giving
//      (I - dt Dx G Dx) u  = h_old + the explicit part of the x faces     rows implicit    (Thomas per row)
//      (I - dt Dy G Dy) h' = u     + the explicit part of the y faces     columns implicit (Thomas per column)
//    (first-order Lie splitting). Newton makes the linear amplification of every mode
//    (1 + mu (G-K)) / (1 + mu G), in (0, 1], for any dt: no Picard-style 2-cycles or staircases at large dt
//    with slopes near Sc (where frozen-K Picard oscillates once d ln K / d ln S > 1).
// 2. Max-principle limiter. The explicit part (G - K) Sn(old) is anti-diffusive and can take a line (row in
//    the first sweep, column in the second) outside the range of its input. Such a line (only those: the
//    check is a pass over the result) is solved again with Picard faces (G = K, no explicit flux) around
//    every cell whose right-hand side left that range, until all do not; a tridiagonal M-matrix solve of
//    in-range right-hand sides stays in range, so neither sweep makes a new extremum. (A local, 3-cell
//    range fires in smooth transients and its Picard faces build staircases: the line range is used.)
// 3. Critical-slope projection. Any one linearisation piles material at the foot of slopes far above Sc
//    (K jumps by up to 1000 there), so a 3 Sc cone still has 2.7 Sc faces after 10 steps of 1e5 yr. Each
//    row, then each column, is projected (mass-conserving L2 projection, pool-adjacent-violators: O(n),
//    each pooled run becomes a ramp at the cap, within its old range) onto |Sn| <= sqrt(Sc^2 - St^2) with
//    St from the neighbouring lines (floor Sc / sqrt 2), so slopes diagonal to the grid are capped too;
//    lines in two colours (odd, then even) so the caps read only lines nobody writes at the time. A 2 Sc
//    cone at dt 1e5 is within 1.1 Sc (max 2x2-block gradient) after 4 steps, a rough 3 Sc one after 5.
//    Clips at the fixed ends count as outflow.
// The cost per step is fixed (one pass of each sweep, a checking pass, the projection's scans; re-solves
// and pooling only where needed): linear in the samples at any dt and resolution. Steady states of the
// discrete law below Sc are fixed points of the step (the limiter and projection do not act there).
//
// Edges: the first and last row and column are fixed (base level, Dirichlet); what flows into them is
// lastBoundaryOutflowM3() (so interior volume change == -outflow to round-off). Flux form: conservative.
//
// Determinism: each row (then each block of columns) is solved by one task from data no other task writes;
// the outflow is summed per row and per column, then in index order. Bit-identical for any thread count.
// Cancellation: checked between the passes (and per block of rows within them); when cancelled h is
// unchanged (the result is built in scratch and copied into h only once every pass completed).
//
// Memory: three double scratch maps (24 bytes a sample: the result, face coefficients / the projection's
// cumulative caps, explicit face fluxes / its block sums) plus 8 bytes per row and column; allocated on
// construction, so steps allocate nothing.
#pragma once

#include <span>
#include <vector>

#include "core/error.hpp"
#include "core/huge_pages.hpp"
#include "core/parallel.hpp"

namespace orogen::erosion {

struct FaceLaw;
struct HillslopeParams {
  double diffusivity = 0.01;    // D, m^2 / yr (the low-slope, linear limit)
  double criticalSlope = 1.2;   // Sc, m / m
};

// The tangent of the flux law is capped at this times D (the regularisation above).
inline constexpr double kMaxTangentRatio = 1000.0;
// The critical-slope projection caps a face's normal slope at sqrt(Sc^2 - St^2), but not below this times Sc.
inline constexpr double kMinCapFraction = 0.7071067811865476;

class NonlinearHillslope {
 public:
  NonlinearHillslope(int width, int height, double spacingMetres);
  NonlinearHillslope(const NonlinearHillslope&) = delete;
  NonlinearHillslope& operator=(const NonlinearHillslope&) = delete;

  // Advances h (metres, row-major width*height) by dt years. Edge rows/columns are fixed (base level).
  // Deterministic and bit-identical for any thread count; returns Error::cancelled() if cancelled (h is
  // then unchanged). Error::usage for D < 0, Sc <= 0, dt < 0, non-finite values or a wrong h size.
  Status step(std::span<double> h, const HillslopeParams& p, double dtYears, RowRunner& rows);
  // What the projection leaves steep, cell by cell: every face between interior 4-neighbours dropping more than
  // 1.01 criticalSlope * spacing gets half its excess moved across it and the two cells are looked at again (all
  // four faces of each), from a worklist in a fixed order (sequential, so deterministic), at most maxVisits cell
  // visits. Faces to the fixed edges are left alone (an edge would feed its neighbour without end: the caller
  // moves the edges). The first scan is parallel and linear in the samples; the rest costs what is steep
  // (eroded-alps at 1025²: 0.13-0.44 visits a sample). Returns the cells still steep (0: every interior face
  // within 1.01 of the cap, so every interior central-difference gradient within 1.01 sqrt 2 Sc). h changes only
  // where steep; interior mass conserved exactly. Cancelled: Error::cancelled(), h partly relaxed (finite,
  // within its old range).
  Result<std::size_t> relaxSteepFaces(std::span<double> h, double criticalSlope, std::size_t maxVisits, RowRunner& rows);
  // Linearised implicit solves per step (always 1: one Newton-linearised split step, no sub-steps; the
  // limiter's re-solves of single lines are not counted).
  int lastIterations() const { return iterations_; }
  // Volume (m^3) that crossed from the interior into the fixed edges during the last step (negative: in).
  double lastBoundaryOutflowM3() const { return outflow_; }
  // Scratch bytes per sample (for the node's memory declaration).
  static constexpr int kScratchBytesPerSample = 24;

 private:
  bool implicitStep(const FaceLaw& law, const double* s, RowRunner& rows);
  bool projectSteepSlopes(double criticalSlope, RowRunner& rows);
  double sumOutflow();
  int w_, hh_;
  double dx_;
  // Zero-filled on first use, in parallel (zeroScratch): at 4097² the three are 400 MB, whose first touch in the
  // constructor took longer than a cancel may wait.
  using Scratch = std::vector<double, UninitHugePageAllocator<double>>;
  Scratch u_;   // row-sweep result, then the column sweep's forward values and result
  Scratch a_;   // per face: dt G / dx^2 (x faces of a row while it is swept, then y faces)
  Scratch c_;   // per face: explicit flux dt (G - K) / dx^2 (h_j - h_i); Thomas scratch
  bool zeroed_ = false;
  bool zeroScratch(RowRunner& rows);  // false if cancelled
  std::vector<double> rowOut_, colOut_;  // outflow per row (x sweep) and per column (y sweep)
  int iterations_ = 0;
  double outflow_ = 0.0;
};

}  // namespace orogen::erosion
