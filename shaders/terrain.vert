#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Grid coordinates of the vertex (heightmap samples); the height comes from the height texture.
layout(location = 0) in uvec2 inGrid;

layout(location = 0) out vec3 vWorld;
layout(location = 1) out vec2 vGrid;
layout(location = 2) out float vHeight;

void main() {
  ivec2 g = ivec2(inGrid);
  float h = texelFetch(heights, g, 0).r;
  vec3 p = vec3(float(g.x) * u.grid.z - 0.5 * u.terrain.x, h * u.terrain.z, float(g.y) * u.grid.z - 0.5 * u.terrain.y);
  vWorld = p;
  vGrid = vec2(g);
  vHeight = h;
  gl_Position = u.viewProj * vec4(p, 1.0);
}
