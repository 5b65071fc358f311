#include "core/lsystem/lsystem.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "core/hash.hpp"
#include "core/heightmap.hpp"
#include "core/parallel.hpp"

namespace orogen::lsystem {
namespace {

// U+2212 MINUS SIGN (as pasted from typeset rules) reads as '-'.
std::string normaliseMinus(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 3, "\xE2\x88\x92") == 0) {
      out += '-';
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }
// A printable ASCII symbol (spaces are skipped before this is asked).
bool isSymbol(char c) { return c > ' ' && c < 127; }

std::string at(std::size_t i) { return " at character " + std::to_string(i + 1); }
std::string quoted(char c) { return std::string("'") + c + "'"; }
std::string describeChar(char c) {
  return isSymbol(c) ? quoted(c) : "byte " + std::to_string(int(static_cast<unsigned char>(c)));
}

// Checks brackets and symbols of s[from, s.size()) (a successor or an axiom); returns the fault or "".
std::string checkSymbols(std::string_view s, std::size_t from) {
  std::vector<std::size_t> open;
  for (std::size_t i = from; i < s.size(); ++i) {
    const char c = s[i];
    if (isSpace(c)) continue;
    if (!isSymbol(c)) return describeChar(c) + at(i) + " is not an ASCII symbol";
    if (c == '[') open.push_back(i);
    if (c == ']') {
      if (open.empty()) return "unmatched ']'" + at(i);
      open.pop_back();
    }
    if (c == '(' || c == ')' || c == '=')
      return "unexpected " + quoted(c) + at(i) + " (a weight goes in parentheses right after '=': F=(0.5)F[+F])";
  }
  if (!open.empty()) return "unbalanced '['" + at(open.front());
  return {};
}

// One rule's text (trimmed); `number` is 1-based.
Status parseRule(std::string_view text, int number, RuleSet& set) {
  const auto fail = [&](const std::string& what) {
    return Error::usage("rule " + std::to_string(number) + " '" + std::string(text) + "': " + what);
  };
  std::size_t i = 0;
  const auto skip = [&] {
    while (i < text.size() && isSpace(text[i])) ++i;
  };
  skip();
  const char p = text[i];
  if (p == '=') return fail("the left side is empty (expected one symbol before '=')");
  if (!isSymbol(p)) return fail(describeChar(p) + at(i) + " is not an ASCII symbol");
  if (p == '[' || p == ']' || p == '(' || p == ')' || p == ';')
    return fail(quoted(p) + at(i) + " cannot be rewritten (the left side must be one symbol other than [ ] ( ))");
  ++i;
  skip();
  if (i == text.size()) return fail("missing '=' after " + quoted(p));
  if (text[i] != '=') return fail("the left side must be one symbol (found " + describeChar(text[i]) + at(i) + ")");
  ++i;
  skip();
  Production prod;
  if (i < text.size() && text[i] == '(') {
    const std::size_t open = i;
    const std::size_t close = text.find(')', open);
    if (close == std::string_view::npos) return fail("weight" + at(open) + ": missing ')'");
    std::string_view w = text.substr(open + 1, close - open - 1);
    while (!w.empty() && isSpace(w.front())) w.remove_prefix(1);
    while (!w.empty() && isSpace(w.back())) w.remove_suffix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), value);
    if (w.empty() || ec != std::errc() || end != w.data() + w.size())
      return fail("weight '(" + std::string(w) + ")'" + at(open) + " is not a number (write e.g. F=(0.5)F[+F])");
    if (!std::isfinite(value) || value <= 0.0)
      return fail("weight '(" + std::string(w) + ")'" + at(open) + " must be a number above 0");
    prod.weight = value;
    i = close + 1;
  }
  if (const std::string fault = checkSymbols(text, i); !fault.empty()) return fail(fault);
  for (; i < text.size(); ++i)
    if (!isSpace(text[i])) prod.successor += text[i];

  int& slot = set.ruleOf[static_cast<unsigned char>(p)];
  if (slot == 0) {
    set.rules.push_back(Rule{p, {}, 0.0});
    slot = int(set.rules.size());
  }
  Rule& rule = set.rules[std::size_t(slot - 1)];
  rule.totalWeight += prod.weight;
  rule.productions.push_back(std::move(prod));
  return {};
}

// The production a stochastic rule picks for the symbol at `pos` in the string of iteration `iteration`.
const Production& choose(const Rule& rule, std::uint64_t seed, int iteration, std::size_t pos) {
  if (rule.productions.size() == 1) return rule.productions[0];
  const std::uint64_t h = mix64(seed ^ mix64((std::uint64_t(iteration) << 40) ^ std::uint64_t(pos)));
  const double target = double(h >> 11) * 0x1.0p-53 * rule.totalWeight;
  double sum = 0.0;
  for (const Production& p : rule.productions) {
    sum += p.weight;
    if (target < sum) return p;
  }
  return rule.productions.back();
}

}  // namespace

Result<RuleSet> parseRules(std::string_view rulesText) {
  const std::string text = normaliseMinus(rulesText);
  RuleSet set;
  int number = 0;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find_first_of(";\n", begin);
    if (end == std::string::npos) end = text.size();
    std::string_view rule = std::string_view(text).substr(begin, end - begin);
    while (!rule.empty() && isSpace(rule.front())) rule.remove_prefix(1);
    while (!rule.empty() && isSpace(rule.back())) rule.remove_suffix(1);
    if (!rule.empty()) OROGEN_TRY(parseRule(rule, ++number, set));
    begin = end + 1;
  }
  return set;
}

Status checkAxiom(std::string_view axiomText) {
  const std::string axiom = normaliseMinus(axiomText);
  if (std::all_of(axiom.begin(), axiom.end(), isSpace))
    return Error::usage("the axiom is empty (set it to the start string, e.g. F)");
  if (const std::string fault = checkSymbols(axiom, 0); !fault.empty())
    return Error::usage("axiom '" + axiom + "': " + fault);
  return {};
}

Result<std::string> expand(std::string_view axiomText, const RuleSet& rules, int iterations, std::uint64_t seed,
                           std::size_t cap, const std::function<bool()>& cancelled) {
  std::string current;
  for (char c : normaliseMinus(axiomText))
    if (!isSpace(c)) current += c;
  const auto tooLong = [&](int iteration, std::size_t length) {
    return Error::usage("the expanded string would exceed the cap of " + std::to_string(cap) + " symbols at iteration " +
                        std::to_string(iteration) + " (" + std::to_string(length) +
                        " symbols): use fewer iterations or shorter rules");
  };
  if (current.size() > cap) return tooLong(0, current.size());
  std::string next;
  for (int it = 1; it <= iterations; ++it) {
    if (cancelled && cancelled()) return Error::cancelled();
    // The exact length first (the same choices as below), so an oversized string is never allocated.
    std::size_t length = 0;
    for (std::size_t j = 0; j < current.size(); ++j) {
      const Rule* r = rules.find(current[j]);
      length += r ? choose(*r, seed, it, j).successor.size() : 1;
      if (length > cap) {
        // Finish the count for the message (cheap: the current string is within the cap).
        for (std::size_t k = j + 1; k < current.size(); ++k) {
          const Rule* rk = rules.find(current[k]);
          length += rk ? choose(*rk, seed, it, k).successor.size() : 1;
        }
        return tooLong(it, length);
      }
    }
    next.clear();
    next.reserve(length);
    for (std::size_t j = 0; j < current.size(); ++j) {
      const Rule* r = rules.find(current[j]);
      if (r)
        next += choose(*r, seed, it, j).successor;
      else
        next += current[j];
    }
    std::swap(current, next);
  }
  return current;
}

std::vector<Segment> interpretStrokes(std::string_view symbols, const TurtleParams& turtle) {
  struct State {
    double x, y, heading, step;
    int level;
  };
  State s{turtle.startX, turtle.startY, turtle.headingDegrees, turtle.step, 0};
  std::vector<State> stack;
  std::vector<Segment> out;
  bool extendable = false;  // the last segment ends here, drawn in the current direction
  const auto turn = [&](double degrees) {
    s.heading = std::fmod(s.heading + degrees, 360.0);
    extendable = false;
  };
  for (char c : symbols) {
    switch (c) {
      case 'F':
      case 'G':
      case 'f': {
        const double h = s.heading * (std::numbers::pi / 180.0);
        const double nx = s.x + s.step * std::cos(h), ny = s.y - s.step * std::sin(h);  // north is -y
        if (c == 'f') {
          extendable = false;
        } else if (extendable) {
          out.back().x1 = nx;
          out.back().y1 = ny;
        } else {
          out.push_back({s.x, s.y, nx, ny, s.level});
          extendable = true;
        }
        s.x = nx;
        s.y = ny;
        break;
      }
      case '+': turn(turtle.angleDegrees); break;
      case '-': turn(-turtle.angleDegrees); break;
      case '|': turn(180.0); break;
      case '[':
        stack.push_back(s);
        s.step *= turtle.stepScale;
        ++s.level;
        extendable = false;
        break;
      case ']':
        if (!stack.empty()) {
          s = stack.back();
          stack.pop_back();
        }
        extendable = false;
        break;
      default: break;
    }
  }
  return out;
}

float strokeProfile(float d, float r, float f) {
  if (d <= r) return 1.0f;
  if (!(f > 0.0f)) return 0.0f;
  const float t = (d - r) / f;
  if (t >= 1.0f) return 0.0f;
  return 1.0f - t * t * (3.0f - 2.0f * t);
}

bool rasteriseStrokes(const std::vector<Segment>& segments, const StrokeStyle& style, const Heightmap* input,
                      float amplitude, Heightmap& out, RowRunner& rows) {
  const int W = out.width(), H = out.height();
  const double inv = 1.0 / out.spacingMetres();  // metres -> samples
  constexpr int kTile = 32;
  const int tilesX = (W + kTile - 1) / kTile, tilesY = (H + kTile - 1) / kTile;

  // Segments in sample units, with their half-width and falloff at their level.
  struct Seg {
    float ax, ay, dx, dy, invLen2, r, f, reach;
  };
  std::vector<Seg> segs;
  segs.reserve(segments.size());
  for (const Segment& s : segments) {
    const double scale = std::pow(style.widthScale, double(s.level));
    const double r = 0.5 * style.widthMetres * scale * inv, f = style.falloffMetres * scale * inv;
    const double reach = r + f;
    double ax = s.x0 * inv, ay = s.y0 * inv, dx = s.x1 * inv - ax, dy = s.y1 * inv - ay;
    // Clip to the terrain grown by the reach (Liang-Barsky): every sample's nearest point within reach lies
    // inside, so distances stay exact, and far-off endpoints do not cost float precision.
    double t0 = 0.0, t1 = 1.0;
    const auto clip = [&](double p, double q) {  // keeps the part where p * t <= q
      if (p == 0.0) return q >= 0.0;
      const double t = q / p;
      if (p < 0.0)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
      return t0 <= t1;
    };
    if (!clip(-dx, ax + reach) || !clip(dx, double(W - 1) + reach - ax) || !clip(-dy, ay + reach) ||
        !clip(dy, double(H - 1) + reach - ay))
      continue;  // entirely off the terrain
    ax += t0 * dx;
    ay += t0 * dy;
    dx *= t1 - t0;
    dy *= t1 - t0;
    const double len2 = dx * dx + dy * dy;
    segs.push_back({float(ax), float(ay), float(dx), float(dy), len2 > 0.0 ? float(1.0 / len2) : 0.0f, float(r),
                    float(f), float(reach)});
  }

  // floor(v) or ceil(v) clamped to [lo, hi] before the conversion (far-off turtles give huge coordinates).
  const auto floorIn = [](float v, int lo, int hi) { return int(std::floor(std::clamp(v, float(lo), float(hi)))); };
  const auto ceilIn = [](float v, int lo, int hi) { return int(std::ceil(std::clamp(v, float(lo), float(hi)))); };

  // The x range [x0, x1] (samples, unclipped) of the points within `reach` of a segment, for rows in [ylo, yhi].
  const auto xRange = [](const Seg& s, float ylo, float yhi, float& x0, float& x1) {
    float t0 = 0.0f, t1 = 1.0f;
    const float lo = ylo - s.reach, hi = yhi + s.reach;
    if (s.dy == 0.0f) {
      if (s.ay < lo || s.ay > hi) return false;
    } else {
      float ta = (lo - s.ay) / s.dy, tb = (hi - s.ay) / s.dy;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(ta, 0.0f);
      t1 = std::min(tb, 1.0f);
      if (t0 > t1) return false;
    }
    const float xa = s.ax + t0 * s.dx, xb = s.ax + t1 * s.dx;
    x0 = std::min(xa, xb) - s.reach;
    x1 = std::max(xa, xb) + s.reach;
    return true;
  };

  // Bucket the segments by tile (a segment lands in each tile its reach touches), counting sort by tile.
  std::vector<std::uint32_t> start(std::size_t(tilesX) * std::size_t(tilesY) + 1, 0);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (tile, segment)
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if ((i & 4095) == 0 && rows.cancelled()) return false;
    const Seg& s = segs[i];
    const float ymin = std::min(s.ay, s.ay + s.dy) - s.reach, ymax = std::max(s.ay, s.ay + s.dy) + s.reach;
    const int ty0 = floorIn(ymin / kTile, 0, tilesY - 1), ty1 = floorIn(ymax / kTile, 0, tilesY - 1);
    for (int ty = ty0; ty <= ty1; ++ty) {
      float x0, x1;
      if (!xRange(s, float(ty * kTile), float(ty * kTile + kTile - 1), x0, x1)) continue;
      const int tx0 = floorIn(x0 / kTile, 0, tilesX - 1), tx1 = floorIn(x1 / kTile, 0, tilesX - 1);
      for (int tx = tx0; tx <= tx1; ++tx) pairs.emplace_back(std::uint32_t(ty * tilesX + tx), std::uint32_t(i));
    }
  }
  for (const auto& p : pairs) ++start[p.first + 1];
  for (std::size_t t = 1; t < start.size(); ++t) start[t] += start[t - 1];
  std::vector<std::uint32_t> list(pairs.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const auto& p : pairs) list[fill[p.first]++] = p.second;
  }
  pairs = {};
  if (rows.cancelled()) return false;

  return rows.forRows(H, [&](int y0, int y1) {
    std::vector<float> best(static_cast<std::size_t>(W));
    for (int y = y0; y < y1; ++y) {
      std::fill(best.begin(), best.end(), 0.0f);
      const float py = float(y);
      const int ty = y / kTile;
      for (int tx = 0; tx < tilesX; ++tx) {
        const std::size_t tile = std::size_t(ty) * std::size_t(tilesX) + std::size_t(tx);
        const int cx0 = tx * kTile, cx1 = std::min(W - 1, cx0 + kTile - 1);
        for (std::uint32_t k = start[tile]; k < start[tile + 1]; ++k) {
          const Seg& s = segs[list[k]];
          float fx0, fx1;
          if (!xRange(s, py, py, fx0, fx1)) continue;
          const int x0 = ceilIn(fx0, cx0, cx1 + 1), x1 = floorIn(fx1, cx0 - 1, cx1);
          const float reach2 = s.reach * s.reach;
          for (int x = x0; x <= x1; ++x) {
            const float px = float(x) - s.ax, qy = py - s.ay;
            const float t = std::clamp((px * s.dx + qy * s.dy) * s.invLen2, 0.0f, 1.0f);
            const float ex = px - t * s.dx, ey = qy - t * s.dy;
            const float d2 = ex * ex + ey * ey;
            if (d2 > reach2) continue;
            best[std::size_t(x)] = std::max(best[std::size_t(x)], strokeProfile(std::sqrt(d2), s.r, s.f));
          }
        }
      }
      const float* in = input ? input->row(y) : nullptr;
      float* o = out.row(y);
      for (int x = 0; x < W; ++x) o[x] = (in ? in[x] : 0.0f) + amplitude * best[std::size_t(x)];
    }
  });
}

}  // namespace orogen::lsystem
