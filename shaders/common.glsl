// Shared by terrain.vert/.geom/.frag. Mirrors render::TerrainUniforms (src/render/terrain_renderer.cpp).
layout(set = 0, binding = 0, std140) uniform TerrainUniforms {
  mat4 viewProj;
  vec4 eye;         // xyz eye position (world metres); w: shading mode (0 slope, 1 height, 2 normals, 3 flat)
  vec4 terrain;     // x: X extent (m), y: Z extent (m), z: metres per height unit (with exaggeration), w: exaggeration
  vec4 grid;        // x: heightmap width, y: height (samples), z: sample spacing (m), w: smooth normals (0/1)
  vec4 sun;         // xyz: unit vector towards the sun; w: ambient
  vec4 fog;         // x: fog start (m from eye), y: fog end, z: density, w: barycentric wireframe (0/1)
  vec4 thresholds;  // x: rock slope (deg), y: slope blend (deg), z: sand height, w: snow height
  vec4 misc;        // x: height blend, y: wireframe line width (px), z: max ray correction (m), w: sea level (normalised; < -1e29: no sea)
  vec4 rock;
  vec4 grass;
  vec4 dirt;
  vec4 sand;
  vec4 snow;
  vec4 background;
  vec4 wire;        // rgb: wireframe colour, a: opacity
  vec4 sunColour;   // rgb: the sun's light (core/shading.cpp sunColour); w: shadows from the lighting texture (0/1)
  vec4 ambientColour;  // rgb: the sky's ambient light; w: ambient occlusion from the lighting texture (0/1)
  vec4 skyHorizon;  // rgb: the sky at the horizon; w: slope mode paints the albedo texture (material layers) (0/1)
  vec4 skyZenith;   // rgb: the sky overhead; w: sky on (0/1; off: the background colour everywhere)
  vec4 skyGround;   // rgb: the ground haze straight down (below the horizon); w: the heights texture holds water levels (0/1)
  mat4 invViewProj;
} u;

layout(set = 0, binding = 1) uniform sampler2D heights;    // R32F normalised heights (RG32F: .g the lakes' and rivers' water level, 0 where dry), texelFetch only
// RGBA16F mips: dh/dx, dh/dz in metres/metre (no exaggeration), sun visibility, ambient occlusion
// (core/lighting): one trilinear fetch gives the smooth normal and the light.
layout(set = 0, binding = 2) uniform sampler2D gradients;
layout(set = 0, binding = 3) uniform sampler2D albedo;     // RGBA8 mips: the material layers' colour (core/materials)
// R8, one level: a live paint stroke's mask (TerrainRenderer::updateTint), the terrain tinted red by it; 1x1: none.
layout(set = 0, binding = 4) uniform sampler2D tint;

// The haze's colour along unit direction d: the sky's gradient without the sun (the twin of hazeColour() in
// src/core/shading.cpp).
vec3 hazeColour(vec3 d) {
  if (u.skyZenith.w < 0.5) return u.background.rgb;
  return d.y >= 0.0 ? mix(u.skyHorizon.rgb, u.skyZenith.rgb, sqrt(min(d.y, 1.0)))
                    : mix(u.skyHorizon.rgb, u.skyGround.rgb, sqrt(min(-d.y, 1.0)));
}

// The sky along unit direction d, with the sun's glow and disc: the twin of skyColour() in src/core/shading.cpp.
vec3 skyColour(vec3 d) {
  if (u.skyZenith.w < 0.5) return u.background.rgb;
  vec3 c = hazeColour(d);
  float cs = max(0.0, dot(d, u.sun.xyz));
  float glow = 0.35 * pow(cs, 48.0) + (cs > 0.9995 ? 1.0 : 0.0);
  return min(vec3(1.0), c + glow * u.sunColour.rgb);
}

// World position (metres) of grid point g with normalised height h (camera.hpp's placement).
vec3 worldAt(vec2 g, float h) {
  return vec3(g.x * u.grid.z - 0.5 * u.terrain.x, h * u.terrain.z, g.y * u.grid.z - 0.5 * u.terrain.y);
}
