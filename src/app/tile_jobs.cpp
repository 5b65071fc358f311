#include "app/tile_jobs.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/hash.hpp"
#include "core/stats.hpp"
#include "io/atomic_file.hpp"

namespace orogen::app {
namespace fs = std::filesystem;
namespace {

// The overlap folder: pass 1 creates it (with its parents), pass 2 needs it. The error names the folder as its
// file, so it is not blamed on the project (generate names the project for errors without a file).
Status checkOverlapDir(const TileJob& job, bool create) {
  std::error_code ec;
  if (fs::is_directory(job.overlapDir, ec)) return {};
  if (!create)
    return Error("--overlap-dir: no such folder (pass 1, --pass overlap, writes it)").inFile(job.overlapDir.string());
  fs::create_directories(job.overlapDir, ec);
  if (ec || !fs::is_directory(job.overlapDir, ec))
    return Error("--overlap-dir: cannot create the folder" + (ec ? ": " + ec.message() : std::string()))
        .inFile(job.overlapDir.string());
  return {};
}

}  // namespace

Result<std::pair<int, int>> parseIntPair(const std::string& flag, const std::string& text, const std::string& form) {
  const auto comma = text.find(',');
  const auto bad = [&] { return Error::usage(flag + " " + text + ": expected " + form); };
  if (comma == std::string::npos) return bad();
  int a = 0, b = 0;
  const char* s = text.data();
  const char* end = s + text.size();
  auto ra = std::from_chars(s, s + comma, a);
  auto rb = std::from_chars(s + comma + 1, end, b);
  if (ra.ec != std::errc() || ra.ptr != s + comma || rb.ec != std::errc() || rb.ptr != end) return bad();
  return std::pair{a, b};
}

void addTileOptions(CLI::App& cmd, TileArgs& a) {
  cmd.add_option("--tiles", a.tiles, "Cut the world into N,M tiles (west-east, north-south); needs --tile");
  cmd.add_option("--tile", a.tile, "The tile to generate, I,J from 0,0 at the north-west corner");
  cmd.add_option("--tile-size", a.tileSize,
                 "Samples on a tile's side (tiles share edges: the world is N*(S-1)+1 wide); default: the document's size is the world's");
  cmd.add_option("--overlap", a.overlap,
                 "Global nodes (erosion, hydrology): samples each tile's window overlaps its neighbours (default: the nodes' reach, e.g. a droplet's lifetime and brush; at least 32). Nodes without a bounded reach (stream-power, fill, flow, rivers, path, lsystem) have no default: giving it accepts approximate tiles (docs/tiles.md)");
  cmd.add_option("--pass", a.pass,
                 "Global nodes: 'overlap' writes the tile's window to --overlap-dir, 'seam' blends the neighbours' overlaps into -o");
  cmd.add_option("--overlap-dir", a.overlapDir, "Folder of the overlap files --pass overlap writes and --pass seam reads");
  cmd.add_option("--tile-naming", a.tileNaming,
                 "unreal, unity or godot: name, size and encode the tile as that engine's tiled import expects; -o DIR/NAME names the pack (docs/engine-tiles.md)");
  cmd.add_option("--range-pass-size", a.rangePassSize,
                 "Range nodes (normalise, terrace, ...): the world's range comes from the whole world at this many samples a side (default 2049; exact for worlds no larger)");
  cmd.add_option("--ranges", a.rangesFile,
                 "FILE: the Range nodes' world ranges, computed once by orogen plan (DIR/ranges.json), instead of this job's own coarse range pass");
}

bool tilesRequested(const TileArgs& a) {
  return !a.tiles.empty() || !a.tile.empty() || a.tileSize != 0 || a.overlap != 0 || !a.pass.empty() ||
         !a.overlapDir.empty() || a.rangePassSize != kRangePassSize || !a.tileNaming.empty() || !a.rangesFile.empty();
}

namespace {

std::uint64_t rangesHash(const WorldRanges& ranges) {
  std::vector<std::pair<std::string, std::pair<float, float>>> sorted(ranges.begin(), ranges.end());
  std::sort(sorted.begin(), sorted.end());
  Hasher h;
  h.add(std::string_view("ranges"));
  for (const auto& [id, r] : sorted) h.add(std::string_view(id)).add(double(r.first)).add(double(r.second));
  return h.value();
}

// The job's ranges: read from --ranges, else the coarse range pass (not for a seam pass: it evaluates nothing).
Status resolveRanges(TileJob& job, const TileArgs& a) {
  job.rangePassSize = a.rangePassSize;
  if (job.plan.rangeNodes.empty()) {
    if (!a.rangesFile.empty())
      return Error::usage("--ranges " + a.rangesFile +
                          ": this document has no Range node (normalise, invert, power, terrace): leave it out");
    job.rangesKnown = true;  // none to know
    return {};
  }
  if (!a.rangesFile.empty()) {
    auto r = readRangesFile(a.rangesFile, job.world, job.grid, job.plan, a.rangePassSize);
    if (!r) return std::move(r).error();
    job.ranges = std::move(*r);
    job.rangesKnown = true;
    return {};
  }
  if (job.pass == TilePass::Seam) return {};
  std::cerr << "note: range pass: the whole world at up to " << a.rangePassSize << " samples a side for node '"
            << job.plan.rangeNodes.front() << "' (orogen plan runs it once for all tiles: --ranges FILE)\n";
  auto r = worldRanges(job.world, job.grid, job.plan, a.rangePassSize, 0);
  if (!r) return std::move(r).error();
  job.ranges = std::move(*r);
  job.rangesKnown = true;
  return {};
}

}  // namespace

std::uint64_t rangesWorldKey(const Document& world, const TileGrid& grid, int rangePassSize) {
  auto whole = contentKey(world, 0, 0, TileRect{0, 0, 2, 2});  // every node's type, values and links
  Hasher h;
  h.add(std::string_view("world-ranges")).add(whole ? *whole : 0).add(std::uint64_t(grid.worldWidth));
  h.add(std::uint64_t(grid.worldHeight)).add(std::uint64_t(rangePassSize));
  return h.value();
}

std::string rangesFileText(const Document& world, const TileGrid& grid, int rangePassSize, const WorldRanges& ranges) {
  nlohmann::ordered_json j;
  j["generator"] = "orogen";
  j["kind"] = "world-ranges";
  j["world_key"] = std::to_string(rangesWorldKey(world, grid, rangePassSize));
  j["range_pass_size"] = rangePassSize;
  j["world"] = {grid.worldWidth, grid.worldHeight};
  std::vector<std::pair<std::string, std::pair<float, float>>> sorted(ranges.begin(), ranges.end());
  std::sort(sorted.begin(), sorted.end());
  nlohmann::ordered_json r = nlohmann::ordered_json::object();
  // A float widened to double prints its shortest round-trip digits: it reads back as the same float.
  for (const auto& [id, mm] : sorted) r[id] = {double(mm.first), double(mm.second)};
  j["ranges"] = std::move(r);
  return j.dump(2) + "\n";
}

Result<WorldRanges> readRangesFile(const fs::path& file, const Document& world, const TileGrid& grid,
                                   const TilingPlan& plan, int rangePassSize) {
  const std::string name = "--ranges " + file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error::usage(name + ": cannot be read (orogen plan writes it: DIR/ranges.json)");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("kind", "") != "world-ranges" || !j.contains("ranges") ||
      !j["ranges"].is_object() || !j.contains("world_key") || !j["world_key"].is_string())
    return Error::usage(name + ": not an Orogen ranges file (orogen plan writes DIR/ranges.json)");
  if (j.value("range_pass_size", 0) != rangePassSize)
    return Error::usage(name + ": written with --range-pass-size " + std::to_string(j.value("range_pass_size", 0)) +
                        ", this job has " + std::to_string(rangePassSize));
  if (j["world_key"].get<std::string>() != std::to_string(rangesWorldKey(world, grid, rangePassSize)))
    return Error::usage(name + ": the ranges of another document or world size (run orogen plan again)");
  WorldRanges ranges;
  for (const auto& [id, r] : j["ranges"].items()) {
    if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number())
      return Error::usage(name + ": node '" + id + "': want [MIN, MAX]");
    ranges[id] = {r[0].get<float>(), r[1].get<float>()};
  }
  for (const std::string& id : plan.rangeNodes)
    if (!ranges.count(id)) return Error::usage(name + ": has no range for node '" + id + "' (run orogen plan again)");
  if (ranges.size() != plan.rangeNodes.size())
    return Error::usage(name + ": names nodes that are not this document's Range nodes (run orogen plan again)");
  return ranges;
}

Result<TileJob> prepareTileJob(const TileArgs& a, const Document& doc, const std::vector<PortRef>& outputs) {
  if (a.tiles.empty()) {  // name the flag that was given
    const char* flag = !a.tile.empty()                      ? "--tile"
                       : a.tileSize != 0                    ? "--tile-size"
                       : a.overlap != 0                     ? "--overlap"
                       : !a.pass.empty()                    ? "--pass"
                       : !a.overlapDir.empty()              ? "--overlap-dir"
                       : !a.tileNaming.empty()              ? "--tile-naming"
                       : !a.rangesFile.empty()              ? "--ranges"
                                                            : "--range-pass-size";
    return Error::usage(std::string(flag) + " needs --tiles N,M (and --tile I,J)");
  }
  if (a.tile.empty())
    return Error::usage("--tiles " + a.tiles + " needs --tile I,J (orogen plan writes the job for every tile)");
  auto n = parseIntPair("--tiles", a.tiles, "N,M (tiles west-east, north-south), e.g. 4,4");
  if (!n) return std::move(n).error();
  auto ij = parseIntPair("--tile", a.tile, "I,J (0,0 is the north-west tile), e.g. 0,0");
  if (!ij) return std::move(ij).error();
  if (a.overlap < 0 || a.overlap > kMaxSize)
    return Error::usage("--overlap " + std::to_string(a.overlap) + ": must be between 0 (the default) and " +
                        std::to_string(kMaxSize));
  if (a.rangePassSize < kMinSize || a.rangePassSize > kMaxSize)
    return Error::usage("--range-pass-size " + std::to_string(a.rangePassSize) + ": must be between " +
                        std::to_string(kMinSize) + " and " + std::to_string(kMaxSize));
  TileJob job;
  auto grid = makeTileGrid(doc.terrain, n->first, n->second, a.tileSize);
  if (!grid) return std::move(grid).error();
  job.grid = *grid;
  auto rect = tileRect(job.grid, ij->first, ij->second);
  if (!rect) return std::move(rect).error();
  job.i = ij->first;
  job.j = ij->second;
  job.rect = *rect;
  auto plan = planTiling(doc, job.grid, a.overlap, outputs);
  if (!plan) return std::move(plan).error();
  job.plan = std::move(*plan);
  job.window = tileWindow(job.grid, job.plan, job.rect);
  if (job.window.width > kMaxSize || job.window.height > kMaxSize)
    return Error::usage("--tiles " + a.tiles + ": tile " + a.tile + " with its halo is " +
                        std::to_string(job.window.width) + "x" + std::to_string(job.window.height) +
                        " samples, more than " + std::to_string(kMaxSize) + ": use more tiles or a smaller --overlap");
  if (a.pass.empty()) {
    job.pass = TilePass::Single;
  } else if (a.pass == "overlap") {
    job.pass = TilePass::Overlap;
  } else if (a.pass == "seam") {
    job.pass = TilePass::Seam;
  } else {
    return Error::usage("--pass " + a.pass + ": must be overlap or seam");
  }
  if (job.pass != TilePass::Single) {
    if (!job.plan.needsSeamPass)
      return Error::usage("--pass " + a.pass +
                          ": this document has no global node, so each tile is exact in one pass (leave out --pass)");
    if (a.overlapDir.empty()) return Error::usage("--pass " + a.pass + " needs --overlap-dir DIR");
    job.overlapDir = a.overlapDir;
  } else if (!a.overlapDir.empty()) {
    return Error::usage("--overlap-dir needs --pass overlap or --pass seam");
  }
  if (!a.tileNaming.empty()) {
    auto e = io::parseTileEngine(a.tileNaming);
    if (!e) return std::move(e).error();
    job.engine = *e;
    OROGEN_TRY(io::checkEnginePack(job.engine, job.grid, doc.terrain));
  }
  job.world = worldDocument(doc, job.grid);
  OROGEN_TRY(resolveRanges(job, a));
  auto key = contentKey(job.world, 0, 0, job.window, &job.ranges);
  if (!key) return std::move(key).error();
  Hasher h;
  h.add(std::string_view("tile")).add(*key).add(std::uint64_t(job.grid.tilesX)).add(std::uint64_t(job.grid.tilesY));
  h.add(std::uint64_t(job.i)).add(std::uint64_t(job.j)).add(std::uint64_t(job.plan.overlapSamples));
  h.add(std::uint64_t(job.pass)).add(std::uint64_t(job.plan.rangeNodes.empty() ? 0 : a.rangePassSize));
  if (job.rangesKnown && !job.plan.rangeNodes.empty()) h.add(rangesHash(job.ranges));
  job.contentKey = h.value();
  return job;
}

Result<EngineOutput> engineOutput(const TileJob& job, const std::string& output, const io::HeightExportOptions& base) {
  const fs::path out(output);
  const std::string name = out.filename().string();
  if (name.empty() || out.has_extension())
    return Error::usage("-o " + output + ": with --tile-naming, -o names the pack (DIR/NAME, no extension): the " +
                        std::string(io::tileEngineName(job.engine)) + " file name and format follow");
  auto f = io::engineTileFile(job.engine, name, job.grid, job.i, job.j, base);
  if (!f) return std::move(f).error();
  return EngineOutput{out.parent_path() / f->fileName, f->options};
}

Result<EvalResult> evaluateTileJob(const TileJob& job, EvalOptions options) {
  if (!job.rangesKnown) return Error("tile " + std::to_string(job.i) + "," + std::to_string(job.j) + ": no world ranges");
  return evaluateTileWindow(job.world, job.grid, job.plan, job.rect, job.ranges, std::move(options));
}

Result<TileRun> runTileJob(const TileJob& job, const EvalOptions& options) {
  TileRun run;
  if (job.pass == TilePass::Seam) {
    auto blended = seamTile(job);
    if (!blended) return std::move(blended).error();
    run.result.stats = computeStats(*blended, nullptr, false);
    run.result.heightmap = std::make_shared<const Heightmap>(std::move(*blended));
    return run;
  }
  auto r = evaluateTileJob(job, options);
  if (!r) return std::move(r).error();
  run.result = std::move(*r);
  if (job.pass == TilePass::Overlap) {
    OROGEN_TRY(writeOverlap(job, *run.result.heightmap));
    return run;
  }
  EvalResult& e = run.result;
  run.window = e.heightmap;
  run.windowOutputs = e.outputs;
  e.heightmap = std::make_shared<const Heightmap>(cropTo(*e.heightmap, job.rect));
  for (auto& m : e.outputs) m = std::make_shared<const Heightmap>(cropTo(*m, job.rect));
  e.stats = computeStats(*e.heightmap, nullptr, false);
  return run;
}

fs::path overlapFile(const fs::path& dir, int i, int j) {
  return dir / ("overlap_" + std::to_string(i) + "_" + std::to_string(j) + ".f32");
}

namespace {
nlohmann::json rectJson(const TileRect& r) { return {r.x0, r.y0, r.width, r.height}; }

// The key every pass-1 job of this plan records: the same for all tiles of one document and grid. (The
// document's part is the key of its north-west 2x2 window: it covers every node's type, values and links.)
std::uint64_t planKey(const TileJob& job) {
  auto whole = contentKey(job.world, 0, 0, TileRect{0, 0, 2, 2});
  Hasher h;
  h.add(std::string_view("plan")).add(whole ? *whole : 0).add(std::uint64_t(job.grid.tilesX));
  h.add(std::uint64_t(job.grid.tilesY)).add(std::uint64_t(job.plan.overlapSamples)).add(std::uint64_t(job.plan.haloSamples));
  return h.value();
}
}  // namespace

Status writeOverlap(const TileJob& job, const Heightmap& window) {
  OROGEN_TRY(checkOverlapDir(job, true));
  const fs::path file = overlapFile(job.overlapDir, job.i, job.j);
  OROGEN_TRY(io::writeFileAtomically(file, [&](std::ostream& out) -> Status {
    static_assert(std::endian::native == std::endian::little, "overlap files are little-endian float32");
    out.write(reinterpret_cast<const char*>(window.data().data()), std::streamsize(window.sampleCount() * sizeof(float)));
    return {};
  }));
  nlohmann::ordered_json j;
  j["generator"] = "orogen";
  j["kind"] = "tile-overlap";
  j["tiles"] = {job.grid.tilesX, job.grid.tilesY};
  j["tile"] = {job.i, job.j};
  j["tile_rect"] = rectJson(job.rect);
  j["window"] = rectJson({window.originX(), window.originY(), window.width(), window.height()});
  j["overlap"] = job.plan.overlapSamples;
  j["plan_key"] = std::to_string(planKey(job));
  const std::string text = j.dump(2) + "\n";
  return io::writeFileAtomically(fs::path(file) += ".json", [&](std::ostream& out) -> Status {
    out.write(text.data(), std::streamsize(text.size()));
    return {};
  });
}

Result<Heightmap> seamTile(const TileJob& job) {
  OROGEN_TRY(checkOverlapDir(job, false));
  const std::string want = std::to_string(planKey(job));
  struct Open {
    TileRect tile, window;
    std::shared_ptr<std::ifstream> in;
    fs::path file;
  };
  std::vector<Open> opened;
  // The tile and its neighbours, in the order of tiles (j, then i): every job blends in the same order.
  for (int j = std::max(0, job.j - 1); j <= std::min(job.grid.tilesY - 1, job.j + 1); ++j)
    for (int i = std::max(0, job.i - 1); i <= std::min(job.grid.tilesX - 1, job.i + 1); ++i) {
      const fs::path file = overlapFile(job.overlapDir, i, j);
      std::ifstream meta(fs::path(file) += ".json");
      const std::string where = file.string() + ".json";
      if (!meta)
        return Error("seam pass of tile " + std::to_string(job.i) + "," + std::to_string(job.j) + ": " + where +
                     " is missing (run --pass overlap for tile " + std::to_string(i) + "," + std::to_string(j) + " first)");
      nlohmann::json m = nlohmann::json::parse(meta, nullptr, false);
      if (m.is_discarded() || !m.contains("plan_key") || !m.contains("window") || !m.contains("tile_rect"))
        return Error(where + ": not an Orogen overlap file");
      if (m["plan_key"] != want)
        return Error(where + ": written for another document or plan (run --pass overlap for tile " +
                     std::to_string(i) + "," + std::to_string(j) + " again)");
      Open o;
      const auto rect = [](const nlohmann::json& r) { return TileRect{r[0], r[1], r[2], r[3]}; };
      o.tile = rect(m["tile_rect"]);
      o.window = rect(m["window"]);
      o.file = file;
      o.in = std::make_shared<std::ifstream>(file, std::ios::binary);
      std::error_code ec;
      const auto size = fs::file_size(file, ec);
      if (!*o.in || ec || size != std::uintmax_t(o.window.width) * std::uintmax_t(o.window.height) * sizeof(float))
        return Error(file.string() + ": missing or not the size its .json gives");
      opened.push_back(std::move(o));
    }
  std::vector<OverlapWindow> windows;
  for (const Open& o : opened)
    windows.push_back({o.tile, o.window, [o](int y, int x, int count, float* out) -> Status {
                         const std::uint64_t at = (std::uint64_t(y - o.window.y0) * std::uint64_t(o.window.width) +
                                                   std::uint64_t(x - o.window.x0)) * sizeof(float);
                         o.in->seekg(std::streamoff(at));
                         o.in->read(reinterpret_cast<char*>(out), std::streamsize(count) * std::streamsize(sizeof(float)));
                         if (!*o.in) return Error(o.file.string() + ": cannot be read");
                         return {};
                       }});
  WorldExtent e = job.world.terrain.extent();
  e.worldWidth = job.grid.worldWidth;
  e.worldHeight = job.grid.worldHeight;
  e.originX = job.rect.x0;
  e.originY = job.rect.y0;
  return blendSeams(job.rect, job.plan.overlapSamples, windows, e);
}

}  // namespace orogen::app
