// Thermal erosion (talus slippage): material slides to lower neighbours where the slope exceeds the talus
// angle. docs/erosion.md has the full description.
//
// Model (Olsen 2004 style, 8 neighbours, world units): for cell i and neighbour j at distance d_ij
// (spacing or spacing * sqrt 2, metres), the excess is x_ij = max(0, h_i - h_j - tan(talus) * d_ij)
// (heights in metres, so the angle is a true angle and the result does not depend on the resolution).
// Each iteration cell i sheds out_i = strength * max_j(x_ij) / 2, shared among its lower neighbours in
// proportion to x_ij. Jacobi iterations: every cell reads a frozen copy of the previous iteration and
// gathers its own new value, h_i' = h_i - out_i + sum_j out_j * x_ji / sum_k x_jk, so the result is
// bit-identical for any thread count (and on every SIMD target: only separate Add/Sub/Mul/Div/Max).
//
// Edges: closed. Cells outside the map do not exist (no flow over the edge), so the total volume is
// conserved up to float rounding. Non-finite cells (NaN, +-inf, |h| >= 1e30) are walls: nothing flows
// into or out of them and they keep their value.
//
// Memory: one scratch map of the height's size (the double buffer) plus a few rows per running task.
#pragma once

#include "core/erosion/param_info.hpp"
#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/parallel.hpp"

namespace orogen::erosion {

struct ThermalParams {
  double talusDegrees = 35.0;  // angle of repose
  int iterations = 50;
  double strength = 0.5;  // fraction of half the largest excess moved per iteration (0..1)
};

struct ThermalReport {
  double moved = 0;     // m^3 shed by all cells over all iterations
  int iterations = 0;   // iterations run
};

// talus (optional, allocated at the height's size, else an error): where material came to rest,
// max(0, output - input) in metres / 50 m, clamped to 1 (port_scale.hpp; 0 everywhere if nothing moved).
Result<ThermalReport> thermal(const ThermalParams& p, Heightmap& height, Heightmap* talus, RowRunner& rows);

// Parameter table for the thermal node (found by key; its keys are the node's), in ThermalParams' order
// (thermal() validates by position).
inline constexpr ErosionParamInfo kThermalParamInfo[] = {
    {"talus", "°", 0.0, 89.0, 35.0, "Angle of repose: steeper slopes shed material until they reach it"},
    {"iterations", "", 0.0, 10000.0, 50.0, "Relaxation steps; more = closer to the talus angle everywhere"},
    {"strength", "", 0.0, 1.0, 0.5, "Fraction of the excess moved per iteration (1 = fastest, may ripple)"},
};

}  // namespace orogen::erosion
