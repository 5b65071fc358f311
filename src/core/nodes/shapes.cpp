// Shapes: radial (gradient / cone / island mask) and linear gradient generators, in world coordinates.
// (`constant` is the third shape; it lives in constant.cpp.)
#include <cmath>
#include <numbers>

#include "core/nodes/toolbox_util.hpp"

namespace orogen::nodes {
namespace {

using toolbox::ToolboxNode;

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

Status runRadial(const NodeRunContext& ctx, Heightmap& out) {
  const auto profile = RadialProfile(ctx.params.getInt("profile"));
  const float height = ctx.params.getFloat("height");
  const double dx = out.spacingMetres();
  const double cx = ctx.params.get("center_x") * out.extent().sizeMetres;
  const double cz = ctx.params.get("center_y") * out.worldDepthMetres();
  const int ox = out.originX(), oy = out.originY();  // world positions: a tile computes the world's samples
  const float invR = float(1.0 / ctx.params.get("radius"));
  const float plateau = 1.0f - ctx.params.getFloat("falloff");
  const int W = out.width();
  return toolbox::forRows(ctx, out.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* o = out.row(y);
      const float pz = float(double(oy + y) * dx - cz);
      const float z2 = pz * pz;
      const float x0 = float(-cx), sx = float(dx);
      for (int x = 0; x < W; ++x) {
        const float px = x0 + float(ox + x) * sx;
        const float t = std::sqrt(px * px + z2) * invR;
        o[x] = height * radialProfile(profile, t, plateau);
      }
    }
  });
}

Status runLinearGradient(const NodeRunContext& ctx, Heightmap& out) {
  const double theta = ctx.params.get("direction") * std::numbers::pi / 180.0;
  const double nx = std::cos(theta), nz = std::sin(theta);
  const double sizeX = out.extent().sizeMetres, sizeZ = out.worldDepthMetres(), dx = out.spacingMetres();
  const int ox = out.originX(), oy = out.originY();
  // Projection of the terrain's corners onto the direction: the gradient runs from the first corner
  // reached to the last one, so `low` and `high` are met exactly at the terrain's extremes.
  const double reach = 0.5 * (std::abs(nx) * sizeX + std::abs(nz) * sizeZ);
  const float low = ctx.params.getFloat("low"), high = ctx.params.getFloat("high");
  const int W = out.width();
  return toolbox::forRows(ctx, out.height(), [&](int y0, int y1) {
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
}

}  // namespace

const NodeType& radialNode() {
  static const ToolboxNode node{
      "radial", "Radial gradient", "A round gradient, cone or island mask around a centre point",
      NodeCategory::Generator,
      {enumParam("profile", "Profile", {"gradient", "cone", "island"}, 0,
                 "gradient: smooth dome; cone: straight sides; island: flat top, soft shore"),
       floatParam("center_x", "Centre X", -1.0, 2.0, 0.5, "× width", "Centre from the west edge"),
       floatParam("center_y", "Centre Y", -1.0, 2.0, 0.5, "× depth", "Centre from the north edge"),
       floatParam("radius", "Radius", 1.0, 1000000.0, 4000.0, "m", "Distance at which the shape reaches 0"),
       floatParam("falloff", "Falloff", 0.0, 1.0, 0.5, "× radius", "Island: width of the soft shore"),
       floatParam("height", "Height", -1.0, 2.0, 1.0, "× max height", "Height at the centre")},
      &runRadial,
      "t = distance from the centre / `radius`. gradient: 1 - smoothstep(t) (a dome with flat top and "
      "foot); cone: max(1 - t, 0); island: 1 up to t = 1 - `falloff`, then a smoothstep down to 0 at t "
      "= 1. Output = `height` × profile; 0 beyond the radius. Distances are in metres, so the shape "
      "does not depend on the resolution.", Reach::Local};
  return node;
}

const NodeType& linearGradientNode() {
  static const ToolboxNode node{
      "linear-gradient", "Linear gradient", "A straight slope across the whole terrain", NodeCategory::Generator,
      {floatParam("direction", "Direction", -180.0, 180.0, 0.0, "°", "Uphill direction: 0 = east, 90 = south"),
       floatParam("low", "Low", -1.0, 2.0, 0.0, "× max height", "Height at the downhill edge"),
       floatParam("high", "High", -1.0, 2.0, 1.0, "× max height", "Height at the uphill edge")},
      &runLinearGradient,
      "A plane rising along `direction` from `low` at the first terrain corner reached to `high` at "
      "the last one (so the extremes sit exactly on the terrain's edge or corner).", Reach::Local};
  return node;
}

}  // namespace orogen::nodes
