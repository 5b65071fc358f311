// L-system: strokes drawn by a turtle following a rewritten string, raised as ridges or carved as valleys into
// the input (docs/lsystem.md). The engine (parse, expand, turtle, rasterise) is core/lsystem/lsystem.hpp.
#include "core/lsystem/lsystem.hpp"

#include "core/node.hpp"
#include "core/nodes/all_nodes.hpp"
#include "core/parallel.hpp"

namespace orogen::nodes {
namespace {

class LSystemNode final : public NodeType {
 public:
  std::string_view type() const override { return "lsystem"; }
  std::string_view label() const override { return "L-system"; }
  std::string_view help() const override {
    return "Branching strokes from rewriting rules (trees, river networks, ridges), raised or carved into the input";
  }
  NodeCategory category() const override { return NodeCategory::Filter; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::string_view notes() const override {
    return "The `axiom` is rewritten `iterations` times by the `rules` (`P=SUCCESSOR`, separated by `;` or "
           "newlines; the same P several times makes a stochastic rule, each successor weighted by an optional "
           "`(w)` right after `=`: `F=(2)F[+F]F; F=(1)F[-F]F`). A turtle then reads the string: `F` and `G` draw "
           "one `step` forward, `f` moves without drawing, `+`/`-` turn left/right by `angle`, `|` turns 180°, "
           "`[`/`]` push/pop the turtle (each `[` scales the step by `step_scale` and the stroke width by "
           "`width_scale`); other symbols only rewrite. Heading 0 = east, 90 = north; `start_x`/`start_y` are "
           "metres from the west/north edge. Each stroke is a flat core `width` wide with a smoothstep shoulder "
           "`falloff` wide; overlapping strokes take the highest profile, and the input gets `depth` × that "
           "(positive raises ridges, negative carves valleys). Without an input the strokes stand on a flat 0. "
           "The expanded string is capped at 2,000,000 symbols (an error names the iteration that would pass "
           "it). All in metres: a 513² and a 2049² terrain look alike. See docs/lsystem.md.";
  }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> outputs) const override {
    Heightmap& out = *outputs[0];
    const ParamSet& p = ctx.params;
    if (auto st = lsystem::checkAxiom(p.getText("axiom")); !st) return std::move(st.error().forParameter("axiom"));
    auto rules = lsystem::parseRules(p.getText("rules"));
    if (!rules) return std::move(rules.error().forParameter("rules"));
    auto symbols = lsystem::expand(p.getText("axiom"), *rules, p.getInt("iterations"), ctx.seed,
                                   lsystem::kMaxSymbols, [&] { return ctx.rows.cancelled(); });
    if (!symbols) return std::move(symbols.error().forParameter("iterations"));
    if (ctx.rows.cancelled()) return Error::cancelled();

    lsystem::TurtleParams turtle;
    turtle.startX = p.get("start_x");
    turtle.startY = p.get("start_y");
    turtle.headingDegrees = p.get("heading");
    turtle.angleDegrees = p.get("angle");
    turtle.step = p.get("step");
    turtle.stepScale = p.get("step_scale");
    const std::vector<lsystem::Segment> segments = lsystem::interpretStrokes(*symbols, turtle);
    if (ctx.rows.cancelled()) return Error::cancelled();

    lsystem::StrokeStyle style;
    style.widthMetres = p.get("width");
    style.falloffMetres = p.get("falloff");
    style.widthScale = p.get("width_scale");
    const float amplitude = float(p.get("depth") / out.extent().maxHeightMetres);
    if (!lsystem::rasteriseStrokes(segments, style, ctx.input, amplitude, out, ctx.rows)) return Error::cancelled();
    return {};
  }

 private:
  const std::vector<ParamSpec> params_ = {
      textParam("axiom", "Axiom", "Start string, e.g. F or X (brackets must balance)"),
      textParam("rules", "Rules",
                "Rewriting rules P=SUCCESSOR separated by ; or newlines; P=(w)SUCCESSOR weights a stochastic choice"),
      intParam("iterations", "Iterations", 0, 16, 4, "Times the rules rewrite the axiom"),
      floatParam("angle", "Angle", -360.0, 360.0, 25.0, "°", "Turn of + (left) and - (right)"),
      floatParam("step", "Step", 0.01, 1000000.0, 100.0, "m", "Length of one F, G or f"),
      floatParam("step_scale", "Step scale", 0.05, 2.0, 1.0, "× per [", "Each '[' multiplies the step by this (taper)"),
      floatParam("start_x", "Start X", -1000000.0, 1000000.0, 5000.0, "m", "Turtle start from the west edge"),
      floatParam("start_y", "Start Y", -1000000.0, 1000000.0, 5000.0, "m", "Turtle start from the north edge"),
      floatParam("heading", "Heading", -360.0, 360.0, 90.0, "°", "Start direction: 0 = east, 90 = north"),
      floatParam("width", "Width", 0.0, 100000.0, 40.0, "m", "Width of a stroke's flat core"),
      floatParam("width_scale", "Width scale", 0.05, 2.0, 1.0, "× per [",
                 "Each '[' multiplies the width and falloff by this"),
      floatParam("falloff", "Falloff", 0.0, 100000.0, 150.0, "m", "Width of the smooth shoulder on each side"),
      floatParam("depth", "Depth", -10000.0, 10000.0, -50.0, "m", "Stroke height: positive raises ridges, negative carves valleys"),
      seedParam(),
  };
};

}  // namespace

const NodeType& lsystemNode() {
  static const LSystemNode node;
  return node;
}

}  // namespace orogen::nodes
