// View settings: how a terrain is looked at and shaded. Plain data shared by the renderer (which draws with
// it), the project file (which saves it when written from the editor) and the colour-map exporter (which
// reproduces the renderer's palette on the CPU). The renderer's shaders read the same fields as uniforms.
//
// Every field is declared once in viewFields() (group, key, label, type, range, default), the way node
// parameters are: the project file's <view> reader and writer, the editor's View panel, `orogen render
// --view GROUP.KEY=VALUE` (and its --shading/--exaggeration shortcuts) and validateView() all use that table.
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace orogen {

enum class ShadingMode { Slope = 0, Height, Normals, Flat };
inline constexpr std::array<std::string_view, 4> kShadingModeNames = {"slope", "height", "normals", "flat"};
inline constexpr std::array<std::string_view, 4> kShadingModeLabels = {"Slope", "Height", "Normals", "Flat"};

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
  // Light from the heightfield (core/lighting): the terrain's own shadows from the sun and ambient occlusion
  // of the sky (horizon-based, within aoRadiusMetres); the sky gradient behind the terrain and as the haze.
  bool shadows = true;
  bool ambientOcclusion = true;
  float aoRadiusMetres = 300.0f;
  bool sky = true;
  bool wireframe = false;
  // Shading normals: true = smooth, bilinear between per-sample normals (central differences of the full
  // heightmap); false = faceted, the face normal of each full-resolution grid triangle (the geometry
  // shader's face normal where the drawn triangle is one cell, the same plane rebuilt per pixel elsewhere).
  bool smoothNormals = true;
  bool operator==(const ViewSettings&) const = default;
};

// The sun at `hours` (0..24) of a day at mid latitude, for the time-of-day control: rises in the east at 6,
// stands in the south at noon at maxElevationDegrees, sets in the west at 18 (below the horizon outside).
// Sets sunAzimuthDegrees and sunElevationDegrees.
void setTimeOfDay(ViewSettings& view, float hours, float maxElevationDegrees = 60.0f);
// The inverse: the hour the sun's azimuth stands for (6..18 on the day side), for the control's position.
float timeOfDay(const ViewSettings& view);

// ---- the table of view fields

enum class ViewFieldType { Float, Bool, Colour, Choice };

struct ViewField {
  std::string_view group;  // the project file's element under <view>: camera, shading, sun, palette, thresholds
  std::string_view key;    // its attribute; `orogen render --view GROUP.KEY=VALUE`
  std::string_view label;  // the View panel's label
  ViewFieldType type = ViewFieldType::Float;
  double min = 0.0, max = 0.0;  // Float: the allowed range, the same in the file, the panel and the flags
  double sliderMin = 0.0, sliderMax = 0.0;  // Float: the span of the panel's slider (within min..max; typed
                                            // values, Ctrl+click, may use the whole allowed range)
  std::string_view format;      // Float: printf format of the panel's slider ("%.2fx")
  std::string_view help;
  bool inPanel = true;          // false: set by the camera controller (mouse), not by a slider
  bool logarithmic = false;     // Float: the slider is logarithmic
  // Accessors (one is set, by type).
  float& (*number)(ViewSettings&) = nullptr;
  bool& (*flag)(ViewSettings&) = nullptr;
  Rgb& (*colour)(ViewSettings&) = nullptr;
  ShadingMode& (*choice)(ViewSettings&) = nullptr;  // Choice: names kShadingModeNames, labels kShadingModeLabels

  std::string name() const { return std::string(group) + "." + std::string(key); }  // "shading.fog"
  std::string allowedRange() const;  // "a number between 0 and 1", "one of: slope, height, normals, flat", ...
};

// Every view field, in file order, grouped by `group` (groups in the order camera, shading, sun, palette,
// thresholds).
std::span<const ViewField> viewFields();
// Looks up "GROUP.KEY" (e.g. "sun.elevation"); nullptr if unknown.
const ViewField* findViewField(std::string_view name);
// All "GROUP.KEY" names, comma-separated (for error messages).
std::string viewFieldNames();

// Sets a field from text as files and flags write it: numbers ("0.5"), true/false, "R G B" (each 0..1),
// a choice name. Errors say what is allowed (the caller adds where: file and line, or the flag).
Status setViewField(ViewSettings& view, const ViewField& field, std::string_view text);
// The text setViewField() reads back to the same value (shortest round-trip numbers).
std::string formatViewField(const ViewSettings& view, const ViewField& field);
// Every field within its range (after edits from code; files and flags are checked as they are read).
Status validateView(const ViewSettings& view);
// Brings every number into its allowed range (non-finite values become the default). The editor applies it to
// every view it keeps, so whatever it saves, the file reader accepts.
void clampView(ViewSettings& view);
// The Markdown table of every field (docs/file-format.md holds it; a test keeps it up to date).
std::string viewFieldsMarkdown();

}  // namespace orogen
