// The implicit stream-power incision pass over stack chunks (complete outlet trees), shared by the
// stream-power solver (stream_power.hpp). Receivers first, as described there.
#pragma once

#include <cstddef>
#include <cstdint>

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

}  // namespace orogen::erosion
