#include "core/view_settings.hpp"

#include <charconv>
#include <algorithm>
#include <cmath>
#include <vector>

namespace orogen {
namespace {

using T = ViewFieldType;

// Builders keep the table below one line a field.
ViewField field(std::string_view group, std::string_view key, std::string_view label, T type, std::string_view help) {
  ViewField f;
  f.group = group;
  f.key = key;
  f.label = label;
  f.type = type;
  f.help = help;
  return f;
}
ViewField num(std::string_view group, std::string_view key, std::string_view label, double min, double max,
              std::string_view format, float& (*get)(ViewSettings&), std::string_view help = {}, bool inPanel = true,
              bool logarithmic = false) {
  ViewField f = field(group, key, label, T::Float, help);
  f.min = f.sliderMin = min;
  f.max = f.sliderMax = max;
  f.format = format;
  f.inPanel = inPanel;
  f.logarithmic = logarithmic;
  f.number = get;
  return f;
}
// The panel's slider spans [lo, hi]; typed values (Ctrl+click) may use the whole allowed range.
ViewField slider(ViewField f, double lo, double hi) {
  f.sliderMin = lo;
  f.sliderMax = hi;
  return f;
}
ViewField flag(std::string_view group, std::string_view key, std::string_view label, bool& (*get)(ViewSettings&),
               std::string_view help = {}) {
  ViewField f = field(group, key, label, T::Bool, help);
  f.flag = get;
  return f;
}
ViewField colour(std::string_view key, std::string_view label, Rgb& (*get)(ViewSettings&)) {
  ViewField f = field("palette", key, label, T::Colour, {});
  f.colour = get;
  return f;
}

constexpr double kFar = 1.0e9;  // camera coordinates in metres

const std::vector<ViewField>& fields() {
  static const std::vector<ViewField> kFields = {
    num("camera", "target-x", "Target X", -kFar, kFar, "%.1f m", [](ViewSettings& v) -> float& { return v.camera.targetX; }, "orbit target, metres east of the centre", false),
    num("camera", "target-y", "Target Y", -kFar, kFar, "%.1f m", [](ViewSettings& v) -> float& { return v.camera.targetY; }, "orbit target, metres up", false),
    num("camera", "target-z", "Target Z", -kFar, kFar, "%.1f m", [](ViewSettings& v) -> float& { return v.camera.targetZ; }, "orbit target, metres south of the centre", false),
    num("camera", "yaw", "Yaw", -360.0, 360.0, "%.1f deg", [](ViewSettings& v) -> float& { return v.camera.yawDegrees; }, "degrees; 0 looks north", false),
    num("camera", "pitch", "Pitch", -90.0, 90.0, "%.1f deg", [](ViewSettings& v) -> float& { return v.camera.pitchDegrees; }, "degrees above the horizon", false),
    num("camera", "distance", "Distance", 0.0, kFar, "%.0f m", [](ViewSettings& v) -> float& { return v.camera.distance; },
        "metres from the target; 0 = fit the terrain", false),
    slider(num("camera", "fov-y", "Field of view", 1.0, 179.0, "%.0f deg", [](ViewSettings& v) -> float& { return v.camera.fovYDegrees; },
        "vertical field of view"), 10.0, 120.0),
    [] {
      ViewField f = field("shading", "mode", "Shading", T::Choice,
                          "slope: rock on steep faces, sand low, snow high; height: colour by height; normals; flat");
      f.choice = [](ViewSettings& v) -> ShadingMode& { return v.shading; };
      return f;
    }(),
    slider(num("shading", "exaggeration", "Exaggeration", 0.0, 100.0, "%.2fx", [](ViewSettings& v) -> float& { return v.exaggeration; },
        "vertical exaggeration of the displayed terrain", true, true), 0.1, 10.0),
    num("shading", "ambient", "Ambient", 0.0, 1.0, "%.2f", [](ViewSettings& v) -> float& { return v.ambient; },
        "light that reaches faces turned away from the sun"),
    num("shading", "fog", "Fog", 0.0, 1.0, "%.2f", [](ViewSettings& v) -> float& { return v.fogDensity; },
        "fraction of fog at the far side of the terrain"),
    flag("shading", "wireframe", "Wireframe", [](ViewSettings& v) -> bool& { return v.wireframe; }, "overlay the drawn triangles"),
    flag("shading", "smooth-normals", "Smooth normals", [](ViewSettings& v) -> bool& { return v.smoothNormals; },
         "bilinear per-sample normals; off: the faceted normal of each grid triangle"),
    slider(num("sun", "azimuth", "Sun azimuth", -360.0, 360.0, "%.0f deg", [](ViewSettings& v) -> float& { return v.sunAzimuthDegrees; },
        "compass bearing the light comes from (135 = south-east)"), 0.0, 360.0),
    slider(num("sun", "elevation", "Sun elevation", -90.0, 90.0, "%.0f deg", [](ViewSettings& v) -> float& { return v.sunElevationDegrees; },
        "degrees above the horizon"), 1.0, 90.0),
    flag("sun", "shadows", "Shadows", [](ViewSettings& v) -> bool& { return v.shadows; },
         "the terrain's own shadows, exact for the heightfield"),
    flag("sun", "ambient-occlusion", "Ambient occlusion", [](ViewSettings& v) -> bool& { return v.ambientOcclusion; },
         "darken valleys and crevices by the sky they do not see"),
    slider(num("sun", "ao-radius", "AO radius", 1.0, 1.0e5, "%.0f m", [](ViewSettings& v) -> float& { return v.aoRadiusMetres; },
        "metres around each point searched for the horizon (ambient occlusion)", true, true), 10.0, 5000.0),
    flag("sun", "sky", "Sky", [](ViewSettings& v) -> bool& { return v.sky; },
         "a sky gradient with the sun behind the terrain, and haze of the sky's colour; off: the background colour"),
    colour("rock", "Rock", [](ViewSettings& v) -> Rgb& { return v.palette.rock; }),
    colour("grass", "Grass", [](ViewSettings& v) -> Rgb& { return v.palette.grass; }),
    colour("dirt", "Dirt", [](ViewSettings& v) -> Rgb& { return v.palette.dirt; }),
    colour("sand", "Sand", [](ViewSettings& v) -> Rgb& { return v.palette.sand; }),
    colour("snow", "Snow", [](ViewSettings& v) -> Rgb& { return v.palette.snow; }),
    colour("background", "Background", [](ViewSettings& v) -> Rgb& { return v.palette.background; }),
    num("thresholds", "rock-slope", "Rock slope", 0.0, 90.0, "%.0f deg", [](ViewSettings& v) -> float& { return v.thresholds.rockSlopeDegrees; },
        "faces steeper than this are rock"),
    slider(num("thresholds", "slope-blend", "Slope blend", 0.0, 90.0, "%.0f deg", [](ViewSettings& v) -> float& { return v.thresholds.slopeBlendDegrees; },
        "width of the grass-to-rock transition"), 0.0, 45.0),
    slider(num("thresholds", "sand-height", "Sand height", -10.0, 10.0, "%.2f", [](ViewSettings& v) -> float& { return v.thresholds.sandHeight; },
        "height, as a fraction of the max height setting (1 = max-height-m), below which gentle ground is sand"), 0.0, 1.0),
    slider(num("thresholds", "snow-height", "Snow height", -10.0, 10.0, "%.2f", [](ViewSettings& v) -> float& { return v.thresholds.snowHeight; },
        "height, as a fraction of the max height setting (1 = max-height-m), above which gentle ground is snow; above 1: none"), 0.0, 1.5),
    slider(num("thresholds", "height-blend", "Height blend", 0.0, 10.0, "%.2f", [](ViewSettings& v) -> float& { return v.thresholds.heightBlend; },
        "width of the height transitions, as a fraction of the max height setting"), 0.0, 0.5),
  };
  return kFields;
}

std::string shortest(double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string shortest(float v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string choiceList() {
  std::string s;
  for (std::string_view n : kShadingModeNames) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

}  // namespace

std::string ViewField::allowedRange() const {
  switch (type) {
    case T::Float: return "a number between " + shortest(min) + " and " + shortest(max);
    case T::Bool: return "true or false";
    case T::Colour: return "three numbers between 0 and 1 (\"R G B\")";
    case T::Choice: return "one of: " + choiceList();
  }
  return {};
}

std::span<const ViewField> viewFields() { return fields(); }

const ViewField* findViewField(std::string_view name) {
  for (const ViewField& f : fields())
    if (name.size() == f.group.size() + 1 + f.key.size() && name.starts_with(f.group) && name[f.group.size()] == '.' &&
        name.substr(f.group.size() + 1) == f.key)
      return &f;
  return nullptr;
}

std::string viewFieldNames() {
  std::string s;
  for (const ViewField& f : fields()) s += (s.empty() ? "" : ", ") + f.name();
  return s;
}

Status setViewField(ViewSettings& view, const ViewField& f, std::string_view text) {
  const auto bad = [&] { return Error::usage("\"" + std::string(text) + "\": must be " + f.allowedRange()); };
  switch (f.type) {
    case T::Float: {
      float v = 0.0f;
      auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (text.empty() || ec != std::errc() || p != text.data() + text.size() || !std::isfinite(v) ||
          double(v) < f.min || double(v) > f.max)
        return bad();
      f.number(view) = v;
      return {};
    }
    case T::Bool:
      if (text == "true") f.flag(view) = true;
      else if (text == "false") f.flag(view) = false;
      else return bad();
      return {};
    case T::Colour: {
      Rgb c{};
      const char* p = text.data();
      const char* end = text.data() + text.size();
      for (int i = 0; i < 3; ++i) {
        while (p < end && *p == ' ') ++p;
        auto r = std::from_chars(p, end, c[std::size_t(i)]);
        if (r.ec != std::errc() || !(c[std::size_t(i)] >= 0.0f && c[std::size_t(i)] <= 1.0f)) return bad();
        p = r.ptr;
      }
      while (p < end && *p == ' ') ++p;
      if (p != end) return bad();
      f.colour(view) = c;
      return {};
    }
    case T::Choice:
      for (std::size_t i = 0; i < kShadingModeNames.size(); ++i)
        if (kShadingModeNames[i] == text) {
          f.choice(view) = ShadingMode(int(i));
          return {};
        }
      return bad();
  }
  return bad();
}

std::string formatViewField(const ViewSettings& view, const ViewField& f) {
  ViewSettings v = view;  // the accessors hand out references; read them from a copy
  switch (f.type) {
    case T::Float: return shortest(f.number(v));
    case T::Bool: return f.flag(v) ? "true" : "false";
    case T::Colour: {
      const Rgb& c = f.colour(v);
      return shortest(c[0]) + " " + shortest(c[1]) + " " + shortest(c[2]);
    }
    case T::Choice: return std::string(kShadingModeNames[std::size_t(f.choice(v))]);
  }
  return {};
}

void clampView(ViewSettings& view) {
  ViewSettings defaults;
  for (const ViewField& f : fields()) {
    if (f.type != T::Float) continue;
    float& x = f.number(view);
    if (!std::isfinite(x)) x = f.number(defaults);
    x = std::clamp(x, float(f.min), float(f.max));
  }
}

Status validateView(const ViewSettings& view) {
  ViewSettings copy = view;
  for (const ViewField& f : fields())
    if (auto st = setViewField(copy, f, formatViewField(view, f)); !st)
      return Error::usage("view " + f.name() + " " + st.error().message());
  return {};
}

void setTimeOfDay(ViewSettings& view, float hours, float maxElevationDegrees) {
  const float h = std::clamp(hours, 0.0f, 24.0f);
  view.sunAzimuthDegrees = std::fmod(90.0f + (h - 6.0f) * 15.0f + 360.0f, 360.0f);  // east at 6, south at noon
  view.sunElevationDegrees = std::clamp(maxElevationDegrees * std::sin((h - 6.0f) / 12.0f * 3.14159265f), -90.0f, 90.0f);
}

float timeOfDay(const ViewSettings& view) {
  const float az = std::fmod(std::fmod(view.sunAzimuthDegrees, 360.0f) + 360.0f, 360.0f);
  return std::clamp(6.0f + (az - 90.0f) / 15.0f, 6.0f, 18.0f);
}

std::string viewFieldsMarkdown() {
  const ViewSettings defaults;
  std::string md = "| element | attribute | allowed | default | meaning |\n| --- | --- | --- | --- | --- |\n";
  for (const ViewField& f : fields()) {
    std::string help(f.help.empty() ? f.label : f.help);
    for (char& c : help)
      if (c == '|') c = '/';
    md += "| `<" + std::string(f.group) + ">` | `" + std::string(f.key) + "` | " + f.allowedRange() + " | `" +
          formatViewField(defaults, f) + "` | " + help + " |\n";
  }
  return md;
}

}  // namespace orogen
