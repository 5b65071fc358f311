#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Derives each triangle's face normal and marks triangles no larger than one heightmap cell ("fine"), whose
// face normal is the full-resolution one. Built with OROGEN_BARY_WIREFRAME (devices without
// fillModeNonSolid) it also passes barycentrics for the wireframe overlay.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

layout(location = 0) in vec2 vGrid[];
layout(location = 1) in float vHeight[];

layout(location = 0) out vec2 gGrid;
layout(location = 1) out float gHeight;
layout(location = 2) flat out vec4 gFace;  // xyz: unit face normal (y >= 0); w: 1 for a fine triangle
#ifdef OROGEN_BARY_WIREFRAME
layout(location = 3) noperspective out vec3 gBary;
#endif

void main() {
  vec3 p0 = worldAt(vGrid[0], vHeight[0]), p1 = worldAt(vGrid[1], vHeight[1]), p2 = worldAt(vGrid[2], vHeight[2]);
  vec3 n = normalize(cross(p1 - p0, p2 - p0));
  if (n.y < 0.0) n = -n;
  vec2 e = max(max(abs(vGrid[1] - vGrid[0]), abs(vGrid[2] - vGrid[0])), abs(vGrid[2] - vGrid[1]));
  vec4 face = vec4(n, max(e.x, e.y) <= 1.0 ? 1.0 : 0.0);
  for (int i = 0; i < 3; ++i) {
    gGrid = vGrid[i];
    gHeight = vHeight[i];
    gFace = face;
#ifdef OROGEN_BARY_WIREFRAME
    gBary = vec3(i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0);
#endif
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
