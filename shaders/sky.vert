#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// A triangle over the whole target at the far plane (depth 1): drawn after the terrain with depth test
// LESS_OR_EQUAL, it fills only the pixels no terrain covers.
// The view ray to the far plane, interpolated linearly across the screen (the far plane's points share one
// clip w, so the world-space ray is affine in screen position) and normalised per pixel.
layout(location = 0) noperspective out vec3 vRay;

void main() {
  vec2 p = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2)) * 2.0 - 1.0;
  vec4 a = u.invViewProj * vec4(p, 0.0, 1.0);
  vec4 b = u.invViewProj * vec4(p, 1.0, 1.0);
  vRay = b.xyz / b.w - a.xyz / a.w;
  gl_Position = vec4(p, 1.0, 1.0);
}
