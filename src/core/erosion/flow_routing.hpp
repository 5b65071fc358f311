// Single-flow-direction (D8) routing with depressions handled, the Braun & Willett (2013) stack order and
// drainage area. Used by the stream-power solver (stream_power.hpp), terrain analysis
// (analysis/geomorphometry.hpp), depression filling and breaching (hydrology/fill.hpp) and the hydrology
// nodes.
//
// Receivers: each interior cell drains to its steepest-descent neighbour among the 8, slope weighted by
// distance ((h_i - h_n) / d, d = spacing or spacing * sqrt 2); ties keep the first neighbour in the fixed
// order N, S, W, E, NW, NE, SW, SE. All four edges are outlets (base level): receiver[i] == i.
//
// Randomised receivers (RouteOptions::randomReceivers, opt-in; off by default, and then every result is the
// D8 above bit for bit): D8 locks channels onto the 8 grid directions (parallel diagonal channels, straight
// axis-aligned valleys, L-shaped scarps). With the option each interior cell drains to ONE of its strictly
// lower neighbours, picked with probability proportional to slope^p (slope = drop / distance as above,
// p = randomExponent, 1 by default; p -> infinity tends to D8, p = 0 picks uniformly), by a counter-based
// hash of (cell index, randomSeed) compared with the cumulative weights in the fixed neighbour order. The
// graph is still a single-receiver tree (what the implicit stream-power solver needs); on a plane the mean
// flow direction follows the true gradient instead of the nearest grid direction, and a new seed per time
// step averages the grid directions out of the channels (as the random-receiver variants of fastscape and
// Schwanghart et al.). The same seed gives the same graph for any thread count; pits (cells without a
// strictly lower neighbour) are exactly D8's, so the depression handling below is unchanged. p = 1 is
// vectorised with Highway (receivers_simd.hpp), other p are scalar; cost in docs/erosion.md ("Routing").
//
// Depressions: interior cells without a strictly lower neighbour (pits, flats) are resolved with the basin
// graph of Cordonnier, Bovy & Braun (2019), "carve" variant: every pit's basin is linked to its neighbour
// basins through its lowest pass (max of the two cells' heights), a minimum spanning tree (Kruskal) rooted at
// the outlets picks the spill route, and the receivers along the path from the pass down to the pit are
// reversed so the basin drains through the pass. Pits that touch at equal height (a flat: a plateau, a
// terrace, a clamped sea) are one basin: the pass path ends at one of its pits and the flat's other pits are
// routed to it breadth first (each to the neighbour that reached it); a flat of several pits that shares an
// edge at its own height with ground already routed out no higher (cells draining straight to the edge, or
// a basin oriented before it) drains breadth first from all those edges instead, each pit to the nearest.
// So a flat costs one basin, not one per cell. Chosen over priority-flood (Barnes et al. 2014) for speed:
// a priority-flood costs O(N log N) heap work on every call, the basin graph costs one parallel D8 pass
// plus work proportional to the cells of the (usually few) pit basins, which is what makes a stream-power
// step of a few milliseconds possible. The surface itself is not changed (hydrology/fill.hpp fills or breaches
// it along this routing).
//
// Stack: cells in an order where every cell comes after its receiver (outlet trees, depth first), built in
// parallel over fixed groups of outlets ("chunks"); each chunk holds complete trees, so a pass over one
// chunk touches no cell of another (consumers may process chunks in parallel and stay deterministic).
//
// Determinism: receivers are computed per cell; pits are gathered in row order; spanning-tree ties are
// broken by cell index; chunks do not depend on the thread count. The result is bit-identical for any
// number of threads.
//
// Memory: receiver + stack + receiverPos (12 bytes a cell) plus scratch kept in the graph (a basin label and a
// donor mask, 5 bytes a cell, a second copy of the stack and receiver positions in chunks, 8 bytes a cell,
// and lists proportional to the pit basins) so repeated calls allocate nothing. The large buffers ask for
// transparent huge pages (core/huge_pages.hpp): a fresh graph's first touch is otherwise a large part of a
// call's cost.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/huge_pages.hpp"
#include "core/parallel.hpp"

namespace orogen::erosion {

struct FlowGraph {
  int width = 0;
  int height = 0;
  HugeVector<std::int32_t> receiver;     // receiver[i] == i: outlet (edge cell)
  HugeVector<std::int32_t> stack;        // every cell after its receiver (size width * height)
  std::vector<std::int32_t> chunkStart;  // stack[chunkStart[k], chunkStart[k + 1]): complete outlet trees
  std::vector<std::int32_t> chunkOrder;  // chunk indices, largest chunk first (ties by index)
  // receiverPos[k]: the stack position of stack[k]'s receiver (k itself for an outlet), so passes in stack
  // order can keep per-cell values in stack order and read their receiver's value from nearby memory.
  // Empty when routed with RouteOptions::receiverPositions false.
  HugeVector<std::int32_t> receiverPos;
  int pitsResolved = 0;                  // interior local minima (incl. flat cells) rerouted by the last call
  int sinks = 0;                         // interior cells left as outlets (routeFlow with resolveDepressions false)

  std::size_t size() const { return receiver.size(); }
  int chunkCount() const { return chunkStart.empty() ? 0 : int(chunkStart.size()) - 1; }
  // Distance from cell i to its receiver in units of the grid spacing: 1, sqrt 2, or 0 for an outlet.
  double receiverDistance(std::int32_t i) const {
    const std::int32_t d = receiver[std::size_t(i)] - i;
    if (d == 0) return 0.0;
    return (d == 1 || d == -1 || d == width || d == -width) ? 1.0 : 1.4142135623730951;
  }

  // Scratch reused between calls (not part of the result).
  HugeVector<std::int32_t> scratchLabel;  // 0 everywhere between calls
  HugeVector<std::uint8_t> scratchDonors; // bit k: neighbour k drains into the cell
  std::vector<HugeVector<std::int32_t>> scratchChunks;
  std::vector<HugeVector<std::int32_t>> scratchChunkReceiverPos;  // receiver positions within each chunk
  struct PassLink {  // a candidate pass between two basins (0 = the outlets), ca in basin a
    double weight;
    std::int32_t a, b, ca, cb;
  };
  std::vector<PassLink> scratchLinks;
};

// A FlowGraph lent from a small process-wide pool (at most kMaxIdle idle graphs, kMaxIdleBytes of buffers): a
// graph handed back keeps its buffers, so the next routing at that size (the next hydrology node, the next
// evaluation) neither allocates nor pays the first touch of ~20 bytes a cell. Thread-safe; the graph returns
// to the pool when the lease ends.
class FlowGraphLease {
 public:
  FlowGraphLease();
  ~FlowGraphLease();
  FlowGraphLease(const FlowGraphLease&) = delete;
  FlowGraphLease& operator=(const FlowGraphLease&) = delete;
  FlowGraph& operator*() { return *graph_; }
  FlowGraph* operator->() { return graph_.get(); }

  // Frees the idle graphs (tests that measure what a node allocates start from an empty pool).
  static void releaseIdle();

  static constexpr std::size_t kMaxIdle = 2;
  static constexpr std::size_t kMaxIdleBytes = std::size_t(1) << 30;

 private:
  std::unique_ptr<FlowGraph> graph_;
};

// Runs fn(chunk) for every chunk in `order` in parallel, one chunk per task: the workers take the next
// chunk of `order` as they become free, so with order = FlowGraph::chunkOrder (largest first) a basin of a
// quarter of the map starts first instead of last. Chunks are independent: the result does not depend on
// the order or the thread count. Returns false if cancelled.
bool forEachChunk(std::span<const std::int32_t> order, RowRunner& rows, const std::function<void(int chunk)>& fn);

struct RouteOptions {
  // false: pits and flat cells are not rerouted but stay sinks (receiver[i] == i, roots of their own trees
  // after the edge outlets; counted in FlowGraph::sinks), so their flow ends there.
  bool resolveDepressions = true;
  // false: leave receiverPos empty (saves 8 bytes a cell of writes and memory when no pass needs it).
  bool receiverPositions = true;
  // true: randomised receivers (see the top of this file) instead of D8 steepest descent. randomSeed picks
  // the graph (pass a new one per time step to average grid directions out); randomExponent (finite, >= 0)
  // is p in the slope^p weights. Both are ignored when randomReceivers is false.
  bool randomReceivers = false;
  std::uint64_t randomSeed = 0;
  double randomExponent = 1.0;
};

// Routes flow over `height` (only the values matter; spacing is uniform). Fills receiver, stack, chunkStart,
// chunkOrder and receiverPos. Returns Error::cancelled() if the runner was cancelled, Error::usage() for a
// randomExponent that is negative or not finite.
Status routeFlow(const Heightmap& height, FlowGraph& graph, RowRunner& rows, RouteOptions options = {});
// The same on a double-precision grid (row-major, width * height values), for solvers working in metres.
Status routeFlow(std::span<const double> height, int width, int heightRows, FlowGraph& graph, RowRunner& rows,
                 RouteOptions options = {});

// Drainage area in cells (each cell counts itself): exact integers, so order-independent.
void drainageCells(const FlowGraph& graph, std::vector<std::uint32_t>& cells, RowRunner& rows);
// The same into a buffer of graph.size() values (doubles hold the counts exactly).
void drainageCells(const FlowGraph& graph, std::span<std::uint32_t> cells, RowRunner& rows);
void drainageCells(const FlowGraph& graph, std::span<double> cells, RowRunner& rows);
// Drainage area in m^2 = cells upstream (self included) * cellAreaM2 (cellAreaM2 = spacing^2).
void drainageArea(const FlowGraph& graph, double cellAreaM2, std::vector<double>& area, RowRunner& rows);

// Depression filling and breaching (on this routing): hydrology/fill.hpp.

// Interior cells strictly lower than all 8 neighbours on the raw surface (edges excluded).
std::size_t countPits(const Heightmap& height);

}  // namespace orogen::erosion
