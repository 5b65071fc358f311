// Depressions of the D8 routing resolved with the basin graph (Cordonnier, Bovy & Braun 2019, "carve"):
// flow_routing.hpp describes the method; this file holds its steps, one function each, for routeFlow().
#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <tuple>
#include <vector>

#include "core/erosion/flow_pits.hpp"

namespace orogen::erosion::detail {
namespace {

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

}  // namespace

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

template int resolvePits<float>(const float*, int, int, const std::vector<std::int32_t>&, FlowGraph&, RowRunner&);
template int resolvePits<double>(const double*, int, int, const std::vector<std::int32_t>&, FlowGraph&, RowRunner&);

}  // namespace orogen::erosion::detail
