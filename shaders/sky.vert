#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// A triangle over the whole target at the far plane (depth 1): drawn after the terrain with depth test
// LESS_OR_EQUAL, it fills only the pixels no terrain covers.
layout(location = 0) out vec2 vNdc;

void main() {
  vec2 p = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2)) * 2.0 - 1.0;
  vNdc = p;
  gl_Position = vec4(p, 1.0, 1.0);
}
