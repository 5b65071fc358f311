#include "core/erosion/flow_routing.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <tuple>
#include <type_traits>

#include "core/erosion/flow_pits.hpp"
#include "core/erosion/receivers_simd.hpp"

namespace orogen::erosion {

namespace detail {

// donors[c] bit k set when neighbour k of c has c as its receiver (edge cells are never donors).
void computeDonorMasks(const std::int32_t* rcv, int w, int hh, std::uint8_t* donors, RowRunner& rows) {
  const std::int32_t off[8] = {-w, w, -1, 1, -w - 1, -w + 1, w - 1, w + 1};
  const auto edgeAware = [&](int x, int y) {
    const std::int32_t c = y * w + x;
    unsigned m = 0;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx <= 0 || ny <= 0 || nx >= w - 1 || ny >= hh - 1) continue;
      m |= unsigned(rcv[ny * w + nx] == c) << k;
    }
    donors[c] = std::uint8_t(m);
  };
  rows.forRows(hh, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      if (y < 2 || y >= hh - 2 || w < 5) {
        for (int x = 0; x < w; ++x) edgeAware(x, y);
        continue;
      }
      for (int x : {0, 1, w - 2, w - 1}) edgeAware(x, y);
      // Every neighbour is interior: a branch-free loop over the row the compiler vectorises.
      const std::int32_t base = y * w;
      const std::int32_t* r[8];
      for (int k = 0; k < 8; ++k) r[k] = rcv + base + off[k];
      std::uint8_t* out = donors + base;
      for (std::int32_t x = 2; x < w - 2; ++x) {
        const std::int32_t c = base + x;
        out[x] = std::uint8_t(unsigned(r[0][x] == c) | unsigned(r[1][x] == c) << 1 | unsigned(r[2][x] == c) << 2 |
                              unsigned(r[3][x] == c) << 3 | unsigned(r[4][x] == c) << 4 | unsigned(r[5][x] == c) << 5 |
                              unsigned(r[6][x] == c) << 6 | unsigned(r[7][x] == c) << 7);
      }
    }
  });
}

}  // namespace detail

namespace {

using detail::computeDonorMasks;
using detail::kDx;
using detail::kDy;
using detail::resolvePits;

constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr int kChunks = 64;  // fixed: the stack layout must not depend on the thread count


// splitmix64's finaliser: a bijection of 64-bit words with full avalanche.
inline std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Randomised receivers of row y with slope^p weights, p != 1 (p == 1: randomReceiversRow in receivers_simd.cpp,
// the same rule with the weights the slopes): each interior cell drains to one of its strictly lower neighbours
// with probability proportional to slope^p, u[x] in [0, 1) drawing it; cells without a strictly lower
// neighbour stay their own receiver (the same cells as D8's pits: the same slopes, the same strict comparison,
// NaN never lower). Returns the number of such cells.
template <class T>
std::int32_t randomReceiversRowPow(const T* h, int w, int y, const double* u, double p, std::int32_t* rcv) {
  const std::int32_t off[8] = {-w, w, -1, 1, -w - 1, -w + 1, w - 1, w + 1};
  const std::int32_t base = std::int32_t(y) * w;
  std::int32_t pits = 0;
  for (int x = 1; x < w - 1; ++x) {
    const std::int32_t i = base + x;
    const double hi = double(h[i]);
    double s[8];
    double best = 0.0;
    for (int k = 0; k < 8; ++k) {  // slopes, 0 for neighbours not strictly lower (and NaN)
      const double drop = hi - double(h[i + off[k]]);
      const double sk = k < 4 ? drop : drop * kInvSqrt2;
      s[k] = sk > 0.0 ? sk : 0.0;
      best = s[k] > best ? s[k] : best;
    }
    if (!(best > 0.0)) {
      rcv[i] = i;
      ++pits;
      continue;
    }
    // The first k whose cumulative weight passes target = u * total: the count of cumulative weights <= target
    // (a neighbour of weight 0 never ends the count); the last positive weight if rounding puts target at the
    // total. Weights (slope / steepest)^p: no overflow, the steepest 1.
    double c[8], acc = 0.0;
    int last = 0;
    for (int k = 0; k < 8; ++k) {
      acc += s[k] > 0.0 ? std::pow(s[k] / best, p) : 0.0;
      c[k] = acc;
      last = s[k] > 0.0 ? k : last;
    }
    const double target = u[x] * acc;
    int count = 0;
    for (int k = 0; k < 8; ++k) count += c[k] <= target ? 1 : 0;
    rcv[i] = i + off[std::min(count, last)];
  }
  return pits;
}

// Steepest descent by receiversRow (Highway, the same rule for float and double grids), or the randomised
// receivers. Also counts, per row, the interior cells left without a lower neighbour (pits and flats).
template <class T>
void computeReceivers(const T* h, int w, int hh, std::int32_t* rcv, std::vector<std::int32_t>& rowPits, RowRunner& rows,
                      const RouteOptions& options) {
  const std::uint64_t seedKey = mix64(options.randomSeed ^ 0x6A09E667F3BCC909ull);
  rowPits.assign(std::size_t(hh), 0);
  rows.forRows(hh, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const std::int32_t rowBase = std::int32_t(y) * w;
      if (y == 0 || y == hh - 1) {
        for (int x = 0; x < w; ++x) rcv[rowBase + x] = rowBase + x;
        continue;
      }
      rcv[rowBase] = rowBase;
      rcv[rowBase + w - 1] = rowBase + w - 1;
      if (!options.randomReceivers) {
        rowPits[std::size_t(y)] = receiversRow(h, w, y, rcv);
        continue;
      }
      thread_local std::vector<double> u;  // u[x] in [0, 1): a hash of (cell, seed), the cell's draw
      u.resize(std::size_t(w));
      for (int x = 1; x < w - 1; ++x)
        u[std::size_t(x)] = double(mix64(seedKey + std::uint32_t(rowBase + x)) >> 11) * 0x1.0p-53;
      rowPits[std::size_t(y)] = options.randomExponent == 1.0
                                    ? randomReceiversRow(h, w, y, u.data(), rcv)
                                    : randomReceiversRowPow(h, w, y, u.data(), options.randomExponent, rcv);
    }
  });
}

// Depth-first from `root`, appending every cell of its tree to `out` (receivers before donors), reading donors
// from a bit mask per cell (bit k: neighbour k drains here). Also appends, for
// every cell, the position of its receiver in `out` (the root's own position for the root).
inline void appendTreeMasked(std::int32_t root, int w, const std::uint8_t* donors, HugeVector<std::int32_t>& out,
                             HugeVector<std::int32_t>* outReceiverPos, std::vector<std::int32_t>& todo) {
  const std::int32_t off[8] = {-w, w, -1, 1, -w - 1, -w + 1, w - 1, w + 1};
  todo.clear();
  todo.push_back(std::int32_t(out.size()));
  if (outReceiverPos) outReceiverPos->push_back(std::int32_t(out.size()));
  out.push_back(root);
  while (!todo.empty()) {  // positions in `out`
    const std::int32_t p = todo.back();
    todo.pop_back();
    const std::int32_t c = out[std::size_t(p)];
    for (unsigned m = donors[c]; m != 0; m &= m - 1) {
      todo.push_back(std::int32_t(out.size()));
      if (outReceiverPos) outReceiverPos->push_back(p);
      out.push_back(c + off[__builtin_ctz(m)]);
    }
  }
}

template <class T>
Status routeImpl(const T* h, int w, int hh, FlowGraph& g, RowRunner& rows, RouteOptions options) {
  if (options.randomReceivers && !(std::isfinite(options.randomExponent) && options.randomExponent >= 0.0))
    return Error::usage("flow routing: randomExponent must be finite and >= 0");
  const bool resolveDepressions = options.resolveDepressions;
  const std::size_t n = std::size_t(w) * std::size_t(hh);
  g.width = w;
  g.height = hh;
  g.receiver.resize(n);
  g.stack.resize(n);
  if (g.scratchLabel.size() != n) g.scratchLabel.assign(n, 0);
  std::vector<std::int32_t> rowPits;
  computeReceivers(h, w, hh, g.receiver.data(), rowPits, rows, options);
  if (rows.cancelled()) return Error::cancelled();
  g.pitsResolved = 0;
  g.sinks = 0;
  if (resolveDepressions) {
    g.pitsResolved = resolvePits(h, w, hh, rowPits, g, rows);
    if (g.pitsResolved < 0 || rows.cancelled()) {
      g.pitsResolved = 0;
      return Error::cancelled();
    }
  }

  // Outlets in a fixed order: row 0, last row, then the west and east columns of the rows between.
  std::vector<std::int32_t> roots;
  roots.reserve(std::size_t(2 * w + 2 * hh));
  for (int x = 0; x < w; ++x) roots.push_back(x);
  for (int x = 0; x < w; ++x) roots.push_back((hh - 1) * w + x);
  for (int y = 1; y < hh - 1; ++y) {
    roots.push_back(y * w);
    roots.push_back(y * w + w - 1);
  }
  if (!resolveDepressions) {  // the pits stay: each is the root of its own tree, after the edges (row order)
    const std::size_t edgeRoots = roots.size();
    for (int y = 1; y < hh - 1; ++y)
      for (int x = 1; x < w - 1 && rowPits[std::size_t(y)] > 0; ++x)
        if (g.receiver[std::size_t(y * w + x)] == y * w + x) roots.push_back(y * w + x);
    g.sinks = int(roots.size() - edgeRoots);
  }
  const int chunks = std::min<int>(kChunks, int(roots.size()));
  // Build the largest chunks of the last call first (trees change little from one solver step to the next).
  if (g.chunkOrder.size() != std::size_t(chunks)) {
    g.chunkOrder.resize(std::size_t(chunks));
    std::iota(g.chunkOrder.begin(), g.chunkOrder.end(), 0);
  }
  g.scratchChunks.resize(std::size_t(chunks));
  const std::int32_t* rcv = g.receiver.data();
  g.scratchDonors.resize(n);
  computeDonorMasks(rcv, w, hh, g.scratchDonors.data(), rows);
  if (rows.cancelled()) return Error::cancelled();
  const std::uint8_t* donors = g.scratchDonors.data();
  if (options.receiverPositions) g.scratchChunkReceiverPos.resize(std::size_t(chunks));
  forEachChunk(g.chunkOrder, rows, [&](int c) {
    thread_local std::vector<std::int32_t> todo;
    HugeVector<std::int32_t>& out = g.scratchChunks[std::size_t(c)];
    HugeVector<std::int32_t>* outRp = options.receiverPositions ? &g.scratchChunkReceiverPos[std::size_t(c)] : nullptr;
    out.clear();
    if (outRp) outRp->clear();
    const std::size_t r0 = roots.size() * std::size_t(c) / std::size_t(chunks);
    const std::size_t r1 = roots.size() * std::size_t(c + 1) / std::size_t(chunks);
    for (std::size_t r = r0; r < r1 && !rows.cancelled(); ++r) appendTreeMasked(roots[r], w, donors, out, outRp, todo);
  });
  if (rows.cancelled()) return Error::cancelled();
  g.chunkStart.assign(std::size_t(chunks) + 1, 0);
  for (int c = 0; c < chunks; ++c)
    g.chunkStart[std::size_t(c) + 1] = g.chunkStart[std::size_t(c)] + std::int32_t(g.scratchChunks[std::size_t(c)].size());
  assert(std::size_t(g.chunkStart.back()) == n && "flow routing: a cell does not reach an outlet");
  const auto chunkSize = [&](std::int32_t c) { return g.chunkStart[std::size_t(c) + 1] - g.chunkStart[std::size_t(c)]; };
  std::iota(g.chunkOrder.begin(), g.chunkOrder.end(), 0);
  std::stable_sort(g.chunkOrder.begin(), g.chunkOrder.end(),
                   [&](std::int32_t p, std::int32_t q) { return chunkSize(p) > chunkSize(q); });
  if (options.receiverPositions) {
    g.receiverPos.resize(n);
  } else {
    HugeVector<std::int32_t>().swap(g.receiverPos);
    g.scratchChunkReceiverPos.clear();
  }
  rows.forRows(chunks, [&](int c0, int c1) {
    for (int c = c0; c < c1; ++c) {
      const std::int32_t start = g.chunkStart[std::size_t(c)];
      std::copy(g.scratchChunks[std::size_t(c)].begin(), g.scratchChunks[std::size_t(c)].end(), g.stack.begin() + start);
      if (!options.receiverPositions) continue;
      const HugeVector<std::int32_t>& rp = g.scratchChunkReceiverPos[std::size_t(c)];
      std::int32_t* dst = g.receiverPos.data() + start;
      for (std::size_t k = 0; k < rp.size(); ++k) dst[k] = start + rp[k];
    }
  });
  if (rows.cancelled()) return Error::cancelled();
  return {};
}

}  // namespace

namespace {

std::size_t graphBytes(const FlowGraph& g) {
  std::size_t b = (g.receiver.capacity() + g.stack.capacity() + g.receiverPos.capacity() + g.scratchLabel.capacity()) *
                      sizeof(std::int32_t) +
                  g.scratchDonors.capacity();
  for (const auto& v : g.scratchChunks) b += v.capacity() * sizeof(std::int32_t);
  for (const auto& v : g.scratchChunkReceiverPos) b += v.capacity() * sizeof(std::int32_t);
  return b;
}

struct GraphPool {
  std::mutex mutex;
  std::vector<std::unique_ptr<FlowGraph>> idle;  // oldest first
  static GraphPool& instance() {
    static GraphPool* pool = new GraphPool;  // never destroyed: leases may end during static destruction
    return *pool;
  }
};

}  // namespace

FlowGraphLease::FlowGraphLease() {
  GraphPool& pool = GraphPool::instance();
  std::lock_guard lock(pool.mutex);
  if (!pool.idle.empty()) {
    graph_ = std::move(pool.idle.back());  // the most recent: likely the size asked for next
    pool.idle.pop_back();
  } else {
    graph_ = std::make_unique<FlowGraph>();
  }
}

FlowGraphLease::~FlowGraphLease() {
  if (!graph_) return;
  const std::size_t bytes = graphBytes(*graph_);
  if (bytes > kMaxIdleBytes) return;
  GraphPool& pool = GraphPool::instance();
  std::lock_guard lock(pool.mutex);
  std::size_t total = bytes;
  for (const auto& g : pool.idle) total += graphBytes(*g);
  while (!pool.idle.empty() && (pool.idle.size() >= kMaxIdle || total > kMaxIdleBytes)) {
    total -= graphBytes(*pool.idle.front());
    pool.idle.erase(pool.idle.begin());
  }
  pool.idle.push_back(std::move(graph_));
}

void FlowGraphLease::releaseIdle() {
  std::vector<std::unique_ptr<FlowGraph>> idle;
  GraphPool& pool = GraphPool::instance();
  {
    std::lock_guard lock(pool.mutex);
    idle.swap(pool.idle);
  }
}

bool forEachChunk(std::span<const std::int32_t> order, RowRunner& rows, const std::function<void(int)>& fn) {
  // One task per thread (forRows blocks hold up to 16 "rows"), each pulling chunks from a shared counter.
  constexpr int kSpread = 16;
  std::atomic<std::size_t> next{0};
  return rows.forRows(std::max(1, rows.threads()) * kSpread, [&](int, int) {
    for (std::size_t k = next++; k < order.size(); k = next++) {
      if (rows.cancelled()) return;
      fn(order[k]);
    }
  });
}

Status routeFlow(const Heightmap& height, FlowGraph& graph, RowRunner& rows, RouteOptions options) {
  return routeImpl(height.data().data(), height.width(), height.height(), graph, rows, options);
}

Status routeFlow(std::span<const double> height, int width, int heightRows, FlowGraph& graph, RowRunner& rows,
                 RouteOptions options) {
  assert(height.size() == std::size_t(width) * std::size_t(heightRows));
  return routeImpl(height.data(), width, heightRows, graph, rows, options);
}

namespace {

template <class T>
void accumulateCells(const FlowGraph& g, T* a, RowRunner& rows) {
  const std::int32_t* rcv = g.receiver.data();
  const std::int32_t* st = g.stack.data();
  forEachChunk(g.chunkOrder, rows, [&](int c) {
    const std::int32_t b = g.chunkStart[std::size_t(c)], e = g.chunkStart[std::size_t(c) + 1];
    for (std::int32_t k = b; k < e; ++k) a[st[k]] = T(1);
    for (std::int32_t k = e - 1; k >= b; --k) {
      const std::int32_t i = st[k];
      if (rcv[i] != i) a[rcv[i]] += a[i];
    }
  });
}

}  // namespace

void drainageCells(const FlowGraph& g, std::vector<std::uint32_t>& cells, RowRunner& rows) {
  cells.resize(g.size());
  accumulateCells(g, cells.data(), rows);
}

void drainageCells(const FlowGraph& g, std::span<std::uint32_t> cells, RowRunner& rows) {
  assert(cells.size() == g.size());
  accumulateCells(g, cells.data(), rows);
}

void drainageCells(const FlowGraph& g, std::span<double> cells, RowRunner& rows) {
  assert(cells.size() == g.size());
  accumulateCells(g, cells.data(), rows);
}

void drainageArea(const FlowGraph& g, double cellAreaM2, std::vector<double>& area, RowRunner& rows) {
  std::vector<std::uint32_t> cells;
  drainageCells(g, cells, rows);
  area.resize(cells.size());
  rows.forRows(g.height, [&](int y0, int y1) {
    for (std::size_t i = std::size_t(y0) * std::size_t(g.width); i < std::size_t(y1) * std::size_t(g.width); ++i)
      area[i] = double(cells[i]) * cellAreaM2;
  });
}

std::size_t countPits(const Heightmap& height) {
  const int w = height.width(), hh = height.height();
  std::size_t pits = 0;
  for (int y = 1; y < hh - 1; ++y)
    for (int x = 1; x < w - 1; ++x) {
      const float v = height.at(x, y);
      bool lowest = true;
      for (int k = 0; k < 8 && lowest; ++k) lowest = v < height.at(x + kDx[k], y + kDy[k]);
      pits += lowest ? 1 : 0;
    }
  return pits;
}

}  // namespace orogen::erosion
