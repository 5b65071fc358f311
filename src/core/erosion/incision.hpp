// The implicit stream-power incision pass over stack chunks (complete outlet trees), shared by the
// stream-power solver (stream_power.hpp). Receivers first, as described there.
//
// Erosion-deposition (Davy & Lague 2009, implicit as in Yuan et al. 2019, JGR Earth Surface 124):
//   dh/dt = U - K A^m S^n + (G / A) Qs,   Qs = the volume eroded upstream (net of deposition) per year.
// Per chunk, Gauss-Seidel iterations between the sediment flux and the heights: the first pass is the
// detachment-limited one (Qs = 0); then, repeatedly, Qs is summed donors first (reverse stack order; each
// cell passes on what reached it plus its own net loss h* - h) and the heights are
// solved receivers first with h* + G Qs_in dt / A in place of h* (n == 1 closed form, else Newton; the fill
// rule of inciseTrees: lakes fill, paid for by the sediment passed downstream, so eroded = deposited + out;
// never more laid down than arrives), until no height moved by more than kDepositionTolMetres or after
// kDepositionMaxIterations passes. A = the cells draining here (itself included) x cell area: G Qs / A is G
// times the mean net erosion rate upstream. Deterministic: a chunk's iterations read only the chunk.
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

inline constexpr double kDepositionTolMetres = 1e-3;  // Gauss-Seidel: largest height change between passes
inline constexpr int kDepositionMaxIterations = 20;   // Gauss-Seidel: height passes at most

// Buffers and results of the erosion-deposition pass (stack order; only allocated when G > 0).
struct DepositionScratch {
  std::vector<double> ht;    // heights before incision (h*)
  std::vector<double> qin;   // sediment reaching each cell from upstream, metres x cells per step
  std::vector<int> iterations;  // per chunk: height passes taken
  std::vector<double> out;      // per chunk: sediment leaving through its outlets, metres x cells per step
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
