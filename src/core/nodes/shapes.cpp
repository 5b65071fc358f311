// Shapes: radial (gradient / cone / island mask) and linear gradient generators, in world coordinates.
// (`constant` is the third shape; it lives in constant.cpp.)
#include <cmath>
#include <numbers>

#include "core/nodes/toolbox_util.hpp"

namespace orogen::nodes {
namespace {

enum class RadialProfile { Gradient = 0, Cone, Island };

// t = r / radius (0 at the centre). Returns the profile's height fraction in [0, 1].
inline float radialProfile(RadialProfile p, float t, float plateau) {
  switch (p) {
    case RadialProfile::Gradient: {  // smooth dome: 1 at the centre, flat tangent at both ends
      const float u = std::min(t, 1.0f);
      return 1.0f - u * u * (3.0f - 2.0f * u);
    }
    case RadialProfile::Cone: return std::max(1.0f - t, 0.0f);
    case RadialProfile::Island: return 1.0f - toolbox::smoothstep(plateau, 1.0f, t);
  }
  return 0.0f;
}

}  // namespace

const NodeType& radialNode() {
  static const auto type = [] {
    NodeTypeBuilder b("radial", "Radial gradient", NodeCategory::Generator,
                      "A round gradient, cone or island mask around a centre point");
    const auto profile = b.enumParam<RadialProfile>(
        "profile", "Profile", {"gradient", "cone", "island"}, 0,
        "gradient: smooth dome; cone: straight sides; island: flat top, soft shore");
    const auto centerX = b.param("center_x", "Centre X", -1.0, 2.0, 0.5, "× width", "Centre from the west edge");
    const auto centerY = b.param("center_y", "Centre Y", -1.0, 2.0, 0.5, "× depth", "Centre from the north edge");
    const auto radius =
        b.param("radius", "Radius", 1.0, 1000000.0, 4000.0, "m", "Distance at which the shape reaches 0");
    const auto falloff = b.spec<float>(
        floatParam("falloff", "Falloff", 0.0, 1.0, 0.5, "× radius", "Island: width of the soft shore"));
    const auto height =
        b.spec<float>(floatParam("height", "Height", -1.0, 2.0, 1.0, "× max height", "Height at the centre"));
    b.notes("t = distance from the centre / `radius`. gradient: 1 - smoothstep(t) (a dome with flat top and "
            "foot); cone: max(1 - t, 0); island: 1 up to t = 1 - `falloff`, then a smoothstep down to 0 at t "
            "= 1. Output = `height` × profile; 0 beyond the radius. Distances are in metres, so the shape "
            "does not depend on the resolution.");
    b.reach(Reach::Local);
    b.run([=](const NodeRun& r) {
      const RadialProfile prof = r[profile];
      const float h = r[height];
      Heightmap& out = r.height();
      const double dx = r.spacing();
      const double cx = r[centerX] * out.extent().sizeMetres;
      const double cz = r[centerY] * out.worldDepthMetres();
      const int ox = r.worldX(0), oy = r.worldY(0);  // world positions: a tile computes the world's samples
      const float invR = float(1.0 / r[radius]);
      const float plateau = 1.0f - r[falloff];
      const int W = r.width();
      return toolbox::forRows(r, out.height(), [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          float* o = out.row(y);
          const float pz = float(double(oy + y) * dx - cz);
          const float z2 = pz * pz;
          const float x0 = float(-cx), sx = float(dx);
          for (int x = 0; x < W; ++x) {
            const float px = x0 + float(ox + x) * sx;
            const float t = std::sqrt(px * px + z2) * invR;
            o[x] = h * radialProfile(prof, t, plateau);
          }
        }
      });
    });
    return b.build();
  }();
  return *type;
}

const NodeType& linearGradientNode() {
  static const auto type = [] {
    NodeTypeBuilder b("linear-gradient", "Linear gradient", NodeCategory::Generator,
                      "A straight slope across the whole terrain");
    const auto direction =
        b.param("direction", "Direction", -180.0, 180.0, 0.0, "°", "Uphill direction: 0 = east, 90 = south");
    const auto lowH =
        b.spec<float>(floatParam("low", "Low", -1.0, 2.0, 0.0, "× max height", "Height at the downhill edge"));
    const auto highH =
        b.spec<float>(floatParam("high", "High", -1.0, 2.0, 1.0, "× max height", "Height at the uphill edge"));
    b.notes("A plane rising along `direction` from `low` at the first terrain corner reached to `high` at "
            "the last one (so the extremes sit exactly on the terrain's edge or corner).");
    b.reach(Reach::Local);
    b.run([=](const NodeRun& r) {
      Heightmap& out = r.height();
      const double theta = r[direction] * std::numbers::pi / 180.0;
      const double nx = std::cos(theta), nz = std::sin(theta);
      const double sizeX = out.extent().sizeMetres, sizeZ = out.worldDepthMetres(), dx = r.spacing();
      const int ox = r.worldX(0), oy = r.worldY(0);
      // Projection of the terrain's corners onto the direction: the gradient runs from the first corner
      // reached to the last one, so `low` and `high` are met exactly at the terrain's extremes.
      const double reach = 0.5 * (std::abs(nx) * sizeX + std::abs(nz) * sizeZ);
      const float low = r[lowH], high = r[highH];
      const int W = r.width();
      return toolbox::forRows(r, out.height(), [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          float* o = out.row(y);
          const double rowT = ((double(oy + y) * dx - 0.5 * sizeZ) * nz + reach - 0.5 * sizeX * nx) / (2.0 * reach);
          const float r0 = float(rowT), s = float(dx * nx / (2.0 * reach));
          for (int x = 0; x < W; ++x) {
            const float t = std::min(std::max(r0 + float(ox + x) * s, 0.0f), 1.0f);
            o[x] = low * (1.0f - t) + high * t;
          }
        }
      });
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
