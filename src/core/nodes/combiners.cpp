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

using toolbox::ToolboxNode;

Status copyInput2(const NodeRunContext& ctx, Heightmap& out) {
  const Heightmap& b = *ctx.input2;
  const int w = out.width();
  return toolbox::forRows(ctx, out.height(), [&](int y0, int y1) {
    std::memcpy(out.row(y0), b.row(y0), sizeof(float) * std::size_t(w) * std::size_t(y1 - y0));
  });
}

template <BlendMode Mode>
Status runBlendCombiner(const NodeRunContext& ctx, Heightmap& out) {
  OROGEN_TRY(copyInput2(ctx, out));
  blendInto(Mode, ctx.params.getFloat("weight"), *ctx.input, out, ctx.rows);
  if (ctx.rows.cancelled()) return Error::cancelled();
  return {};
}

Status runLerp(const NodeRunContext& ctx, Heightmap& out) { return copyInput2(ctx, out); }

Status runJoin(const NodeRunContext& ctx, Heightmap& out) {
  const Heightmap& a = *ctx.input;
  const Heightmap& b = *ctx.input2;
  const double theta = ctx.params.get("direction") * std::numbers::pi / 180.0;
  const double sizeX = out.extent().sizeMetres, sizeZ = out.worldDepthMetres(), dx = out.spacingMetres();
  const int ox = out.originX(), oy = out.originY();  // world positions: a tile computes the world's samples
  // Unit normal of the line: direction 0 = A in the west, B in the east; 90 = A north, B south.
  const double nx = std::cos(theta), nz = std::sin(theta);
  // Position 0..1 moves the line across the terrain along the normal; 0.5 passes through the centre.
  const double reach = 0.5 * (std::abs(nx) * sizeX + std::abs(nz) * sizeZ);
  const double offset = (ctx.params.get("position") * 2.0 - 1.0) * reach;
  const float width = ctx.params.getFloat("width");
  const int W = out.width();
  return toolbox::forRows(ctx, out.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* pa = a.row(y);
      const float* pb = b.row(y);
      float* o = out.row(y);
      const float rowD = float((double(oy + y) * dx - 0.5 * sizeZ) * nz - offset);
      const float stepD = float(dx * nx), startD = float(-0.5 * sizeX * nx);
      for (int x = 0; x < W; ++x) {
        const float d = rowD + startD + float(ox + x) * stepD;  // signed distance from the line, metres
        const float t = toolbox::smoothstep(-0.5f * width, 0.5f * width, d);
        o[x] = pa[x] + (pb[x] - pa[x]) * t;
      }
    }
  });
}

ParamSpec weightParam(double def = 1.0) {
  return floatParam("weight", "Weight", 0.0, 2.0, def, "", "Strength of input 2's contribution (0 = input only)");
}

}  // namespace

const NodeType& mixNode() {
  static const ToolboxNode node{"mix", "Mix", "Cross-fades from the input to input 2 by a weight",
                                NodeCategory::Combiner, {weightParam(0.5)}, &runBlendCombiner<BlendMode::Replace>, {}, Reach::Local};
  return node;
}

const NodeType& lerpNode() {
  static const ToolboxNode node{
      "lerp", "Lerp by mask",
      "Input where the mask is 0, input 2 where it is 1 (connect the mask input; without one: input 2)",
      NodeCategory::Combiner, {}, &runLerp,
      "\"Lerp by mask\" is a combiner whose own output is input 2; the mask input (any node) then "
      "does the lerp through the evaluator's mask step, out = input + (input 2 - input) × clamp(mask, "
      "0, 1). So the three inputs are input (mask 0), input 2 (mask 1) and the mask. Without a mask "
      "the result is input 2.", Reach::Local};
  return node;
}

const NodeType& addNode() {
  static const ToolboxNode node{"add", "Add", "Input plus input 2 (times weight)", NodeCategory::Combiner,
                                {weightParam()}, &runBlendCombiner<BlendMode::Add>, {}, Reach::Local};
  return node;
}

const NodeType& subtractNode() {
  static const ToolboxNode node{"subtract", "Subtract", "Input minus input 2 (times weight)",
                                NodeCategory::Combiner, {weightParam()}, &runBlendCombiner<BlendMode::Subtract>, {}, Reach::Local};
  return node;
}

const NodeType& multiplyNode() {
  static const ToolboxNode node{"multiply", "Multiply", "Input times input 2 (weight fades from 1 to input 2)",
                                NodeCategory::Combiner, {weightParam()}, &runBlendCombiner<BlendMode::Multiply>, {}, Reach::Local};
  return node;
}

const NodeType& minNode() {
  static const ToolboxNode node{"min", "Min", "The lower of input and input 2", NodeCategory::Combiner,
                                {weightParam()}, &runBlendCombiner<BlendMode::Min>, {}, Reach::Local};
  return node;
}

const NodeType& maxNode() {
  static const ToolboxNode node{"max", "Max", "The higher of input and input 2", NodeCategory::Combiner,
                                {weightParam()}, &runBlendCombiner<BlendMode::Max>, {}, Reach::Local};
  return node;
}

const NodeType& joinNode() {
  static const ToolboxNode node{
      "join", "Join", "Input on one side of a straight line, input 2 on the other, blended across a band",
      NodeCategory::Combiner,
      {floatParam("position", "Position", 0.0, 1.0, 0.5, "",
                  "Where the line crosses the terrain along the direction (0.5 = through the centre)"),
       floatParam("width", "Width", 0.0, 100000.0, 1000.0, "m", "Width of the blend band (0 = hard edge)"),
       floatParam("direction", "Direction", -180.0, 180.0, 0.0, "°",
                  "Direction from input to input 2: 0 = towards east, 90 = towards south")},
      &runJoin,
      "Signed distance d (metres) from a straight line across the terrain: the line's normal points "
      "along `direction` and crosses the terrain centre at `position` 0.5 (0 and 1: the terrain's far "
      "edges along that direction). out = input + (input 2 - input) × smoothstep(-width/2, width/2, "
      "d): input on the negative side, input 2 on the positive side, exactly half-way on the line.", Reach::Local};
  return node;
}

}  // namespace orogen::nodes
