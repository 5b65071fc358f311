// Combiners: two inputs, A = `input` (the stack by default) and B = `input2`.
//
// mix, add, subtract, multiply, min, max: the same arithmetic as a generator's blend modes (blendInto),
// with B in the role of the generator's field and `weight` its strength: weight 0 gives A exactly.
// lerp: outputs B; connect a mask and the evaluator's mask step makes it A + (B - A) * mask, i.e. the
// "lerp by mask" with the mask as third input (without a mask the result is B).
// join: A on one side of a straight line, B on the other, blended across a band `width` metres wide.
#include <cmath>
#include <cstring>
#include <numbers>

#include "core/evaluator.hpp"
#include "core/nodes/toolbox_util.hpp"

namespace orogen::nodes {
namespace {

// Input 2 (never null for a combiner: the evaluator refuses an empty link).
const Heightmap& input2(const NodeRun& r) { return *r.context().input2; }

Status copyInput2(const NodeRun& r) {
  const Heightmap& b = input2(r);
  Heightmap& out = r.height();
  const int w = out.width();
  return toolbox::forRows(r, out.height(), [&](int y0, int y1) {
    std::memcpy(out.row(y0), b.row(y0), sizeof(float) * std::size_t(w) * std::size_t(y1 - y0));
  });
}

ParamSpec weightParam(double def = 1.0) {
  return floatParam("weight", "Weight", 0.0, 2.0, def, "", "Strength of input 2's contribution (0 = input only)");
}

// mix, add, subtract, multiply, min, max: input 2 blended onto the input like a generator's field.
std::unique_ptr<const NodeType> blendCombiner(std::string_view type, std::string_view label, std::string_view help,
                                              BlendMode mode, double weightDefault = 1.0) {
  NodeTypeBuilder b(type, label, NodeCategory::Combiner, help);
  const auto weight = b.spec<float>(weightParam(weightDefault));
  b.reach(Reach::Local);
  b.run([=](const NodeRun& r) -> Status {
    OROGEN_TRY(copyInput2(r));
    blendInto(mode, r[weight], r.input(), r.height(), r.rows());
    if (r.rows().cancelled()) return Error::cancelled();
    return {};
  });
  return b.build();
}

}  // namespace

const NodeType& mixNode() {
  static const auto type =
      blendCombiner("mix", "Mix", "Cross-fades from the input to input 2 by a weight", BlendMode::Replace, 0.5);
  return *type;
}

const NodeType& lerpNode() {
  static const auto type = [] {
    NodeTypeBuilder b("lerp", "Lerp by mask", NodeCategory::Combiner,
                      "Input where the mask is 0, input 2 where it is 1 (connect the mask input; without one: input 2)");
    b.notes("\"Lerp by mask\" is a combiner whose own output is input 2; the mask input (any node) then "
            "does the lerp through the evaluator's mask step, out = input + (input 2 - input) × clamp(mask, "
            "0, 1). So the three inputs are input (mask 0), input 2 (mask 1) and the mask. Without a mask "
            "the result is input 2.");
    b.reach(Reach::Local);
    b.run([](const NodeRun& r) { return copyInput2(r); });
    return b.build();
  }();
  return *type;
}

const NodeType& addNode() {
  static const auto type = blendCombiner("add", "Add", "Input plus input 2 (times weight)", BlendMode::Add);
  return *type;
}

const NodeType& subtractNode() {
  static const auto type =
      blendCombiner("subtract", "Subtract", "Input minus input 2 (times weight)", BlendMode::Subtract);
  return *type;
}

const NodeType& multiplyNode() {
  static const auto type = blendCombiner("multiply", "Multiply",
                                         "Input times input 2 (weight fades from 1 to input 2)", BlendMode::Multiply);
  return *type;
}

const NodeType& minNode() {
  static const auto type = blendCombiner("min", "Min", "The lower of input and input 2", BlendMode::Min);
  return *type;
}

const NodeType& maxNode() {
  static const auto type = blendCombiner("max", "Max", "The higher of input and input 2", BlendMode::Max);
  return *type;
}

const NodeType& joinNode() {
  static const auto type = [] {
    NodeTypeBuilder b("join", "Join", NodeCategory::Combiner,
                      "Input on one side of a straight line, input 2 on the other, blended across a band");
    const auto position = b.param("position", "Position", 0.0, 1.0, 0.5, "",
                                  "Where the line crosses the terrain along the direction (0.5 = through the centre)");
    const auto width = b.spec<float>(
        floatParam("width", "Width", 0.0, 100000.0, 1000.0, "m", "Width of the blend band (0 = hard edge)"));
    const auto direction = b.param("direction", "Direction", -180.0, 180.0, 0.0, "°",
                                   "Direction from input to input 2: 0 = towards east, 90 = towards south");
    b.notes("Signed distance d (metres) from a straight line across the terrain: the line's normal points "
            "along `direction` and crosses the terrain centre at `position` 0.5 (0 and 1: the terrain's far "
            "edges along that direction). out = input + (input 2 - input) × smoothstep(-width/2, width/2, "
            "d): input on the negative side, input 2 on the positive side, exactly half-way on the line.");
    b.reach(Reach::Local);
    b.run([=](const NodeRun& r) {
      const Heightmap& a = r.input();
      const Heightmap& in2 = input2(r);
      Heightmap& out = r.height();
      const double theta = r[direction] * std::numbers::pi / 180.0;
      const double sizeX = out.extent().sizeMetres, sizeZ = out.worldDepthMetres(), dx = r.spacing();
      const int ox = r.worldX(0), oy = r.worldY(0);  // world positions: a tile computes the world's samples
      // Unit normal of the line: direction 0 = A in the west, B in the east; 90 = A north, B south.
      const double nx = std::cos(theta), nz = std::sin(theta);
      // Position 0..1 moves the line across the terrain along the normal; 0.5 passes through the centre.
      const double reach = 0.5 * (std::abs(nx) * sizeX + std::abs(nz) * sizeZ);
      const double offset = (r[position] * 2.0 - 1.0) * reach;
      const float w = r[width];
      const int W = r.width();
      return toolbox::forRows(r, out.height(), [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const float* pa = a.row(y);
          const float* pb = in2.row(y);
          float* o = out.row(y);
          const float rowD = float((double(oy + y) * dx - 0.5 * sizeZ) * nz - offset);
          const float stepD = float(dx * nx), startD = float(-0.5 * sizeX * nx);
          for (int x = 0; x < W; ++x) {
            const float d = rowD + startD + float(ox + x) * stepD;  // signed distance from the line, metres
            const float t = toolbox::smoothstep(-0.5f * w, 0.5f * w, d);
            o[x] = pa[x] + (pb[x] - pa[x]) * t;
          }
        }
      });
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
