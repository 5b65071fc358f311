// Evaluation: Document -> Heightmap, on worker threads, cancellable, with progress and a node cache.
//
// Thread safety: evaluate() may run on any thread; the document is read only (pass a snapshot copy from
// the editor). An EvalCache must not be shared by two evaluations running at the same time.
//
// Memory: node outputs come from a process-wide pool of recycled maps, handed out unwritten (each node
// writes every sample; see NodeType::needsZeroedOutputs), so repeated evaluations at one size pay neither
// page faults nor fills. A map returns to the pool when its last shared_ptr (result, cache entry) is dropped;
// an evaluation drops a node's maps once the last node reading them has run, and reuses them for the next
// node, so it holds only the maps still needed (estimateMemory() counts them). Between evaluations at most 4
// idle maps and 320 MiB stay in the pool.
//
// Cost: every enabled node not found in the cache runs once (one virtual call; rows in parallel blocks of
// at most 16 rows, so a cancel is seen within one block); stats are computed once on the final map.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/document.hpp"
#include "core/heightmap.hpp"
#include "core/parallel.hpp"
#include "core/stats.hpp"
#include "core/thumbnail.hpp"
#include "core/tiling.hpp"

namespace orogen {

// Remembers each node's outputs (all its computed ports) from the last evaluation, keyed by the hash of
// everything they depend on (terrain settings, the node's type and values, its inputs' keys and ports). Re-evaluating a document
// whose first k nodes did not change reuses their results.
class EvalCache {
 public:
  // A node's outputs, by port index (NodeType::outputs()); null for a port that was not computed.
  using Maps = std::vector<std::shared_ptr<const Heightmap>>;
  struct Entry {
    Maps maps;
    std::shared_ptr<const Thumbnail> thumbnail;  // of the height port, when EvalOptions::thumbnailSize asked
  };
  const Entry* find(std::uint64_t key) const;
  void store(std::uint64_t key, Entry entry);
  // Keeps only the given keys (the last evaluation's chain), so memory stays bounded.
  void retainOnly(const std::vector<std::uint64_t>& keys);
  void clear() { entries_.clear(); }
  std::size_t size() const { return entries_.size(); }

 private:
  std::unordered_map<std::uint64_t, Entry> entries_;
};

struct EvalOptions {
  int threads = 0;                     // <= 0: all hardware threads
  const CancelToken* cancel = nullptr;  // optional
  // Optional, called from worker threads with [0, 1]: rises while nodes run (node k of n within
  // [k, k + 1] / n of 0.99), and 1.0 comes once, after the last node has finished.
  ProgressFn progress;
  EvalCache* cache = nullptr;          // optional
  // Override the document's resolution (e.g. a fast low-resolution preview); 0 = the document's.
  int width = 0;
  int height = 0;
  // Node outputs wanted besides the final height (exports of NODE:PORT, the editor showing a port):
  // returned in EvalResult::outputs, in this order. Each must name an enabled node and one of its ports.
  std::vector<PortRef> outputs;
  // Optional, called on the evaluating thread when a node starts to run (not for cached nodes): progress
  // lines name the node being worked on.
  std::function<void(const Node&)> nodeStarted;
  // > 0: a Thumbnail of every evaluated node's height at most this many samples on a side
  // (EvalResult::thumbnails), made when the node runs and kept in the cache with its maps (the graph canvas).
  int thumbnailSize = 0;
  // Evaluate a window of the world only (a tile and its halo, core/tiling.hpp): the document's width and
  // height are then the world's (up to kMaxWorldSize), every map is window.width x window.height at the
  // world's spacing, placed at window.x0, y0 (WorldExtent). Width 0: the whole world.
  TileRect window;
  // With a window: the world's input range for each Reach::Range node, by node id (tileRanges()); a node
  // missing here uses its window's own.
  std::unordered_map<std::string, std::pair<float, float>> worldRanges;
  // Record in EvalResult::inputRanges the minimum and maximum of every Reach::Range node's input (the coarse
  // whole-world pass that gives tiles their worldRanges).
  bool recordInputRanges = false;
  // Also fill EvalResult::stats.histogram (a second pass over the final map; the editor's Info panel shows it).
  bool histogram = false;
};

struct NodeTiming {
  std::string nodeId;
  double milliseconds = 0.0;
  bool cached = false;
};

struct EvalResult {
  std::shared_ptr<const Heightmap> heightmap;
  HeightStats stats;  // of the final map; its histogram only with EvalOptions::histogram
  std::vector<std::shared_ptr<const Heightmap>> outputs;  // EvalOptions::outputs, in order
  std::vector<NodeTiming> timings;  // one per evaluated node, in evaluation order
  double totalMilliseconds = 0.0;
  // The hash of everything the terrain depends on (contentKey()): equal keys, equal heights.
  std::uint64_t contentKey = 0;
  // By document node index (EvalOptions::thumbnailSize > 0): null for a node that did not run (disabled, or
  // nothing needs its output).
  std::vector<std::shared_ptr<const Thumbnail>> thumbnails;
  // EvalOptions::recordInputRanges: each Range node's input minimum and maximum, by node id.
  std::unordered_map<std::string, std::pair<float, float>> inputRanges;
};

// Evaluates the document: the terrain is the port Document::output names (a disabled node passes its input
// through; a flat zero map for an empty output). Only the nodes it and options.outputs
// need run, inputs first (among ready nodes, in document order). Errors carry the node id; a cancel returns
// Error::cancelled() promptly.
Result<EvalResult> evaluate(const Document& document, const EvalOptions& options = {});

// The hash of everything the terrain of `document` at its size (or width x height) depends on: the terrain
// settings, and the types, values and links of the nodes that feed the output (not names, canvas positions,
// material layers or unused nodes). Computed without evaluating; equal to EvalResult::contentKey. For the
// editor's history and `orogen generate --cache`. (A file a node reads counts by its path, not its contents.)
// With a window (a tile's, core/tiling.hpp), the key of that window of the world, given the world ranges its
// Range nodes use (EvalOptions::worldRanges).
Result<std::uint64_t> contentKey(const Document& document, int width = 0, int height = 0, const TileRect& window = {},
                                 const std::unordered_map<std::string, std::pair<float, float>>* worldRanges = nullptr);

// What evaluate(document, options) will hold in memory at its worst moment, from the plan alone (no node
// runs): the maps alive at once (outputs still to be read, the node's new outputs, a flat input) plus that
// node's scratch memory. Without a cache; with one, every map stays. For refusing a size the machine cannot
// hold before the work starts.
struct MemoryEstimate {
  std::uint64_t mapBytes = 0;   // one map at the evaluated size
  std::uint64_t peakBytes = 0;  // maps and scratch at the worst node
  int peakMaps = 0;             // maps alive then
  std::string peakNode;         // that node's id (empty: no node runs)
};
Result<MemoryEstimate> estimateMemory(const Document& document, const EvalOptions& options = {});

// The water surface of several `water` ports (Document::waterSources(), evaluated): their per-sample maximum,
// null for none (one map is returned as it is).
std::shared_ptr<const Heightmap> waterSurface(std::span<const std::shared_ptr<const Heightmap>> maps);

// Tests: fill every unwritten map the evaluator hands a node with `value` first (e.g. NaN), so a node that
// reads or keeps a sample it did not write shows in its output (EvaluatorPoison.*). Process-wide; nullopt
// (the default) leaves them unwritten.
void setUnwrittenMapFill(std::optional<float> value);
// Maps the evaluator has handed out that are still held (node outputs, cache entries, results), and the most
// held at once since resetMapPeak(): what estimateMemory() predicts (EvaluatorMemory.*).
struct MapCounters {
  int live = 0;
  int peak = 0;
};
MapCounters mapCounters();
void resetMapPeak();

// Combines a generator's field with its input (both normalised), as the evaluator does: exposed for tests.
void blendInto(BlendMode mode, float weight, const Heightmap& input, Heightmap& field, RowRunner& rows);

}  // namespace orogen
