// Helpers shared by the core tests: one-node documents, evaluation, comparisons.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/evaluator.hpp"

namespace orogen::testutil {

// A document with one node of `type` at w x h, settings applied as "KEY=VALUE" on that node.
inline Document oneNode(std::string_view type, int w, int h, std::vector<std::string> settings = {},
                        double sizeMetres = 10000.0) {
  Document d;
  d.terrain.width = w;
  d.terrain.height = h;
  d.terrain.sizeMetres = sizeMetres;
  auto n = d.addNode(type);
  EXPECT_TRUE(n) << n.error().describe();
  for (const std::string& s : settings) {
    auto st = d.applySetting(d.nodes.back().id + "." + s);
    EXPECT_TRUE(st) << st.error().describe();
  }
  return d;
}

inline Heightmap eval(const Document& d, int threads = 0) {
  EvalOptions opt;
  opt.threads = threads;
  auto r = evaluate(d, opt);
  EXPECT_TRUE(r) << r.error().describe();
  return r ? *r->heightmap : Heightmap();
}

inline std::pair<float, float> minMax(const Heightmap& m) {
  float mn = m.data()[0], mx = m.data()[0];
  for (float v : m.data()) {
    mn = std::min(mn, v);
    mx = std::max(mx, v);
  }
  return {mn, mx};
}

inline double maxAbsDiff(const Heightmap& a, const Heightmap& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.sampleCount(); ++i) d = std::max(d, double(std::abs(a.data()[i] - b.data()[i])));
  return d;
}

// The seven core algorithm nodes (issue 3).
inline const std::vector<std::string>& coreTypes() {
  static const std::vector<std::string> t = {"perlin",         "fbm",      "ridged", "inverse-ridged",
                                             "diamond-square", "midpoint", "terrace"};
  return t;
}

// A document evaluating `type`; filters (terrace) get an fbm input.
inline Document withInput(std::string_view type, int w, int h) {
  if (type != "terrace") return oneNode(type, w, h);
  Document d = oneNode("fbm", w, h, {"octaves=5"});
  EXPECT_TRUE(d.addNode("terrace"));
  return d;
}

}  // namespace orogen::testutil
