// Evaluation: Document -> Heightmap, on worker threads, cancellable, with progress and a node cache.
//
// Thread safety: evaluate() may run on any thread; the document is read only (pass a snapshot copy from
// the editor). An EvalCache must not be shared by two evaluations running at the same time.
//
// Memory: node outputs come from a small process-wide pool of recycled maps (at most 4 idle maps and
// 320 MiB), so repeated evaluations at one size do not pay fresh page faults; a map returns to the pool when
// its last shared_ptr (result, cache entry) is dropped.
//
// Cost: every enabled node not found in the cache runs once (one virtual call; rows in parallel blocks of
// at most 16 rows, so a cancel is seen within one block); stats are computed once on the final map.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/document.hpp"
#include "core/heightmap.hpp"
#include "core/parallel.hpp"
#include "core/stats.hpp"
#include "core/thumbnail.hpp"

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
};

struct NodeTiming {
  std::string nodeId;
  double milliseconds = 0.0;
  bool cached = false;
};

struct EvalResult {
  std::shared_ptr<const Heightmap> heightmap;
  HeightStats stats;
  std::vector<std::shared_ptr<const Heightmap>> outputs;  // EvalOptions::outputs, in order
  std::vector<NodeTiming> timings;  // one per evaluated node, in evaluation order
  double totalMilliseconds = 0.0;
  // The hash of everything the terrain depends on (contentKey()): equal keys, equal heights.
  std::uint64_t contentKey = 0;
  // By document node index (EvalOptions::thumbnailSize > 0): null for a node that did not run (disabled, or
  // nothing needs its output).
  std::vector<std::shared_ptr<const Thumbnail>> thumbnails;
};

// Evaluates the document: the terrain is the last node's height (Document::outputNode(); a disabled node
// passes its input through; a flat zero map for an empty document). Only the nodes it and options.outputs
// need run, inputs first (among ready nodes, in document order). Errors carry the node id; a cancel returns
// Error::cancelled() promptly.
Result<EvalResult> evaluate(const Document& document, const EvalOptions& options = {});

// The hash of everything the terrain of `document` at its size (or width x height) depends on: the terrain
// settings, and the types, values and links of the nodes that feed the output (not names, canvas positions,
// material layers or unused nodes). Computed without evaluating; equal to EvalResult::contentKey. For the
// editor's history and `orogen generate --cache`. (A file a node reads counts by its path, not its contents.)
Result<std::uint64_t> contentKey(const Document& document, int width = 0, int height = 0);

// The water surface of several `water` ports (Document::waterSources(), evaluated): their per-sample maximum,
// null for none (one map is returned as it is).
std::shared_ptr<const Heightmap> waterSurface(std::span<const std::shared_ptr<const Heightmap>> maps);

// Combines a generator's field with its input (both normalised), as the evaluator does: exposed for tests.
void blendInto(BlendMode mode, float weight, const Heightmap& input, Heightmap& field, RowRunner& rows);

}  // namespace orogen
