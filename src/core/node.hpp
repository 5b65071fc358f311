// Node types: the unit every generator, filter and combiner plugs in as.
//
// A NodeType is stateless and const: run() may be called from several threads for different evaluations
// at once. Per-sample work happens inside run() in tight (SIMD) loops; there is one virtual call per node
// evaluation, never per sample.
//
// How a node's output is formed (the evaluator does the generic parts, see evaluator.hpp):
//   Generator: run() writes a fresh field into `out`; the evaluator then combines it with the node's input
//              using the common `blend` and `weight` parameters (replace, add, subtract, multiply, max, min).
//   Filter:    run() writes f(input) into `out`.
//   Combiner:  run() writes f(input, input2) into `out`.
// Any node may have a mask input: out = input + (out - input) * clamp(mask, 0, 1).
//
// Ports. A node type declares its inputs (InputSpec: `input`, `input2`, `mask` by category, then its own, such
// as stream-power's `uplift`) and its outputs (ports) as tables, like its parameters. Output port 0 is always `height`; a type may add named ports,
// typically 0..1 masks such as the erosion nodes' `flow`. Any input of any node may name `NODE:PORT`
// (plain `NODE` = its height); blend and mask apply to the height port only.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/params.hpp"

namespace orogen {

class RowRunner;
struct TerrainSettings;

enum class NodeCategory { Generator, Filter, Combiner };

// How far a node's output at a sample depends on other samples (tiles, see core/tiling.hpp):
//   Local:  on the sample's world position and its inputs at the same sample only (noise, shapes, pointwise
//           filters, combiners);
//   Radius: on its inputs within NodeType::reachSamples() samples (blur, warp, slope);
//   Range:  on the sample and its input's minimum and maximum over the whole world (normalise, remap): tiles
//           get the world's range from a coarse pass over the whole world;
//   Global: on the whole input (droplet erosion, flow routing, depression filling).
enum class Reach { Local, Radius, Range, Global };
std::string_view reachName(Reach r);
std::string_view categoryName(NodeCategory c);

// One input of a node type, declared in a table like its parameters (NodeType::inputs()). Links are by key:
// in files (an attribute of <node>), on the command line (--set/--link) and in the editor (one socket each).
struct InputSpec {
  std::string_view key;        // [a-z][a-z0-9_]*, unique in the type, not a <node> attribute (id, type, name...)
  std::string_view label;      // "Uplift"
  std::string_view help;       // one line: what the input's map means
  bool required = false;       // an empty link is an error (a combiner's second input)
  std::string_view whenEmpty;  // what an empty link stands for: "a flat map at 0", "everywhere"
};
// The keys every category uses: a generator's and a filter's `input` (what it blends onto or works on), a
// combiner's `input2`, every node's `mask`.
inline constexpr std::string_view kInputKey = "input";
inline constexpr std::string_view kInput2Key = "input2";
inline constexpr std::string_view kMaskKey = "mask";

// An output of a node type. Port 0 of every type is `height`.
struct PortSpec {
  std::string_view name;   // stable, used in NODE:PORT links and exports: "flow"; [a-z0-9-]+
  std::string_view label;  // "Flow"
  std::string_view help;   // one line: what the field holds and its range ("0..1: where water ran")
};
inline constexpr std::string_view kHeightPort = "height";

struct NodeRunContext {
  const ParamSet& params;           // this node's values (schema: NodeType::params() + common params)
  const TerrainSettings& terrain;   // document settings (size, world extent, global seed)
  std::uint64_t seed;               // node's own `seed` parameter mixed with the global seed (0 if none)
  const Heightmap* input = nullptr;   // primary input; never null for filters and combiners
  const Heightmap* input2 = nullptr;  // second input; never null for combiners
  RowRunner& rows;                  // parallel row loops with cancellation and progress
  std::string_view baseDir = {};    // Document::baseDir: where relative file paths resolve
  // For Reach::Range types evaluated on a window of the world (a tile): the input's minimum and maximum over
  // the whole world, from a coarse pass (EvalOptions::worldRanges); null: the input's own.
  const std::pair<float, float>* worldRange = nullptr;
  // Every declared input's map by NodeType::inputs() index (input, input2 and mask included); null where the
  // link is empty (an optional input: see its InputSpec::whenEmpty).
  std::span<const Heightmap* const> inputs = {};
  // The maps driving per-sample parameters (ParamDriver), by schema index, as their producers made them; null
  // or missing: the parameter's own value. Types read them through NodeRun::field (core/node_builder.hpp),
  // which applies the driver's range row by row (the map clamped to 0..1).
  std::span<const Heightmap* const> drivers = {};
  // Where this evaluation's maps lie in the world: the world's size, spacing and the maps' origin (a tile's
  // window; 0, 0 for the whole world). Part of every node's cache key, as the world ranges are.
  WorldExtent window = {};
};

class NodeType {
 public:
  virtual ~NodeType() = default;

  virtual std::string_view type() const = 0;   // stable id used in files: "fbm"
  virtual std::string_view label() const = 0;  // "fBm (octave Perlin)"
  virtual std::string_view help() const = 0;   // one line for menus, tooltips and docs
  virtual NodeCategory category() const = 0;
  // The type's own parameters. The full schema (NodeType::schema()) adds the common ones.
  virtual std::span<const ParamSpec> ownParams() const = 0;
  // Optional longer notes (Markdown paragraph) for docs/nodes.md: algorithm, size handling, caveats.
  virtual std::string_view notes() const { return {}; }

  // Output ports beyond `height` (none by default).
  virtual std::span<const PortSpec> ownOutputs() const { return {}; }
  // True for types whose result depends on the terrain's sea level (NodeRunContext::terrain): the
  // evaluator's cache key then includes it, so moving the sea re-runs only these nodes.
  virtual bool usesSeaLevel() const { return false; }
  // True for types whose run() relies on zero-filled outputs (adds into them, or writes only some samples):
  // the evaluator then fills them first. EvaluatorPoison.* checks every type's answer.
  virtual bool needsZeroedOutputs() const { return false; }
  // Memory run() needs besides its outputs, in bytes per sample of the map (flow graphs, queues, copies):
  // estimateMemory() adds it at this node. EvaluatorMemory.DeclaredScratchCoversWhatEachNodeAllocates counts
  // what run() allocates (257² to 513², every port asked for) and holds this figure to it: at least the
  // measured growth per sample, at most 1.5x it + 1 byte. (bench/node_memory.sh gives resident bytes at 2049².)
  virtual double scratchBytesPerSample() const { return 0.0; }
  // The same for a node's own values, where they change what run() holds (the evaluator's memory estimate
  // asks this one); by default the figure above.
  virtual double scratchBytesPerSample(const ParamSet& /*params*/) const { return scratchBytesPerSample(); }
  // Memory run() holds at its peak that does not grow with the map: an image file it loads (decoded at the
  // file's size, core/image_source.hpp imageLoadBytes). `baseDir`: the document's folder, for relative paths.
  // estimateMemory() adds it at this node; ImageMemory.* (tests/io) holds it to what a load allocates.
  virtual std::uint64_t fixedScratchBytes(const ParamSet& /*params*/, std::string_view /*baseDir*/) const { return 0; }
  // Its reach (see Reach). Global unless the type says otherwise: a type that claims less must be exact on
  // tiles (TileEvaluation.* checks every registered type).
  virtual Reach reach() const { return Reach::Global; }
  // For Reach::Radius: how many samples away an output sample's inputs may lie, at these values and this
  // sample spacing (metres). Tile windows grow by it. For Reach::Global: how far one step of the work
  // reaches directly (a droplet's path and brush, thermal relaxation's steps), 0 if there is no such bound:
  // the seam pass's default overlap (core/tiling.hpp).
  virtual int reachSamples(const ParamSet& params, double spacingMetres) const {
    (void)params;
    (void)spacingMetres;
    return 0;
  }
  // Non-empty: why this type cannot be evaluated in tiles at all (a per-map lattice, say); tile requests
  // of a document that runs it are refused with this text.
  virtual std::string_view untileable() const { return {}; }
  // Inputs beyond the category's (none by default): run() reads them through NodeRunContext::inputs.
  virtual std::span<const InputSpec> ownInputs() const { return {}; }

  // Fills the outputs: out[i] is outputs()[i] (out.size() == outputs().size()), each allocated at the
  // document size with the world extent set, its samples unwritten (recycled or fresh memory; NaN in tests):
  // run() must write every sample of every output it is given, unless needsZeroedOutputs(). out[0] (height)
  // is never null; the other ports are null when nothing asked for them in this evaluation (skip their work).
  // Use ctx.rows.forRows() for the per-row work; return Error::cancelled() if it returns false.
  virtual Status run(const NodeRunContext& ctx, std::span<Heightmap* const> out) const = 0;

  // `height` followed by ownOutputs(). Built by the NodeRegistry like schema() (a type outside the
  // registry, e.g. a test's, has `height` only).
  std::span<const PortSpec> outputs() const;
  // Index of a port in outputs(): "" and "height" are 0; -1 if the type has no such port.
  int outputIndex(std::string_view port) const;
  // The inputs: `input` (and a combiner's `input2`), then ownInputs(), then `mask`. Built by the NodeRegistry
  // (a type outside the registry has its category's only).
  std::span<const InputSpec> inputs() const;
  // Index of an input in inputs(); -1 if the type has no such input.
  int inputIndex(std::string_view key) const;
  bool hasInput(std::string_view key) const { return inputIndex(key) >= 0; }

  // Own parameters followed by the common ones for this category (`blend`, `weight` for generators).
  // Built once by the NodeRegistry's constructor (a function-local static: thread-safe), lives as long as the
  // type.
  std::span<const ParamSpec> schema() const;

 private:
  mutable std::vector<ParamSpec> schema_;  // filled by NodeRegistry::NodeRegistry() (node.cpp)
  mutable std::vector<PortSpec> outputs_;  // likewise
  mutable std::vector<InputSpec> inputs_;  // likewise
  friend class NodeRegistry;
};

// "a TYPE node has no port 'PORT' (ports: height, flow, ...)": the one message for a port a type lacks.
Error noSuchPort(const NodeType& type, std::string_view port);

// Common generator parameters (present in every generator's schema).
enum class BlendMode { Replace = 0, Add, Subtract, Multiply, Max, Min };
inline constexpr std::string_view kBlendKey = "blend";
inline constexpr std::string_view kWeightKey = "weight";
inline constexpr std::string_view kSeedKey = "seed";

// "a TYPE node has no input 'KEY' (inputs: input, mask, ...)": the one message for an input a type lacks.
Error noSuchInput(const NodeType& type, std::string_view key);

// All node types, registered once on first use (nodes/all_nodes.cpp lists them).
class NodeRegistry {
 public:
  static const NodeRegistry& instance();

  const NodeType* find(std::string_view type) const;
  // Builds a type's full schema, ports and inputs (and checks its input keys: std::logic_error). The registry
  // does it for its types; NodeTypeBuilder::build() for every type it makes (a test's, too).
  static void prepare(const NodeType& type);
  std::span<const NodeType* const> all() const { return types_; }

 private:
  NodeRegistry();
  std::vector<const NodeType*> types_;
};

}  // namespace orogen
