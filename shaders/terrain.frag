#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Shading: the GLSL twin of src/core/shading.cpp (keep them in step).
layout(location = 0) in vec2 gGrid;
layout(location = 1) in float gHeight;  // normalised, interpolated over the drawn triangle
layout(location = 2) flat in vec4 gFace;  // face normal, fine flag (terrain.geom)
#ifdef OROGEN_BARY_WIREFRAME
layout(location = 3) noperspective in vec3 gBary;
#endif

layout(push_constant) uniform Push { int lineMode; } pc;  // 1: polygonMode LINE overlay pass

layout(location = 0) out vec4 outColor;

float ss(float e0, float e1, float x) {
  if (e1 <= e0) return x < e0 ? 0.0 : 1.0;
  float t = clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

float H(ivec2 c) { return texelFetch(heights, c, 0).r * u.terrain.z; }

// The lakes' and rivers' water level at grid point g (normalised; 0 where dry and on an R32F texture),
// bilinear; below -1e29 where all four samples are dry (no water there, whatever the terrain height).
float waterLevel(vec2 g) {
  vec2 gc = clamp(g, vec2(0.0), u.grid.xy - 1.0);
  ivec2 c = clamp(ivec2(floor(gc)), ivec2(0), ivec2(u.grid.xy) - 2);
  vec2 f = gc - vec2(c);
  float w00 = texelFetch(heights, c, 0).g, w10 = texelFetch(heights, c + ivec2(1, 0), 0).g;
  float w01 = texelFetch(heights, c + ivec2(0, 1), 0).g, w11 = texelFetch(heights, c + ivec2(1, 1), 0).g;
  if (max(max(w00, w10), max(w01, w11)) <= 0.0) return -1e30;
  return mix(mix(w00, w10, f.x), mix(w01, w11, f.x), f.y);
}

// The full-resolution mesh's triangle under grid point g (same diagonals as the full mesh): returns its
// height there (metres, exaggerated) and its slope `d` (dh/dx, dh/dz in metres per metre).
float meshSurface(vec2 g, out vec2 d) {
  vec2 gc = clamp(g, vec2(0.0), u.grid.xy - 1.0);
  ivec2 c = clamp(ivec2(floor(gc)), ivec2(0), ivec2(u.grid.xy) - 2);
  vec2 f = gc - vec2(c);
  float h00 = H(c), h10 = H(c + ivec2(1, 0)), h01 = H(c + ivec2(0, 1)), h11 = H(c + ivec2(1, 1));
  float dx, dz, h;
  if ((c.x & 1) == (c.y & 1)) {  // diagonal (0,0)-(1,1)
    if (f.x >= f.y) { dx = h10 - h00; dz = h11 - h10; }
    else            { dx = h11 - h01; dz = h01 - h00; }
    h = h00 + dx * f.x + dz * f.y;
  } else {                       // diagonal (1,0)-(0,1)
    if (f.x + f.y <= 1.0) { dx = h10 - h00; dz = h01 - h00; h = h00 + dx * f.x + dz * f.y; }
    else                  { dx = h11 - h01; dz = h11 - h10; h = h11 - dx * (1.0 - f.x) - dz * (1.0 - f.y); }
  }
  d = vec2(dx, dz) / u.grid.z;
  return h;
}

// Smooth normal from the gradient mip chain's texel (central differences of the full-resolution heightmap,
// box filtered per level): trilinear filtering matches the pixel footprint, so distant detail does not sparkle.
vec3 smoothNormal(vec4 surface) {
  vec2 d = surface.rg * u.terrain.w;
  return normalize(vec3(-d.x, 1.0, -d.y));
}

// The drawn (view) mesh deviates from the heightmap by up to its error bound, so the eye ray meets it a
// little off the full-resolution surface. Newton steps along the ray against the full mesh's triangles (exact
// once a step stays in one triangle) move the shading sample to where the full mesh would have been hit (the
// view mesh then only shifts silhouettes). Returns the corrected grid point; `h` receives the full mesh's
// height there (metres) and `n` its face normal.
vec2 correctedGrid(vec3 world, out float h, out vec3 n) {
  vec3 r = normalize(world - u.eye.xyz);
  vec2 g = gGrid, d;
  float t = 0.0;
  h = meshSurface(g, d);
  for (int i = 0; i < 2; ++i) {
    float slope = r.y - dot(d, r.xz);  // d/dt of (ray height - surface height)
    if (slope > -0.05) break;          // grazing or facing away: keep the last point
    t = clamp(t + (h - (world.y + t * r.y)) / slope, -u.misc.z, u.misc.z);
    g = gGrid + t * r.xz / u.grid.z;
    h = meshSurface(g, d);
  }
  n = normalize(vec3(-d.x, 1.0, -d.y));
  return g;
}

vec3 heightRamp(float t) {
  if (t < 0.3) return mix(u.sand.rgb, u.grass.rgb, t / 0.3);
  if (t < 0.55) return mix(u.grass.rgb, u.dirt.rgb, (t - 0.3) / 0.25);
  if (t < 0.78) return mix(u.dirt.rgb, u.rock.rgb, (t - 0.55) / 0.23);
  return mix(u.rock.rgb, u.snow.rgb, min((t - 0.78) / 0.22, 1.0));
}

vec3 surfaceColour(int mode, float h, vec3 n) {
  if (mode == 0) {
    float slope = degrees(acos(clamp(n.y, -1.0, 1.0)));
    float hb = max(u.misc.x, 0.0) * 0.5;
    vec3 c = mix(u.sand.rgb, u.grass.rgb, ss(u.thresholds.z - hb, u.thresholds.z + hb, h));
    c = mix(c, u.snow.rgb, ss(u.thresholds.w - hb, u.thresholds.w + hb, h));
    float b = max(u.thresholds.y, 0.0);
    c = mix(c, u.dirt.rgb, ss(u.thresholds.x - 2.0 * b, u.thresholds.x - b, slope));
    c = mix(c, u.rock.rgb, ss(u.thresholds.x - b, u.thresholds.x, slope));
    return c;
  }
  if (mode == 1) return heightRamp(floor(clamp(h, 0.0, 0.9999) * 10.0) / 9.0);
  if (mode == 2) return n * 0.5 + 0.5;
  return vec3(0.7);
}

// Water over the lit terrain colour: the twin of shadeWater() in src/core/shading.cpp (constants there).
// depthM: real metres of water above the surface; its screen derivative widens the shoreline band to at
// least 1.5 pixels.
vec3 shadeWater(vec3 lit, vec3 world, float depthM, float depthWidth) {
  vec3 r = normalize(world - u.eye.xyz);
  float cosv = max(-r.y, 0.05);
  float t = exp(-max(depthM, 0.0) / cosv / 6.0);
  vec3 c = mix(vec3(0.03, 0.13, 0.22), lit * vec3(0.55, 0.85, 0.9), t);
  float k = 1.0 - cosv;
  c = mix(c, u.background.rgb, 0.02 + 0.98 * (k * k) * (k * k) * k);
  float glint = pow(clamp(dot(reflect(r, vec3(0.0, 1.0, 0.0)), u.sun.xyz), 0.0, 1.0), 300.0) * 0.8;
  c += glint * vec3(1.0, 0.95, 0.85);
  float foam = 1.0 - ss(0.0, max(0.8, 1.5 * depthWidth), depthM);
  return mix(c, vec3(0.92, 0.94, 0.95), 0.55 * foam);
}

void main() {
  if (pc.lineMode == 1) {
    outColor = vec4(u.wire.rgb, 1.0);
    return;
  }
  int mode = int(u.eye.w + 0.5);
  vec3 world = worldAt(gGrid, gHeight);
  float height = gHeight;
  vec2 g = gGrid;
  vec3 n = gFace.xyz;
  if (gFace.w < 0.5) {
    float hTrue;
    g = correctedGrid(world, hTrue, n);
    height = hTrue / max(u.terrain.z, 1e-6);
  }
  // The surface texture (gradients and light) and the albedo at the corrected point; the mip level follows the
  // footprint of the drawn surface (derivatives of gGrid, taken in uniform control flow).
  vec2 scale = 1.0 / u.grid.xy;
  vec2 dgx = dFdx(gGrid) * scale, dgy = dFdy(gGrid) * scale;
  vec4 surface = textureGrad(gradients, (g + 0.5) * scale, dgx, dgy);
  vec2 lit = surface.ba;
  if (u.grid.w > 0.5) n = smoothNormal(surface);
  vec3 c;
  if (mode == 0 && u.skyHorizon.w > 0.5) {
    // Bilinear in the nearest mip level of the footprint (half the texel reads of trilinear filtering; the
    // layers' colours change slowly, so the level steps do not show).
    vec2 fx = dgx * u.grid.xy, fy = dgy * u.grid.xy;
    float lod = 0.5 * log2(max(max(dot(fx, fx), dot(fy, fy)), 1.0));
    c = textureLod(albedo, (g + 0.5) * scale, floor(lod + 0.5)).rgb;
  }
  else c = surfaceColour(mode, height, n);
  if (textureSize(tint, 0).x > 1) c = mix(c, vec3(0.85, 0.12, 0.08), 0.6 * textureLod(tint, (g + 0.5) * scale, 0.0).r);
  // Real metres of water above this point (no exaggeration): the sea, or a lake's or river's level
  // (bilinear over the samples, 0 where dry, so the level sinks below the ground at a shore between two
  // samples and the shoreline is smooth); derivatives taken in uniform control flow.
  float depthM = (max(u.misc.w, u.skyGround.w > 0.5 ? waterLevel(g) : -1e30) - height) * u.terrain.z / max(u.terrain.w, 1e-6);
  float depthWidth = fwidth(depthM);
  if (mode != 2) {
    // Sky light (occluded by the terrain around) plus the sun's (blocked by the terrain's shadow): the twin of
    // shadeSample() in src/core/shading.cpp.
    float shadow = u.sunColour.w > 0.5 ? lit.r : 1.0;
    float ao = u.ambientColour.w > 0.5 ? lit.g : 1.0;
    float direct = (1.0 - u.sun.w) * max(0.0, dot(n, u.sun.xyz)) * shadow;
    c *= u.sun.w * ao * u.ambientColour.rgb + direct * u.sunColour.rgb;
    if (depthM > 0.0) c = shadeWater(c, world, depthM, depthWidth);
    // Aerial perspective: haze of the sky's colour along the view ray, growing with distance.
    float span = max(u.fog.y - u.fog.x, 1e-3);
    float t = clamp((length(world - u.eye.xyz) - u.fog.x) / span, 0.0, 1.0);
    c = mix(c, hazeColour(normalize(world - u.eye.xyz)), clamp(u.fog.z, 0.0, 1.0) * t * t);
  }
#ifdef OROGEN_BARY_WIREFRAME
  if (u.fog.w > 0.5) {
    vec3 d = fwidth(gBary);
    vec3 a = smoothstep(vec3(0.0), d * u.misc.y, gBary);
    float edge = 1.0 - min(min(a.x, a.y), a.z);
    c = mix(c, u.wire.rgb, edge * u.wire.a);
  }
#endif
  outColor = vec4(c, 1.0);
}
