#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// The sky behind the terrain along each pixel's view ray (skyColour, common.glsl).
layout(location = 0) noperspective in vec3 vRay;
layout(location = 0) out vec4 outColor;

void main() { outColor = vec4(skyColour(normalize(vRay)), 1.0); }
