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
} u;

layout(set = 0, binding = 1) uniform sampler2D heights;    // R32F normalised heights (RG32F: .g the lakes' and rivers' water level, 0 where dry), texelFetch only
layout(set = 0, binding = 2) uniform sampler2D gradients;  // RG16F mips: dh/dx, dh/dz in metres/metre (no exaggeration)

// World position (metres) of grid point g with normalised height h (camera.hpp's placement).
vec3 worldAt(vec2 g, float h) {
  return vec3(g.x * u.grid.z - 0.5 * u.terrain.x, h * u.terrain.z, g.y * u.grid.z - 0.5 * u.terrain.y);
}
