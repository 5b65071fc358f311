// Selectors: turn the input terrain into a mask in [0, 1] (for any node's mask input).
//
// Height selector: 1 for heights inside [low, high] metres, 0 outside, with a smooth (smoothstep) edge
// `falloff` metres wide centred on each threshold (mask = 0.5 exactly at `low` and at `high`).
// Slope selector: the same on the slope angle in degrees, from central differences in world units
// (metres across / metres up), so the mask does not depend on the resolution.
#include <cmath>
#include <vector>

#include "core/nodes/toolbox_simd.hpp"
#include "core/nodes/toolbox_util.hpp"

namespace orogen::nodes {
namespace {

// Band mask: smooth rise centred on lo, smooth fall centred on hi, each `f` wide (f = 0: hard edges).
// Branch-free so the per-sample loops vectorise.
struct Band {
  float rise0, riseInv, fall0, fallInv;
  Band(float lo, float hi, float f) {
    const float h = 0.5f * f;
    const float inv = f > 0.0f ? 1.0f / f : 1e30f;
    rise0 = lo - h;
    fall0 = hi - h;
    riseInv = fallInv = inv;
  }
  float operator()(float v) const {
    const float a = std::min(std::max((v - rise0) * riseInv, 0.0f), 1.0f);
    const float b = std::min(std::max((v - fall0) * fallInv, 0.0f), 1.0f);
    return a * a * (3.0f - 2.0f * a) * (1.0f - b * b * (3.0f - 2.0f * b));
  }
};

// The band's parameters (low, high, falloff, invert), declared alike by both selectors.
struct BandParams {
  ParamHandle<float> low, high, falloff;
  ParamHandle<bool> invert;
};

Status readBand(const NodeRun& r, const BandParams& p, float& lo, float& hi, float& f) {
  lo = r[p.low];
  hi = r[p.high];
  f = r[p.falloff];
  if (lo > hi) return Error::usage("low must not exceed high").forParameter("low");
  return {};
}

}  // namespace

const NodeType& heightMaskNode() {
  static const auto type = [] {
    NodeTypeBuilder b("height-mask", "Height selector", NodeCategory::Filter,
                      "A mask that is 1 where the input's height is in a band (metres)");
    BandParams p;
    p.low = b.spec<float>(floatParam("low", "Low", -20000.0, 20000.0, 1000.0, "m",
                                     "Heights above this are selected (mask 0.5 here)"));
    p.high = b.spec<float>(floatParam("high", "High", -20000.0, 20000.0, 20000.0, "m",
                                      "Heights below this are selected (mask 0.5 here)"));
    p.falloff = b.spec<float>(floatParam("falloff", "Falloff", 0.0, 20000.0, 100.0, "m",
                                         "Width of the soft edge around each threshold"));
    p.invert = b.boolParam("invert", "Invert", false, "Select heights outside the band instead");
    b.notes("mask = smoothstep over [`low` - f/2, `low` + f/2] × (1 - smoothstep over [`high` - f/2, `high` "
            "+ f/2]) with f = `falloff`, heights in metres (normalised height × max height): 0 below low - "
            "f/2, exactly 0.5 at low, 1 from low + f/2 up to high - f/2. Use it as another node's mask "
            "input.");
    b.reach(Reach::Local);
    b.run([=](const NodeRun& r) -> Status {
      float lo, hi, f;
      OROGEN_TRY(readBand(r, p, lo, hi, f));
      const bool invert = r[p.invert];
      const float metres = float(r.input().extent().maxHeightMetres);
      const Band band(lo, hi, f);
      const float flip = invert ? 1.0f : 0.0f, sign = invert ? -1.0f : 1.0f;
      return toolbox::mapSamples(r, [=](float h) { return flip + sign * band(h * metres); });
    });
    return b.build();
  }();
  return *type;
}

const NodeType& slopeMaskNode() {
  static const auto type = [] {
    NodeTypeBuilder b("slope-mask", "Slope selector", NodeCategory::Filter,
                      "A mask that is 1 where the input's slope is in a band (degrees)");
    BandParams p;
    p.low = b.spec<float>(
        floatParam("low", "Low", 0.0, 90.0, 30.0, "°", "Slopes steeper than this are selected (mask 0.5 here)"));
    p.high = b.spec<float>(
        floatParam("high", "High", 0.0, 90.0, 90.0, "°", "Slopes gentler than this are selected (mask 0.5 here)"));
    p.falloff = b.spec<float>(
        floatParam("falloff", "Falloff", 0.0, 90.0, 5.0, "°", "Width of the soft edge around each threshold"));
    p.invert = b.boolParam("invert", "Invert", false, "Select slopes outside the band instead");
    b.notes("The slope angle (degrees) from central differences in metres (one-sided at the edges), then the "
            "same band as the height selector on the angle. Because the gradient is measured in metres per "
            "metre, the same terrain gives the same mask at any resolution.");
    // Central differences: one sample each way.
    b.reach(Reach::Radius, [](const NodeValues&, double) { return 1; });
    b.run([=](const NodeRun& r) -> Status {
      float lo, hi, f;
      OROGEN_TRY(readBand(r, p, lo, hi, f));
      const bool invert = r[p.invert];
      const Heightmap& in = r.input();
      Heightmap& out = r.height();
      const int W = in.width(), H = in.height();
      // Height difference (normalised) -> rise over run: metres up / metres across (central: 2 spacings).
      const float scale = float(in.extent().maxHeightMetres / (2.0 * in.spacingMetres()));
      const Band band(lo, hi, f);
      const float flip = invert ? 1.0f : 0.0f, sign = invert ? -1.0f : 1.0f;
      return toolbox::forRows(r, H, [&](int y0, int y1) {
        std::vector<float> s2(std::size_t(W) + 2);
        std::vector<float> deg(std::size_t(W) + 2);
        for (int y = y0; y < y1; ++y) {
          const float* up = in.row(std::max(y - 1, 0));
          const float* dn = in.row(std::min(y + 1, H - 1));
          const float* c = in.row(y);
          // One-sided differences at the edges cover one spacing instead of two.
          const float sy = (y == 0 || y == H - 1) ? 2.0f * scale : scale;
          const auto sq = [](float gx, float gy) { return gx * gx + gy * gy; };
          s2[0] = sq((c[1] - c[0]) * 2.0f * scale, (dn[0] - up[0]) * sy);
          for (int x = 1; x + 1 < W; ++x) s2[std::size_t(x)] = sq((c[x + 1] - c[x - 1]) * scale, (dn[x] - up[x]) * sy);
          s2[std::size_t(W - 1)] = sq((c[W - 1] - c[W - 2]) * 2.0f * scale, (dn[W - 1] - up[W - 1]) * sy);
          toolbox::atanDegreesOfSqrt(s2.data(), deg.data(), W);
          float* o = out.row(y);
          for (int x = 0; x < W; ++x) o[x] = flip + sign * band(deg[std::size_t(x)]);
        }
      });
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
