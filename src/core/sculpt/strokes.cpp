// Strokes: the text format, validation and geometry (strokes.hpp). The brushes themselves: brushes.cpp.
#include "core/sculpt/strokes.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>

#include "core/hash.hpp"

namespace orogen::sculpt {
namespace {

struct BrushInfo {
  Brush brush;
  std::string_view name;
  bool sculpt, paint;
};
constexpr std::array<BrushInfo, 9> kBrushes{{
    {Brush::Raise, "raise", true, false},
    {Brush::Smooth, "smooth", true, true},
    {Brush::Flatten, "flatten", true, false},
    {Brush::Roughen, "roughen", true, false},
    {Brush::Ramp, "ramp", true, false},
    {Brush::Erase, "erase", true, true},
    {Brush::Paint, "paint", false, true},
    {Brush::FillHeight, "fill-height", false, true},
    {Brush::FillSlope, "fill-slope", false, true},
}};

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string numberText(double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, std::size_t(r.ptr - buf));
}

// A whole token as a number (from_chars: shortest round trip; a leading '+' is accepted). nullopt: not one.
std::optional<double> parseNumber(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

Error strokeError(std::size_t index, const std::string& what) {
  return Error::usage("stroke " + std::to_string(index + 1) + ": " + what);
}

bool usesScale(Brush b) { return b == Brush::Smooth || b == Brush::Roughen; }
bool usesRange(Brush b) { return b == Brush::FillHeight || b == Brush::FillSlope; }

// "X Y, X Y, ..." of one stroke into `out`.
Status parsePoints(std::string_view text, std::size_t index, std::vector<StrokePoint>& out) {
  const std::size_t count = std::size_t(std::count(text.begin(), text.end(), ',')) + 1;
  if (count > kMaxStrokePoints)
    return Error::usage("stroke " + std::to_string(index + 1) + " has " + std::to_string(count) +
                        " points (at most " + std::to_string(kMaxStrokePoints) + " a stroke)");
  if (trim(text).empty()) return strokeError(index, "no points after ':'");
  out.reserve(count);
  std::size_t k = 0;
  while (true) {
    const std::size_t comma = text.find(',');
    const std::string_view item = trim(text.substr(0, comma));
    const std::size_t gap = item.find_first_of(" \t\r\n");
    const std::string pointName = "point " + std::to_string(k + 1);
    if (gap == std::string_view::npos)
      return strokeError(index, pointName + ": expected 'X Y', found '" + std::string(item) + "'");
    const std::string_view xs = item.substr(0, gap), ys = trim(item.substr(gap));
    const auto x = parseNumber(xs), y = parseNumber(ys);
    if (!x) return strokeError(index, pointName + ": expected a number for x, found '" + std::string(xs) + "'");
    if (!y) return strokeError(index, pointName + ": expected a number for y, found '" + std::string(ys) + "'");
    out.push_back({*x, *y});
    ++k;
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
  return {};
}

// One "BRUSH KEY=VALUE ...: points" into `s` (the defaults filled in), unvalidated.
Status parseOne(StrokeSet set, std::string_view text, std::size_t index, Stroke& s) {
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos)
    return strokeError(index, "expected 'BRUSH r=RADIUS ...: X Y, ...', found no ':' before the points");
  std::string_view head = trim(text.substr(0, colon));
  const std::size_t gap = head.find_first_of(" \t\r\n");
  const std::string_view name = head.substr(0, gap);
  const auto brush = brushFromName(name);
  const char* setName = set == StrokeSet::Sculpt ? "sculpt" : "paint";
  if (!brush)
    return strokeError(index, "unknown brush '" + std::string(name) + "' (" + setName + " brushes: " +
                                  brushNames(set) + ")");
  if (!brushAllowed(set, *brush))
    return strokeError(index, "brush '" + std::string(name) + "' is not a " + setName + " brush (" + setName +
                                  " brushes: " + brushNames(set) + ")");
  s.brush = *brush;
  head = gap == std::string_view::npos ? std::string_view{} : trim(head.substr(gap));
  bool seen[8] = {};
  constexpr std::array<std::string_view, 8> keys{"r", "f", "s", "h", "h2", "scale", "lo", "hi"};
  std::optional<double> values[8];
  while (!head.empty()) {
    const std::size_t end = head.find_first_of(" \t\r\n");
    const std::string_view token = head.substr(0, end);
    head = end == std::string_view::npos ? std::string_view{} : trim(head.substr(end));
    const std::size_t eq = token.find('=');
    const std::string_view key = token.substr(0, eq);
    const auto it = std::find(keys.begin(), keys.end(), key);
    const std::size_t k = std::size_t(it - keys.begin());
    const bool allowed = it != keys.end() && (k < 3 || (k == 3 && (s.brush == Brush::Flatten || s.brush == Brush::Ramp)) ||
                                              (k == 4 && s.brush == Brush::Ramp) || (k == 5 && usesScale(s.brush)) ||
                                              (k >= 6 && usesRange(s.brush)));
    if (eq == std::string_view::npos || !allowed)
      return strokeError(index, "unknown setting '" + std::string(token) + "' for brush '" + std::string(name) +
                                    "' (expected KEY=VALUE, keys: r, f, s" +
                                    (s.brush == Brush::Flatten ? ", h" : s.brush == Brush::Ramp ? ", h, h2" : "") +
                                    (usesScale(s.brush) ? ", scale" : "") + (usesRange(s.brush) ? ", lo, hi" : "") +
                                    ")");
    if (seen[k]) return strokeError(index, "'" + std::string(key) + "' is given twice");
    seen[k] = true;
    const std::string_view vs = token.substr(eq + 1);
    values[k] = parseNumber(vs);
    if (!values[k]) return strokeError(index, "expected a number for '" + std::string(key) + "', found '" + std::string(vs) + "'");
  }
  if (!values[0]) return strokeError(index, "no radius: give r=METRES");
  s.radius = *values[0];
  s.falloff = values[1].value_or(0.5);
  s.strength = values[2].value_or(1.0);
  s.height = values[3];
  s.height2 = values[4];
  s.scale = usesScale(s.brush) ? values[5].value_or(s.radius / 4.0) : Stroke{}.scale;
  s.low = usesRange(s.brush) ? values[6].value_or(0.0) : 0.0;
  s.high = usesRange(s.brush) ? values[7].value_or(s.brush == Brush::FillSlope ? 90.0 : kMaxHeightValueMetres) : 0.0;
  return parsePoints(text.substr(colon + 1), index, s.points);
}

}  // namespace

std::string_view brushName(Brush b) {
  for (const BrushInfo& i : kBrushes)
    if (i.brush == b) return i.name;
  return "?";
}

std::optional<Brush> brushFromName(std::string_view name) {
  for (const BrushInfo& i : kBrushes)
    if (i.name == name) return i.brush;
  return std::nullopt;
}

bool brushAllowed(StrokeSet set, Brush b) {
  for (const BrushInfo& i : kBrushes)
    if (i.brush == b) return set == StrokeSet::Sculpt ? i.sculpt : i.paint;
  return false;
}

std::string brushNames(StrokeSet set) {
  std::string out;
  for (const BrushInfo& i : kBrushes)
    if (set == StrokeSet::Sculpt ? i.sculpt : i.paint) {
      if (!out.empty()) out += ", ";
      out += i.name;
    }
  return out;
}

Status validateStroke(StrokeSet set, const Stroke& s, std::size_t index) {
  const std::string_view name = brushName(s.brush);
  if (!brushAllowed(set, s.brush))
    return strokeError(index, "brush '" + std::string(name) + "' is not a " +
                                  (set == StrokeSet::Sculpt ? "sculpt" : "paint") + " brush (" + brushNames(set) + ")");
  const auto range = [&](const char* what, double v, double lo, double hi, const char* unit, bool openLow) -> Status {
    if (std::isfinite(v) && (openLow ? v > lo : v >= lo) && v <= hi) return {};
    return strokeError(index, std::string(what) + " must be " + (openLow ? "> " : "between ") + numberText(lo) +
                                  (openLow ? " and at most " : " and ") + numberText(hi) + unit + ", found " +
                                  numberText(v));
  };
  OROGEN_TRY(range("radius", s.radius, 0.0, kMaxRadiusMetres, " m", true));
  OROGEN_TRY(range("falloff", s.falloff, 0.0, 1.0, " (a share of the radius)", false));
  if (s.brush == Brush::Raise) {
    OROGEN_TRY(range("strength", s.strength, -kMaxStrengthMetres, kMaxStrengthMetres, " m", false));
  } else if (s.brush == Brush::Roughen) {
    OROGEN_TRY(range("strength", s.strength, 0.0, kMaxStrengthMetres, " m", false));
  } else {
    OROGEN_TRY(range("strength", s.strength, 0.0, 1.0, "", false));
  }
  if (s.height) OROGEN_TRY(range("h", *s.height, -kMaxHeightValueMetres, kMaxHeightValueMetres, " m", false));
  if (s.height2) OROGEN_TRY(range("h2", *s.height2, -kMaxHeightValueMetres, kMaxHeightValueMetres, " m", false));
  if (usesScale(s.brush)) OROGEN_TRY(range("scale", s.scale, kMinScaleMetres, kMaxRadiusMetres, " m", false));
  if (s.brush == Brush::FillSlope) {
    OROGEN_TRY(range("lo", s.low, 0.0, 90.0, " degrees", false));
    OROGEN_TRY(range("hi", s.high, 0.0, 90.0, " degrees", false));
  } else if (s.brush == Brush::FillHeight) {
    OROGEN_TRY(range("lo", s.low, -kMaxHeightValueMetres, kMaxHeightValueMetres, " m", false));
    OROGEN_TRY(range("hi", s.high, -kMaxHeightValueMetres, kMaxHeightValueMetres, " m", false));
  }
  if (usesRange(s.brush) && s.low > s.high)
    return strokeError(index, "lo (" + numberText(s.low) + ") must not exceed hi (" + numberText(s.high) + ")");
  if (s.points.empty()) return strokeError(index, "no points");
  if (s.points.size() > kMaxStrokePoints)
    return Error::usage("stroke " + std::to_string(index + 1) + " has " + std::to_string(s.points.size()) +
                        " points (at most " + std::to_string(kMaxStrokePoints) + " a stroke)");
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    const StrokePoint p = s.points[k];
    for (int axis = 0; axis < 2; ++axis) {
      const double v = axis ? p.y : p.x;
      if (std::isfinite(v) && std::abs(v) <= paths::kMaxCoordinateMetres) continue;
      return strokeError(index, "point " + std::to_string(k + 1) + ": " + (axis ? "y" : "x") +
                                    (std::isfinite(v) ? " must be within ±1e+08 m" : " is not a finite number") +
                                    " ('" + numberText(v) + "')");
    }
  }
  return {};
}

Status validateStrokes(StrokeSet set, std::span<const Stroke> strokes) {
  if (strokes.size() > kMaxStrokes)
    return Error::usage(std::to_string(strokes.size()) + " strokes (at most " + std::to_string(kMaxStrokes) + ")");
  std::size_t total = 0;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    OROGEN_TRY(validateStroke(set, strokes[i], i));
    total += strokes[i].points.size();
    if (total > kMaxTotalPoints)
      return strokeError(i, "the strokes so far have " + std::to_string(total) + " points (at most " +
                                std::to_string(kMaxTotalPoints) + " in all)");
  }
  return {};
}

Result<std::vector<Stroke>> parseStrokes(StrokeSet set, std::string_view text) {
  std::vector<Stroke> out;
  if (trim(text).empty()) return out;
  const std::size_t count = std::size_t(std::count(text.begin(), text.end(), ';')) + 1;
  if (count > kMaxStrokes)
    return Error::usage(std::to_string(count) + " strokes (at most " + std::to_string(kMaxStrokes) + ")");
  out.reserve(count);
  std::size_t total = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t semi = text.find(';');
    const std::string_view one = trim(text.substr(0, semi));
    if (one.empty()) return strokeError(i, "empty (two ';' in a row, or one at the start or end)");
    Stroke s;
    OROGEN_TRY(parseOne(set, one, i, s));
    OROGEN_TRY(validateStroke(set, s, i));
    total += s.points.size();
    if (total > kMaxTotalPoints)
      return strokeError(i, "the strokes so far have " + std::to_string(total) + " points (at most " +
                                std::to_string(kMaxTotalPoints) + " in all)");
    out.push_back(std::move(s));
    if (semi == std::string_view::npos) break;
    text.remove_prefix(semi + 1);
  }
  return out;
}

std::string formatStroke(const Stroke& s) {
  std::string out(brushName(s.brush));
  const auto kv = [&](const char* key, double v) {
    out += ' ';
    out += key;
    out += '=';
    out += numberText(v);
  };
  kv("r", s.radius);
  kv("f", s.falloff);
  kv("s", s.strength);
  if (s.height && (s.brush == Brush::Flatten || s.brush == Brush::Ramp)) kv("h", *s.height);
  if (s.height2 && s.brush == Brush::Ramp) kv("h2", *s.height2);
  if (usesScale(s.brush)) kv("scale", s.scale);
  if (usesRange(s.brush)) {
    kv("lo", s.low);
    kv("hi", s.high);
  }
  out += ':';
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    out += k ? ", " : " ";
    out += numberText(s.points[k].x);
    out += ' ';
    out += numberText(s.points[k].y);
  }
  return out;
}

std::string formatStrokes(std::span<const Stroke> strokes) {
  std::string out;
  for (const Stroke& s : strokes) {
    if (!out.empty()) out += "; ";
    out += formatStroke(s);
  }
  return out;
}

Result<std::string> appendStroke(StrokeSet set, std::string_view text, const Stroke& stroke) {
  auto strokes = parseStrokes(set, text);
  if (!strokes) return std::move(strokes).error();
  OROGEN_TRY(validateStroke(set, stroke, strokes->size()));
  strokes->push_back(stroke);
  OROGEN_TRY(validateStrokes(set, *strokes));
  return formatStrokes(*strokes);
}

// ---- geometry

double brushWeight(const Stroke& s, double d) {
  if (d >= s.radius) return 0.0;
  const double fade = s.radius * s.falloff;
  if (d <= s.radius - fade) return 1.0;
  const double t = (s.radius - d) / fade;
  return t * t * (3.0 - 2.0 * t);
}

double distanceToStroke(const Stroke& s, StrokePoint p) {
  double best = INFINITY;
  const auto& q = s.points;
  if (q.size() == 1) return std::hypot(p.x - q[0].x, p.y - q[0].y);
  for (std::size_t i = 0; i + 1 < q.size(); ++i) {
    const double dx = q[i + 1].x - q[i].x, dy = q[i + 1].y - q[i].y;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0.0 ? ((p.x - q[i].x) * dx + (p.y - q[i].y) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double ex = q[i].x + t * dx - p.x, ey = q[i].y + t * dy - p.y;
    best = std::min(best, ex * ex + ey * ey);
  }
  return std::sqrt(best);
}

int blurTaps(double sigmaMetres, double spacingMetres) {
  const double k = std::ceil(3.0 * sigmaMetres / spacingMetres);
  return std::isfinite(k) ? int(std::clamp(k, 0.0, double(kMaxBlurTaps))) : kMaxBlurTaps;
}

std::uint64_t strokeSeed(const Stroke& s) {
  Hasher h;
  h.add(std::uint64_t(s.brush)).add(s.radius).add(s.falloff).add(s.strength).add(s.scale);
  if (!s.points.empty()) h.add(s.points.front().x).add(s.points.front().y);
  return h.value();
}

SampleRect strokeFootprint(const Stroke& s, const Heightmap& map) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const StrokePoint& p : s.points) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  const double h = map.spacingMetres();
  // World samples strictly within the radius of the box (brushWeight is 0 at the radius), then the map's own.
  const auto lo = [&](double v, int origin, int size) {
    return int(std::clamp(std::floor((v - s.radius) / h) + 1.0 - origin, 0.0, double(size)));
  };
  const auto hi = [&](double v, int origin, int size) {
    return int(std::clamp(std::ceil((v + s.radius) / h) - origin, 0.0, double(size)));
  };
  SampleRect r;
  r.x0 = lo(x0, map.originX(), map.width());
  r.x1 = hi(x1, map.originX(), map.width());
  r.y0 = lo(y0, map.originY(), map.height());
  r.y1 = hi(y1, map.originY(), map.height());
  return r;
}

int strokeReachSamples(const Stroke& s, double spacing) {
  const auto farthest = [&](StrokePoint e) {
    double d = 0.0;
    for (const StrokePoint& p : s.points) d = std::max(d, std::hypot(p.x - e.x, p.y - e.y));
    return std::ceil((d + s.radius) / spacing) + 1.0;
  };
  double reach = 0.0;
  if (s.brush == Brush::Smooth) reach = std::ceil(3.0 * s.scale / spacing);
  if ((s.brush == Brush::Flatten || s.brush == Brush::Ramp) && !s.height) reach = farthest(s.points.front());
  if (s.brush == Brush::Ramp && !s.height2) reach = std::max(reach, farthest(s.points.back()));
  if (s.brush == Brush::FillSlope) reach = 1.0;
  return int(std::min(reach, double(1 << 20)));
}

int strokesReachSamples(std::span<const Stroke> strokes, double spacing) {
  double sum = 0.0;
  bool slope = false;
  for (const Stroke& s : strokes) {
    if (s.brush == Brush::FillSlope) {
      slope = true;  // reads the node's input, which strokes do not change: once
      continue;
    }
    sum += strokeReachSamples(s, spacing);
  }
  return int(std::min(sum + (slope ? 1.0 : 0.0), double(1 << 20)));
}

}  // namespace orogen::sculpt
