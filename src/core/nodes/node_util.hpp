// Helpers shared by the node implementations.
#pragma once

#include <algorithm>

#include "core/node.hpp"
#include "core/parallel.hpp"

namespace orogen::nodes {

// Copies the node's primary input into `out` (same size), row blocks in parallel: for filters that then work
// on their output in place (erosion, hydrology).
inline void copyInput(const NodeRunContext& ctx, Heightmap& out) {
  const Heightmap& in = *ctx.input;
  ctx.rows.forRows(out.height(), [&](int y0, int y1) {
    std::copy(in.row(y0), in.row(y0) + std::size_t(y1 - y0) * std::size_t(out.width()), out.row(y0));
  });
}

// Sets every sample of `out` (if not null) to 0, in parallel: for a port a node draws into sparsely (outputs
// come unwritten, see NodeType::run()).
inline void zeroFill(Heightmap* out, RowRunner& rows) {
  if (!out) return;
  rows.forRows(out->height(), [&](int y0, int y1) {
    std::fill(out->row(y0), out->row(y0) + std::size_t(y1 - y0) * std::size_t(out->width()), 0.0f);
  });
}

}  // namespace orogen::nodes
