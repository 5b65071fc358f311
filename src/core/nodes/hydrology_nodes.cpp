// Hydrology nodes: depression filling/breaching, drainage area and river channels. Thin wrappers over
// core/hydrology/ (the algorithms, their references and guarantees are documented there and in
// docs/water-and-paths.md). Each is a filter: it works on its input (copied into the height port first).
#include <algorithm>
#include <string>
#include <vector>

#include "core/hydrology/fill.hpp"
#include "core/hydrology/flow.hpp"
#include "core/hydrology/rivers.hpp"
#include "core/node.hpp"
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/node_util.hpp"

namespace orogen::nodes {
namespace {

// ---- fill

constexpr std::array<PortSpec, 2> kFillPorts{{
    {"lakes", "Lakes",
     "0..1: lake depth, clamp((filled - input) * max height / lake_depth, 0, 1); 0 on lakes shallower than "
     "min_depth and everywhere in breach mode"},
    {"water", "Water",
     "The lakes' water surface: the filled height (normalised, like the height port) where the lakes port is "
     "above 0, 0 elsewhere; the 3D view and orogen render draw water there"},
}};

class FillNode final : public NodeType {
 public:
  FillNode()
      : params_{
            enumParam("mode", "Mode", {"fill", "breach"}, 0,
                      "fill: raise each depression to its spill height (a lake); breach: cut a descending channel "
                      "out through its lowest pass"),
            floatParam("lake_depth", "Lake depth", 0.1, 10000.0, 50.0, "m", "Lake depth that maps to 1 in the lakes port"),
            floatParam("min_depth", "Minimum lake depth", 0.0, 10000.0, 1.0, "m",
                       "Lakes shallower than this are filled but left out of the lakes port"),
        } {}
  std::string_view type() const override { return "fill"; }
  double scratchBytesPerSample() const override { return 28.0; }  // bench/node_memory.sh: 21.8-24.9
  std::string_view label() const override { return "Fill depressions"; }
  std::string_view help() const override {
    return "Fills (or breaches) every closed depression so all ground drains to the map edge; the lakes port "
           "shows where water would stand";
  }
  NodeCategory category() const override { return NodeCategory::Filter; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::span<const PortSpec> ownOutputs() const override { return kFillPorts; }
  std::string_view notes() const override {
    return "Fill gives the Priority-Flood result (Barnes, Lehman & Mulla 2014) without a priority queue: the pit "
           "basins, their lowest passes and the spanning tree of spill routes come from the D8 routing "
           "(Cordonnier et al. 2019), and one pass inward from the edge raises every cell to the highest pass on "
           "its way out. Epsilon: a second pass lifts every cell at least one float step above its receiver and "
           "each lake one step per breadth-first layer from its outlet, so lakes and flats drain (flow crosses a "
           "lake straight to its outlet). Breach lowers the spill path from each pit over its pass and down to "
           "lower ground instead (each cell one float step below the one upstream): breached ≤ input, and only "
           "the cells on those paths change. Either way no interior cell is left without a strictly lower "
           "neighbour. O(N), bit-identical for any thread count. See docs/water-and-paths.md.";
  }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> out) const override {
    copyInput(ctx, *out[0]);
    erosion::FlowGraphLease graph;
    if (ctx.params.getInt("mode") == 1) {  // breach: no lakes, no water
      zeroFill(out[1], ctx.rows);
      zeroFill(out[2], ctx.rows);
      return hydrology::breachDepressions(*out[0], *graph, ctx.rows);
    }
    OROGEN_TRY(hydrology::fillDepressions(*out[0], true, *graph, ctx.rows));
    if (!out[1] && !out[2]) return {};
    hydrology::LakeParams lp;
    lp.lakeDepthMetres = ctx.params.get("lake_depth");
    lp.minDepthMetres = ctx.params.get("min_depth");
    Heightmap scratch;
    Heightmap* lakes = out[1];
    if (!lakes) {  // only the water surface was asked for
      scratch = Heightmap(out[0]->width(), out[0]->height(), out[0]->extent());
      lakes = &scratch;
    }
    OROGEN_TRY(hydrology::lakeMap(*ctx.input, *out[0], *graph, lp, *lakes, ctx.rows));
    if (!out[2]) return {};
    const float* filled = out[0]->data().data();
    const float* depth = lakes->data().data();
    float* water = out[2]->data().data();
    const std::size_t w = std::size_t(out[0]->width());
    if (!ctx.rows.forRows(out[0]->height(), [&](int y0, int y1) {
          for (std::size_t i = std::size_t(y0) * w; i < std::size_t(y1) * w; ++i)
            water[i] = depth[i] > 0.0f ? filled[i] : 0.0f;
        }))
      return Error::cancelled();
    return {};
  }

 private:
  std::vector<ParamSpec> params_;
};

// ---- flow

constexpr std::array<PortSpec, 2> kFlowPorts{{
    {"flow", "Flow", "0..1: drainage area, ln(cells) / ln(total cells) (cells: area in samples, self included)"},
    {"wetness", "Wetness",
     "0..1: topographic wetness index ln(a / tan β) / 20, clamped (a = area / spacing in metres, tan β the slope, "
     "at least 0.001)"},
}};

class FlowNode final : public NodeType {
 public:
  FlowNode()
      : params_{
            enumParam("method", "Method", {"d8", "mfd"}, 0,
                      "d8: all flow to the steepest neighbour (channels); mfd: shared among all lower neighbours "
                      "by slope (smooth, spreading)"),
            floatParam("exponent", "MFD exponent", 0.1, 20.0, 1.1, "",
                       "MFD: flow split in proportion to slope^exponent (Freeman 1991: 1.1; larger is closer to d8)"),
            boolParam("depressions", "Through depressions", true,
                      "Route flow on through closed depressions (d8: carved through the pass; mfd: over the filled "
                      "surface); off: they are sinks"),
        } {}
  std::string_view type() const override { return "flow"; }
  double scratchBytesPerSample() const override { return 30.0; }  // bench/node_memory.sh: 27.1
  std::string_view label() const override { return "Flow accumulation"; }
  std::string_view help() const override {
    return "Drainage area (where water gathers) and topographic wetness; the height passes through unchanged";
  }
  NodeCategory category() const override { return NodeCategory::Filter; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::span<const PortSpec> ownOutputs() const override { return kFlowPorts; }
  std::string_view notes() const override {
    return "d8 routes by steepest descent with depressions carved through their lowest passes, as the "
           "stream-power node does; mfd is Freeman's (1991) multiple flow direction, each cell sharing its flow "
           "among its lower neighbours in proportion to slope^exponent, processed in one fixed topological order. "
           "flow = ln(cells) / ln(total cells); wetness = clamp(ln(a / max(tan β, 0.001)) / 20, 0, 1) with "
           "a = cells × spacing (metres) and tan β the input's central-difference slope: a fixed range, so a "
           "wetness value means the same on every map. Bit-identical for any thread count. See "
           "docs/water-and-paths.md.";
  }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> out) const override {
    copyInput(ctx, *out[0]);
    if (!out[1] && !out[2]) return {};
    hydrology::FlowParams fp;
    fp.method = ctx.params.getInt("method") == 1 ? hydrology::FlowMethod::Mfd : hydrology::FlowMethod::D8;
    fp.exponent = ctx.params.get("exponent");
    fp.depressions = ctx.params.getBool("depressions");
    HugeVector<double> cells;
    OROGEN_TRY(hydrology::drainageCells(*ctx.input, fp, cells, ctx.rows));
    if (out[1]) hydrology::flowMap(cells, *out[1], ctx.rows);
    if (out[2]) hydrology::wetnessMap(*ctx.input, cells, *out[2], ctx.rows);
    if (ctx.rows.cancelled()) return Error::cancelled();
    return {};
  }

 private:
  std::vector<ParamSpec> params_;
};

// ---- rivers

constexpr std::array<PortSpec, 2> kRiverPorts{{
    {"rivers", "Rivers", "0..1: 1 on a channel's bed, falling to 0 across its banks, 0 away from rivers"},
    {"water", "Water",
     "Water-surface height (normalised like height) where a channel holds water: the highest bed + water_fill × "
     "depth among the channel cross-sections below it there; 0 elsewhere; draw water where water > height"},
}};

class RiversNode final : public NodeType {
 public:
  RiversNode()
      : params_{
            floatParam("threshold", "Source area", 0.001, 10000.0, 0.5, "km²",
                       "Drainage area where a river starts"),
            floatParam("width_coef", "Width at 1 km²", 0.0, 1000.0, 5.0, "m",
                       "Channel width at 1 km² of drainage area: width = width_coef × A^width_exp"),
            floatParam("width_exp", "Width exponent", 0.0, 1.0, 0.5, "",
                       "How width grows with drainage area (Leopold & Maddock: about 0.5)"),
            floatParam("depth_coef", "Depth at 1 km²", 0.0, 1000.0, 1.5, "m",
                       "Channel depth at 1 km² of drainage area: depth = depth_coef × A^depth_exp"),
            floatParam("depth_exp", "Depth exponent", 0.0, 1.0, 0.4, "",
                       "How depth grows with drainage area (Leopold & Maddock: about 0.4)"),
            floatParam("bank", "Bank width", 0.0, 5000.0, 40.0, "m",
                       "Distance over which the banks rise smoothly from the bed to the terrain"),
            floatParam("max_width", "Maximum width", 0.0, 10000.0, 300.0, "m", "Channels grow no wider than this"),
            floatParam("water_fill", "Water fill", 0.0, 1.0, 0.8, "",
                       "Fraction of the channel depth that holds water (the water port)"),
            floatParam("lake_area", "Lake area", 0.0, 10000.0, 0.25, "km²",
                       "Levelled lakes (after fill) at least this large stop a river: it ends at the shore and "
                       "starts again at the outlet; smaller flats are cut through"),
        } {}
  std::string_view type() const override { return "rivers"; }
  double scratchBytesPerSample() const override { return 48.0; }  // bench/node_memory.sh: 39.4-42.9
  std::string_view label() const override { return "Rivers"; }
  std::string_view help() const override {
    return "Carves river channels where the drainage area passes a threshold, wider and deeper downstream";
  }
  NodeCategory category() const override { return NodeCategory::Filter; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::span<const PortSpec> ownOutputs() const override { return kRiverPorts; }
  std::string_view notes() const override {
    return "The input is depression-filled and routed by D8 on the filled surface; cells whose drainage area A "
           "reaches the threshold are channels, width = min(width_coef × A^width_exp, max_width) and depth = "
           "depth_coef × A^depth_exp (metres, A in km²; hydraulic geometry after Leopold & Maddock 1953). The bed "
           "(terrain − depth) is made to strictly descend from every source to the map edge; across a channel the "
           "bed is flat over the width and the banks rise to the terrain with a smoothstep over `bank` metres. "
           "Levelled lakes of `lake_area` or more are standing water: no channel is cut across them (the river "
           "ends at the shore, its bed never below the lake, and starts again at the outlet). World units "
           "throughout, so a 513² preview and a 2049² final carve the same rivers. Bit-identical for any thread "
           "count. See docs/water-and-paths.md.";
  }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> out) const override {
    const ParamSet& p = ctx.params;
    hydrology::RiverParams rp;
    rp.thresholdKm2 = p.get("threshold");
    rp.widthCoef = p.get("width_coef");
    rp.widthExp = p.get("width_exp");
    rp.depthCoef = p.get("depth_coef");
    rp.depthExp = p.get("depth_exp");
    rp.bankMetres = p.get("bank");
    rp.maxWidthMetres = p.get("max_width");
    rp.waterFill = p.get("water_fill");
    rp.lakeAreaKm2 = p.get("lake_area");
    copyInput(ctx, *out[0]);
    zeroFill(out[1], ctx.rows);  // the rivers mask is drawn along the channels only
    auto r = hydrology::carveRivers(rp, *out[0], {out[1], out[2]}, ctx.rows);
    if (!r) return std::move(r).error();
    return {};
  }

 private:
  std::vector<ParamSpec> params_;
};

}  // namespace

const NodeType& fillNode() {
  static const FillNode node;
  return node;
}
const NodeType& flowNode() {
  static const FlowNode node;
  return node;
}
const NodeType& riversNode() {
  static const RiversNode node;
  return node;
}

}  // namespace orogen::nodes
