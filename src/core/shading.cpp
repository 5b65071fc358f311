#include "core/shading.hpp"

#include <algorithm>
#include <cmath>

namespace orogen {
namespace {

constexpr float kPi = 3.14159265358979f;

Rgb mix(const Rgb& a, const Rgb& b, float t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

Rgb heightRamp(const Palette& p, float t) {
  // Stops: sand 0, grass 0.3, dirt 0.55, rock 0.78, snow 1.
  if (t < 0.3f) return mix(p.sand, p.grass, t / 0.3f);
  if (t < 0.55f) return mix(p.grass, p.dirt, (t - 0.3f) / 0.25f);
  if (t < 0.78f) return mix(p.dirt, p.rock, (t - 0.55f) / 0.23f);
  return mix(p.rock, p.snow, std::min((t - 0.78f) / 0.22f, 1.0f));
}

}  // namespace

Normal sunDirection(const ViewSettings& view) {
  const float az = view.sunAzimuthDegrees * (kPi / 180.0f);
  const float el = view.sunElevationDegrees * (kPi / 180.0f);
  return {std::sin(az) * std::cos(el), std::sin(el), -std::cos(az) * std::cos(el)};
}

float normalSlopeDegrees(const Normal& n) {
  return std::acos(std::clamp(n[1], -1.0f, 1.0f)) * (180.0f / kPi);
}

Rgb surfaceColour(const ViewSettings& view, float height, const Normal& n) {
  const Palette& p = view.palette;
  const ShadingThresholds& t = view.thresholds;
  switch (view.shading) {
    case ShadingMode::Slope: {
      const float slope = normalSlopeDegrees(n);
      const float hb = std::max(t.heightBlend, 0.0f) * 0.5f;
      Rgb c = mix(p.sand, p.grass, shaderSmoothstep(t.sandHeight - hb, t.sandHeight + hb, height));
      c = mix(c, p.snow, shaderSmoothstep(t.snowHeight - hb, t.snowHeight + hb, height));
      const float b = std::max(t.slopeBlendDegrees, 0.0f);
      c = mix(c, p.dirt, shaderSmoothstep(t.rockSlopeDegrees - 2.0f * b, t.rockSlopeDegrees - b, slope));
      c = mix(c, p.rock, shaderSmoothstep(t.rockSlopeDegrees - b, t.rockSlopeDegrees, slope));
      return c;
    }
    case ShadingMode::Height: {
      const float h = std::clamp(height, 0.0f, 0.9999f);
      return heightRamp(p, std::floor(h * 10.0f) / 9.0f);
    }
    case ShadingMode::Normals:
      return {n[0] * 0.5f + 0.5f, n[1] * 0.5f + 0.5f, n[2] * 0.5f + 0.5f};
    case ShadingMode::Flat:
      break;
  }
  return {0.7f, 0.7f, 0.7f};
}

Rgb sunColour(const ViewSettings& view) {
  if (!view.sky) return {1.0f, 1.0f, 1.0f};
  const float el = view.sunElevationDegrees;
  const float warm = 1.0f - shaderSmoothstep(2.0f, 25.0f, el);  // 1 at sunrise, 0 from 25 degrees up
  const float dim = shaderSmoothstep(-4.0f, 2.0f, el);           // the sun sets
  const Rgb c = mix(Rgb{1.0f, 0.97f, 0.92f}, Rgb{1.0f, 0.62f, 0.34f}, warm);
  return {c[0] * dim, c[1] * dim, c[2] * dim};
}

Rgb skyHorizonColour(const ViewSettings& view) {
  const float warm = 1.0f - shaderSmoothstep(0.0f, 20.0f, view.sunElevationDegrees);
  return mix(view.palette.background, Rgb{0.86f, 0.62f, 0.48f}, 0.45f * warm);
}
Rgb skyZenithColour(const ViewSettings& view) {
  const Rgb& b = view.palette.background;
  return {b[0] * 0.45f, b[1] * 0.6f, std::min(1.0f, b[2] * 0.95f)};
}

Rgb ambientColour(const ViewSettings& view) {
  if (!view.sky) return {1.0f, 1.0f, 1.0f};
  const Rgb z = skyZenithColour(view);
  const float m = std::max({z[0], z[1], z[2], 1e-3f});
  return mix(Rgb{1.0f, 1.0f, 1.0f}, Rgb{z[0] / m, z[1] / m, z[2] / m}, 0.35f);
}

Rgb skyGroundColour(const ViewSettings& view) {
  const Rgb h = skyHorizonColour(view);
  return {h[0] * 0.62f, h[1] * 0.66f, h[2] * 0.72f};
}

Rgb hazeColour(const ViewSettings& view, const Normal& d) {
  if (!view.sky) return view.palette.background;
  // Above the horizon towards the zenith, below it towards a darker ground haze (an editor's camera mostly
  // looks down past the terrain's edge).
  return d[1] >= 0.0f ? mix(skyHorizonColour(view), skyZenithColour(view), std::sqrt(std::min(d[1], 1.0f)))
                      : mix(skyHorizonColour(view), skyGroundColour(view), std::sqrt(std::min(-d[1], 1.0f)));
}

Rgb skyColour(const ViewSettings& view, const Normal& d) {
  if (!view.sky) return view.palette.background;
  const Rgb c = hazeColour(view, d);
  const Normal s = sunDirection(view);
  const float cs = std::max(0.0f, d[0] * s[0] + d[1] * s[1] + d[2] * s[2]);
  const Rgb sc = sunColour(view);
  const float glow = 0.35f * std::pow(cs, 48.0f) + (cs > 0.9995f ? 1.0f : 0.0f);
  return {std::min(1.0f, c[0] + glow * sc[0]), std::min(1.0f, c[1] + glow * sc[1]), std::min(1.0f, c[2] + glow * sc[2])};
}

Rgb shadeSample(const ViewSettings& view, float height, const Normal& n, float shadow, float ao, const Rgb* albedo) {
  const Rgb c = albedo && view.shading == ShadingMode::Slope ? *albedo : surfaceColour(view, height, n);
  if (view.shading == ShadingMode::Normals) return c;
  return shadeAlbedo(view, c, n, shadow, ao);
}

Rgb shadeAlbedo(const ViewSettings& view, const Rgb& c, const Normal& n, float shadow, float ao) {
  const Normal s = sunDirection(view);
  const float lambert = std::max(0.0f, n[0] * s[0] + n[1] * s[1] + n[2] * s[2]);
  const Rgb sun = sunColour(view), amb = ambientColour(view);
  const float direct = (1.0f - view.ambient) * lambert * shadow, sky = view.ambient * ao;
  return {c[0] * (sky * amb[0] + direct * sun[0]), c[1] * (sky * amb[1] + direct * sun[1]),
          c[2] * (sky * amb[2] + direct * sun[2])};
}

Rgb shadeWater(const ViewSettings& view, const Rgb& litTerrain, float depthMetres, float viewCosine, float sunGlint,
               float foamMetres) {
  const float cosv = std::max(viewCosine, 0.05f);
  const float t = std::exp(-std::max(depthMetres, 0.0f) / cosv / kWaterClarityMetres);
  const Rgb through = {litTerrain[0] * kWaterShallowTint[0], litTerrain[1] * kWaterShallowTint[1],
                       litTerrain[2] * kWaterShallowTint[2]};
  Rgb c = mix(kWaterDeep, through, t);
  const float k = 1.0f - cosv;
  const float fresnel = 0.02f + 0.98f * (k * k) * (k * k) * k;
  c = mix(c, view.palette.background, fresnel);
  const float glint = std::pow(std::clamp(sunGlint, 0.0f, 1.0f), 300.0f) * 0.8f;
  c = {c[0] + glint, c[1] + glint * 0.95f, c[2] + glint * 0.85f};
  const float foam = 1.0f - shaderSmoothstep(0.0f, foamMetres, depthMetres);
  return mix(c, Rgb{0.92f, 0.94f, 0.95f}, 0.55f * foam);
}

Rgb applyFog(const ViewSettings& view, const Rgb& c, float f, const Normal& viewDir) {
  return mix(c, hazeColour(view, viewDir), std::clamp(f, 0.0f, 1.0f));
}

float fogFraction(const ViewSettings& view, float distance, float fogStart, float fogEnd) {
  const float span = std::max(fogEnd - fogStart, 1e-3f);
  const float t = std::clamp((distance - fogStart) / span, 0.0f, 1.0f);
  return std::clamp(view.fogDensity, 0.0f, 1.0f) * t * t;
}

}  // namespace orogen
