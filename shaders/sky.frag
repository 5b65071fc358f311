#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// The sky behind the terrain along each pixel's view ray (skyColour, common.glsl).
layout(location = 0) in vec2 vNdc;
layout(location = 0) out vec4 outColor;

void main() {
  vec4 a = u.invViewProj * vec4(vNdc, 0.0, 1.0);
  vec4 b = u.invViewProj * vec4(vNdc, 1.0, 1.0);
  outColor = vec4(skyColour(normalize(b.xyz / b.w - a.xyz / a.w)), 1.0);
}
