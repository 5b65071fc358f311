// Value filters: clamp, remap, normalise, invert, power, curve, add white noise, quantise.
//
// Heights are in the normalised unit (1 = the document's max height, "× max height"), like `constant`.
// Each filter is a pure per-sample function of its input (plus, for normalise/invert/power, the input's
// min and max), so results are identical for any thread count and any resolution of the same terrain.
#include <array>
#include <cmath>
#include <vector>

#include "core/nodes/toolbox_util.hpp"

namespace orogen::nodes {
namespace {

constexpr std::string_view kHeightUnit = "× max height";

// Heights in the normalised unit: a float parameter read as float (what each filter's arithmetic uses).
ParamHandle<float> heightParam(NodeTypeBuilder& b, std::string_view key, std::string_view label, double def,
                               std::string_view help) {
  return b.spec<float>(floatParam(key, label, -1.0, 2.0, def, kHeightUnit, help));
}

}  // namespace

const NodeType& clampNode() {
  static const auto type = [] {
    NodeTypeBuilder b("clamp", "Clamp", NodeCategory::Filter, "Limits heights to a range");
    const auto low = heightParam(b, "low", "Low", 0.0, "Heights below this become this");
    const auto high = heightParam(b, "high", "High", 1.0, "Heights above this become this");
    b.reach(Reach::Local);
    b.run([=](const NodeRun& r) -> Status {
      const float lo = r[low], hi = r[high];
      if (lo > hi) return Error::usage("low must not exceed high").forParameter("low");
      return toolbox::mapSamples(r, [=](float h) { return std::min(std::max(h, lo), hi); });
    });
    return b.build();
  }();
  return *type;
}

const NodeType& remapNode() {
  static const auto type = [] {
    NodeTypeBuilder b("remap", "Remap", NodeCategory::Filter,
                      "Maps heights linearly from one range to another (endpoints exactly)");
    const auto fromLow = heightParam(b, "from_low", "From low", 0.0, "Input height mapped to 'to low'");
    const auto fromHigh = heightParam(b, "from_high", "From high", 1.0, "Input height mapped to 'to high'");
    const auto toLow = heightParam(b, "to_low", "To low", 0.0, "Output for 'from low'");
    const auto toHigh = heightParam(b, "to_high", "To high", 1.0, "Output for 'from high'");
    const auto clampOut = b.boolParam("clamp", "Clamp", false, "Keep the output within the 'to' range");
    b.notes("out = to_low + (to_high - to_low) × t with t = (h - from_low) / (from_high - from_low), "
            "computed so that from_low and from_high map exactly onto to_low and to_high. Without `clamp` "
            "heights outside the from range extrapolate linearly.");
    b.reach(Reach::Local);
    b.run([=](const NodeRun& r) -> Status {
      const float f0 = r[fromLow], f1 = r[fromHigh];
      const float t0 = r[toLow], t1 = r[toHigh];
      const bool clamp = r[clampOut];
      if (f0 == f1) return Error::usage("from_low and from_high must differ").forParameter("from_high");
      const float d = f1 - f0;
      // t = (h - f0) / d is exactly 0 and 1 at the endpoints, and t0*(1-t) + t1*t is then exactly t0 and t1.
      if (clamp)
        return toolbox::mapSamples(r, [=](float h) {
          const float t = std::min(std::max((h - f0) / d, 0.0f), 1.0f);
          return t0 * (1.0f - t) + t1 * t;
        });
      return toolbox::mapSamples(r, [=](float h) {
        const float t = (h - f0) / d;
        return t0 * (1.0f - t) + t1 * t;
      });
    });
    return b.build();
  }();
  return *type;
}

const NodeType& normaliseNode() {
  static const auto type = [] {
    NodeTypeBuilder b("normalise", "Normalise", NodeCategory::Filter,
                      "Stretches the input's lowest..highest height onto a range");
    const auto low = heightParam(b, "low", "Low", 0.0, "Height the input's minimum maps to");
    const auto high = heightParam(b, "high", "High", 1.0, "Height the input's maximum maps to");
    b.notes("Maps the input's minimum exactly to `low` and its maximum exactly to `high` (linear in "
            "between). A flat input becomes `low` everywhere.");
    b.reach(Reach::Range);
    b.run([=](const NodeRun& r) -> Status {
      const float t0 = r[low], t1 = r[high];
      auto mm = r.inputRange();
      if (!mm) return std::move(mm.error());
      const float f0 = mm->first, d = mm->second - mm->first;
      if (!(d > 0.0f)) return toolbox::mapSamples(r, [=](float) { return t0; });  // flat input
      return toolbox::mapSamples(r, [=](float h) {
        const float t = (h - f0) / d;
        return t0 * (1.0f - t) + t1 * t;
      });
    });
    return b.build();
  }();
  return *type;
}

const NodeType& invertNode() {
  static const auto type = [] {
    NodeTypeBuilder b("invert", "Invert", NodeCategory::Filter,
                      "Turns the terrain upside down within its own height range (peaks become pits)");
    b.notes("out = min + (max - h) with the input's own min and max: the highest point becomes exactly the "
            "lowest and the range is kept.");
    b.reach(Reach::Range);
    b.run([](const NodeRun& r) -> Status {
      auto mm = r.inputRange();
      if (!mm) return std::move(mm.error());
      const float lo = mm->first, hi = mm->second;
      // Mirror about the middle of the input's range: peaks become pits (the highest point becomes exactly the
      // lowest), the range is kept.
      return toolbox::mapSamples(r, [=](float h) { return std::min(std::max(lo + (hi - h), lo), hi); });
    });
    return b.build();
  }();
  return *type;
}

const NodeType& powerNode() {
  static const auto type = [] {
    NodeTypeBuilder b("power", "Power", NodeCategory::Filter,
                      "Raises heights (within the input's range) to an exponent: >1 widens valleys, <1 peaks");
    const auto exponent = b.spec<float>(floatParam("exponent", "Exponent", 0.05, 20.0, 2.0, "",
                                                   "Above 1: flatter lowlands, sharper peaks; below 1: the opposite"));
    b.notes("t = (h - min) / (max - min) over the input's range, out = min + (max - min) × t^`exponent`: the "
            "lowest and highest points stay where they are.");
    b.reach(Reach::Range);
    b.run([=](const NodeRun& r) -> Status {
      const float p = r[exponent];
      auto mm = r.inputRange();
      if (!mm) return std::move(mm.error());
      const float lo = mm->first, d = mm->second - mm->first;
      if (!(d > 0.0f)) return toolbox::mapSamples(r, [](float h) { return h; });
      return toolbox::mapSamples(r, [=](float h) {
        const float t = std::min(std::max((h - lo) / d, 0.0f), 1.0f);
        return lo + d * std::pow(t, p);
      });
    });
    return b.build();
  }();
  return *type;
}

// Curve: five control points at inputs 0, 0.25, 0.5, 0.75, 1 (normalised heights), joined by a monotone
// cubic (Fritsch-Carlson, so it never overshoots between monotone points). Outside [0, 1] the curve
// continues with slope 1. Evaluated through a 4097-entry table with linear interpolation; control points
// fall exactly on table entries, so the curve passes through them exactly.
const NodeType& curveNode() {
  static const auto type = [] {
    constexpr int kPoints = 5;
    NodeTypeBuilder b("curve", "Curve", NodeCategory::Filter,
                      "Reshapes heights with a smooth curve through five control points");
    const std::array<ParamHandle<double>, kPoints> points = {
        b.param("y0", "Output at 0", -1.0, 2.0, 0.0, kHeightUnit, "Output for input height 0"),
        b.param("y1", "Output at 0.25", -1.0, 2.0, 0.25, kHeightUnit, "Output for input height 0.25"),
        b.param("y2", "Output at 0.5", -1.0, 2.0, 0.5, kHeightUnit, "Output for input height 0.5"),
        b.param("y3", "Output at 0.75", -1.0, 2.0, 0.75, kHeightUnit, "Output for input height 0.75"),
        b.param("y4", "Output at 1", -1.0, 2.0, 1.0, kHeightUnit, "Output for input height 1"),
    };
    b.notes("A monotone cubic (Fritsch-Carlson) through (0, `y0`), (0.25, `y1`), (0.5, `y2`), (0.75, `y3`), "
            "(1, `y4`) in normalised heights; it does not overshoot between monotone points and passes "
            "exactly through the control points. Below 0 and above 1 it continues with slope 1.");
    b.reach(Reach::Local);
    b.run([=](const NodeRun& r) {
      constexpr int kTable = 4096;
      std::array<double, kPoints> y{};
      for (int i = 0; i < kPoints; ++i) y[std::size_t(i)] = r[points[std::size_t(i)]];
      const double hx = 1.0 / (kPoints - 1);
      std::array<double, kPoints - 1> slope{};
      for (int i = 0; i + 1 < kPoints; ++i) slope[std::size_t(i)] = (y[std::size_t(i) + 1] - y[std::size_t(i)]) / hx;
      std::array<double, kPoints> m{};
      m[0] = slope[0];
      m[kPoints - 1] = slope[kPoints - 2];
      for (int i = 1; i + 1 < kPoints; ++i) {
        const double a = slope[std::size_t(i) - 1], c = slope[std::size_t(i)];
        m[std::size_t(i)] = (a * c <= 0.0) ? 0.0 : 2.0 / (1.0 / a + 1.0 / c);  // harmonic mean keeps monotone
      }
      std::vector<float> table(kTable + 2);
      for (int j = 0; j <= kTable; ++j) {
        const int seg = std::min(j * (kPoints - 1) / kTable, kPoints - 2);
        const double t = double(j) / kTable * (kPoints - 1) - seg;
        const double t2 = t * t, t3 = t2 * t;
        const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
        const std::size_t s = std::size_t(seg);
        table[std::size_t(j)] =
            float(h00 * y[s] + h10 * hx * m[s] + h01 * y[s + 1] + h11 * hx * m[s + 1]);
      }
      for (int i = 0; i < kPoints; ++i) table[std::size_t(i * kTable / (kPoints - 1))] = float(y[std::size_t(i)]);
      table[kTable + 1] = table[kTable];
      const float y0 = table[0], y1 = table[kTable];
      const float* tab = table.data();
      return toolbox::mapSamples(r, [=](float h) {
        if (h <= 0.0f) return y0 + h;
        if (h >= 1.0f) return y1 + (h - 1.0f);
        const float f = h * float(kTable);
        const int i = int(f);
        const float fr = f - float(i);
        return tab[i] + (tab[i + 1] - tab[i]) * fr;
      });
    });
    return b.build();
  }();
  return *type;
}

const NodeType& whiteNoiseNode() {
  static const auto type = [] {
    NodeTypeBuilder b("white-noise", "White noise", NodeCategory::Filter,
                      "Adds seeded per-sample random noise (grain; depends on resolution)");
    const auto amplitude =
        b.spec<float>(floatParam("amplitude", "Amplitude", 0.0, 1.0, 0.01, kHeightUnit, "Largest change of a sample"));
    b.seed();
    b.notes("Adds amplitude × u with u uniform in [-1, 1) from a seeded hash of the sample's row and column. "
            "This is the only toolbox node whose look depends on the resolution (one value per sample).");
    b.reach(Reach::Local);
    b.run([=](const NodeRun& r) {
      const float amp = r[amplitude];
      const std::uint32_t seed = toolbox::seed32(r.seed());
      const Heightmap& in = r.input();
      Heightmap& out = r.height();
      const int w = r.width();
      return toolbox::forRows(r, out.height(), [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const float* s = in.row(y);
          float* o = out.row(y);
          // Hashed from the world sample, so a tile draws the world's grain.
          const std::uint32_t rowKey = toolbox::hash32(seed ^ (std::uint32_t(r.worldY(y)) * 0x9e3779b9U));
          for (int x = 0; x < w; ++x) {
            const float u = toolbox::unitFloat(toolbox::hash32(rowKey + std::uint32_t(r.worldX(x)) * 0x85ebca6bU));
            o[x] = s[x] + amp * (2.0f * u - 1.0f);
          }
        }
      });
    });
    return b.build();
  }();
  return *type;
}

const NodeType& quantiseNode() {
  static const auto type = [] {
    NodeTypeBuilder b("quantise", "Quantise", NodeCategory::Filter,
                      "Rounds heights to multiples of a step (hard terraces)");
    const auto stepH = b.spec<float>(floatParam("step", "Step", 0.001, 1.0, 0.05, kHeightUnit, "Height between levels"));
    const auto offsetH =
        b.spec<float>(floatParam("offset", "Offset", -1.0, 1.0, 0.0, kHeightUnit, "Height of one of the levels"));
    b.notes("out = offset + step × round((h - offset) / step): every output is a level, at most step/2 from "
            "its input. For soft steps use `terrace`.");
    b.reach(Reach::Local);
    b.run([=](const NodeRun& r) {
      const float step = r[stepH], offset = r[offsetH];
      return toolbox::mapSamples(r, [=](float h) { return std::floor((h - offset) / step + 0.5f) * step + offset; });
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
