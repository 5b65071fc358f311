#include "core/evaluator.hpp"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <optional>
#include <vector>

#include "core/eval_plan.hpp"
#include "core/hash.hpp"
#include "core/thumbnail.hpp"

namespace orogen {

using namespace evalplan;

const EvalCache::Entry* EvalCache::find(std::uint64_t key) const {
  auto it = entries_.find(key);
  return it == entries_.end() ? nullptr : &it->second;
}

void EvalCache::store(std::uint64_t key, Entry entry) { entries_[key] = std::move(entry); }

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

// Recycles heightmap buffers within and between evaluations. A fresh map costs its page faults (a fresh
// 4097^2 map tens of milliseconds on a VM, more than the noise itself); a recycled one costs nothing, since
// node outputs are handed out unwritten (a node writes every sample of its outputs). Maps return here when
// their last shared_ptr goes (node outputs, cache entries, results). While an evaluation runs, every map it
// frees is kept for its next node (all its maps have one size, so this never raises its peak); when none
// runs, at most kMaxSpares idle maps and kMaxBytes idle memory stay. Thread-safe.
class MapPool {
 public:
  static MapPool& instance() {
    static MapPool* pool = new MapPool;  // never destroyed: maps may be released during static destruction
    return *pool;
  }

  // A w x h map with `extent`: zero-filled if `zero`, else with unspecified contents (setUnwrittenMapFill's
  // value, if set). Fills run on `rows` (after a cancel they may be incomplete).
  std::shared_ptr<Heightmap> acquire(int w, int h, const WorldExtent& extent, RowRunner& rows, bool zero) {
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
    {
      std::lock_guard lock(mutex_);
      peakLive_ = std::max(peakLive_, ++live_);
    }
    if (map)
      map->setExtent(extent);
    else
      map = std::make_unique<Heightmap>(w, h, extent, Heightmap::Uninitialised{});
    std::optional<float> fill = zero ? std::optional<float>(0.0f) : std::nullopt;
    if (!fill) {
      std::lock_guard lock(mutex_);
      fill = testFill_;
    }
    if (fill) {
      const float v = *fill;
      rows.forRows(h, [&](int y0, int y1) { std::fill(map->row(y0), map->row(y0) + std::size_t(y1 - y0) * std::size_t(w), v); });
    }
    return std::shared_ptr<Heightmap>(map.release(), [](Heightmap* m) { instance().release(m); });
  }

  // An evaluation starts / ends (ends: trims the spares to the idle bounds when none runs any more).
  void begin() {
    std::lock_guard lock(mutex_);
    ++active_;
  }
  void end() {
    std::vector<std::unique_ptr<Heightmap>> dropped;  // freed outside the lock
    std::lock_guard lock(mutex_);
    if (--active_ > 0) return;
    while (!spares_.empty() && (spares_.size() > kMaxSpares || bytes_ > kMaxBytes)) {
      bytes_ -= bytesOf(*spares_.front());  // the oldest first
      dropped.push_back(std::move(spares_.front()));
      spares_.erase(spares_.begin());
    }
  }
  MapCounters counters() {
    std::lock_guard lock(mutex_);
    return {live_, peakLive_};
  }
  void resetPeak() {
    std::lock_guard lock(mutex_);
    peakLive_ = live_;
  }
  void setFill(std::optional<float> value) {
    std::lock_guard lock(mutex_);
    testFill_ = value;
  }

 private:
  static constexpr std::size_t kMaxSpares = 4;
  static constexpr std::size_t kMaxBytes = std::size_t(320) << 20;
  static std::size_t bytesOf(const Heightmap& m) { return m.sampleCount() * sizeof(float); }

  void release(Heightmap* m) {
    std::unique_ptr<Heightmap> owned(m);
    std::lock_guard lock(mutex_);
    --live_;
    if (active_ == 0) {
      if (bytesOf(*m) > kMaxBytes) return;
      while (!spares_.empty() && (spares_.size() >= kMaxSpares || bytes_ + bytesOf(*m) > kMaxBytes)) {
        bytes_ -= bytesOf(*spares_.front());  // drop the oldest
        spares_.erase(spares_.begin());
      }
    }
    bytes_ += bytesOf(*m);
    spares_.push_back(std::move(owned));
  }

  std::mutex mutex_;
  std::vector<std::unique_ptr<Heightmap>> spares_;
  std::size_t bytes_ = 0;
  int active_ = 0;
  int live_ = 0;  // maps handed out and not yet returned
  int peakLive_ = 0;
  std::optional<float> testFill_;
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


void setUnwrittenMapFill(std::optional<float> value) { MapPool::instance().setFill(value); }
MapCounters mapCounters() { return MapPool::instance().counters(); }
void resetMapPeak() { MapPool::instance().resetPeak(); }

Result<std::uint64_t> contentKey(const Document& doc, int width, int height, const TileRect& window,
                                 const RangeMap* worldRanges) {
  auto terrain = evaluatedTerrain(doc, width, height, window);
  if (!terrain) return std::move(terrain).error();
  auto plan = makePlan(doc, *terrain, {}, window, worldRanges);
  if (!plan) return std::move(plan).error();
  return plan->outputKey;
}


Result<MemoryEstimate> estimateMemory(const Document& doc, const EvalOptions& opt) {
  auto terrainOr = evaluatedTerrain(doc, opt.width, opt.height, opt.window);
  if (!terrainOr) return std::move(terrainOr).error();
  const TerrainSettings& terrain = *terrainOr;
  auto planOr = makePlan(doc, terrain, opt.outputs, opt.window, &opt.worldRanges);
  if (!planOr) return std::move(planOr).error();
  const Plan& plan = *planOr;
  MemoryEstimate e;
  const std::uint64_t samples = opt.window.width > 0
                                    ? std::uint64_t(opt.window.width) * std::uint64_t(opt.window.height)
                                    : std::uint64_t(terrain.width) * std::uint64_t(terrain.height);
  e.mapBytes = samples * sizeof(float);
  const std::vector<std::size_t> last = lastUses(doc, plan, opt.outputs);
  std::vector<int> alive(doc.nodes.size(), 0);  // maps each node holds now
  int live = 0;
  bool zero = false;  // the flat input: counted from the first node that could need one to the end
  for (std::size_t k = 0; k < plan.order.size(); ++k) {
    const std::size_t i = plan.order[k];
    const Node& node = doc.nodes[i];
    if (!zero && needsFlatInput(node, plan.inputs[i])) {
      zero = true;
      ++live;
    }
    alive[i] = portMaps(plan, i);
    live += alive[i];
    const std::uint64_t bytes =
        std::uint64_t(live) * e.mapBytes + std::uint64_t(node.type->scratchBytesPerSample(node.params) * double(samples)) +
        node.type->fixedScratchBytes(node.params, doc.baseDir);
    if (bytes > e.peakBytes) {
      e.peakBytes = bytes;
      e.peakMaps = live;
      e.peakNode = node.id;
    }
    for (const Source& s : plan.inputs[i])
      if (s.node >= 0 && last[std::size_t(s.node)] == k) {
        live -= alive[std::size_t(s.node)];
        alive[std::size_t(s.node)] = 0;
      }
  }
  if (plan.order.empty()) {
    e.peakBytes = e.mapBytes;  // the flat terrain
    e.peakMaps = 1;
  }
  return e;
}

Result<EvalResult> evaluate(const Document& doc, const EvalOptions& opt) {
  const auto t0 = Clock::now();
  auto terrainOr = evaluatedTerrain(doc, opt.width, opt.height, opt.window);
  if (!terrainOr) return std::move(terrainOr).error();
  const TerrainSettings terrain = *terrainOr;
  const bool windowed = opt.window.width > 0;
  const int W = windowed ? opt.window.width : terrain.width, H = windowed ? opt.window.height : terrain.height;
  const WorldExtent extent = mapExtent(terrain, opt.window);
  auto planOr = makePlan(doc, terrain, opt.outputs, opt.window, &opt.worldRanges);
  if (!planOr) return std::move(planOr).error();
  const Plan& plan = *planOr;

  RowRunner rows(opt.threads, opt.cancel);
  if (opt.progress) rows.setProgress(opt.progress);
  MapPool& pool = MapPool::instance();
  pool.begin();
  struct PoolEnd {
    MapPool& pool;
    ~PoolEnd() { pool.end(); }
  } poolEnd{pool};
  // Declared after poolEnd: the maps this evaluation holds go back to the pool before it trims.

  std::vector<EvalCache::Entry> outputs(doc.nodes.size());  // maps by port; empty until the node has run
  std::shared_ptr<const Heightmap> zero;  // flat input for a first node, allocated only if one needs it
  const auto zeroMap = [&]() -> const Heightmap& {
    if (!zero) zero = pool.acquire(W, H, extent, rows, true);
    return *zero;
  };
  std::vector<std::uint64_t> usedKeys;
  EvalResult result;
  result.contentKey = plan.outputKey;
  if (opt.thumbnailSize > 0) result.thumbnails.resize(doc.nodes.size());

  const std::size_t nodeCount = plan.order.size();
  std::size_t done = 0;
  // A node's maps are dropped once the last node reading them has run (unless they are the terrain or a
  // requested output), so they go back to the pool for the next node: memory holds only the maps still
  // needed, and a fresh process allocates each map once. (A cache keeps its own references.)
  const std::vector<std::size_t> lastUse = lastUses(doc, plan, opt.outputs);
  // Node k's run() reports progress over [k, k + 1] / nodeCount of kNodesShare; 1.0 is reported once, at the
  // very end (after the last node's blend and mask and the stats), so 1.0 means "done".
  constexpr float kNodesShare = 0.99f;
  const auto progressAt = [&](std::size_t nodes) { return kNodesShare * float(nodes) / float(nodeCount); };
  const auto mapOf = [&](const Source& s) -> std::shared_ptr<const Heightmap> {
    return s.node < 0 ? nullptr : outputs[std::size_t(s.node)].maps[std::size_t(s.port)];
  };

  for (const std::size_t i : plan.order) {
    const Node& node = doc.nodes[i];
    const auto tn = Clock::now();
    const NodeType& type = *node.type;
    const NodeCategory cat = type.category();

    const auto& src = plan.inputs[i];
    const std::shared_ptr<const Heightmap> in1 = mapOf(inputSource(node, src, kInputKey));
    const std::shared_ptr<const Heightmap> in2 = mapOf(inputSource(node, src, kInput2Key));
    const std::shared_ptr<const Heightmap> mask = mapOf(inputSource(node, src, kMaskKey));
    std::vector<const Heightmap*> inputMaps(type.inputs().size());
    for (std::size_t k = 0; k < inputMaps.size(); ++k) {
      inputMaps[k] = mapOf(src[k]).get();
      const InputSpec& spec = type.inputs()[k];
      if (spec.required && !inputMaps[k])
        return Error::usage("a " + std::string(type.type()) + " node needs its " + std::string(spec.key) + " (" +
                            std::string(spec.label) + ") linked")
            .inNode(node.id);
    }
    const BlendMode blendMode =
        cat == NodeCategory::Generator ? BlendMode(node.params.getInt(kBlendKey)) : BlendMode::Replace;
    const float blendWeight = cat == NodeCategory::Generator ? node.params.getFloat(kWeightKey) : 1.0f;
    const bool replaces = replacesInput(node);
    const Heightmap* inputPtr = in1 ? in1.get() : nullptr;
    rows.setProgressSpan(progressAt(done), progressAt(done));
    if (needsFlatInput(node, src)) inputPtr = &zeroMap();

    const std::uint64_t key = plan.keys[i];
    const std::vector<bool>& ports = plan.wanted[i];
    EvalCache::Entry entry;
    if (const EvalCache::Entry* hit = opt.cache ? opt.cache->find(key) : nullptr) {
      bool complete = !opt.thumbnailSize || hit->thumbnail;
      // A cached run that skipped a port now wanted runs again.
      for (std::size_t p = 0; p < ports.size(); ++p) complete &= !ports[p] || hit->maps[p] != nullptr;
      if (complete) entry = *hit;
    }
    const bool cached = !entry.maps.empty();
    if (!cached) {
      if (opt.nodeStarted) opt.nodeStarted(node);
      // Progress stays monotone: buffer fills report no progress, the node's run() its own span.
      const float spanBegin = progressAt(done), spanEnd = progressAt(done + 1);
      rows.setProgressSpan(spanBegin, spanBegin);
      std::vector<std::shared_ptr<Heightmap>> fields(ports.size());
      std::vector<Heightmap*> out(ports.size(), nullptr);
      for (std::size_t p = 0; p < ports.size(); ++p) {
        if (p != 0 && !ports[p]) continue;
        fields[p] = pool.acquire(W, H, extent, rows, type.needsZeroedOutputs());
        out[p] = fields[p].get();
      }
      if (rows.cancelled()) return Error::cancelled();
      const int seedIndex = node.params.indexOf(kSeedKey);
      const std::uint64_t seed =
          seedIndex >= 0 ? mixSeed(terrain.seed, std::uint64_t(node.params.values()[std::size_t(seedIndex)]))
                         : mixSeed(terrain.seed, 0);
      // Generators ignore ctx.input; filters get the flat map when they have no input.
      const Heightmap* ctxInput = inputPtr ? inputPtr : (cat == NodeCategory::Generator ? nullptr : &zeroMap());
      // Driven parameters: their maps as they are (NodeRun::field computes each row's values).
      std::vector<const Heightmap*> drivers;
      for (std::size_t d = 0; d < plan.drivers[i].size(); ++d) {
        const std::size_t p = plan.drivers[i][d];
        if (drivers.size() <= p) drivers.resize(p + 1, nullptr);
        drivers[p] = mapOf(src[inputMaps.size() + d]).get();
      }
      rows.setProgressSpan(spanBegin, spanEnd);
      NodeRunContext ctx{node.params, terrain, seed, ctxInput, in2.get(), rows, doc.baseDir};
      ctx.inputs = inputMaps;
      ctx.drivers = drivers;
      ctx.window = extent;
      ctx.worldRange = worldRangeOf(node, opt.window, &opt.worldRanges);
      auto st = type.run(ctx, out);
      if (st && opt.recordInputRanges && type.reach() == Reach::Range && ctxInput) {
        const HeightStats s = computeStats(*ctxInput, &rows, false);
        result.inputRanges[node.id] = {s.min, s.max};
      }
      if (!st) {
        if (st.error().isCancelled()) return Error::cancelled();
        return std::move(st.error().inNode(node.id));
      }
      Heightmap& field = *fields[0];
      if (cat == NodeCategory::Generator && !replaces) blendInto(blendMode, blendWeight, *inputPtr, field, rows);
      if (mask) applyMask(*inputPtr, *mask, field, rows);
      if (rows.cancelled()) return Error::cancelled();
      entry.maps.assign(fields.begin(), fields.end());
      if (opt.thumbnailSize > 0) entry.thumbnail = std::make_shared<const Thumbnail>(makeThumbnail(field, opt.thumbnailSize));
      if (opt.cache) opt.cache->store(key, entry);
    }
    usedKeys.push_back(key);
    if (opt.thumbnailSize > 0) result.thumbnails[i] = entry.thumbnail;
    outputs[i] = std::move(entry);
    for (const Source& s : src)
      if (s.node >= 0 && lastUse[std::size_t(s.node)] == done) outputs[std::size_t(s.node)].maps.clear();
    ++done;
    result.timings.push_back({node.id, msSince(tn), cached});
  }
  if (opt.cache) opt.cache->retainOnly(usedKeys);

  rows.setProgressSpan(kNodesShare, kNodesShare);  // stats: no reports of their own
  result.heightmap = plan.output.node >= 0 ? mapOf(plan.output) : nullptr;
  if (!result.heightmap) result.heightmap = zero ? zero : pool.acquire(W, H, extent, rows, true);
  for (const PortRef& ref : opt.outputs) {
    const std::size_t k = std::size_t(doc.indexOf(ref.node));
    result.outputs.push_back(outputs[k].maps[std::size_t(doc.nodes[k].type->outputIndex(ref.port))]);
  }
  result.stats = computeStats(*result.heightmap, &rows, opt.histogram);
  if (rows.cancelled()) return Error::cancelled();
  if (opt.progress) opt.progress(1.0f);
  result.totalMilliseconds = msSince(t0);
  return result;
}

}  // namespace orogen
