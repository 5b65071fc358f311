// Internal to the flow routing (flow_routing.cpp and flow_pits.cpp; not for other users): the pieces the
// two files share.
#pragma once

#include <cstdint>
#include <vector>

#include "core/erosion/flow_routing.hpp"
#include "core/parallel.hpp"

namespace orogen::erosion::detail {

// Neighbour order N, S, W, E, NW, NE, SW, SE (dx, dy).
inline constexpr int kDx[8] = {0, 0, -1, 1, -1, 1, -1, 1};
inline constexpr int kDy[8] = {-1, 1, 0, 0, -1, -1, 1, 1};

// donors[c] bit k set when neighbour k of c has c as its receiver (edge cells are never donors).
void computeDonorMasks(const std::int32_t* rcv, int w, int hh, std::uint8_t* donors, RowRunner& rows);

// Reroutes the interior cells left without a lower neighbour (rowPits[y]: how many in row y) through their
// basins' passes, so every cell reaches an edge (flow_routing.hpp, "Depressions"). g.scratchLabel is 0 on
// entry and on return. Returns the number of pits rerouted, or -1 if cancelled. For float and double.
template <class T>
int resolvePits(const T* h, int w, int hh, const std::vector<std::int32_t>& rowPits, FlowGraph& g, RowRunner& rows);

extern template int resolvePits<float>(const float*, int, int, const std::vector<std::int32_t>&, FlowGraph&, RowRunner&);
extern template int resolvePits<double>(const double*, int, int, const std::vector<std::int32_t>&, FlowGraph&,
                                        RowRunner&);

}  // namespace orogen::erosion::detail
