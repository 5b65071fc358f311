// Erosion nodes: thin wrappers that map a node's parameters onto the algorithms in core/erosion/ and its
// output ports onto their optional maps. Each is a filter: it erodes its input (copied into the height
// port first); a mask limits where the result applies, as for any node.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/erosion/hydraulic.hpp"
#include "core/erosion/port_scale.hpp"
#include "core/erosion/stream_power.hpp"
#include "core/erosion/thermal.hpp"
#include "core/node.hpp"
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/node_util.hpp"

namespace orogen::nodes {
namespace {

// A parameter whose range, default and help come from an algorithm's table (erosion::ErosionParamInfo).
struct Field {
  std::string_view key, label;
  int info;  // index into the algorithm's table
  ParamType type = ParamType::Float;
};

std::vector<ParamSpec> specsFrom(std::span<const Field> fields, std::span<const erosion::ErosionParamInfo> info) {
  std::vector<ParamSpec> out;
  for (const Field& f : fields) {
    const erosion::ErosionParamInfo& i = info[std::size_t(f.info)];
    ParamSpec s = floatParam(f.key, f.label, i.min, i.max, i.def, i.unit, i.help);
    s.type = f.type;
    out.push_back(s);
  }
  return out;
}

// The ports' help texts (and docs/nodes.md, generated from them) state the fixed scales of port_scale.hpp.
static_assert(erosion::kHydraulicFlowLowM2 == 1.0e2 && erosion::kHydraulicFlowHighM2 == 1.0e6, "update the help");
static_assert(erosion::kStreamPowerFlowLowM2 == 1.0e4 && erosion::kStreamPowerFlowHighM2 == 1.0e8, "update the help");
static_assert(erosion::kHydraulicErosionScaleMetres == 100.0, "update the hydraulic erosion port's help");
static_assert(erosion::kHydraulicDepositionScaleMetres == 40.0, "update the hydraulic deposition port's help");
static_assert(erosion::kThermalTalusScaleMetres == 50.0, "update the talus port's help");
static_assert(erosion::kStreamPowerErosionScaleMetres == 2000.0, "update the stream-power erosion port's help");

// ---- hydraulic (droplets)

constexpr std::array<Field, 12> kHydraulicFields{{
    {"droplets", "Droplets", 0},
    {"radius", "Erosion radius", 1},
    {"inertia", "Inertia", 2},
    {"capacity", "Sediment capacity", 3},
    {"min_capacity", "Minimum capacity", 4},
    {"erode_speed", "Erode speed", 5},
    {"deposit_speed", "Deposit speed", 6},
    {"evaporation", "Evaporation", 7},
    {"gravity", "Gravity", 8},
    {"lifetime", "Lifetime", 9},
    {"initial_water", "Initial water", 10},
    {"initial_speed", "Initial speed", 11},
}};

constexpr std::array<PortSpec, 3> kHydraulicPorts{{
    {"flow", "Flow",
     "0..1: where water ran: the area whose droplets' water passed each sample, log10(A / 100 m²) / 4 (0 at 100 m² "
     "or less, 1 at 1 km² or more)"},
    {"erosion", "Erosion", "0..1: metres of material removed / 100 m (1 at 100 m or more)"},
    {"deposition", "Deposition", "0..1: metres of material laid down / 40 m (1 at 40 m or more)"},
}};

class HydraulicNode final : public NodeType {
 public:
  HydraulicNode() {
    params_ = specsFrom(kHydraulicFields, erosion::kHydraulicParamInfo);
    params_.push_back(seedParam());
  }
  std::string_view type() const override { return "hydraulic"; }
  // A droplet travels at most its lifetime and erodes within its brush: the seam pass's overlap.
  int reachSamples(const ParamSet& p, double spacingMetres) const override {
    return int(std::min(std::ceil((p.get("lifetime") + p.get("radius")) / spacingMetres), 1.0e6)) + 1;
  }
  // Beyond its outputs only fixed-size buffers (a droplet batch, ~1.3 MB; the brush): none per sample
  // (EvaluatorMemory.DeclaredScratchCoversWhatEachNodeAllocates measures what run() allocates).
  double scratchBytesPerSample() const override { return 0.0; }
  std::string_view label() const override { return "Hydraulic erosion"; }
  std::string_view help() const override {
    return "Droplets run downhill, picking up sediment and laying it down: gullies, channels, fans";
  }
  NodeCategory category() const override { return NodeCategory::Filter; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::span<const PortSpec> ownOutputs() const override { return kHydraulicPorts; }
  std::string_view notes() const override {
    return "The droplet model of Beyer (2015), in world units: the droplet count is a density (per km²), the "
           "brush radius and the lifetime are in metres and the per-step rates refer to 10 m of path, so a 513² "
           "preview and a 2049² final look alike. Droplets run in fixed batches and spatial tiles (never in thread "
           "order): bit-identical for any thread count. See docs/erosion.md.";
  }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> out) const override {
    const ParamSet& p = ctx.params;
    erosion::HydraulicParams hp;
    hp.dropletsPerKm2 = p.get("droplets");
    hp.radiusMetres = p.get("radius");
    hp.inertia = p.get("inertia");
    hp.capacity = p.get("capacity");
    hp.minCapacity = p.get("min_capacity");
    hp.erodeSpeed = p.get("erode_speed");
    hp.depositSpeed = p.get("deposit_speed");
    hp.evaporation = p.get("evaporation");
    hp.gravity = p.get("gravity");
    hp.maxLifetime = p.get("lifetime");
    hp.initialWater = p.get("initial_water");
    hp.initialSpeed = p.get("initial_speed");
    hp.seed = ctx.seed & 0xffffffffu;  // the node seed mixed with the terrain seed (the algorithm takes 32 bits)
    copyInput(ctx, *out[0]);
    auto r = erosion::hydraulic(hp, *out[0], {out[1], out[2], out[3]}, ctx.rows);
    if (!r) return std::move(r).error();
    return {};
  }

 private:
  std::vector<ParamSpec> params_;
};

// ---- thermal (talus)

constexpr std::array<Field, 3> kThermalFields{{
    {"talus", "Talus angle", 0},
    {"iterations", "Iterations (at 10 m spacing)", 1, ParamType::Int},
    {"strength", "Strength", 2},
}};

constexpr std::array<PortSpec, 1> kThermalPorts{{
    {"talus", "Talus", "0..1: metres of material come to rest / 50 m (1 at 50 m or more): scree at the foot of slopes"},
}};

class ThermalNode final : public NodeType {
 public:
  ThermalNode() : params_(specsFrom(kThermalFields, erosion::kThermalParamInfo)) {}
  std::string_view type() const override { return "thermal"; }
  // Material moves about one sample per relaxation step (iterations count steps at 10 m).
  int reachSamples(const ParamSet& p, double spacingMetres) const override {
    return int(std::min(std::ceil(p.get("iterations") * erosion::kReferenceStepMetres / spacingMetres), 1.0e6)) + 1;
  }
  // The double buffer (4) plus ~50 padded rows a running task (EvaluatorMemory.Declared*: 4.27 at 513², 2 threads).
  double scratchBytesPerSample() const override { return 5.0; }
  std::string_view label() const override { return "Thermal erosion"; }
  std::string_view help() const override {
    return "Material slides down where the slope is steeper than the talus angle: scree slopes, softened cliffs";
  }
  NodeCategory category() const override { return NodeCategory::Filter; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::span<const PortSpec> ownOutputs() const override { return kThermalPorts; }
  std::string_view notes() const override {
    return "Slopes are measured in metres per metre, so the talus angle is a true angle at every resolution; "
           "`iterations` counts relaxation steps at 10 m spacing (material moves about one sample per step), so a "
           "finer map runs proportionally more and relaxes over the same distance in metres. "
           "Jacobi iterations (each sample gathers from a frozen copy): bit-identical for any thread count; "
           "the edges are closed and the volume is conserved. See docs/erosion.md.";
  }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> out) const override {
    erosion::ThermalParams tp;
    tp.talusDegrees = ctx.params.get("talus");
    // Material moves about one sample per iteration: `iterations` counts them at the reference spacing
    // (10 m), so a finer map runs more of them and the slopes relax over the same distance in metres.
    const double perSpacing = erosion::kReferenceStepMetres / out[0]->spacingMetres();
    tp.iterations = int(std::min(1.0e6, std::round(ctx.params.get("iterations") * perSpacing)));
    if (ctx.params.getInt("iterations") > 0) tp.iterations = std::max(tp.iterations, 1);
    tp.strength = ctx.params.get("strength");
    copyInput(ctx, *out[0]);
    auto r = erosion::thermal(tp, *out[0], out[1], ctx.rows);
    if (!r) return std::move(r).error();
    return {};
  }

 private:
  std::vector<ParamSpec> params_;
};

// ---- stream power (fluvial landscape evolution)

constexpr std::array<Field, 8> kStreamPowerFields{{
    {"uplift", "Uplift", 0},
    {"erodibility", "Erodibility K", 1},
    {"m", "Area exponent m", 2},
    {"n", "Slope exponent n", 3},
    {"diffusivity", "Diffusivity", 4},
    {"time_step", "Time step", 5},
    {"duration", "Duration", 6},
    {"channel_area", "Channel area", 7},
}};

constexpr std::array<PortSpec, 2> kStreamPowerPorts{{
    {"flow", "Flow",
     "0..1: drainage area A, log10(A / 1 ha) / 4: 0 at 1 ha or less, 1 at 100 km² or more: the river network"},
    {"erosion", "Erosion", "0..1: metres removed over the run (uplift included) / 2000 m (1 at 2000 m or more)"},
}};

class StreamPowerNode final : public NodeType {
 public:
  StreamPowerNode() : params_(specsFrom(kStreamPowerFields, erosion::streamPowerParamTable())) {}
  std::string_view type() const override { return "stream-power"; }
  // Allocated by run() (EvaluatorMemory.Declared*: 59.0 at 513²; docs/erosion.md lists the buffers); resident
  // at 2049² 51.6 (bench/node_memory.sh: the chunk lists' spare capacity is never touched).
  double scratchBytesPerSample() const override { return 60.0; }
  std::string_view label() const override { return "Stream-power erosion"; }
  std::string_view help() const override {
    return "Landscape evolution: uplift, rivers cutting by the stream-power law and hillslope diffusion (dendritic "
           "valleys)";
  }
  NodeCategory category() const override { return NodeCategory::Filter; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::span<const PortSpec> ownOutputs() const override { return kStreamPowerPorts; }
  std::string_view notes() const override {
    return "dh/dt = U − K·A^m·S^n + D·∇²h, solved with the implicit O(n) scheme of Braun & Willett (2013) on D8 "
           "steepest-descent flow with depressions carved through their passes; the terrain's edges are base "
           "level. Heights in metres, times in years. See docs/erosion.md.";
  }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> out) const override {
    const ParamSet& p = ctx.params;
    erosion::StreamPowerParams sp;
    sp.upliftMetresPerYear = p.get("uplift");
    sp.erodibility = p.get("erodibility");
    sp.m = p.get("m");
    sp.n = p.get("n");
    sp.diffusivity = p.get("diffusivity");
    sp.timeStepYears = p.get("time_step");
    sp.durationYears = p.get("duration");
    sp.channelAreaM2 = p.get("channel_area");
    copyInput(ctx, *out[0]);
    auto r = erosion::streamPower(sp, *out[0], {out[1], out[2]}, ctx.rows);
    if (!r) return std::move(r).error();
    return {};
  }

 private:
  std::vector<ParamSpec> params_;
};

}  // namespace

const NodeType& hydraulicNode() {
  static const HydraulicNode node;
  return node;
}
const NodeType& thermalNode() {
  static const ThermalNode node;
  return node;
}
const NodeType& streamPowerNode() {
  static const StreamPowerNode node;
  return node;
}

}  // namespace orogen::nodes
