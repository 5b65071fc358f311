// L-systems: rule parsing, rewriting, turtle interpretation and stroke rasterisation for the `lsystem` node
// (nodes/lsystem.cpp, docs/lsystem.md). Pure functions; only rasteriseStrokes() touches a Heightmap.
//
// Rules text: rules separated by ';' or newlines, each `P=SUCCESSOR` where P is one symbol. The same P may
// appear several times: a stochastic rule, one of its successors picked per symbol and iteration with
// probability weight / (sum of P's weights). A weight is written in parentheses right after '=':
// `F=(2)F[+F]F; F=(1)F[-F]F`; without one it is 1. Spaces and tabs are ignored; empty rules are skipped.
// Symbols without a rule are copied unchanged. Brackets must balance in the axiom and in every successor.
//
// Turtle (interpretStrokes): F and G draw forward one step, f moves without drawing, + turns left
// (counter-clockwise on the map) and - turns right by the angle, | turns 180°, [ pushes and ] pops the
// position, heading and step. Every other symbol is ignored. Coordinates are world metres: x from the west
// edge (east), y from the north edge (south); heading 0 = east, 90 = north.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"

namespace orogen {
class Heightmap;
class RowRunner;
}  // namespace orogen

namespace orogen::lsystem {

// The longest string expand() builds (symbols). Checked before each iteration allocates its string.
inline constexpr std::size_t kMaxSymbols = 2'000'000;

struct Production {
  std::string successor;
  double weight = 1.0;
};

struct Rule {
  char predecessor = 0;
  std::vector<Production> productions;  // one: deterministic; several: stochastic
  double totalWeight = 0.0;
};

struct RuleSet {
  std::vector<Rule> rules;
  std::array<int, 256> ruleOf{};  // symbol -> index into rules + 1; 0 = no rule (copied unchanged)
  const Rule* find(char c) const {
    const int i = ruleOf[static_cast<unsigned char>(c)];
    return i ? &rules[std::size_t(i - 1)] : nullptr;
  }
};

// Parses the rules text (syntax above). Errors name the rule (number and text), the character and the fault:
// "rule 2 'F=F[+F': unbalanced '[' at character 4".
Result<RuleSet> parseRules(std::string_view text);

// Checks an axiom: not empty, ASCII, brackets balanced ("axiom 'F]F': unmatched ']' at character 2").
Status checkAxiom(std::string_view axiom);

// Rewrites `axiom` `iterations` times. Stochastic choices hash (seed, iteration, position): deterministic.
// Fails (before allocating) if an iteration's string would exceed `cap` symbols, naming the cap and the
// iteration. `cancelled`, if set, is polled between iterations (returns Error::cancelled()).
Result<std::string> expand(std::string_view axiom, const RuleSet& rules, int iterations, std::uint64_t seed,
                           std::size_t cap = kMaxSymbols, const std::function<bool()>& cancelled = {});

struct TurtleParams {
  double startX = 0.0, startY = 0.0;  // metres from the west / north edge
  double headingDegrees = 90.0;       // 0 = east, 90 = north
  double angleDegrees = 25.0;         // turn of + and -
  double step = 100.0;                // metres per F, f, G
  double stepScale = 1.0;             // each '[' multiplies the step by this
};

// A drawn stroke in world metres; `level` is the bracket nesting depth where it was drawn.
struct Segment {
  double x0, y0, x1, y1;
  int level;
};

// Interprets symbols as turtle moves. Consecutive draws in the same direction (no turn, bracket or move in
// between) merge into one segment.
std::vector<Segment> interpretStrokes(std::string_view symbols, const TurtleParams& turtle);

struct StrokeStyle {
  double widthMetres = 50.0;    // full width of the stroke's flat core
  double falloffMetres = 100.0; // smooth shoulder beyond the core (smoothstep down to 0)
  double widthScale = 1.0;      // width and falloff are multiplied by this per nesting level
};

// Height fraction at distance d (metres) from a stroke of core half-width r and falloff f: 1 for d <= r,
// 1 - smoothstep((d - r) / f) up to r + f, 0 beyond.
float strokeProfile(float d, float r, float f);

// out = input + amplitude * (max over strokes of strokeProfile(distance to the stroke)), sample by sample;
// input may be null (0). Metres map to samples through out.spacingMetres(). Rows run in parallel, each
// independent: bit-identical for any thread count. Returns false if cancelled.
bool rasteriseStrokes(const std::vector<Segment>& segments, const StrokeStyle& style, const Heightmap* input,
                      float amplitude, Heightmap& out, RowRunner& rows);

}  // namespace orogen::lsystem
