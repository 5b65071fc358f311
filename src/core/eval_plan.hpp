// The evaluation's plan (internal to the core: evaluator.cpp): what an evaluation will do, decided from the
// document alone (no node runs): which nodes are needed, in which order, what each reads (inputs and the maps
// driving parameters), which ports are wanted, and every node's cache key. contentKey(), estimateMemory() and
// evaluate() all start from it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/document.hpp"
#include "core/tiling.hpp"

namespace orogen::evalplan {

using RangeMap = std::unordered_map<std::string, std::pair<float, float>>;

// Where a link's map comes from once disabled nodes are passed through: node `node`'s port `port`, or
// nothing (node < 0).
struct Source {
  int node = -1;
  int port = 0;
};

// What an evaluation will do, decided from the document alone (no node runs): which nodes are needed, in
// which order, what each reads, which ports are wanted, and every node's cache key.
struct Plan {
  std::vector<std::size_t> order;                          // needed enabled nodes, inputs first
  // By node index: its inputs by NodeType::inputs() index, then the maps driving its parameters (drivers).
  std::vector<std::vector<Source>> inputs;
  std::vector<std::vector<std::size_t>> drivers;           // by node index: schema indices of driven parameters
  std::vector<std::vector<bool>> wanted;                   // by node index, by port
  std::vector<std::uint64_t> keys;                         // by node index (needed nodes only)
  Source output;                                           // the terrain
  std::uint64_t outputKey = 0;
};

// Where a link reads from once disabled nodes pass their input through.
Source resolve(const Document& doc, const PortRef& link);
// The world range a Range node of a window evaluation uses (EvalOptions::worldRanges); null: its own.
const std::pair<float, float>* worldRangeOf(const Node& n, const TileRect& window, const RangeMap* ranges);
// The plan for the terrain and `outputs` (each checked: an enabled node and a port it has).
Result<Plan> makePlan(const Document& doc, const TerrainSettings& terrain, const std::vector<PortRef>& outputs,
                      const TileRect& window = {}, const RangeMap* ranges = nullptr);
// The document validated and its settings at the evaluated size (a window: of a world up to kMaxWorldSize).
Result<TerrainSettings> evaluatedTerrain(const Document& doc, int width, int height, const TileRect& window = {});
// The extent of every map an evaluation makes: the world's, placed at the window (if any).
WorldExtent mapExtent(const TerrainSettings& terrain, const TileRect& window);
// For each node index: the position in plan.order of the last node that reads it, or order.size() for the
// maps that must outlive the nodes (the terrain, the requested outputs).
std::vector<std::size_t> lastUses(const Document& doc, const Plan& plan, const std::vector<PortRef>& outputs);
// Replace at full weight ignores the input: a generator without one then needs no flat map.
bool replacesInput(const Node& n);
// The source of input `key` (a key the type has) among a node's resolved inputs.
const Source& inputSource(const Node& n, const std::vector<Source>& in, std::string_view key);
// A node without an input that still reads one (a filter, a blending generator, a mask) reads a flat map.
bool needsFlatInput(const Node& n, const std::vector<Source>& in);
// The maps node i's run gets: its height and the other wanted ports.
int portMaps(const Plan& plan, std::size_t i);

}  // namespace orogen::evalplan
