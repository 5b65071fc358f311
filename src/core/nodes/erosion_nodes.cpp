// Erosion nodes: thin wrappers that map a node's parameters onto the algorithms in core/erosion/ and its
// output ports onto their optional maps. Each is a filter: it erodes its input (copied into the height
// port first); a mask limits where the result applies, as for any node.
#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "core/erosion/hydraulic.hpp"
#include "core/erosion/port_scale.hpp"
#include "core/erosion/stream_power.hpp"
#include "core/erosion/thermal.hpp"
#include "core/node.hpp"
#include "core/node_builder.hpp"
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/node_util.hpp"

namespace orogen::nodes {
namespace {

// A parameter whose range, default, unit and help come from the algorithm's table row with the same key
// (erosion::ErosionParamInfo): the node's key is the table's, and a key the table lacks is a registration error.
ParamSpec tableParam(std::span<const erosion::ErosionParamInfo> table, std::string_view type, std::string_view key,
                     std::string_view label, ParamType paramType = ParamType::Float) {
  for (const erosion::ErosionParamInfo& i : table)
    if (key == i.key) {
      ParamSpec s = floatParam(key, label, i.min, i.max, i.def, i.unit, i.help);
      s.type = paramType;
      return s;
    }
  throw std::logic_error("node type " + std::string(type) + ": parameter '" + std::string(key) +
                         "' is not in its algorithm's parameter table");
}

// The ports' help texts (and docs/nodes.md, generated from them) state the fixed scales of port_scale.hpp.
static_assert(erosion::kHydraulicFlowLowM2 == 1.0e2 && erosion::kHydraulicFlowHighM2 == 1.0e6, "update the help");
static_assert(erosion::kStreamPowerFlowLowM2 == 1.0e4 && erosion::kStreamPowerFlowHighM2 == 1.0e8, "update the help");
static_assert(erosion::kHydraulicErosionScaleMetres == 100.0, "update the hydraulic erosion port's help");
static_assert(erosion::kHydraulicDepositionScaleMetres == 40.0, "update the hydraulic deposition port's help");
static_assert(erosion::kThermalTalusScaleMetres == 50.0, "update the talus port's help");
static_assert(erosion::kStreamPowerErosionScaleMetres == 2000.0, "update the stream-power erosion port's help");
static_assert(erosion::kStreamPowerDepositionScaleMetres == 22.0, "update the stream-power deposition port's help");

}  // namespace

// ---- hydraulic (droplets)

const NodeType& hydraulicNode() {
  static const auto type = [] {
    NodeTypeBuilder b("hydraulic", "Hydraulic erosion", NodeCategory::Filter,
                      "Droplets run downhill, picking up sediment and laying it down: gullies, channels, fans");
    const auto param = [&](std::string_view key, std::string_view label) {
      return b.spec<double>(tableParam(erosion::kHydraulicParamInfo, "hydraulic", key, label));
    };
    const auto droplets = param("droplets", "Droplets");
    const auto radius = param("radius", "Erosion radius");
    const auto inertia = param("inertia", "Inertia");
    const auto capacity = param("capacity", "Sediment capacity");
    const auto minCapacity = param("min_capacity", "Minimum capacity");
    const auto erodeSpeed = param("erode_speed", "Erode speed");
    const auto depositSpeed = param("deposit_speed", "Deposit speed");
    const auto evaporation = param("evaporation", "Evaporation");
    const auto gravity = param("gravity", "Gravity");
    const auto lifetime = param("lifetime", "Lifetime");
    const auto initialWater = param("initial_water", "Initial water");
    const auto initialSpeed = param("initial_speed", "Initial speed");
    b.seed();
    const PortHandle flow = b.port(
        "flow", "Flow",
        "0..1: where water ran: the area whose droplets' water passed each sample, log10(A / 100 m²) / 4 (0 at 100 m² "
        "or less, 1 at 1 km² or more)");
    const PortHandle erosionPort = b.port("erosion", "Erosion", "0..1: metres of material removed / 100 m (1 at 100 m or more)");
    const PortHandle deposition = b.port("deposition", "Deposition", "0..1: metres of material laid down / 40 m (1 at 40 m or more)");
    b.notes("The droplet model of Beyer (2015), in world units: the droplet count is a density (per km²), the "
            "brush radius and the lifetime are in metres and the per-step rates refer to 10 m of path, so a 513² "
            "preview and a 2049² final look alike. Droplets run in fixed batches and spatial tiles (never in thread "
            "order): bit-identical for any thread count. See docs/erosion.md.");
    // A droplet travels at most its lifetime and erodes within its brush: the seam pass's overlap.
    b.reach(Reach::Global, [=](const NodeValues& v, double spacingMetres) {
      return int(std::min(std::ceil((v[lifetime] + v[radius]) / spacingMetres), 1.0e6)) + 1;
    });
    // Beyond its outputs only fixed-size buffers (a droplet batch, ~1.3 MB; the brush): none per sample
    // (EvaluatorMemory.DeclaredScratchCoversWhatEachNodeAllocates measures what run() allocates).
    b.scratch(0.0);
    b.run([=](const NodeRun& r) -> Status {
      erosion::HydraulicParams hp;
      hp.dropletsPerKm2 = r[droplets];
      hp.radiusMetres = r[radius];
      hp.inertia = r[inertia];
      hp.capacity = r[capacity];
      hp.minCapacity = r[minCapacity];
      hp.erodeSpeed = r[erodeSpeed];
      hp.depositSpeed = r[depositSpeed];
      hp.evaporation = r[evaporation];
      hp.gravity = r[gravity];
      hp.maxLifetime = r[lifetime];
      hp.initialWater = r[initialWater];
      hp.initialSpeed = r[initialSpeed];
      hp.seed = r.seed() & 0xffffffffu;  // the node seed mixed with the terrain seed (the algorithm takes 32 bits)
      copyInput(r.context(), r.height());
      auto res = erosion::hydraulic(hp, r.height(), {r.port(flow), r.port(erosionPort), r.port(deposition)}, r.rows());
      if (!res) return std::move(res).error();
      return {};
    });
    return b.build();
  }();
  return *type;
}

// ---- thermal (talus)

const NodeType& thermalNode() {
  static const auto type = [] {
    NodeTypeBuilder b("thermal", "Thermal erosion", NodeCategory::Filter,
                      "Material slides down where the slope is steeper than the talus angle: scree slopes, softened "
                      "cliffs");
    const auto table = std::span<const erosion::ErosionParamInfo>(erosion::kThermalParamInfo);
    const auto talus = b.spec<double>(tableParam(table, "thermal", "talus", "Talus angle"));
    // An integer in files and the editor, read as a double (its steps are scaled by the spacing).
    const auto iterations =
        b.spec<double>(tableParam(table, "thermal", "iterations", "Iterations (at 10 m spacing)", ParamType::Int));
    const auto strength = b.spec<double>(tableParam(table, "thermal", "strength", "Strength"));
    const PortHandle talusPort = b.port(
        "talus", "Talus", "0..1: metres of material come to rest / 50 m (1 at 50 m or more): scree at the foot of slopes");
    b.notes("Slopes are measured in metres per metre, so the talus angle is a true angle at every resolution; "
            "`iterations` counts relaxation steps at 10 m spacing (material moves about one sample per step), so a "
            "finer map runs proportionally more and relaxes over the same distance in metres. "
            "Jacobi iterations (each sample gathers from a frozen copy): bit-identical for any thread count; "
            "the edges are closed and the volume is conserved. See docs/erosion.md.");
    // Material moves about one sample per relaxation step (iterations count steps at 10 m).
    b.reach(Reach::Global, [=](const NodeValues& v, double spacingMetres) {
      return int(std::min(std::ceil(v[iterations] * erosion::kReferenceStepMetres / spacingMetres), 1.0e6)) + 1;
    });
    // The double buffer (4) plus ~50 padded rows a running task (EvaluatorMemory.Declared*: 4.27 at 513², 2 threads).
    b.scratch(5.0);
    b.run([=](const NodeRun& r) -> Status {
      erosion::ThermalParams tp;
      tp.talusDegrees = r[talus];
      // Material moves about one sample per iteration: `iterations` counts them at the reference spacing
      // (10 m), so a finer map runs more of them and the slopes relax over the same distance in metres.
      const double perSpacing = erosion::kReferenceStepMetres / r.height().spacingMetres();
      tp.iterations = int(std::min(1.0e6, std::round(r[iterations] * perSpacing)));
      if (int(r[iterations]) > 0) tp.iterations = std::max(tp.iterations, 1);
      tp.strength = r[strength];
      copyInput(r.context(), r.height());
      auto res = erosion::thermal(tp, r.height(), r.port(talusPort), r.rows());
      if (!res) return std::move(res).error();
      return {};
    });
    return b.build();
  }();
  return *type;
}

// ---- stream power (fluvial landscape evolution)

const NodeType& streamPowerNode() {
  static const auto type = [] {
    NodeTypeBuilder b("stream-power", "Stream-power erosion", NodeCategory::Filter,
                      "Landscape evolution: uplift, rivers cutting by the stream-power law and hillslope diffusion "
                      "(dendritic valleys)");
    const std::span<const erosion::ErosionParamInfo> table = erosion::streamPowerParamTable();
    const auto param = [&](std::string_view key, std::string_view label) {
      return b.spec<double>(tableParam(table, "stream-power", key, label));
    };
    const auto uplift = param("uplift", "Uplift");
    const auto erodibility = param("erodibility", "Erodibility K");
    const auto m = param("m", "Area exponent m");
    const auto n = param("n", "Slope exponent n");
    const auto diffusivity = param("diffusivity", "Diffusivity");
    const auto timeStep = param("time_step", "Time step");
    const auto duration = param("duration", "Duration");
    const auto channelArea = param("channel_area", "Channel area");
    // Added with issue 28: a file without them keeps the behaviour from before (ParamSpec::absentInFile).
    const auto legacyParam = [&](std::string_view key, std::string_view label, ParamType type = ParamType::Float) {
      ParamSpec s = tableParam(table, "stream-power", key, label, type);
      s.absentInFile = 0.0;
      return b.spec<double>(s);
    };
    const auto amount = legacyParam("amount", "How far");
    const auto upliftFollows = legacyParam("uplift_follows", "Uplift follows map");
    const auto evolutionGrid = legacyParam("evolution_grid", "Evolution grid", ParamType::Int);
    const auto criticalSlope = legacyParam("critical_slope", "Critical slope");
    const auto randomRouting = legacyParam("random_routing", "Random routing", ParamType::Bool);
    const auto channelWidth = legacyParam("channel_width", "Channel width");
    const InputHandle upliftMap = b.input({"uplift_map", "Uplift map",
                                           "0..1: where rock rises (uplift × the map, as far as uplift_follows says)",
                                           false, "the node's own input: mountains rise where they are"});
    const auto deposition = legacyParam("deposition", "Deposition G");
    const auto openEdges = legacyParam("open_edges", "Open edges", ParamType::Bool);
    const PortHandle flow = b.port(
        "flow", "Flow",
        "0..1: drainage area A, log10(A / 1 ha) / 4: 0 at 1 ha or less, 1 at 100 km² or more: the river network");
    const PortHandle erosionPort =
        b.port("erosion", "Erosion", "0..1: metres removed over the run (uplift included) / 2000 m (1 at 2000 m or more)");
    const PortHandle depositionPort = b.port(
        "deposition", "Deposition",
        "0..1: metres laid down over the run (rise above the uplift: river sediment with Deposition G > 0, "
        "filled lakes) / 22 m (1 at 22 m or more)");
    b.notes("dh/dt = U − K·A^m·S^n + D·∇²h, solved with the implicit O(n) scheme of Braun & Willett (2013) on D8 "
            "steepest-descent flow with depressions carved through their passes; the terrain's edges are base "
            "level, or with open edges the land goes on past them (mirrored) while it evolves. Heights in metres, times in years. See docs/erosion.md.");
    b.reach(Reach::Global);
    // Allocated by run() (EvaluatorMemory.Declared*, measured from 513² to 1025²: at 257² the map is the evolution
    // grid itself): at the defaults 67 a sample with every port wanted. The evolution grid is a fixed 257² plus its
    // open edges' band (~14 MB with its flow graph, hillslope and deposition scratch); then at full resolution the
    // heights and uplift rates (16), the finishing hillslope step's scratch (24, freed before the outputs) and the
    // flow port's leased flow graph with its drainage (~50, after the run, beside the heights and rates). On the
    // map's own grid (evolution_grid 0, as in files from before issue 28) the solver holds 59 (measured before),
    // nonlinear hillslopes 24 more, deposition 26 more, uplift rates 8; open edges make that grid 1.25x larger.
    b.scratch(70.0, [=](const NodeValues& v) {
      if (v[evolutionGrid] > 0.0) return 70.0;
      const double own = 60.0 + (v[criticalSlope] > 0.0 && v[diffusivity] > 0.0 ? 24.0 : 0.0) +
                         (v[deposition] > 0.0 ? 26.0 : 0.0) + (v[upliftFollows] > 0.0 ? 8.0 : 0.0);
      return v[openEdges] > 0.0 ? 1.26 * own + 16.0 : own;  // + the unpadded heights and rates beside the grid
    });
    b.run([=](const NodeRun& r) -> Status {
      erosion::StreamPowerParams sp;
      sp.upliftMetresPerYear = r[uplift];
      sp.erodibility = r[erodibility];
      sp.m = r[m];
      sp.n = r[n];
      sp.diffusivity = r[diffusivity];
      sp.timeStepYears = r[timeStep];
      sp.durationYears = r[duration];
      sp.channelAreaM2 = r[channelArea];
      sp.amount = r[amount];
      sp.upliftFollows = r[upliftFollows];
      sp.evolutionGrid = int(r[evolutionGrid]);
      sp.criticalSlopeDegrees = r[criticalSlope];
      sp.randomRouting = r[randomRouting] != 0.0;
      sp.channelWidthMetres = r[channelWidth];
      sp.deposition = r[deposition];
      sp.openEdges = r[openEdges] != 0.0;
      copyInput(r.context(), r.height());
      auto res = erosion::streamPower(sp, r.height(), {r.port(flow), r.port(erosionPort), r.port(depositionPort)},
                                      r.rows(), r.input(upliftMap));
      if (!res) return std::move(res).error();
      return {};
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
