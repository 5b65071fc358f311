#include "core/hydrology/fill.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace orogen::hydrology {
namespace {

constexpr erosion::RouteOptions kRoute{true, false};  // no pass here reads receiver positions

}  // namespace

Status fillDepressions(Heightmap& height, bool epsilon, erosion::FlowGraph& g, RowRunner& rows) {
  OROGEN_TRY(erosion::routeFlow(height, g, rows, kRoute));
  if (g.pitsResolved == 0) return {};  // every cell already drains strictly downhill: nothing to fill
  const int w = height.width();
  float* h = height.data().data();
  const std::int32_t* rcv = g.receiver.data();
  const std::int32_t* st = g.stack.data();
  // The graph's label scratch (0 between calls) marks the lakes for the epsilon pass: lake[i] = the cell
  // where i's lake drains out (its root in the routing) + 1, -1 once the lake's search has set it.
  HugeVector<std::int32_t>& lake = g.scratchLabel;
  const auto cancelled = [&] {
    std::fill(lake.begin(), lake.end(), 0);
    return Error::cancelled();
  };
  // Spill heights: each cell at least its receiver's (the highest pass on its way out).
  bool done = erosion::forEachChunk(g.chunkOrder, rows, [&](int c) {
    const std::int32_t b = g.chunkStart[std::size_t(c)], e = g.chunkStart[std::size_t(c) + 1];
    for (std::int32_t k = b; k < e; ++k) {
      const std::int32_t i = st[k], r = rcv[i];
      if (r == i || !(h[r] > h[i])) continue;
      h[i] = h[r];
      if (epsilon) lake[std::size_t(i)] = lake[std::size_t(r)] != 0 ? lake[std::size_t(r)] : i + 1;
    }
  });
  if (!done) return cancelled();
  if (!epsilon) return {};
  // Epsilon: every cell one float step above its receiver at least; a lake instead rises one step per
  // breadth-first layer from its outlet (straight steps before diagonal ones), so the flow across it runs
  // straight to the outlet (as Priority-Flood + epsilon's FIFO queue has it), not to the old pit.
  const std::int32_t off[8] = {-w, w, -1, 1, -w - 1, -w + 1, w - 1, w + 1};
  done = erosion::forEachChunk(g.chunkOrder, rows, [&](int c) {
    std::vector<std::int32_t> todo;
    const std::int32_t b = g.chunkStart[std::size_t(c)], e = g.chunkStart[std::size_t(c) + 1];
    for (std::int32_t k = b; k < e; ++k) {
      const std::int32_t i = st[k], r = rcv[i];
      if (r == i) continue;
      const std::int32_t id = lake[std::size_t(i)];
      if (id == -1) {  // set by its lake's search
        lake[std::size_t(i)] = 0;
        continue;
      }
      h[i] = std::max(h[i], nextUp(h[r]));
      if (id == 0) continue;
      // A lake's outlet cell (the lake lies above it in the stack, in this chunk): search the whole lake.
      lake[std::size_t(i)] = 0;
      todo.assign(1, i);
      for (std::size_t begin = 0; begin < todo.size();) {
        const std::size_t end = todo.size();
        for (const int j0 : {0, 4})
          for (std::size_t q = begin; q < end; ++q) {
            const std::int32_t cur = todo[q];
            for (int j = j0; j < j0 + 4; ++j) {
              const std::int32_t m = cur + off[j];  // lake cells are interior: every neighbour exists
              if (lake[std::size_t(m)] != id) continue;
              lake[std::size_t(m)] = -1;
              h[m] = std::max(h[m], nextUp(h[cur]));
              todo.push_back(m);
            }
          }
        begin = end;
      }
    }
  });
  if (!done) return cancelled();
  return {};
}

Status fillDepressions(Heightmap& height, bool epsilon, RowRunner& rows) {
  erosion::FlowGraphLease g;
  return fillDepressions(height, epsilon, *g, rows);
}

Status breachDepressions(Heightmap& height, erosion::FlowGraph& g, RowRunner& rows) {
  OROGEN_TRY(erosion::routeFlow(height, g, rows, kRoute));
  if (g.pitsResolved == 0) return {};
  float* h = height.data().data();
  const std::int32_t* rcv = g.receiver.data();
  const std::int32_t* st = g.stack.data();
  const bool done = erosion::forEachChunk(g.chunkOrder, rows, [&](int c) {
    const std::int32_t b = g.chunkStart[std::size_t(c)], e = g.chunkStart[std::size_t(c) + 1];
    for (std::int32_t k = e - 1; k >= b; --k) {  // donors before their receiver
      const std::int32_t i = st[k], r = rcv[i];
      if (r != i) h[r] = std::min(h[r], nextDown(h[i]));
    }
  });
  if (!done) return Error::cancelled();
  return {};
}

Status breachDepressions(Heightmap& height, RowRunner& rows) {
  erosion::FlowGraphLease g;
  return breachDepressions(height, *g, rows);
}

Status lakeMap(const Heightmap& original, const Heightmap& filled, const erosion::FlowGraph& g,
               const LakeParams& params, Heightmap& lakes, RowRunner& rows) {
  const int w = filled.width(), hh = filled.height();
  const float* h0 = original.data().data();
  const float* h1 = filled.data().data();
  float* out = lakes.data().data();
  const double scale = filled.extent().maxHeightMetres / params.lakeDepthMetres;
  const auto value = [&](std::size_t i) {
    return float(std::clamp((double(h1[i]) - double(h0[i])) * scale, 0.0, 1.0));
  };
  if (params.minDepthMetres <= 0.0 || g.size() != filled.sampleCount()) {
    if (!rows.forRows(hh, [&](int y0, int y1) {
          for (std::size_t i = std::size_t(y0) * std::size_t(w); i < std::size_t(y1) * std::size_t(w); ++i) out[i] = value(i);
        }))
      return Error::cancelled();
    return {};
  }
  // Deepest point of each lake: raised cells connected through receivers form subtrees of the routing; gather
  // the maximum towards each subtree's root (reverse stack order), then hand it back to every cell of it.
  HugeVector<float> deepest(g.size());
  const std::int32_t* rcv = g.receiver.data();
  const std::int32_t* st = g.stack.data();
  const auto raised = [&](std::int32_t i) { return h1[i] > h0[i]; };
  const bool done = erosion::forEachChunk(g.chunkOrder, rows, [&](int c) {
    const std::int32_t b = g.chunkStart[std::size_t(c)], e = g.chunkStart[std::size_t(c) + 1];
    for (std::int32_t k = b; k < e; ++k) {
      const std::int32_t i = st[k];
      deepest[std::size_t(i)] = raised(i) ? h1[i] - h0[i] : 0.0f;
    }
    for (std::int32_t k = e - 1; k >= b; --k) {
      const std::int32_t i = st[k], r = rcv[i];
      if (r != i && raised(i) && raised(r)) deepest[std::size_t(r)] = std::max(deepest[std::size_t(r)], deepest[std::size_t(i)]);
    }
    for (std::int32_t k = b; k < e; ++k) {
      const std::int32_t i = st[k], r = rcv[i];
      if (r != i && raised(i) && raised(r)) deepest[std::size_t(i)] = deepest[std::size_t(r)];
    }
  });
  if (!done) return Error::cancelled();
  const double minDepth = params.minDepthMetres / filled.extent().maxHeightMetres;
  if (!rows.forRows(hh, [&](int y0, int y1) {
        for (std::size_t i = std::size_t(y0) * std::size_t(w); i < std::size_t(y1) * std::size_t(w); ++i)
          out[i] = double(deepest[i]) < minDepth ? 0.0f : value(i);
      }))
    return Error::cancelled();
  return {};
}

}  // namespace orogen::hydrology
