// L-system: strokes drawn by a turtle following a rewritten string, raised as ridges or carved as valleys into
// the input (docs/lsystem.md). The engine (parse, expand, turtle, rasterise) is core/lsystem/lsystem.hpp.
#include "core/lsystem/lsystem.hpp"

#include "core/node.hpp"
#include "core/node_builder.hpp"
#include "core/nodes/all_nodes.hpp"
#include "core/parallel.hpp"

namespace orogen::nodes {

const NodeType& lsystemNode() {
  static const auto type = [] {
    NodeTypeBuilder b("lsystem", "L-system", NodeCategory::Filter,
                      "Branching strokes from rewriting rules (trees, river networks, ridges), raised or carved into the input");
    const auto axiom = b.textParam("axiom", "Axiom", "Start string, e.g. F or X (brackets must balance)");
    const auto rulesText = b.textParam("rules", "Rules",
                                       "Rewriting rules P=SUCCESSOR separated by ; or newlines; P=(w)SUCCESSOR weights a stochastic choice");
    const auto iterations = b.intParam("iterations", "Iterations", 0, 16, 4, "Times the rules rewrite the axiom");
    const auto angle = b.param("angle", "Angle", -360.0, 360.0, 25.0, "°", "Turn of + (left) and - (right)");
    const auto step = b.param("step", "Step", 0.01, 1000000.0, 100.0, "m", "Length of one F, G or f");
    const auto stepScale = b.param("step_scale", "Step scale", 0.05, 2.0, 1.0, "× per [", "Each '[' multiplies the step by this (taper)");
    const auto startX = b.param("start_x", "Start X", -1000000.0, 1000000.0, 5000.0, "m", "Turtle start from the west edge");
    const auto startY = b.param("start_y", "Start Y", -1000000.0, 1000000.0, 5000.0, "m", "Turtle start from the north edge");
    const auto heading = b.param("heading", "Heading", -360.0, 360.0, 90.0, "°", "Start direction: 0 = east, 90 = north");
    const auto width = b.param("width", "Width", 0.0, 100000.0, 40.0, "m", "Width of a stroke's flat core");
    const auto widthScale = b.param("width_scale", "Width scale", 0.05, 2.0, 1.0, "× per [",
                                    "Each '[' multiplies the width and falloff by this");
    const auto falloff = b.param("falloff", "Falloff", 0.0, 100000.0, 150.0, "m", "Width of the smooth shoulder on each side");
    const auto depth = b.param("depth", "Depth", -10000.0, 10000.0, -50.0, "m", "Stroke height: positive raises ridges, negative carves valleys");
    b.seed();
    b.notes("The `axiom` is rewritten `iterations` times by the `rules` (`P=SUCCESSOR`, separated by `;` or "
            "newlines; the same P several times makes a stochastic rule, each successor weighted by an optional "
            "`(w)` right after `=`: `F=(2)F[+F]F; F=(1)F[-F]F`). A turtle then reads the string: `F` and `G` draw "
            "one `step` forward, `f` moves without drawing, `+`/`-` turn left/right by `angle`, `|` turns 180°, "
            "`[`/`]` push/pop the turtle (each `[` scales the step by `step_scale` and the stroke width by "
            "`width_scale`); other symbols only rewrite. Heading 0 = east, 90 = north; `start_x`/`start_y` are "
            "metres from the west/north edge. Each stroke is a flat core `width` wide with a smoothstep shoulder "
            "`falloff` wide; overlapping strokes take the highest profile, and the input gets `depth` × that "
            "(positive raises ridges, negative carves valleys). Without an input the strokes stand on a flat 0. "
            "The expanded string is capped at 2,000,000 symbols (an error names the iteration that would pass "
            "it). All in metres: a 513² and a 2049² terrain look alike. See docs/lsystem.md.");
    b.reach(Reach::Global);
    b.run([=](const NodeRun& r) -> Status {
      Heightmap& out = r.height();
      if (auto st = lsystem::checkAxiom(r[axiom]); !st) return std::move(st.error().forParameter("axiom"));
      auto rules = lsystem::parseRules(r[rulesText]);
      if (!rules) return std::move(rules.error().forParameter("rules"));
      auto symbols = lsystem::expand(r[axiom], *rules, r[iterations], r.seed(), lsystem::kMaxSymbols,
                                     [&] { return r.rows().cancelled(); });
      if (!symbols) return std::move(symbols.error().forParameter("iterations"));
      if (r.rows().cancelled()) return Error::cancelled();

      lsystem::TurtleParams turtle;
      turtle.startX = r[startX];
      turtle.startY = r[startY];
      turtle.headingDegrees = r[heading];
      turtle.angleDegrees = r[angle];
      turtle.step = r[step];
      turtle.stepScale = r[stepScale];
      const std::vector<lsystem::Segment> segments = lsystem::interpretStrokes(*symbols, turtle);
      if (r.rows().cancelled()) return Error::cancelled();

      lsystem::StrokeStyle style;
      style.widthMetres = r[width];
      style.falloffMetres = r[falloff];
      style.widthScale = r[widthScale];
      const float amplitude = float(r[depth] / out.extent().maxHeightMetres);
      if (!lsystem::rasteriseStrokes(segments, style, &r.input(), amplitude, out, r.rows())) return Error::cancelled();
      return {};
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
