#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Derives each triangle's face normal; marks triangles no larger than one heightmap cell ("fine"), whose face
// normal is the full-resolution one; passes barycentrics for the wireframe fallback.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

layout(location = 0) in vec3 vWorld[];
layout(location = 1) in vec2 vGrid[];
layout(location = 2) in float vHeight[];

layout(location = 0) out vec3 gWorld;
layout(location = 1) out vec2 gGrid;
layout(location = 2) out float gHeight;
layout(location = 3) flat out vec3 gFaceNormal;
layout(location = 4) flat out int gFine;
layout(location = 5) noperspective out vec3 gBary;

void main() {
  vec3 n = normalize(cross(vWorld[1] - vWorld[0], vWorld[2] - vWorld[0]));
  if (n.y < 0.0) n = -n;
  vec2 e = max(max(abs(vGrid[1] - vGrid[0]), abs(vGrid[2] - vGrid[0])), abs(vGrid[2] - vGrid[1]));
  int fine = max(e.x, e.y) <= 1.0 ? 1 : 0;
  for (int i = 0; i < 3; ++i) {
    gWorld = vWorld[i];
    gGrid = vGrid[i];
    gHeight = vHeight[i];
    gFaceNormal = n;
    gFine = fine;
    gBary = vec3(i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0);
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
