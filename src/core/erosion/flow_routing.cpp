#include "core/erosion/flow_routing.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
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

// Steepest descent by receiversRow (Highway, the same rule for float and double grids). Also counts, per row,
// the interior cells left without a lower neighbour (pits and flats).
template <class T>
void computeReceivers(const T* h, int w, int hh, std::int32_t* rcv, std::vector<std::int32_t>& rowPits, RowRunner& rows) {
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
      rowPits[std::size_t(y)] = receiversRow(h, w, y, rcv);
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

// The neighbour offsets in kDx/kDy order (N, S, W, E, NW, NE, SW, SE) on a grid `w` wide.
struct Offsets {
  std::int32_t o[8];
  explicit Offsets(int w) : o{-w, w, -1, 1, -w - 1, -w + 1, w - 1, w + 1} {}
  std::int32_t operator[](int k) const { return o[k]; }
};

// The interior cells left as their own receiver (pits and flat cells), in row order.
std::vector<std::int32_t> collectPits(const std::int32_t* rcv, int w, int hh, const std::vector<std::int32_t>& rowPits) {
  std::vector<std::int32_t> pits;
  for (int y = 1; y < hh - 1; ++y)
    for (int x = 1; x < w - 1 && rowPits[std::size_t(y)] > 0; ++x) {
      const std::int32_t i = y * w + x;
      if (rcv[i] == i) pits.push_back(i);
    }
  return pits;
}

// The pit basins: pits that touch a pit of the same height (a flat) are one. Basin u (0-based; its label is
// u + 1, 0 being the outlets) holds pits[start[u], start[u + 1]), in row order; basins are numbered by their
// first pit in row order.
struct PitBasins {
  std::int32_t count = 0;
  std::vector<std::int32_t> start;
  std::vector<std::int32_t> pits;
};

// Unions the pits that touch a pit of the same height (union by the smaller index: deterministic). `label`
// is 0 everywhere on entry and on return.
template <class T>
PitBasins groupFlats(const T* h, int w, const std::vector<std::int32_t>& pits, HugeVector<std::int32_t>& label) {
  const std::size_t np = pits.size();
  std::vector<std::int32_t> up(np);
  std::iota(up.begin(), up.end(), 0);
  const auto findPit = [&](std::int32_t v) {
    while (up[std::size_t(v)] != v) {
      up[std::size_t(v)] = up[std::size_t(up[std::size_t(v)])];
      v = up[std::size_t(v)];
    }
    return v;
  };
  for (std::size_t p = 0; p < np; ++p) label[std::size_t(pits[p])] = std::int32_t(p + 1);
  for (std::size_t p = 0; p < np; ++p) {
    const std::int32_t c = pits[p];
    for (const std::int32_t o : {std::int32_t(1), w - 1, w, w + 1}) {  // E, SW, S, SE: every touching pair once
      const std::int32_t n = c + o;
      const std::int32_t ln = label[std::size_t(n)];
      if (ln == 0 || !(h[n] == h[c])) continue;
      const std::int32_t a = findPit(std::int32_t(p)), b = findPit(ln - 1);
      if (a != b) up[std::size_t(std::max(a, b))] = std::min(a, b);
    }
  }
  for (std::size_t p = 0; p < np; ++p) label[std::size_t(pits[p])] = 0;
  PitBasins b;
  std::vector<std::int32_t> compOf(np);
  {
    std::vector<std::int32_t> idOfRoot(np, -1);
    for (std::size_t p = 0; p < np; ++p) {
      const std::int32_t r = findPit(std::int32_t(p));
      if (idOfRoot[std::size_t(r)] < 0) idOfRoot[std::size_t(r)] = b.count++;
      compOf[p] = idOfRoot[std::size_t(r)];
    }
  }
  b.start.assign(std::size_t(b.count) + 1, 0);
  for (std::size_t p = 0; p < np; ++p) ++b.start[std::size_t(compOf[p]) + 1];
  for (std::int32_t u = 0; u < b.count; ++u) b.start[std::size_t(u) + 1] += b.start[std::size_t(u)];
  b.pits.resize(np);
  std::vector<std::int32_t> fill(b.start.begin(), b.start.end() - 1);
  for (std::size_t p = 0; p < np; ++p) b.pits[std::size_t(fill[std::size_t(compOf[p])]++)] = pits[p];
  return b;
}

// Labels every cell of a pit basin with its basin (u + 1): depth first from the pits over the donors, in
// parallel over fixed groups of basins (each writes only its own basins' cells).
void labelBasins(const PitBasins& b, int w, HugeVector<std::int32_t>& label, const std::uint8_t* donors,
                 RowRunner& rows) {
  const Offsets off(w);
  const int groups = std::min<int>(b.count, 1024);
  rows.forRows(groups, [&](int g0, int g1) {
    std::vector<std::int32_t> todo;
    for (int gi = g0; gi < g1 && !rows.cancelled(); ++gi) {
      const auto u0 = std::int32_t(std::int64_t(b.count) * gi / groups);
      const auto u1 = std::int32_t(std::int64_t(b.count) * (gi + 1) / groups);
      for (std::int32_t u = u0; u < u1; ++u)
        for (std::int32_t k = b.start[std::size_t(u)]; k < b.start[std::size_t(u) + 1]; ++k) {
          todo.assign(1, b.pits[std::size_t(k)]);
          label[std::size_t(todo[0])] = u + 1;
          while (!todo.empty()) {
            const std::int32_t c = todo.back();
            todo.pop_back();
            for (unsigned m = donors[c]; m != 0; m &= m - 1) {
              const std::int32_t d = c + off[__builtin_ctz(m)];
              label[std::size_t(d)] = u + 1;
              todo.push_back(d);
            }
          }
        }
    }
  });
}

// Sets every label back to 0 (in parallel; serially after a cancel, when forRows does nothing).
void clearLabels(HugeVector<std::int32_t>& label, int w, int hh, RowRunner& rows) {
  const bool all = rows.forRows(hh, [&](int y0, int y1) {
    std::fill(label.begin() + std::ptrdiff_t(y0) * w, label.begin() + std::ptrdiff_t(y1) * w, 0);
  });
  if (!all) std::fill(label.begin(), label.end(), 0);
}

// The order Kruskal takes passes in: lowest first, ties by cell index.
bool lowerPass(const Link& p, const Link& q) { return std::tie(p.weight, p.ca, p.cb) < std::tie(q.weight, q.ca, q.cb); }

// One block's lowest pass per pair of basins: an open-addressing table from the pair to its link in `out`.
class LowestPassPerPair {
 public:
  void reset(std::vector<Link>& out) {
    out_ = &out;
    keys_.assign(256, 0);
    slotOf_.assign(256, -1);
    mask_ = 255;
    lastKey_ = 0;
    lastSlot_ = -1;
  }
  void add(const Link& l) {
    std::vector<Link>& out = *out_;
    const std::uint64_t key = pairKey(l);
    if (key == lastKey_) {  // boundaries run along rows: most passes belong to the pair just seen
      Link& cur = out[std::size_t(lastSlot_)];
      if (lowerPass(l, cur)) cur = l;
      return;
    }
    lastKey_ = key;
    std::size_t s = slotFor(key);
    while (keys_[s] != 0 && keys_[s] != key) s = (s + 1) & mask_;
    if (keys_[s] == key) {
      lastSlot_ = slotOf_[s];
      Link& cur = out[std::size_t(lastSlot_)];
      if (lowerPass(l, cur)) cur = l;
      return;
    }
    keys_[s] = key;
    lastSlot_ = slotOf_[s] = std::int32_t(out.size());
    out.push_back(l);
    if (out.size() * 2 > keys_.size()) grow();
  }

 private:
  static std::uint64_t pairKey(const Link& l) { return std::uint64_t(std::uint32_t(l.a)) << 32 | std::uint32_t(l.b); }
  std::size_t slotFor(std::uint64_t key) const { return std::size_t((key * 0x9E3779B97F4A7C15ull) >> 32) & mask_; }
  void grow() {  // rehash the block's links
    const std::vector<Link>& out = *out_;
    keys_.assign(keys_.size() * 2, 0);
    slotOf_.assign(keys_.size(), -1);
    mask_ = keys_.size() - 1;
    for (std::size_t j = 0; j < out.size(); ++j) {
      const std::uint64_t k2 = pairKey(out[j]);
      std::size_t t = slotFor(k2);
      while (keys_[t] != 0) t = (t + 1) & mask_;
      keys_[t] = k2;
      slotOf_[t] = std::int32_t(j);
    }
  }
  std::vector<Link>* out_ = nullptr;
  std::vector<std::uint64_t> keys_;  // 0 = empty (a >= 1)
  std::vector<std::int32_t> slotOf_;
  std::size_t mask_ = 255;
  std::uint64_t lastKey_ = 0;
  std::int32_t lastSlot_ = -1;
};

// Candidate passes: every pair of neighbouring cells in different basins (each pair once), as a link from
// the pit-basin side (between two pit basins, from the lower label); per pair of basins only the lowest
// pass is kept (ties by cell index, the order Kruskal uses). Gathered in parallel over fixed blocks of
// rows, each keeping its lowest pass per pair; the per-pair minimum does not depend on the blocks. On
// return `links` holds one link per pair, in Kruskal's order (lowerPass). False if cancelled.
template <class T>
bool gatherPasses(const T* h, int w, int hh, const HugeVector<std::int32_t>& label, std::vector<Link>& links,
                  RowRunner& rows) {
  const Offsets off(w);
  links.clear();
  constexpr int kBlockRows = 16;
  const int blocks = (hh + kBlockRows - 1) / kBlockRows;
  std::vector<std::vector<Link>> blockLinks(static_cast<std::size_t>(blocks));
  rows.forRows(blocks, [&](int b0, int b1) {
    LowestPassPerPair table;
    for (int bi = b0; bi < b1 && !rows.cancelled(); ++bi) {
      table.reset(blockLinks[std::size_t(bi)]);
      const int y0 = bi * kBlockRows, y1 = std::min(hh, y0 + kBlockRows);
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < w; ++x) {
          const std::int32_t c = y * w + x;
          const std::int32_t lc = label[std::size_t(c)];
          // E, SW, S, SE: every neighbouring pair once.
          for (int j : {3, 6, 1, 7}) {
            const int nx = x + kDx[j], ny = y + kDy[j];
            if (nx < 0 || nx >= w || ny >= hh) continue;
            const std::int32_t n = c + off[j];
            const std::int32_t ln = label[std::size_t(n)];
            if (ln == lc) continue;
            const double weight = std::max(double(h[c]), double(h[n]));
            const bool fromC = ln == 0 || (lc != 0 && lc < ln);
            table.add(fromC ? Link{weight, lc, ln, c, n} : Link{weight, ln, lc, n, c});
          }
        }
    }
  });
  if (rows.cancelled()) return false;
  std::size_t total = 0;
  for (const auto& b : blockLinks) total += b.size();
  links.reserve(total);
  for (auto& b : blockLinks) {
    links.insert(links.end(), b.begin(), b.end());
    std::vector<Link>().swap(b);
  }
  std::sort(links.begin(), links.end(), [](const Link& p, const Link& q) {
    return std::tie(p.a, p.b, p.weight, p.ca, p.cb) < std::tie(q.a, q.b, q.weight, q.ca, q.cb);
  });
  const auto samePair = [](const Link& p, const Link& q) { return p.a == q.a && p.b == q.b; };
  links.erase(std::unique(links.begin(), links.end(), samePair), links.end());
  std::sort(links.begin(), links.end(), lowerPass);
  return true;
}

// Kruskal over `nb` basins (0 = the outlets) with `links` in lowerPass order: the minimum spanning tree.
std::vector<Link> spanningTree(const std::vector<Link>& links, std::size_t nb) {
  std::vector<std::int32_t> parent(nb);
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](std::int32_t v) {
    while (parent[std::size_t(v)] != v) {
      parent[std::size_t(v)] = parent[std::size_t(parent[std::size_t(v)])];
      v = parent[std::size_t(v)];
    }
    return v;
  };
  std::vector<Link> tree;
  tree.reserve(nb);
  for (const Link& l : links) {
    const std::int32_t ra = find(l.a), rb = find(l.b);
    if (ra == rb) continue;
    parent[std::size_t(ra)] = rb;
    tree.push_back(l);
    if (tree.size() + 1 == nb) break;
  }
  return tree;
}

// The tree's links by basin: the links of basin v are edge[start[v], start[v + 1]) (indices into the tree).
struct TreeAdjacency {
  std::vector<std::int32_t> start, edge;
  TreeAdjacency(const std::vector<Link>& tree, std::size_t nb) : start(nb + 1, 0) {
    for (const Link& l : tree) {
      ++start[std::size_t(l.a) + 1];
      ++start[std::size_t(l.b) + 1];
    }
    for (std::size_t i = 0; i < nb; ++i) start[i + 1] += start[i];
    edge.resize(std::size_t(start[nb]));
    std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
    for (std::int32_t t = 0; t < std::int32_t(tree.size()); ++t) {
      edge[std::size_t(fill[std::size_t(tree[std::size_t(t)].a)]++)] = t;
      edge[std::size_t(fill[std::size_t(tree[std::size_t(t)].b)]++)] = t;
    }
  }
};

// Orients the spanning tree from basin 0 (breadth first) and makes each pit basin drain towards its parent:
// a flat of several pits over the edges it shares with ground already routed out no higher, else through its
// pass (the receivers from the pass down to the pit reversed), then the rest of the flat breadth first.
template <class T>
class TreeCarver {
 public:
  TreeCarver(const T* h, int w, const PitBasins& basins, const HugeVector<std::int32_t>& label, std::int32_t* rcv)
      : h_(h), off_(w), basins_(basins), label_(label), rcv_(rcv) {}

  void carve(const std::vector<Link>& tree) {
    const std::size_t nb = std::size_t(basins_.count) + 1;
    const TreeAdjacency adj(tree, nb);
    seen_.assign(nb, 0);
    // level[u]: the spill level of basin u (the highest pass on its way out: max of its pass and its
    // parent's level).
    level_.assign(nb, -std::numeric_limits<double>::infinity());
    std::vector<std::int32_t> queue{0};
    seen_[0] = 1;
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      const std::int32_t v = queue[qi];
      for (std::int32_t e = adj.start[std::size_t(v)]; e < adj.start[std::size_t(v) + 1]; ++e) {
        const Link& l = tree[std::size_t(adj.edge[std::size_t(e)])];
        const std::int32_t u = l.a == v ? l.b : l.a;
        if (seen_[std::size_t(u)]) continue;
        seen_[std::size_t(u)] = 1;
        level_[std::size_t(u)] = std::max(l.weight, level_[std::size_t(v)]);
        queue.push_back(u);
        todo_.clear();
        if (basins_.start[std::size_t(u)] - basins_.start[std::size_t(u) - 1] > 1) drainFlatOverEdges(u);
        if (todo_.empty()) carvePass(l, u);
        routeFlat(u);
      }
    }
  }

 private:
  // A flat of several pits drains, where it can, over every edge it shares at its own height with ground
  // that is already routed out no higher (a basin oriented before this one, or one draining straight to the
  // edge): each pit of the flat then drains to the nearest such edge, not all of them through one pass. (Its
  // level is then its own height, and its MST pass is one of these edges.) Appends the pits routed to todo_.
  void drainFlatOverEdges(std::int32_t u) {
    const std::int32_t p0 = basins_.start[std::size_t(u) - 1], p1 = basins_.start[std::size_t(u)];
    for (std::int32_t k = p0; k < p1; ++k) {
      const std::int32_t c = basins_.pits[std::size_t(k)];
      if (rcv_[c] != c) continue;
      for (int j = 0; j < 8; ++j) {
        const std::int32_t n = c + off_[j];
        const std::int32_t ln = label_[std::size_t(n)];
        if (ln == u || !(h_[n] == h_[c])) continue;
        if (ln != 0 && !(seen_[std::size_t(ln)] && level_[std::size_t(ln)] <= double(h_[c]))) continue;
        rcv_[c] = n;
        todo_.push_back(c);
        break;
      }
    }
  }

  // The pass cell inside basin u, its neighbour in the parent basin: reverses the receivers from the pass
  // down to the pit it drained to, and appends that pit to todo_.
  void carvePass(const Link& l, std::int32_t u) {
    std::int32_t cur = l.a == u ? l.ca : l.cb;
    std::int32_t prev = l.a == u ? l.cb : l.ca;
    while (rcv_[cur] != cur) {
      const std::int32_t next = rcv_[cur];
      rcv_[cur] = prev;
      prev = cur;
      cur = next;
    }
    rcv_[cur] = prev;
    todo_.push_back(cur);
  }

  // Breadth first over a flat's pits from the cells already routed (todo_), layer by layer, each pit taking
  // the cell that reached it: first across the layer's straight (N, S, W, E) steps, then its diagonal ones,
  // so a flat drains straight towards its outlets where it can. `lc`: the flat's label.
  void routeFlat(std::int32_t lc) {
    for (std::size_t begin = 0; begin < todo_.size();) {
      const std::size_t end = todo_.size();
      for (const int j0 : {0, 4})
        for (std::size_t qi = begin; qi < end; ++qi) {
          const std::int32_t c = todo_[qi];
          for (int j = j0; j < j0 + 4; ++j) {
            const std::int32_t m = c + off_[j];
            // An unrouted pit of the flat?
            if (label_[std::size_t(m)] != lc || rcv_[m] != m || !(h_[m] == h_[c])) continue;
            rcv_[m] = c;
            todo_.push_back(m);
          }
        }
      begin = end;
    }
  }

  const T* h_;
  Offsets off_;
  const PitBasins& basins_;
  const HugeVector<std::int32_t>& label_;
  std::int32_t* rcv_;
  std::vector<char> seen_;
  std::vector<double> level_;
  std::vector<std::int32_t> todo_;
};

// Basin graph + MST + carving (Cordonnier et al. 2019). Changes receivers so every cell reaches an edge.
// Pits that touch at equal height (a flat) form one basin, so a plateau or a flat sea costs one basin, not
// one per cell; its cells are routed by a breadth-first search over the flat (see flow_routing.hpp).
// Returns the number of pits rerouted, or -1 if cancelled (checked every 1024 pits and between phases,
// so a cancel is seen within milliseconds even when pit basins cover a 16k map).
template <class T>
int resolvePits(const T* h, int w, int hh, const std::vector<std::int32_t>& rowPits, FlowGraph& g, RowRunner& rows) {
  std::int32_t* rcv = g.receiver.data();
  const std::vector<std::int32_t> pits = collectPits(rcv, w, hh, rowPits);
  if (pits.empty()) return 0;
  HugeVector<std::int32_t>& label = g.scratchLabel;  // all 0 on entry
  const PitBasins basins = groupFlats(h, w, pits, label);
  if (rows.cancelled()) return -1;
  g.scratchDonors.resize(std::size_t(w) * std::size_t(hh));
  computeDonorMasks(rcv, w, hh, g.scratchDonors.data(), rows);
  labelBasins(basins, w, label, g.scratchDonors.data(), rows);
  if (rows.cancelled() || !gatherPasses(h, w, hh, label, g.scratchLinks, rows)) {
    clearLabels(label, w, hh, rows);
    return -1;
  }
  const std::vector<Link> tree = spanningTree(g.scratchLinks, std::size_t(basins.count) + 1);
  TreeCarver<T>(h, w, basins, label, rcv).carve(tree);
  clearLabels(label, w, hh, rows);
  return int(pits.size());
}

template <class T>
Status routeImpl(const T* h, int w, int hh, FlowGraph& g, RowRunner& rows, RouteOptions options) {
  const bool resolveDepressions = options.resolveDepressions;
  const std::size_t n = std::size_t(w) * std::size_t(hh);
  g.width = w;
  g.height = hh;
  g.receiver.resize(n);
  g.stack.resize(n);
  if (g.scratchLabel.size() != n) g.scratchLabel.assign(n, 0);
  std::vector<std::int32_t> rowPits;
  computeReceivers(h, w, hh, g.receiver.data(), rowPits, rows);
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
