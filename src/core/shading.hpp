// CPU twin of the terrain fragment shader (shaders/terrain.frag): the colour of one surface sample from its
// height, normal, the palette, thresholds and the sun. The colour-map exporter uses it so exported maps match
// the 3D view; the render tests use it to predict pixels. Keep the two in step (tests/render checks it).
//
// Colours are the renderer's output values in 0..1 (written to UNORM targets unchanged, no sRGB curve).
// Thread safety: pure functions.
#pragma once

#include <algorithm>

#include "core/normals.hpp"
#include "core/view_settings.hpp"

namespace orogen {

// The shaders' ss(): a smoothstep from e0 to e1 that tolerates e1 <= e0 (a step at e0 then). Shared by the
// shading twin and the material layers' soft edges.
inline float shaderSmoothstep(float e0, float e1, float x) {
  if (e1 <= e0) return x < e0 ? 0.0f : 1.0f;
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Unit vector towards the sun in world space (x east, y up, z south) from azimuth/elevation.
Normal sunDirection(const ViewSettings& view);

// Slope angle in degrees of a unit normal (0 = flat).
float normalSlopeDegrees(const Normal& n);

// Unlit surface colour for the view's shading mode. `height` is the normalised height (1.0 = max height),
// `n` the displayed unit normal (heights scaled by the view's exaggeration, as computeNormals(map, ex)).
Rgb surfaceColour(const ViewSettings& view, float height, const Normal& n);

// The light: the sun's colour (white high up, warming towards orange below ~25 degrees, dimming below the
// horizon) and the ambient light of the sky (white tinted by the sky's zenith colour). With the sky off: white
// both (the look before sky and shadows).
Rgb sunColour(const ViewSettings& view);
Rgb ambientColour(const ViewSettings& view);
// The sky seen along unit direction `dir` (world space, y up): a gradient from the horizon colour (the
// palette's background, warmed at dawn and dusk) to a deeper zenith above, and to a darker ground haze below,
// with the sun's glow and disc. With the sky off: the background colour in every direction.
Rgb skyColour(const ViewSettings& view, const Normal& dir);
// The same gradient without the sun: the colour of the haze over distant terrain.
Rgb hazeColour(const ViewSettings& view, const Normal& dir);
// Its stops (the renderer's uniforms): the horizon, the zenith, and the ground haze straight down.
Rgb skyHorizonColour(const ViewSettings& view);
Rgb skyZenithColour(const ViewSettings& view);
Rgb skyGroundColour(const ViewSettings& view);

// Lit colour without fog: surface * (ambient * ao * ambientColour + (1 - ambient) * max(0, n . sun) * shadow *
// sunColour), surface = `albedo` when given (material layers in slope mode) else surfaceColour(); `shadow` and
// `ao` (0..1, core/lighting) are 1 where they are off. The normals mode is unlit (n * 0.5 + 0.5).
Rgb shadeSample(const ViewSettings& view, float height, const Normal& n, float shadow = 1.0f, float ao = 1.0f,
                const Rgb* albedo = nullptr);

// `albedo` lit as shadeSample() lights the palette (sun and sky light, shadow and ambient occlusion). For the
// material layers' colours (core/materials: layerAlbedo).
Rgb shadeAlbedo(const ViewSettings& view, const Rgb& albedo, const Normal& n, float shadow = 1.0f, float ao = 1.0f);

// Water (the sea, later lakes and rivers) over a lit terrain colour, the shader's water model:
//   - absorption over the light's path through the water, depthMetres / viewCosine (real metres, without
//     exaggeration; viewCosine = cos of the view ray to the vertical, clamped to >= 0.05): the terrain shows
//     through shallow water tinted, deep water tends to the deep colour (kWaterClarityMetres);
//   - Fresnel reflection of the sky (the background colour): 0.02 looking straight down, 1 at grazing angles;
//   - the sun's glint on the flat surface: sunGlint = max(0, reflected view ray . sun) (0 from above);
//   - a light shoreline band where the water is shallower than foamMetres (the renderer widens it to at least
//     1.5 pixels so the coast stays readable far away).
inline constexpr float kWaterClarityMetres = 6.0f;
inline constexpr float kWaterFoamMetres = 0.8f;
inline constexpr Rgb kWaterDeep = {0.03f, 0.13f, 0.22f};
inline constexpr Rgb kWaterShallowTint = {0.55f, 0.85f, 0.9f};
Rgb shadeWater(const ViewSettings& view, const Rgb& litTerrain, float depthMetres, float viewCosine, float sunGlint,
               float foamMetres = kWaterFoamMetres);

// Mixes `c` towards the haze's colour along the view ray `viewDir` (hazeColour; the background colour with the
// sky off) by `fogFraction` (0..1), as the shader's distance fog does.
Rgb applyFog(const ViewSettings& view, const Rgb& c, float fogFraction, const Normal& viewDir);

// The shader's fog fraction for a fragment at `distance` metres from the eye, where the terrain spans
// [fogStart, fogEnd] metres from the eye: fogDensity * t^2 with t = clamp((d - start) / (end - start)).
float fogFraction(const ViewSettings& view, float distance, float fogStart, float fogEnd);

}  // namespace orogen
