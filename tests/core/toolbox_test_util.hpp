// Helpers shared by the toolbox node tests (tests/core/toolbox_*_test.cpp).
#pragma once

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cmath>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/document.hpp"
#include "core/evaluator.hpp"
#include "core/hash.hpp"
#include "core/node.hpp"
#include "core/parallel.hpp"

namespace orogen::toolbox_test {

inline const NodeType& nodeType(std::string_view type) {
  const NodeType* t = NodeRegistry::instance().find(type);
  EXPECT_NE(t, nullptr) << "node type '" << type << "' is not registered";
  return *t;
}

// Runs one node directly on the given inputs (no document), with `threads` worker threads.
// `set` adjusts the parameters (start: defaults). The output has the inputs' size and extent.
struct RunSpec {
  std::string_view type;
  std::function<void(ParamSet&)> set;
  const Heightmap* input = nullptr;
  const Heightmap* input2 = nullptr;
  int width = 65;
  int height = 49;
  WorldExtent extent{};
  int threads = 2;
  std::uint64_t seed = 1;
};

inline Result<Heightmap> runNode(const RunSpec& s) {
  const NodeType& t = nodeType(s.type);
  ParamSet params(t.schema());
  if (s.set) s.set(params);
  TerrainSettings terrain;
  const Heightmap* ref = s.input ? s.input : s.input2;
  terrain.width = ref ? ref->width() : s.width;
  terrain.height = ref ? ref->height() : s.height;
  const WorldExtent ext = ref ? ref->extent() : s.extent;
  terrain.sizeMetres = ext.sizeMetres;
  terrain.maxHeightMetres = ext.maxHeightMetres;
  Heightmap zero(terrain.width, terrain.height, ext);
  Heightmap out(terrain.width, terrain.height, ext);
  RowRunner rows(s.threads);
  NodeRunContext ctx{params, terrain, s.seed, s.input ? s.input : &zero, s.input2 ? s.input2 : &zero, rows};
  Heightmap* outputs[] = {&out};
  auto st = t.run(ctx, outputs);
  if (!st) return std::move(st.error());
  return out;
}

inline Heightmap runOk(const RunSpec& s) {
  auto r = runNode(s);
  EXPECT_TRUE(r) << r.error().describe();
  return r ? std::move(*r) : Heightmap(2, 2);
}

// A bumpy, deterministic test terrain in [0, 1]: a few smooth waves plus hashed grain.
inline Heightmap bumpy(int w, int h, WorldExtent ext = {}, std::uint64_t seed = 7, float grain = 0.1f) {
  Heightmap m(w, h, ext);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double u = double(x) / (w - 1), v = double(y) / (h - 1);
      const double waves = 0.5 + 0.2 * std::sin(7.0 * u + 1.0) * std::cos(5.0 * v) + 0.15 * std::sin(19.0 * (u + v));
      const double g = double(mix64(seed ^ (std::uint64_t(y) * 100003u + std::uint64_t(x))) >> 11) / 9007199254740992.0;
      m.at(x, y) = float(waves * (1.0 - grain) + g * grain);
    }
  return m;
}

inline double mean(const Heightmap& m) {
  double s = 0.0;
  for (float v : m.data()) s += v;
  return s / double(m.sampleCount());
}

inline double stddev(const Heightmap& m) {
  const double mu = mean(m);
  double s = 0.0;
  for (float v : m.data()) s += (v - mu) * (v - mu);
  return std::sqrt(s / double(m.sampleCount()));
}

inline bool allFinite(const Heightmap& m) {
  for (float v : m.data())
    if (!std::isfinite(v)) return false;
  return true;
}

inline float minOf(const Heightmap& m) {
  float r = m.data()[0];
  for (float v : m.data()) r = std::min(r, v);
  return r;
}
inline float maxOf(const Heightmap& m) {
  float r = m.data()[0];
  for (float v : m.data()) r = std::max(r, v);
  return r;
}

// Runs fn() once per Highway target this CPU supports (best first), then restores automatic dispatch.
// Returns the names of the targets visited.
inline std::vector<std::string> forEachSimdTarget(const std::function<void(const std::string&)>& fn) {
  std::vector<std::string> names;
  hwy::SetSupportedTargetsForTest(0);
  const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  for (std::int64_t t : targets) {
    hwy::SetSupportedTargetsForTest(t);
    hwy::GetChosenTarget().Update(hwy::SupportedTargets());
    names.emplace_back(hwy::TargetName(t));
    fn(names.back());
  }
  hwy::SetSupportedTargetsForTest(0);
  hwy::GetChosenTarget().Update(hwy::SupportedTargets());
  return names;
}

}  // namespace orogen::toolbox_test
