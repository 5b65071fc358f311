// Path: a road, ski run or trail carved into the input along a spline (core/paths/path.hpp, docs/paths.md).
#include <array>
#include <string>
#include <vector>

#include "core/node.hpp"
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/node_util.hpp"
#include "core/paths/path.hpp"

namespace orogen::nodes {
namespace {

constexpr std::array<PortSpec, 2> kPathPorts{{
    {"path", "Path", "0..1: the bed (1 within width/2 of the centre line, 0 beyond, a one-sample soft edge at width/2)"},
    {"banks", "Banks", "0..1: the bed's weight in the bank blend (1 at the bed's edge, 0 at the banks' outer edge and on the bed)"},
}};

class PathNode final : public NodeType {
 public:
  std::string_view type() const override { return "path"; }
  double scratchBytesPerSample() const override { return 4.0; }  // bench/node_memory.sh: 3-3.5
  std::string_view label() const override { return "Path"; }
  std::string_view help() const override {
    return "A road, ski run or trail along a spline: a bed of limited grade cut and filled into the input, with banks";
  }
  NodeCategory category() const override { return NodeCategory::Filter; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::span<const PortSpec> ownOutputs() const override { return kPathPorts; }
  std::string_view notes() const override {
    return "The curve is sampled every min(1 m, size/4096) of arc length and the terrain under it is smoothed over "
           "`smoothing` metres; the bed is the profile nearest that terrain (least largest cut or fill) whose grade "
           "never exceeds `max_grade`, and with `descend_only` never climbs from the first point to the last. "
           "Samples within width/2 of the curve take the bed (with the U or V cross-section), the banks blend back "
           "to the input with a smoothstep, and samples further away are the input, bit for bit. All lengths are in "
           "metres, so a 513² preview and a 2049² final carve the same path. Fewer than two distinct points pass "
           "the input through. `orogen generate --export-paths` writes the bed as GeoJSON or CSV. See docs/paths.md.";
  }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> out) const override {
    auto bp = paths::pathBedParamsFrom(ctx.params);
    if (!bp) return std::move(bp).error();
    const paths::PathBed bed = paths::computePathBed(*bp, *ctx.input);
    paths::CarveParams c;
    c.widthMetres = ctx.params.get("width");
    c.bankMetres = ctx.params.get("bank");
    c.profile = paths::Profile(ctx.params.getInt("profile"));
    c.profileDepthMetres = ctx.params.get("profile_depth");
    zeroFill(out[1], ctx.rows);  // the path and banks masks are drawn near the curve only
    zeroFill(out[2], ctx.rows);
    if (!paths::carvePath(bed, c, *ctx.input, *out[0], out[1], out[2], ctx.rows)) return Error::cancelled();
    return {};
  }

 private:
  const std::vector<ParamSpec> params_ = {
      textParam("points", "Points",
                "Control points in metres from the north-west corner, 'X Y' pairs separated by commas: \"1200 3400, 2500 3900\""),
      enumParam("interpolation", "Interpolation", {"polyline", "catmull-rom"}, 1,
                "polyline: straight segments; catmull-rom: a smooth (centripetal) curve through every point"),
      floatParam("width", "Width", 0.5, 1000.0, 8.0, "m", "Width of the flat bed"),
      floatParam("bank", "Bank", 0.0, 2000.0, 15.0, "m", "Width of the banks on each side, blending the bed back into the terrain"),
      enumParam("profile", "Cross-section", {"flat", "u", "v"}, 0,
                "flat: a level bed; u: rounded, deeper in the middle; v: a V, deepest in the middle"),
      floatParam("profile_depth", "Profile depth", 0.0, 100.0, 1.0, "m", "u and v: how much deeper the middle is than the edges"),
      floatParam("max_grade", "Maximum grade", 0.0, 100.0, 12.0, "%", "Steepest slope along the bed (rise over run)"),
      boolParam("descend_only", "Descend only", false,
                "The bed never climbs from the first point to the last (ski runs, water channels)"),
      floatParam("smoothing", "Smoothing", 0.0, 10000.0, 50.0, "m", "Length over which the terrain under the path is averaged before grading"),
  };
};

}  // namespace

const NodeType& pathNode() {
  static const PathNode node;
  return node;
}

}  // namespace orogen::nodes
