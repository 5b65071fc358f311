// Steepest-descent (D8) and randomised receivers of one grid row, vectorised with Highway (flow_routing.cpp
// uses it for every grid: double precision, the stream-power solver's hot path, and float, the hydrology
// nodes'). Bit-identical to the scalar rule (the scalar tail of each row) on every SIMD target: the same exact
// double subtractions and products, compared strictly in the same neighbour order.
#pragma once

#include <cstdint>

namespace orogen::erosion {

// Writes rcv[y * w + x] for the interior cells x in [1, w - 1) of row y (1 <= y < hh - 1): the steepest-descent
// neighbour (first of equals in the order N, S, W, E, NW, NE, SW, SE; diagonal drops divided by sqrt 2), or the
// cell itself where no neighbour is strictly lower. Returns the number of such cells.
std::int32_t receiversRow(const double* h, int w, int y, std::int32_t* rcv);
// The same on float heights (each promoted to double, as the scalar rule does): the float grids' path.
std::int32_t receiversRow(const float* h, int w, int y, std::int32_t* rcv);

// Randomised receivers with slope^1 weights (flow_routing.hpp, RouteOptions::randomReceivers): for each interior
// cell x of row y, u[x] in [0, 1) picks among the strictly lower neighbours with probability proportional to
// their slope (the first whose cumulative slope in neighbour order exceeds u[x] * the total). Cells without a
// strictly lower neighbour (D8's pits exactly) stay their own receiver; returns their number. The same on
// every SIMD target (the same double operations in the same order).
std::int32_t randomReceiversRow(const double* h, int w, int y, const double* u, std::int32_t* rcv);
std::int32_t randomReceiversRow(const float* h, int w, int y, const double* u, std::int32_t* rcv);

}  // namespace orogen::erosion
