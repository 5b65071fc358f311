#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Grid coordinates of the vertex (heightmap samples); the height comes from the height texture. Only what
// the later stages cannot rebuild is passed on (world position = worldAt(grid, height), common.glsl): on a
// CPU renderer every varying costs setup time per triangle.
layout(location = 0) in uvec2 inGrid;

layout(location = 0) out vec2 vGrid;
layout(location = 1) out float vHeight;

void main() {
  vec2 g = vec2(inGrid);
  float h = texelFetch(heights, ivec2(inGrid), 0).r;
  vGrid = g;
  vHeight = h;
  gl_Position = u.viewProj * vec4(worldAt(g, h), 1.0);
}
