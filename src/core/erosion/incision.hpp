// The implicit stream-power incision pass over stack chunks (complete outlet trees), shared by the
// stream-power solver (stream_power.hpp). Receivers first, as described there.
//
// Erosion-deposition (Davy & Lague 2009, implicit as in Yuan et al. 2019, JGR Earth Surface 124):
//   dh/dt = U - K A^m S^n + (G / A) Qs,   Qs = the volume eroded upstream (net of deposition) per year.
// A = the cells draining here (itself included) x cell area: G Qs / A is G times the mean net erosion rate
// upstream. Per cell, with h* the height before incision, F = K dt A^m / L^n and qin what reaches it from
// its donors (each passes on what reached it plus its net loss h* - h; metres x cells per step):
//   h = h* + c qin - F (h - h_receiver),   c = min(G / cells, 1)   (never more laid down than arrives),
// and the fill rule of inciseTrees: a cell whose h* + c qin is not above its receiver is set just above it
// (lakes fill, paid for by the sediment passed downstream, so qin may go negative and eroded = deposited +
// out holds exactly).
//
// n == 1 (exact): the system is linear in the heights for a given set of filled cells. Donors first (reverse
// stack order), each cell's qin is an affine function of its own new height (the sum of its donors' outgoing
// fluxes), so its height and outgoing flux are affine in its receiver's: one pass accumulates those
// coefficients, one receivers-first pass substitutes them. Which cells the fill rule holds is guessed (those
// it held last step) and found by the substitution; the pair of passes is repeated with the set found while
// the cells found on the other side can move a height by kDepositionTolMetres or more (estimated from how far
// their fluxes were off) and the last repeat moved one by that much (kDepositionMaxIterations pairs at most;
// a step after the first mostly takes one).
// n != 1: Gauss-Seidel iterations between the sediment flux and the heights (Newton per cell): the first
// pass is the detachment-limited one (qin = 0); then, repeatedly, qin is summed donors first and the heights
// solved receivers first, until no height moved by kDepositionTolMetres or after kDepositionMaxIterations.
// Deterministic: a chunk's passes read only the chunk.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/parallel.hpp"

namespace orogen::erosion {

inline constexpr std::size_t kIncisionLut = 4096;  // count^m tabulated below this many cells

struct Incision {
  double* h;               // grid order
  double* hs;              // the new heights in stack order (scratch)
  std::uint32_t* a;        // drainage cells in stack order (scratch)
  const std::int32_t* st;  // stack
  const std::int32_t* rp;  // stack position of each entry's receiver
  const double* lut;  // max(count, minCells)^m below kLut
  double minCells;    // channelAreaM2 / cell area
  double fOrth, fDiag;  // K dt cellArea^m / L^n for the two neighbour distances
  double m, n;
  int w;
  bool linear, erode;
};

// Drainage area then implicit incision over stack[b, e) (complete outlet trees).
void inciseTrees(const Incision& job, std::int32_t b, std::int32_t e, const RowRunner& rows);

inline constexpr double kDepositionTolMetres = 1e-3;  // largest height change between passes to go on
inline constexpr int kDepositionMaxIterations = 20;   // height passes at most

// Buffers and results of the erosion-deposition pass (stack order; only allocated when G > 0): 26 bytes a
// cell for n == 1, 16 otherwise.
struct DepositionScratch {
  std::vector<double> ht;    // heights before incision (h*)
  std::vector<double> qin;   // n != 1: sediment reaching each cell; n == 1: its affine coefficients' constant
  std::vector<double> dq;    // n == 1: d qin / d h of each cell
  std::vector<std::uint8_t> filled;      // n == 1: the fill rule holds (guessed, then as found)
  std::vector<std::uint8_t> filledGrid;  // n == 1: the same in grid order, kept as the next step's guess
  std::vector<int> iterations;  // per chunk: height passes taken
  std::vector<double> out;      // per chunk: sediment leaving through its outlets, metres x cells per step
  void resize(std::size_t cells, int chunks, bool linear);
};

struct Deposition {
  double g;  // G (> 0)
  DepositionScratch* scratch;  // ht and qin sized like the stack, iterations and out like the chunks
};

// Drainage area then erosion-deposition over stack[b, e) (chunk c): writes job.h (grid order) and
// dep.scratch->iterations[c], out[c].
void depositTrees(const Incision& job, const Deposition& dep, int c, std::int32_t b, std::int32_t e,
                  const RowRunner& rows);

}  // namespace orogen::erosion
