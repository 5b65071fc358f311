#include "core/evaluator.hpp"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <vector>

#include "core/hash.hpp"

namespace orogen {

const EvalCache::Maps* EvalCache::find(std::uint64_t key) const {
  auto it = entries_.find(key);
  return it == entries_.end() ? nullptr : &it->second;
}

void EvalCache::store(std::uint64_t key, Maps maps) { entries_[key] = std::move(maps); }

void EvalCache::retainOnly(const std::vector<std::uint64_t>& keys) {
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (std::find(keys.begin(), keys.end(), it->first) == keys.end())
      it = entries_.erase(it);
    else
      ++it;
  }
}

void blendInto(BlendMode mode, float weight, const Heightmap& input, Heightmap& field, RowRunner& rows) {
  const int w = field.width();
  const float wt = weight;
  rows.forRows(field.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* in = input.row(y);
      float* f = field.row(y);
      switch (mode) {
        case BlendMode::Replace:
          for (int x = 0; x < w; ++x) f[x] = in[x] + (f[x] - in[x]) * wt;
          break;
        case BlendMode::Add:
          for (int x = 0; x < w; ++x) f[x] = in[x] + f[x] * wt;
          break;
        case BlendMode::Subtract:
          for (int x = 0; x < w; ++x) f[x] = in[x] - f[x] * wt;
          break;
        case BlendMode::Multiply:
          for (int x = 0; x < w; ++x) f[x] = in[x] * (1.0f + (f[x] - 1.0f) * wt);
          break;
        case BlendMode::Max:
          for (int x = 0; x < w; ++x) f[x] = in[x] + (std::max(in[x], f[x]) - in[x]) * wt;
          break;
        case BlendMode::Min:
          for (int x = 0; x < w; ++x) f[x] = in[x] + (std::min(in[x], f[x]) - in[x]) * wt;
          break;
      }
    }
  });
}

namespace {

// Recycles heightmap buffers between evaluations. A fresh 4097^2 map costs its page faults (tens of
// milliseconds on a VM, more than the noise itself); a recycled one only needs a parallel zero fill. Maps
// handed out return here when their last shared_ptr goes (node outputs, cache entries, results). Bounded:
// at most kMaxSpares idle maps and kMaxBytes idle memory. Thread-safe.
class MapPool {
 public:
  static MapPool& instance() {
    static MapPool* pool = new MapPool;  // never destroyed: maps may be released during static destruction
    return *pool;
  }

  // A zero-filled w x h map with `extent` (the fill runs on `rows`; after a cancel it may be incomplete).
  std::shared_ptr<Heightmap> acquire(int w, int h, const WorldExtent& extent, RowRunner& rows) {
    std::unique_ptr<Heightmap> map;
    {
      std::lock_guard lock(mutex_);
      for (auto it = spares_.begin(); it != spares_.end(); ++it) {
        if ((*it)->width() == w && (*it)->height() == h) {
          map = std::move(*it);
          spares_.erase(it);
          bytes_ -= bytesOf(*map);
          break;
        }
      }
    }
    if (map) {
      map->setExtent(extent);
      rows.forRows(h, [&](int y0, int y1) { std::fill(map->row(y0), map->row(y0) + std::size_t(y1 - y0) * std::size_t(w), 0.0f); });
    } else {
      map = std::make_unique<Heightmap>(w, h, extent);
    }
    return std::shared_ptr<Heightmap>(map.release(), [](Heightmap* m) { instance().release(m); });
  }

 private:
  static constexpr std::size_t kMaxSpares = 4;
  static constexpr std::size_t kMaxBytes = std::size_t(320) << 20;
  static std::size_t bytesOf(const Heightmap& m) { return m.sampleCount() * sizeof(float); }

  void release(Heightmap* m) {
    std::unique_ptr<Heightmap> owned(m);
    std::lock_guard lock(mutex_);
    if (bytesOf(*m) > kMaxBytes) return;
    while (!spares_.empty() && (spares_.size() >= kMaxSpares || bytes_ + bytesOf(*m) > kMaxBytes)) {
      bytes_ -= bytesOf(*spares_.front());  // drop the oldest
      spares_.erase(spares_.begin());
    }
    bytes_ += bytesOf(*m);
    spares_.push_back(std::move(owned));
  }

  std::mutex mutex_;
  std::vector<std::unique_ptr<Heightmap>> spares_;
  std::size_t bytes_ = 0;
};

void applyMask(const Heightmap& input, const Heightmap& mask, Heightmap& out, RowRunner& rows) {
  const int w = out.width();
  rows.forRows(out.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* in = input.row(y);
      const float* m = mask.row(y);
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) o[x] = in[x] + (o[x] - in[x]) * std::clamp(m[x], 0.0f, 1.0f);
    }
  });
}

// An input as the node's key sees it: the producer's key and the port it reads.
struct InputKey {
  std::uint64_t key = 0;
  int port = 0;
};

std::uint64_t nodeKey(const TerrainSettings& t, int width, int height, const Node& n,
                      const std::array<InputKey, kSlotCount>& inputs, std::string_view baseDir) {
  Hasher h;
  // A node that names a file (a text parameter: the image node's path) reads another file in another project
  // folder; the folder does not matter to the others, so moving a project re-reads only its files.
  bool namesFile = false;
  for (const std::string& s : n.params.texts()) namesFile |= !s.empty();
  if (namesFile) h.add(baseDir);
  h.add(std::uint64_t(width)).add(std::uint64_t(height)).add(t.sizeMetres).add(t.maxHeightMetres);
  h.add(std::uint64_t(t.seed)).add(n.typeName());
  if (n.type && n.type->usesSeaLevel()) h.add(std::uint64_t(t.hasSea)).add(t.hasSea ? t.seaLevelMetres : 0.0);
  for (double v : n.params.values()) h.add(v);
  for (const std::string& s : n.params.texts()) h.add(std::string_view(s));
  for (const InputKey& in : inputs) h.add(in.key).add(std::uint64_t(in.port));
  return h.value();
}

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

std::shared_ptr<const Heightmap> waterSurface(std::span<const std::shared_ptr<const Heightmap>> maps) {
  if (maps.empty()) return nullptr;
  if (maps.size() == 1) return maps[0];
  auto out = std::make_shared<Heightmap>(*maps[0]);
  for (std::size_t k = 1; k < maps.size(); ++k) {
    const float* src = maps[k]->data().data();
    float* dst = out->data().data();
    for (std::size_t i = 0; i < out->sampleCount(); ++i) dst[i] = std::max(dst[i], src[i]);
  }
  return out;
}

Result<EvalResult> evaluate(const Document& doc, const EvalOptions& opt) {
  const auto t0 = Clock::now();
  OROGEN_TRY(doc.validate());
  TerrainSettings terrain = doc.terrain;
  if (opt.width > 0) terrain.width = opt.width;
  if (opt.height > 0) terrain.height = opt.height;
  OROGEN_TRY(terrain.validate());
  const int W = terrain.width, H = terrain.height;

  RowRunner rows(opt.threads, opt.cancel);
  if (opt.progress) rows.setProgress(opt.progress);

  struct Output {
    EvalCache::Maps maps;  // by port; empty until the node has run
    std::uint64_t key = 0;
  };
  std::vector<Output> outputs(doc.nodes.size());
  std::shared_ptr<const Heightmap> zero;  // flat input for a first node, allocated only if one needs it
  const auto zeroMap = [&]() -> const Heightmap& {
    if (!zero) zero = MapPool::instance().acquire(W, H, terrain.extent(), rows);
    return *zero;
  };
  std::vector<std::uint64_t> usedKeys;
  EvalResult result;

  // Which ports of each node someone reads (links of enabled nodes, the requested outputs); height always.
  std::vector<std::vector<bool>> wanted(doc.nodes.size());
  for (std::size_t i = 0; i < doc.nodes.size(); ++i) wanted[i].assign(doc.nodes[i].type->outputs().size(), false);
  const auto want = [&](const PortRef& ref) {
    const int k = doc.indexOf(ref.node);
    if (k >= 0) wanted[std::size_t(k)][std::size_t(doc.nodes[std::size_t(k)].type->outputIndex(ref.port))] = true;
  };
  for (const Node& n : doc.nodes)
    if (n.enabled)
      for (const PortRef& link : n.links)
        if (!link.empty()) want(link);
  for (const PortRef& ref : opt.outputs) {
    const int k = doc.indexOf(ref.node);
    if (k < 0) return Error::usage("no node '" + ref.node + "' to take output '" + ref.text() + "' from");
    const Node& n = doc.nodes[std::size_t(k)];
    if (!n.enabled) return Error::usage("output '" + ref.text() + "': the node is disabled").inNode(n.id);
    if (n.type->outputIndex(ref.port) < 0) return noSuchPort(*n.type, ref.port).inNode(n.id);
    want(ref);
  }

  std::size_t enabledCount = 0;
  for (const Node& n : doc.nodes) enabledCount += n.enabled;
  std::size_t done = 0;
  // Node k's run() reports progress over [k, k + 1] / enabledCount of kNodesShare; 1.0 is reported once, at
  // the very end (after the last node's blend and mask and the stats), so 1.0 means "done".
  constexpr float kNodesShare = 0.99f;
  const auto progressAt = [&](std::size_t nodes) { return kNodesShare * float(nodes) / float(enabledCount); };

  int previous = -1;  // index of the last enabled node (the stack input)
  struct Input {
    std::shared_ptr<const Heightmap> map;
    InputKey key;
  };
  const auto resolve = [&](const PortRef& link, bool stackDefault) -> Input {
    if (link.empty()) {
      if (stackDefault && previous >= 0) return {outputs[std::size_t(previous)].maps[0], {outputs[std::size_t(previous)].key, 0}};
      return {};
    }
    const std::size_t k = std::size_t(doc.indexOf(link.node));  // validate() guaranteed it is above
    if (outputs[k].maps.empty()) return {};                     // a disabled node: no input
    const int port = doc.nodes[k].type->outputIndex(link.port);
    return {outputs[k].maps[std::size_t(port)], {outputs[k].key, port}};
  };

  for (std::size_t i = 0; i < doc.nodes.size(); ++i) {
    const Node& node = doc.nodes[i];
    if (!node.enabled) continue;
    const auto tn = Clock::now();
    const NodeType& type = *node.type;
    const NodeCategory cat = type.category();

    const Input in1 = resolve(node.link(Slot::Input), true);
    const Input in2 = resolve(node.link(Slot::Input2), false);
    const Input mask = resolve(node.link(Slot::Mask), false);
    if (cat == NodeCategory::Combiner && !in2.map)
      return Error::usage("combiner needs a second input (input2)").inNode(node.id);
    const BlendMode blendMode =
        cat == NodeCategory::Generator ? BlendMode(node.params.getInt(kBlendKey)) : BlendMode::Replace;
    const float blendWeight = cat == NodeCategory::Generator ? node.params.getFloat(kWeightKey) : 1.0f;
    // Replace at full weight ignores the input: a generator on top of the stack then needs no zero map.
    const bool replaces = cat == NodeCategory::Generator && blendMode == BlendMode::Replace && blendWeight == 1.0f;
    const Heightmap* inputPtr = in1.map ? in1.map.get() : nullptr;
    rows.setProgressSpan(progressAt(done), progressAt(done));
    if (!inputPtr && (!replaces || mask.map)) inputPtr = &zeroMap();

    const std::uint64_t key = nodeKey(terrain, W, H, node, {in1.key, in2.key, mask.key}, doc.baseDir);
    const std::vector<bool>& ports = wanted[i];
    EvalCache::Maps maps;
    if (const EvalCache::Maps* hit = opt.cache ? opt.cache->find(key) : nullptr) {
      bool complete = true;  // a cached run that skipped a port now wanted runs again
      for (std::size_t p = 0; p < ports.size(); ++p) complete &= !ports[p] || (*hit)[p] != nullptr;
      if (complete) maps = *hit;
    }
    const bool cached = !maps.empty();
    if (!cached) {
      if (opt.nodeStarted) opt.nodeStarted(node);
      // Progress stays monotone: buffer fills report no progress, the node's run() its own span.
      const float spanBegin = progressAt(done), spanEnd = progressAt(done + 1);
      rows.setProgressSpan(spanBegin, spanBegin);
      std::vector<std::shared_ptr<Heightmap>> fields(ports.size());
      std::vector<Heightmap*> out(ports.size(), nullptr);
      for (std::size_t p = 0; p < ports.size(); ++p) {
        if (p != 0 && !ports[p]) continue;
        fields[p] = MapPool::instance().acquire(W, H, terrain.extent(), rows);
        out[p] = fields[p].get();
      }
      if (rows.cancelled()) return Error::cancelled();
      const int seedIndex = node.params.indexOf(kSeedKey);
      const std::uint64_t seed =
          seedIndex >= 0 ? mixSeed(terrain.seed, std::uint64_t(node.params.values()[std::size_t(seedIndex)]))
                         : mixSeed(terrain.seed, 0);
      // Generators ignore ctx.input; filters get the flat map when they have no input.
      const Heightmap* ctxInput = inputPtr ? inputPtr : (cat == NodeCategory::Generator ? nullptr : &zeroMap());
      rows.setProgressSpan(spanBegin, spanEnd);
      NodeRunContext ctx{node.params, terrain, seed, ctxInput, in2.map.get(), rows, doc.baseDir};
      auto st = type.run(ctx, out);
      if (!st) {
        if (st.error().isCancelled()) return Error::cancelled();
        return std::move(st.error().inNode(node.id));
      }
      Heightmap& field = *fields[0];
      if (cat == NodeCategory::Generator && !replaces) blendInto(blendMode, blendWeight, *inputPtr, field, rows);
      if (mask.map) applyMask(*inputPtr, *mask.map, field, rows);
      if (rows.cancelled()) return Error::cancelled();
      maps.assign(fields.begin(), fields.end());
      if (opt.cache) opt.cache->store(key, maps);
    }
    usedKeys.push_back(key);
    outputs[i] = {std::move(maps), key};
    previous = int(i);
    ++done;
    result.timings.push_back({node.id, msSince(tn), cached});
  }
  if (opt.cache) opt.cache->retainOnly(usedKeys);

  rows.setProgressSpan(kNodesShare, kNodesShare);  // stats: no reports of their own
  if (previous < 0) zeroMap();
  result.heightmap = previous >= 0 ? outputs[std::size_t(previous)].maps[0] : zero;
  for (const PortRef& ref : opt.outputs) {
    const std::size_t k = std::size_t(doc.indexOf(ref.node));
    result.outputs.push_back(outputs[k].maps[std::size_t(doc.nodes[k].type->outputIndex(ref.port))]);
  }
  result.stats = computeStats(*result.heightmap, &rows);
  if (rows.cancelled()) return Error::cancelled();
  if (opt.progress) opt.progress(1.0f);
  result.totalMilliseconds = msSince(t0);
  return result;
}

}  // namespace orogen
