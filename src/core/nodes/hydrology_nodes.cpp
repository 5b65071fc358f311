// Hydrology nodes: depression filling/breaching, drainage area and river channels. Thin wrappers over
// core/hydrology/ (the algorithms, their references and guarantees are documented there and in
// docs/water-and-paths.md). Each is a filter: it works on its input (copied into the height port first).
#include <algorithm>
#include <vector>

#include "core/hydrology/fill.hpp"
#include "core/hydrology/flow.hpp"
#include "core/hydrology/rivers.hpp"
#include "core/node.hpp"
#include "core/node_builder.hpp"
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/node_util.hpp"

namespace orogen::nodes {

// ---- fill

const NodeType& fillNode() {
  static const auto type = [] {
    NodeTypeBuilder b("fill", "Fill depressions", NodeCategory::Filter,
                      "Fills (or breaches) every closed depression so all ground drains to the map edge; the lakes "
                      "port shows where water would stand");
    const auto mode = b.enumParam("mode", "Mode", {"fill", "breach"}, 0,
                                  "fill: raise each depression to its spill height (a lake); breach: cut a descending "
                                  "channel out through its lowest pass");
    const auto lakeDepth =
        b.param("lake_depth", "Lake depth", 0.1, 10000.0, 50.0, "m", "Lake depth that maps to 1 in the lakes port");
    const auto minDepth = b.param("min_depth", "Minimum lake depth", 0.0, 10000.0, 1.0, "m",
                                  "Lakes shallower than this are filled but left out of the lakes port");
    const PortHandle lakesPort =
        b.port("lakes", "Lakes",
               "0..1: lake depth, clamp((filled - input) * max height / lake_depth, 0, 1); 0 on lakes shallower than "
               "min_depth and everywhere in breach mode");
    const PortHandle waterPort =
        b.port("water", "Water",
               "The lakes' water surface: the filled height (normalised, like the height port) where the lakes port "
               "is above 0, 0 elsewhere; the 3D view and orogen render draw water there");
    b.notes("Fill gives the Priority-Flood result (Barnes, Lehman & Mulla 2014) without a priority queue: the pit "
            "basins, their lowest passes and the spanning tree of spill routes come from the D8 routing "
            "(Cordonnier et al. 2019), and one pass inward from the edge raises every cell to the highest pass on "
            "its way out. Epsilon: a second pass lifts every cell at least one float step above its receiver and "
            "each lake one step per breadth-first layer from its outlet, so lakes and flats drain (flow crosses a "
            "lake straight to its outlet). Breach lowers the spill path from each pit over its pass and down to "
            "lower ground instead (each cell one float step below the one upstream): breached ≤ input, and only "
            "the cells on those paths change. Either way no interior cell is left without a strictly lower "
            "neighbour. O(N), bit-identical for any thread count. See docs/water-and-paths.md.");
    b.reach(Reach::Global);
    b.scratch(28.0);  // bench/node_memory.sh: 21.8-24.9
    b.run([=](const NodeRun& r) -> Status {
      Heightmap& height = r.height();
      Heightmap* const lakesOut = r.port(lakesPort);
      Heightmap* const waterOut = r.port(waterPort);
      copyInput(r.context(), height);
      erosion::FlowGraphLease graph;
      if (r[mode] == 1) {  // breach: no lakes, no water
        zeroFill(lakesOut, r.rows());
        zeroFill(waterOut, r.rows());
        return hydrology::breachDepressions(height, *graph, r.rows());
      }
      OROGEN_TRY(hydrology::fillDepressions(height, true, *graph, r.rows()));
      if (!lakesOut && !waterOut) return {};
      hydrology::LakeParams lp;
      lp.lakeDepthMetres = r[lakeDepth];
      lp.minDepthMetres = r[minDepth];
      Heightmap scratch;
      Heightmap* lakes = lakesOut;
      if (!lakes) {  // only the water surface was asked for
        scratch = Heightmap(height.width(), height.height(), height.extent());
        lakes = &scratch;
      }
      OROGEN_TRY(hydrology::lakeMap(r.input(), height, *graph, lp, *lakes, r.rows()));
      if (!waterOut) return {};
      const float* filled = height.data().data();
      const float* depth = lakes->data().data();
      float* water = waterOut->data().data();
      const std::size_t w = std::size_t(height.width());
      if (!r.rows().forRows(height.height(), [&](int y0, int y1) {
            for (std::size_t i = std::size_t(y0) * w; i < std::size_t(y1) * w; ++i)
              water[i] = depth[i] > 0.0f ? filled[i] : 0.0f;
          }))
        return Error::cancelled();
      return {};
    });
    return b.build();
  }();
  return *type;
}

// ---- flow

const NodeType& flowNode() {
  static const auto type = [] {
    NodeTypeBuilder b("flow", "Flow accumulation", NodeCategory::Filter,
                      "Drainage area (where water gathers) and topographic wetness; the height passes through "
                      "unchanged");
    const auto method = b.enumParam("method", "Method", {"d8", "mfd"}, 0,
                                    "d8: all flow to the steepest neighbour (channels); mfd: shared among all lower "
                                    "neighbours by slope (smooth, spreading)");
    const auto exponent =
        b.param("exponent", "MFD exponent", 0.1, 20.0, 1.1, "",
                "MFD: flow split in proportion to slope^exponent (Freeman 1991: 1.1; larger is closer to d8)");
    const auto depressions = b.boolParam("depressions", "Through depressions", true,
                                         "Route flow on through closed depressions (d8: carved through the pass; "
                                         "mfd: over the filled surface); off: they are sinks");
    const PortHandle flowPort = b.port(
        "flow", "Flow", "0..1: drainage area, ln(cells) / ln(total cells) (cells: area in samples, self included)");
    const PortHandle wetnessPort =
        b.port("wetness", "Wetness",
               "0..1: topographic wetness index ln(a / tan β) / 20, clamped (a = area / spacing in metres, tan β the "
               "slope, at least 0.001)");
    b.notes("d8 routes by steepest descent with depressions carved through their lowest passes, as the "
            "stream-power node does; mfd is Freeman's (1991) multiple flow direction, each cell sharing its flow "
            "among its lower neighbours in proportion to slope^exponent, processed in one fixed topological order. "
            "flow = ln(cells) / ln(total cells); wetness = clamp(ln(a / max(tan β, 0.001)) / 20, 0, 1) with "
            "a = cells × spacing (metres) and tan β the input's central-difference slope: a fixed range, so a "
            "wetness value means the same on every map. Bit-identical for any thread count. See "
            "docs/water-and-paths.md.");
    b.reach(Reach::Global);
    b.scratch(30.0);  // bench/node_memory.sh: 27.1
    b.run([=](const NodeRun& r) -> Status {
      Heightmap* const flowOut = r.port(flowPort);
      Heightmap* const wetnessOut = r.port(wetnessPort);
      copyInput(r.context(), r.height());
      if (!flowOut && !wetnessOut) return {};
      hydrology::FlowParams fp;
      fp.method = r[method] == 1 ? hydrology::FlowMethod::Mfd : hydrology::FlowMethod::D8;
      fp.exponent = r[exponent];
      fp.depressions = r[depressions];
      HugeVector<double> cells;
      OROGEN_TRY(hydrology::drainageCells(r.input(), fp, cells, r.rows()));
      if (flowOut) hydrology::flowMap(cells, *flowOut, r.rows());
      if (wetnessOut) hydrology::wetnessMap(r.input(), cells, *wetnessOut, r.rows());
      if (r.rows().cancelled()) return Error::cancelled();
      return {};
    });
    return b.build();
  }();
  return *type;
}

// ---- rivers

const NodeType& riversNode() {
  static const auto type = [] {
    NodeTypeBuilder b("rivers", "Rivers", NodeCategory::Filter,
                      "Carves river channels where the drainage area passes a threshold, wider and deeper downstream");
    const auto threshold =
        b.param("threshold", "Source area", 0.001, 10000.0, 0.5, "km²", "Drainage area where a river starts");
    const auto widthCoef = b.param("width_coef", "Width at 1 km²", 0.0, 1000.0, 5.0, "m",
                                   "Channel width at 1 km² of drainage area: width = width_coef × A^width_exp");
    const auto widthExp = b.param("width_exp", "Width exponent", 0.0, 1.0, 0.5, "",
                                  "How width grows with drainage area (Leopold & Maddock: about 0.5)");
    const auto depthCoef = b.param("depth_coef", "Depth at 1 km²", 0.0, 1000.0, 1.5, "m",
                                   "Channel depth at 1 km² of drainage area: depth = depth_coef × A^depth_exp");
    const auto depthExp = b.param("depth_exp", "Depth exponent", 0.0, 1.0, 0.4, "",
                                  "How depth grows with drainage area (Leopold & Maddock: about 0.4)");
    const auto bank = b.param("bank", "Bank width", 0.0, 5000.0, 40.0, "m",
                              "Distance over which the banks rise smoothly from the bed to the terrain");
    const auto maxWidth =
        b.param("max_width", "Maximum width", 0.0, 10000.0, 300.0, "m", "Channels grow no wider than this");
    const auto waterFill = b.param("water_fill", "Water fill", 0.0, 1.0, 0.8, "",
                                   "Fraction of the channel depth that holds water (the water port)");
    const auto lakeArea = b.param("lake_area", "Lake area", 0.0, 10000.0, 0.25, "km²",
                                  "Levelled lakes (after fill) at least this large stop a river: it ends at the shore "
                                  "and starts again at the outlet; smaller flats are cut through");
    const PortHandle riversPort =
        b.port("rivers", "Rivers", "0..1: 1 on a channel's bed, falling to 0 across its banks, 0 away from rivers");
    const PortHandle waterPort =
        b.port("water", "Water",
               "Water-surface height (normalised like height) where a channel holds water: the highest bed + "
               "water_fill × depth among the channel cross-sections below it there; 0 elsewhere; draw water where "
               "water > height");
    b.notes("The input is depression-filled and routed by D8 on the filled surface; cells whose drainage area A "
            "reaches the threshold are channels, width = min(width_coef × A^width_exp, max_width) and depth = "
            "depth_coef × A^depth_exp (metres, A in km²; hydraulic geometry after Leopold & Maddock 1953). The bed "
            "(terrain − depth) is made to strictly descend from every source to the map edge; across a channel the "
            "bed is flat over the width and the banks rise to the terrain with a smoothstep over `bank` metres. "
            "Levelled lakes of `lake_area` or more are standing water: no channel is cut across them (the river "
            "ends at the shore, its bed never below the lake, and starts again at the outlet). World units "
            "throughout, so a 513² preview and a 2049² final carve the same rivers. Bit-identical for any thread "
            "count. See docs/water-and-paths.md.");
    b.reach(Reach::Global);
    b.scratch(48.0);  // bench/node_memory.sh: 39.4-42.9
    b.run([=](const NodeRun& r) -> Status {
      hydrology::RiverParams rp;
      rp.thresholdKm2 = r[threshold];
      rp.widthCoef = r[widthCoef];
      rp.widthExp = r[widthExp];
      rp.depthCoef = r[depthCoef];
      rp.depthExp = r[depthExp];
      rp.bankMetres = r[bank];
      rp.maxWidthMetres = r[maxWidth];
      rp.waterFill = r[waterFill];
      rp.lakeAreaKm2 = r[lakeArea];
      copyInput(r.context(), r.height());
      zeroFill(r.port(riversPort), r.rows());  // the rivers mask is drawn along the channels only
      auto res = hydrology::carveRivers(rp, r.height(), {r.port(riversPort), r.port(waterPort)}, r.rows());
      if (!res) return std::move(res).error();
      return {};
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
