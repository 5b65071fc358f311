// View settings: how a terrain is looked at and shaded. Plain data shared by the renderer (which draws with
// it), the project file (which saves it when written from the editor) and the colour-map exporter (which
// reproduces the renderer's palette on the CPU). The renderer's shaders read the same fields as uniforms.
#pragma once

#include <array>
#include <string_view>

namespace orogen {

enum class ShadingMode { Slope = 0, Height, Normals, Flat };
inline constexpr std::array<std::string_view, 4> kShadingModeNames = {"slope", "height", "normals", "flat"};

using Rgb = std::array<float, 3>;  // linear 0..1

struct Palette {
  Rgb rock{0.42f, 0.38f, 0.35f};
  Rgb grass{0.29f, 0.45f, 0.20f};
  Rgb dirt{0.50f, 0.43f, 0.30f};   // between grass and rock on moderate slopes
  Rgb sand{0.76f, 0.70f, 0.50f};   // low ground
  Rgb snow{0.95f, 0.96f, 0.98f};
  Rgb background{0.62f, 0.72f, 0.84f};  // sky / clear colour, also the fog colour
  bool operator==(const Palette&) const = default;
};

struct ShadingThresholds {
  float rockSlopeDegrees = 35.0f;  // faces steeper than this are rock
  float slopeBlendDegrees = 8.0f;  // width of the grass->rock transition
  float sandHeight = 0.08f;        // normalised height below which gentle ground is sand
  float snowHeight = 0.75f;        // normalised height above which gentle ground is snow
  float heightBlend = 0.04f;       // width of the height transitions
  bool operator==(const ShadingThresholds&) const = default;
};

struct OrbitCamera {
  // Target in world metres (x east, y up, z south); yaw/pitch in degrees; distance in metres.
  // yaw 0 looks north (towards -Z) from the south; the default views from the south-east.
  float targetX = 0.0f, targetY = 0.0f, targetZ = 0.0f;
  float yawDegrees = -45.0f;
  float pitchDegrees = 35.0f;
  float distance = 0.0f;  // 0 = fit the terrain
  float fovYDegrees = 45.0f;
  bool operator==(const OrbitCamera&) const = default;
};

struct ViewSettings {
  OrbitCamera camera;
  ShadingMode shading = ShadingMode::Slope;
  Palette palette;
  ShadingThresholds thresholds;
  float exaggeration = 1.0f;      // vertical exaggeration of the displayed terrain
  float sunAzimuthDegrees = 135.0f;  // compass bearing the light comes from (135 = south-east)
  float sunElevationDegrees = 40.0f;
  float ambient = 0.30f;
  float fogDensity = 0.35f;       // fraction of fog at the far side of the terrain (0 = none)
  bool wireframe = false;
  // Shading normals: true = smooth, bilinear between per-sample normals (central differences of the full
  // heightmap); false = faceted, the face normal of each full-resolution grid triangle (the geometry
  // shader's face normal where the drawn triangle is one cell, the same plane rebuilt per pixel elsewhere).
  bool smoothNormals = true;
  bool operator==(const ViewSettings&) const = default;
};

}  // namespace orogen
