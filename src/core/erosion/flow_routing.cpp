#include "core/erosion/flow_routing.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <queue>
#include <tuple>
#include <type_traits>

#include "core/erosion/receivers_simd.hpp"

namespace orogen::erosion {
namespace {

constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr int kChunks = 64;  // fixed: the stack layout must not depend on the thread count

// Neighbour order N, S, W, E, NW, NE, SW, SE (dx, dy).
constexpr int kDx[8] = {0, 0, -1, 1, -1, 1, -1, 1};
constexpr int kDy[8] = {-1, 1, 0, 0, -1, -1, 1, 1};

// Also counts, per row, the interior cells left without a lower neighbour (pits and flats).
template <class T>
void computeReceivers(const T* h, int w, int hh, std::int32_t* rcv, std::vector<std::int32_t>& rowPits, RowRunner& rows) {
  rowPits.assign(std::size_t(hh), 0);
  std::int32_t off[8];
  for (int k = 0; k < 8; ++k) off[k] = kDy[k] * w + kDx[k];
  rows.forRows(hh, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const std::int32_t rowBase = std::int32_t(y) * w;
      if (y == 0 || y == hh - 1) {
        for (int x = 0; x < w; ++x) rcv[rowBase + x] = rowBase + x;
        continue;
      }
      rcv[rowBase] = rowBase;
      rcv[rowBase + w - 1] = rowBase + w - 1;
      if constexpr (std::is_same_v<T, double>) {
        rowPits[std::size_t(y)] = receiversRow(h, w, y, rcv);
        continue;
      }
      std::int32_t pits = 0;
      for (int x = 1; x < w - 1; ++x) {
        const std::int32_t i = rowBase + x;
        const double hi = double(h[i]);
        double best = 0.0;
        std::int32_t r = i;
        // Branch-free argmax (noise makes the branches unpredictable); strict > keeps the first of equals.
        for (int k = 0; k < 8; ++k) {
          const double drop = hi - double(h[i + off[k]]);
          const double s = k < 4 ? drop : drop * kInvSqrt2;
          const bool better = s > best;
          best = better ? s : best;
          r = better ? i + off[k] : r;
        }
        rcv[i] = r;
        pits += r == i ? 1 : 0;
      }
      rowPits[std::size_t(y)] = pits;
    }
  });
}

// Depth-first from `root`, appending every cell of its tree to `out` (receivers before donors). Only the
// root may be an edge cell: edge cells are outlets, never donors, so every other cell has 8 neighbours.
inline void appendTree(std::int32_t root, int w, int hh, const std::int32_t* rcv, std::vector<std::int32_t>& out,
                       std::vector<std::int32_t>& todo) {
  out.push_back(root);
  todo.clear();
  const int rx = root % w, ry = root / w;
  if (rx > 0 && ry > 0 && rx < w - 1 && ry < hh - 1) {
    todo.push_back(root);
  } else {
    for (int k = 0; k < 8; ++k) {
      const int nx = rx + kDx[k], ny = ry + kDy[k];
      if (nx <= 0 || ny <= 0 || nx >= w - 1 || ny >= hh - 1) continue;
      const std::int32_t n = ny * w + nx;
      if (rcv[n] == root) {
        out.push_back(n);
        todo.push_back(n);
      }
    }
  }
  const std::int32_t off[8] = {-w, w, -1, 1, -w - 1, -w + 1, w - 1, w + 1};
  while (!todo.empty()) {
    const std::int32_t c = todo.back();
    todo.pop_back();
    for (int k = 0; k < 8; ++k) {
      const std::int32_t n = c + off[k];
      if (rcv[n] == c && n != c) {
        out.push_back(n);
        todo.push_back(n);
      }
    }
  }
}

// As appendTree, reading donors from a bit mask per cell (bit k: neighbour k drains here). Also appends, for
// every cell, the position of its receiver in `out` (the root's own position for the root).
inline void appendTreeMasked(std::int32_t root, int w, const std::uint8_t* donors, std::vector<std::int32_t>& out,
                             std::vector<std::int32_t>& outReceiverPos, std::vector<std::int32_t>& todo) {
  const std::int32_t off[8] = {-w, w, -1, 1, -w - 1, -w + 1, w - 1, w + 1};
  todo.clear();
  todo.push_back(std::int32_t(out.size()));
  outReceiverPos.push_back(std::int32_t(out.size()));
  out.push_back(root);
  while (!todo.empty()) {  // positions in `out`
    const std::int32_t p = todo.back();
    todo.pop_back();
    const std::int32_t c = out[std::size_t(p)];
    for (unsigned m = donors[c]; m != 0; m &= m - 1) {
      todo.push_back(std::int32_t(out.size()));
      outReceiverPos.push_back(p);
      out.push_back(c + off[__builtin_ctz(m)]);
    }
  }
}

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

using Link = FlowGraph::PassLink;

// Basin graph + MST + carving (Cordonnier et al. 2019). Changes receivers so every cell reaches an edge.
template <class T>
// Returns the number of pits rerouted, or -1 if cancelled (checked every 1024 pits and between phases,
// so a cancel is seen within milliseconds even when pit basins cover a 16k map).
int resolvePits(const T* h, int w, int hh, const std::vector<std::int32_t>& rowPits, FlowGraph& g, RowRunner& rows) {
  std::int32_t* rcv = g.receiver.data();
  std::vector<std::int32_t> pits;
  for (int y = 1; y < hh - 1; ++y)
    for (int x = 1; x < w - 1 && rowPits[std::size_t(y)] > 0; ++x) {
      const std::int32_t i = y * w + x;
      if (rcv[i] == i) pits.push_back(i);
    }
  if (pits.empty()) return 0;
  std::vector<std::int32_t>& label = g.scratchLabel;  // all 0 on entry
  // Cells of each pit basin, basins one after another.
  // Scratch kept in the graph: repeated calls reuse the memory (no page faults, no regrowth copies).
  std::vector<std::int32_t>& cells = g.scratchCells;
  cells.clear();
  std::vector<std::int32_t> todo, basinStart;
  basinStart.reserve(pits.size() + 1);
  for (std::size_t p = 0; p < pits.size(); ++p) {
    basinStart.push_back(std::int32_t(cells.size()));
    appendTree(pits[p], w, hh, rcv, cells, todo);
    if ((p & 1023) == 1023 && rows.cancelled()) return -1;
  }
  basinStart.push_back(std::int32_t(cells.size()));
  for (std::size_t p = 0; p < pits.size(); ++p)
    for (std::int32_t k = basinStart[p]; k < basinStart[p + 1]; ++k) label[std::size_t(cells[std::size_t(k)])] = std::int32_t(p + 1);

  // Candidate passes: every pair of neighbouring cells in different basins, seen from the pit-basin side
  // (a pair of two pit basins once, from the lower label); per basin only the lowest pass to each
  // neighbour basin is kept (ties by cell index, the order Kruskal uses), so the sort below stays small.
  std::vector<Link>& links = g.scratchLinks;
  links.clear();
  std::vector<Link> local;
  const auto byNeighbourThenWeight = [](const Link& p, const Link& q) {
    return std::tie(p.b, p.weight, p.ca, p.cb) < std::tie(q.b, q.weight, q.ca, q.cb);
  };
  for (std::size_t p = 0; p < pits.size(); ++p) {
    if ((p & 1023) == 1023 && rows.cancelled()) {
      for (std::int32_t c : cells) label[std::size_t(c)] = 0;
      return -1;
    }
    local.clear();
    const std::int32_t lc = std::int32_t(p + 1);
    for (std::int32_t k = basinStart[p]; k < basinStart[p + 1]; ++k) {
      const std::int32_t c = cells[std::size_t(k)];
      for (int j = 0; j < 8; ++j) {
        const std::int32_t n = c + kDy[j] * w + kDx[j];  // interior cell: all neighbours exist
        const std::int32_t ln = label[std::size_t(n)];
        if (ln == lc || (ln != 0 && ln < lc)) continue;
        local.push_back({std::max(double(h[c]), double(h[n])), lc, ln, c, n});
      }
    }
    std::sort(local.begin(), local.end(), byNeighbourThenWeight);
    for (std::size_t i = 0; i < local.size(); ++i)
      if (i == 0 || local[i].b != local[i - 1].b) links.push_back(local[i]);
  }
  if (rows.cancelled()) {
    for (std::int32_t c : cells) label[std::size_t(c)] = 0;
    return -1;
  }
  std::sort(links.begin(), links.end(), [](const Link& p, const Link& q) {
    return std::tie(p.weight, p.ca, p.cb) < std::tie(q.weight, q.ca, q.cb);
  });
  // Kruskal.
  const std::size_t nb = pits.size() + 1;
  std::vector<std::int32_t> parent(nb);
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](std::int32_t v) {
    while (parent[std::size_t(v)] != v) {
      parent[std::size_t(v)] = parent[std::size_t(parent[std::size_t(v)])];
      v = parent[std::size_t(v)];
    }
    return v;
  };
  std::vector<std::int32_t> adjStart(nb + 1, 0);
  std::vector<Link> tree;
  tree.reserve(nb);
  for (const Link& l : links) {
    const std::int32_t ra = find(l.a), rb = find(l.b);
    if (ra == rb) continue;
    parent[std::size_t(ra)] = rb;
    tree.push_back(l);
    if (tree.size() + 1 == nb) break;
  }
  // Orient from basin 0 (breadth first) and carve each pit basin towards its parent.
  for (const Link& l : tree) {
    ++adjStart[std::size_t(l.a) + 1];
    ++adjStart[std::size_t(l.b) + 1];
  }
  for (std::size_t i = 0; i < nb; ++i) adjStart[i + 1] += adjStart[i];
  std::vector<std::int32_t> adj(std::size_t(adjStart[nb]));
  {
    std::vector<std::int32_t> fill(adjStart.begin(), adjStart.end() - 1);
    for (std::int32_t t = 0; t < std::int32_t(tree.size()); ++t) {
      adj[std::size_t(fill[std::size_t(tree[std::size_t(t)].a)]++)] = t;
      adj[std::size_t(fill[std::size_t(tree[std::size_t(t)].b)]++)] = t;
    }
  }
  std::vector<char> seen(nb, 0);
  std::vector<std::int32_t> queue{0};
  seen[0] = 1;
  for (std::size_t qi = 0; qi < queue.size(); ++qi) {
    const std::int32_t v = queue[qi];
    for (std::int32_t e = adjStart[std::size_t(v)]; e < adjStart[std::size_t(v) + 1]; ++e) {
      const Link& l = tree[std::size_t(adj[std::size_t(e)])];
      const std::int32_t u = l.a == v ? l.b : l.a;
      if (seen[std::size_t(u)]) continue;
      seen[std::size_t(u)] = 1;
      queue.push_back(u);
      // Pass cell inside basin u, its neighbour in the parent basin v.
      std::int32_t cur = l.a == u ? l.ca : l.cb;
      std::int32_t prev = l.a == u ? l.cb : l.ca;
      const std::int32_t pit = pits[std::size_t(u) - 1];
      while (cur != pit) {
        const std::int32_t next = rcv[cur];
        rcv[cur] = prev;
        prev = cur;
        cur = next;
      }
      rcv[pit] = prev;
    }
  }
  for (std::int32_t c : cells) label[std::size_t(c)] = 0;
  return int(pits.size());
}

template <class T>
Status routeImpl(const T* h, int w, int hh, FlowGraph& g, RowRunner& rows) {
  const std::size_t n = std::size_t(w) * std::size_t(hh);
  g.width = w;
  g.height = hh;
  g.receiver.resize(n);
  g.stack.resize(n);
  if (g.scratchLabel.size() != n) g.scratchLabel.assign(n, 0);
  std::vector<std::int32_t> rowPits;
  computeReceivers(h, w, hh, g.receiver.data(), rowPits, rows);
  if (rows.cancelled()) return Error::cancelled();
  g.pitsResolved = resolvePits(h, w, hh, rowPits, g, rows);
  if (g.pitsResolved < 0 || rows.cancelled()) {
    g.pitsResolved = 0;
    return Error::cancelled();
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
  g.scratchChunkReceiverPos.resize(std::size_t(chunks));
  forEachChunk(g.chunkOrder, rows, [&](int c) {
    thread_local std::vector<std::int32_t> todo;
    std::vector<std::int32_t>& out = g.scratchChunks[std::size_t(c)];
    std::vector<std::int32_t>& outRp = g.scratchChunkReceiverPos[std::size_t(c)];
    out.clear();
    outRp.clear();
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
  g.receiverPos.resize(n);
  rows.forRows(chunks, [&](int c0, int c1) {
    for (int c = c0; c < c1; ++c) {
      const std::int32_t start = g.chunkStart[std::size_t(c)];
      std::copy(g.scratchChunks[std::size_t(c)].begin(), g.scratchChunks[std::size_t(c)].end(), g.stack.begin() + start);
      const std::vector<std::int32_t>& rp = g.scratchChunkReceiverPos[std::size_t(c)];
      std::int32_t* dst = g.receiverPos.data() + start;
      for (std::size_t k = 0; k < rp.size(); ++k) dst[k] = start + rp[k];
    }
  });
  if (rows.cancelled()) return Error::cancelled();
  return {};
}

}  // namespace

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

Status routeFlow(const Heightmap& height, FlowGraph& graph, RowRunner& rows) {
  return routeImpl(height.data().data(), height.width(), height.height(), graph, rows);
}

Status routeFlow(std::span<const double> height, int width, int heightRows, FlowGraph& graph, RowRunner& rows) {
  assert(height.size() == std::size_t(width) * std::size_t(heightRows));
  return routeImpl(height.data(), width, heightRows, graph, rows);
}

void drainageCells(const FlowGraph& g, std::vector<std::uint32_t>& cells, RowRunner& rows) {
  cells.resize(g.size());
  std::uint32_t* a = cells.data();
  const std::int32_t* rcv = g.receiver.data();
  const std::int32_t* st = g.stack.data();
  forEachChunk(g.chunkOrder, rows, [&](int c) {
    const std::int32_t b = g.chunkStart[std::size_t(c)], e = g.chunkStart[std::size_t(c) + 1];
    for (std::int32_t k = b; k < e; ++k) a[st[k]] = 1;
    for (std::int32_t k = e - 1; k >= b; --k) {
      const std::int32_t i = st[k];
      if (rcv[i] != i) a[rcv[i]] += a[i];
    }
  });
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

Status fillDepressions(Heightmap& height, bool epsilon, RowRunner& rows) {
  const int w = height.width(), hh = height.height();
  float* h = height.data().data();
  using Item = std::pair<float, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;  // ties: lower index first
  std::vector<std::int32_t> pit;                                         // cells at the current level
  std::vector<char> closed(height.sampleCount(), 0);
  for (int y = 0; y < hh; ++y)
    for (int x = 0; x < w; ++x)
      if (x == 0 || y == 0 || x == w - 1 || y == hh - 1) {
        const std::int32_t i = y * w + x;
        closed[std::size_t(i)] = 1;
        open.push({h[i], i});
      }
  std::size_t done = 0;
  while (!open.empty() || !pit.empty()) {
    std::int32_t c;
    if (!pit.empty()) {
      c = pit.back();
      pit.pop_back();
    } else {
      c = open.top().second;
      open.pop();
    }
    if ((++done & 0xFFFF) == 0 && rows.cancelled()) return Error::cancelled();
    const int x = c % w, y = c / w;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= hh) continue;
      const std::int32_t n = ny * w + nx;
      if (closed[std::size_t(n)]) continue;
      closed[std::size_t(n)] = 1;
      const float level = epsilon ? std::nextafter(h[c], std::numeric_limits<float>::infinity()) : h[c];
      if (h[n] <= level) {
        h[n] = level;
        pit.push_back(n);
      } else {
        open.push({h[n], n});
      }
    }
  }
  return {};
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
