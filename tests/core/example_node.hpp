// The example node type of docs/architecture.md ("Adding a node type"), compiled and tested as it is printed
// there (node_builder_test.cpp checks the two copies match).
#pragma once

#include <algorithm>
#include <cmath>

#include "core/node_builder.hpp"

namespace orogen::example {
// BEGIN example
// Ripples: waves running east to west across the input, as high as a map says, damped where another says.
inline const NodeType& ripplesNode() {
  static const auto type = [] {
    NodeTypeBuilder b("ripples", "Ripples", NodeCategory::Filter, "Waves across the terrain, east to west");
    // A per-sample parameter: a map may drive it (--link ripples.height=mask,0,0.05).
    const FieldHandle height =
        b.field("height", "Wave height", 0.0, 0.1, 0.01, "× max height", "From the mean to a crest");
    const auto wavelength = b.param("wavelength", "Wavelength", 1.0, 10000.0, 200.0, "m", "Crest to crest");
    const InputHandle damping = b.input({"damping", "Damping", "0..1: how much of the waves dies out", false,
                                         "no damping"});
    const PortHandle crests = b.port("crests", "Crests", "0..1: 1 on a crest, 0 in a trough");
    b.reach(Reach::Local);  // each sample: its world position and its inputs at that sample only
    b.run([=](const NodeRun& r) {
      const RowField h = r.field(height);
      const Heightmap* damp = r.input(damping);
      Heightmap* crest = r.port(crests);  // null when nothing reads it
      const double k = 2.0 * 3.14159265358979 * r.spacing() / r[wavelength];
      return r.forEachRow([&](int y) {
        const float* in = r.input().row(y);
        const float* hy = h.row(y);  // this row's wave heights (the map's, or the slider's everywhere)
        float* out = r.height().row(y);
        for (int x = 0; x < r.width(); ++x) {
          const float wave = float(std::sin(k * double(r.worldX(x))));  // world position: tile-exact
          const float keep = damp ? 1.0f - std::clamp(damp->row(y)[x], 0.0f, 1.0f) : 1.0f;
          out[x] = in[x] + hy[x] * wave * keep;
          if (crest) crest->row(y)[x] = 0.5f + 0.5f * wave;
        }
      });
    });
    return b.build();
  }();
  return *type;
}
// END example
}  // namespace orogen::example
