// Shared helpers for the toolbox nodes (filters, combiners, shapes, cellular and simplex generators).
// Private to src/core/nodes: not part of the core's public API.
//
// ToolboxNode is a NodeType built from a table (id, label, help, category, parameters) and a plain run
// function, so each node is one small function plus its ParamSpec table. Every helper here is
// deterministic for any thread count: row blocks write only their own rows and reductions combine
// per-row partial results in row order.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/document.hpp"
#include "core/hash.hpp"
#include "core/node.hpp"
#include "core/parallel.hpp"

namespace orogen::nodes::toolbox {

class ToolboxNode final : public NodeType {
 public:
  using RunFn = Status (*)(const NodeRunContext&, Heightmap&);
  using ReachFn = int (*)(const ParamSet&, double spacingMetres);
  ToolboxNode(std::string_view type, std::string_view label, std::string_view help, NodeCategory category,
              std::vector<ParamSpec> params, RunFn run, std::string_view notes, Reach reach,
              ReachFn reachSamples = nullptr)
      : type_(type), label_(label), help_(help), notes_(notes), category_(category), params_(std::move(params)),
        run_(run), reach_(reach), reachSamples_(reachSamples) {}

  std::string_view type() const override { return type_; }
  std::string_view label() const override { return label_; }
  std::string_view help() const override { return help_; }
  NodeCategory category() const override { return category_; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  // Longer notes for docs/nodes.md.
  std::string_view notes() const override { return notes_; }
  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> out) const override { return run_(ctx, *out[0]); }
  Reach reach() const override { return reach_; }
  int reachSamples(const ParamSet& params, double spacingMetres) const override {
    return reachSamples_ ? reachSamples_(params, spacingMetres) : 0;
  }

 private:
  std::string_view type_, label_, help_, notes_;
  NodeCategory category_;
  std::vector<ParamSpec> params_;
  RunFn run_;
  Reach reach_;
  ReachFn reachSamples_;
};

// Runs fn(y0, y1) over all rows of `out`; Error::cancelled() if the runner was cancelled.
template <class F>
Status forRows(const NodeRunContext& ctx, int rows, F&& fn) {
  if (!ctx.rows.forRows(rows, std::forward<F>(fn))) return Error::cancelled();
  return {};
}

// Applies f(in) sample by sample: out = f(input). f must be a pure function of its argument.
template <class F>
Status mapSamples(const NodeRunContext& ctx, Heightmap& out, F f) {
  const Heightmap& in = *ctx.input;
  const int w = out.width();
  return forRows(ctx, out.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = in.row(y);
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) o[x] = f(s[x]);
    }
  });
}

// Applies f(a, b) sample by sample over input and input2.
template <class F>
Status mapSamples2(const NodeRunContext& ctx, Heightmap& out, F f) {
  const Heightmap& a = *ctx.input;
  const Heightmap& b = *ctx.input2;
  const int w = out.width();
  return forRows(ctx, out.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* pa = a.row(y);
      const float* pb = b.row(y);
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) o[x] = f(pa[x], pb[x]);
    }
  });
}

// Minimum and maximum of a map (order independent, so identical for any thread count).
struct MinMax {
  float min = 0.0f;
  float max = 0.0f;
};
// A Range node's input on a tile takes the world's (NodeRunContext::worldRange) instead of its own.
inline Result<MinMax> minMax(const NodeRunContext& ctx, const Heightmap& map) {
  if (ctx.worldRange && &map == ctx.input) return MinMax{ctx.worldRange->first, ctx.worldRange->second};
  std::vector<float> lo(std::size_t(map.height())), hi(std::size_t(map.height()));
  const int w = map.width();
  OROGEN_TRY(forRows(ctx, map.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* r = map.row(y);
      constexpr int kLanes = 8;  // independent lanes, so the compiler can vectorise the reduction
      float a[kLanes], b[kLanes];
      for (int j = 0; j < kLanes; ++j) a[j] = b[j] = r[0];
      int x = 0;
      for (; x + kLanes <= w; x += kLanes)
        for (int j = 0; j < kLanes; ++j) {
          a[j] = r[x + j] < a[j] ? r[x + j] : a[j];
          b[j] = r[x + j] > b[j] ? r[x + j] : b[j];
        }
      for (; x < w; ++x) {
        a[0] = std::min(a[0], r[x]);
        b[0] = std::max(b[0], r[x]);
      }
      lo[std::size_t(y)] = *std::min_element(a, a + kLanes);
      hi[std::size_t(y)] = *std::max_element(b, b + kLanes);
    }
  }));
  return MinMax{*std::min_element(lo.begin(), lo.end()), *std::max_element(hi.begin(), hi.end())};
}

// 0 below e0, 1 above e1, smooth (Hermite) in between; a hard step at e0 when e1 <= e0.
inline float smoothstep(float e0, float e1, float v) {
  if (!(e1 > e0)) return v >= e0 ? 1.0f : 0.0f;
  float t = std::clamp((v - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// A 32-bit integer hash (lowbias32) that vectorises: uniform bits from a seed and a sample index.
inline std::uint32_t hash32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}
// Uniform float in [0, 1) from 24 hash bits.
inline float unitFloat(std::uint32_t bits) { return float(bits >> 8) * (1.0f / 16777216.0f); }

// Folds the 64-bit node seed into 32 bits.
inline std::uint32_t seed32(std::uint64_t seed) { return std::uint32_t(seed ^ (seed >> 32)); }

// Pixel -> world coordinates in metres (x east from the west edge, z south from the north edge).
inline double pixelSpacing(const Heightmap& map) { return map.spacingMetres(); }

}  // namespace orogen::nodes::toolbox
