// orogen plan PROJECT --tiles N,M --out DIR --runner parallel|slurm|k8s: the jobs of a tiled world, written for a
// scheduler that already exists (GNU parallel, Slurm, a Kubernetes Indexed Job) instead of a loop of our own
// (docs/tiles.md, "Running a plan").
//
// DIR/project.xml   the document exactly as the jobs evaluate it (after --size/--seed/--set); every job names it,
//                   so editing the user's project later cannot mix tiles of two documents
// DIR/jobs.txt      one line per job, the exact command: pass 1 (the tiles, or their overlaps when a global node
//                   needs a seam pass), then pass 2 (the seam pass); jobs_pass1.txt and jobs_pass2.txt the same
//                   split by pass; line k (from 0) of a pass is tile I = k % N, J = k / N
// DIR/outputs_pass1.txt, outputs_pass2.txt   the file each job writes (empty line: none), for resuming
// DIR/tiles.json    the plan: grid, rects, windows, halo, seam pass, per-job memory, files, commands
// DIR/run-parallel.sh | run-slurm.sbatch + submit-slurm.sh | job.yaml (+ job-seam.yaml, submit-k8s.sh)
//
// Every job that writes a tile carries --if-changed: a tile whose file and sidecar are current is skipped
// (app/tile_resume.hpp), so a re-run plan only evaluates what is missing or damaged.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

#include "app/commands.hpp"
#include "app/document_args.hpp"
#include "app/memory_check.hpp"
#include "app/plan_model.hpp"
#include "app/tile_jobs.hpp"
#include "app/version.hpp"
#include "core/evaluator.hpp"
#include "core/tile_eval.hpp"
#include "core/tiling.hpp"
#include "io/atomic_file.hpp"
#include "io/export.hpp"
#include "io/file_util.hpp"
#include "io/project.hpp"
#include "io/tile_pack.hpp"
#include "io/sample_hash.hpp"

namespace orogen::app {
namespace fs = std::filesystem;
using namespace plan;

namespace plan {

// The file tile (i, j) is written to; i and j may be the placeholders (k8s) except with --tile-naming.
std::string tileFile(const Plan& p, const std::string& i, const std::string& j) {
  if (p.engine != io::TileEngine::None) {
    auto f = io::engineTileFile(p.engine, p.name, p.grid, std::stoi(i), std::stoi(j), {});
    return (p.tilesDir() / (f ? f->fileName : p.name)).string();  // checked by checkEnginePack in run()
  }
  return (p.tilesDir() / (p.name + "_" + i + "_" + j + "." + p.format)).string();
}

// The words of one job after the executable: generate on the plan's project, tile (i, j) given as text.
std::vector<std::string> jobWords(const Plan& p, int pass, const std::string& i, const std::string& j) {
  std::vector<std::string> w = {"generate", p.projectFile().string(), "--tiles",
                                std::to_string(p.grid.tilesX) + "," + std::to_string(p.grid.tilesY), "--tile",
                                i + "," + j};
  if (p.tileSize > 0) w.insert(w.end(), {"--tile-size", std::to_string(p.tileSize)});
  if (p.overlapArg > 0) w.insert(w.end(), {"--overlap", std::to_string(p.overlapArg)});
  if (p.threads > 0) w.insert(w.end(), {"--threads", std::to_string(p.threads)});
  if (p.recordsRanges()) w.insert(w.end(), {"--ranges", p.rangesFile().string()});
  if (p.tiling.needsSeamPass) {
    w.insert(w.end(), {"--pass", pass == 1 ? "overlap" : "seam", "--overlap-dir", p.overlapsDir().string()});
    if (pass == 1) return w;  // the overlap is not a tile file: nothing to check, nothing to name
  }
  if (p.engine != io::TileEngine::None) {  // generate names the file from the pack's DIR/NAME
    w.insert(w.end(), {"--tile-naming", std::string(io::tileEngineName(p.engine)), "--if-changed", "-o",
                       (p.tilesDir() / p.name).string()});
    return w;
  }
  // Tiles of one world share one scale: float metres (GeoTIFF, EXR), or integers over 0..max height.
  if (p.format == "tif") w.push_back("--geotiff");
  if (p.format == "png" || p.format == "r16") w.insert(w.end(), {"--normalise", "range"});
  w.insert(w.end(), {"--if-changed", "-o", tileFile(p, i, j)});
  return w;
}

}  // namespace plan

namespace {

using Json = nlohmann::ordered_json;

constexpr int kPlanVersion = 1;

struct PlanArgs {
  DocumentArgs doc;
  std::string tiles;   // --tiles N,M
  std::string out;     // --out DIR
  std::string runner;  // --runner parallel|slurm|k8s
  int tileSize = 0;    // --tile-size S (0: the document's size is the world's)
  std::string name;    // --name NAME (tile files NAME_I_J.EXT)
  std::string format = "tif";
  int overlap = 0;     // --overlap K (0: planTiling's default)
  std::string orogen;  // --orogen PATH (default: this executable)
  std::string tile;    // --tile I,J: print that tile's commands, write nothing
  std::string tileNaming;  // --tile-naming unreal|unity|godot (io/tile_pack.hpp)
};

// ---- the plan ----------------------------------------------------------------------------------------------


// Each job's memory: the document on the tile's window (EvalOptions::window) and its file, plus the tile cut
// out of the window (a single-pass job holds both). Windows come in a few sizes only (corners, edges,
// inside), so estimates are kept by size: 256 tiles cost 9 estimates.
class JobMemory {
 public:
  JobMemory(const Document& world, double exportPerSample) : world_(world), perSample_(exportPerSample) {}
  Result<std::uint64_t> operator()(const TileRect& window, const TileRect& tile, bool crops) {
    const auto key = std::tuple{window.width, window.height, crops ? tile.width : 0, crops ? tile.height : 0};
    if (auto it = bySize_.find(key); it != bySize_.end()) return it->second;
    EvalOptions eo;
    eo.window = window;
    auto need = memoryNeed(world_, eo, perSample_);  // the window's maps, in a world of any size
    if (!need) return std::move(need).error();
    const std::uint64_t crop = crops ? std::uint64_t(tile.width) * std::uint64_t(tile.height) * sizeof(float) : 0;
    bySize_[key] = need->bytes + crop;
    return need->bytes + crop;
  }

 private:
  const Document& world_;
  double perSample_;
  std::map<std::tuple<int, int, int, int>, std::uint64_t> bySize_;
};

Status makeJobs(Plan& p, const Document& doc) {
  const Document world = worldDocument(doc, p.grid);
  JobMemory memory(world, exportBytesPerSample(tileFile(p, "0", "0")));
  if (p.engine == io::TileEngine::None && p.format == "tif") p.baseBytes = kBaseRssBytes + kGdalRssBytes;
  // The coarse range pass runs once, here (recordRanges), not in the jobs: p.rangePassBytes stays 0. (A job that
  // ran it would hold its peak and one map of it more: the pool and the allocator keep its pages while the
  // window is evaluated; mesas at 2049^2 as 2x2 tiles: 42 MiB over the base and the window.)
  const std::string binary = shellQuote(p.orogen);
  for (int pass = 1; pass <= (p.tiling.needsSeamPass ? 2 : 1); ++pass) {
    std::vector<Job>& jobs = pass == 1 ? p.pass1 : p.pass2;
    jobs.reserve(std::size_t(p.jobsPerPass()));
    for (int j = 0; j < p.grid.tilesY; ++j)
      for (int i = 0; i < p.grid.tilesX; ++i) {
        Job job;
        job.pass = pass;
        job.i = i;
        job.j = j;
        auto rect = tileRect(p.grid, i, j);
        if (!rect) return std::move(rect).error();
        job.rect = *rect;
        job.window = tileWindow(p.grid, p.tiling, job.rect);
        auto bytes = memory(job.window, job.rect, !p.tiling.needsSeamPass);
        if (!bytes) return std::move(bytes).error();
        job.memoryBytes = *bytes;
        p.maxJobBytes = std::max(p.maxJobBytes, job.memoryBytes);
        const std::string is = std::to_string(i), js = std::to_string(j);
        if (pass == 2 || !p.tiling.needsSeamPass) job.output = tileFile(p, is, js);
        job.command = binary + " " + joinWords(jobWords(p, pass, is, js), false);
        jobs.push_back(std::move(job));
      }
  }
  return {};
}

Json rectJson(const TileRect& r) { return {{"x0", r.x0}, {"y0", r.y0}, {"width", r.width}, {"height", r.height}}; }

std::string runnerName(Runner r) { return r == Runner::Parallel ? "parallel" : r == Runner::Slurm ? "slurm" : "k8s"; }

Json planJson(const Plan& p) {
  Json j;
  j["plan_version"] = kPlanVersion;
  j["generator"] = "orogen";
  j["generator_version"] = kVersion;
  j["document"] = {{"project", "project.xml"},
                   {"text_hash", io::hashHex(p.textHash)},
                   {"content_key", io::hashHex(p.contentKey)}};
  j["grid"] = {{"tiles_x", p.grid.tilesX},
               {"tiles_y", p.grid.tilesY},
               {"tile_size", p.tileSize > 0 ? Json(p.tileSize) : Json(nullptr)},
               {"world_width", p.grid.worldWidth},
               {"world_height", p.grid.worldHeight}};
  j["tiling"] = {{"halo_samples", p.tiling.haloSamples},
                 {"needs_seam_pass", p.tiling.needsSeamPass},
                 {"overlap_samples", p.tiling.overlapSamples},
                 {"overlap_requested", p.overlapArg},
                 {"global_nodes", p.tiling.globalNodes},
                 {"range_nodes", p.tiling.rangeNodes}};
  j["name"] = p.name;
  j["format"] = p.format;
  j["runner"] = runnerName(p.runner);
  j["orogen"] = p.orogen;
  j["memory"] = {{"per_job_max_bytes", p.maxJobBytes},
                 {"base_rss_bytes", p.baseBytes},
                 {"range_pass_bytes", p.rangePassBytes},
                 {"margin_percent", kRequestMarginPercent},
                 {"request_bytes", p.requestBytes()},
                 {"request_mib", p.requestMiB()}};
  j["passes"] = p.tiling.needsSeamPass ? 2 : 1;
  j["jobs_per_pass"] = p.jobsPerPass();
  Json jobs = Json::array();
  int index = 0;
  for (const std::vector<Job>* pass : {&p.pass1, &p.pass2})
    for (std::size_t k = 0; k < pass->size(); ++k) {
      const Job& job = (*pass)[k];
      jobs.push_back({{"index", index++},
                      {"pass", job.pass},
                      {"pass_index", k},
                      {"tile", {job.i, job.j}},
                      {"rect", rectJson(job.rect)},
                      {"window", rectJson(job.window)},
                      {"memory_bytes", job.memoryBytes},
                      {"output", job.output.empty() ? Json(nullptr) : Json(job.output)},
                      {"command", job.command}});
    }
  j["jobs"] = std::move(jobs);
  return j;
}

// The Range nodes' world ranges, once for the whole plan: one coarse range pass (core/tile_eval.hpp) here
// instead of one in every job. The plan is the one step every runner has in common (a first job would need
// its own array and dependency in Slurm and a third Job to wait for in Kubernetes), and the jobs' memory
// request no longer holds the pass. DIR/ranges.json is what the jobs read (--ranges); tiles.json shows it.
Status recordRanges(Plan& p, const Document& doc, Json& plan) {
  if (!p.recordsRanges()) return {};
  const Document world = worldDocument(doc, p.grid);
  std::cerr << "plan: the range pass (the whole world at up to " << kRangePassSize << " samples a side), once for "
            << p.jobsPerPass() << " tiles\n";
  auto ranges = worldRanges(world, p.grid, p.tiling, kRangePassSize, p.threads);
  if (!ranges) return std::move(ranges).error();
  p.rangesText = rangesFileText(world, p.grid, kRangePassSize, *ranges);
  plan["ranges"] = {{"file", p.rangesFile().filename().string()},
                    {"range_pass_size", kRangePassSize},
                    {"ranges", Json::parse(p.rangesText)["ranges"]}};
  return {};
}

// ---- the folder --------------------------------------------------------------------------------------------

// DIR may be new, empty, or an earlier plan of the same document and grid (its tiles are kept).
Status checkOutFolder(const Plan& p, const Json& now, const std::string& flagText) {
  std::error_code ec;
  if (!fs::exists(p.dir, ec)) return {};
  if (!fs::is_directory(p.dir, ec)) return Error::usage("--out " + flagText + ": is not a folder");
  if (fs::directory_iterator(p.dir, ec) == fs::directory_iterator()) return {};
  const std::string allowed = ": give a new or empty folder, or the folder of an earlier plan of the same document";
  auto text = io::readFileBytes(p.dir / "tiles.json", std::uintmax_t(64) << 20);
  if (!text) return Error::usage("--out " + flagText + ": is not empty and holds no plan (tiles.json)" + allowed);
  Json old;
  try {
    old = Json::parse(*text);
  } catch (const Json::exception&) {
    return Error::usage("--out " + flagText + ": its tiles.json is not a plan" + allowed);
  }
  const auto same = [&](const char* group, const char* key) {
    return old.contains(group) && old[group].contains(key) && old[group][key] == now[group][key];
  };
  if (!same("document", "text_hash"))
    return Error::usage("--out " + flagText + ": holds a plan of another document" + allowed);
  for (const char* key : {"tiles_x", "tiles_y", "tile_size", "world_width", "world_height"})
    if (!same("grid", key)) return Error::usage("--out " + flagText + ": holds a plan of another tile grid" + allowed);
  if (old.value("name", "") != p.name || old.value("format", "") != p.format)
    return Error::usage("--out " + flagText + ": holds a plan with other tile files (" + old.value("name", "") +
                        "_I_J." + old.value("format", "") + ")" + allowed);
  return {};
}

Status writeText(const fs::path& file, const std::string& text, bool executable = false) {
  OROGEN_TRY(io::writeFileAtomically(file, [&](std::ostream& out) -> Status {
    out.write(text.data(), std::streamsize(text.size()));
    return {};
  }));
  if (executable) {
    std::error_code ec;
    fs::permissions(file, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add, ec);
    if (ec) return Error(file.string() + ": cannot make it executable: " + ec.message());
  }
  return {};
}

// A joblog (run-parallel.sh) records which lines of its jobs file succeeded: for a plan whose jobs changed (another
// --overlap, --threads, --orogen...) it would skip jobs that never ran. Pass 1's change drops both (the seam
// pass reads pass 1's overlaps); true when one was dropped.
Result<bool> dropStaleJoblogs(const Plan& p) {
  const auto changed = [&](const char* file, const std::vector<Job>& jobs) {
    auto old = io::readFileBytes(p.dir / file, std::uintmax_t(256) << 20);
    return !old || *old != lines(jobs, false);
  };
  const bool pass1 = changed("jobs_pass1.txt", p.pass1);
  const bool pass2 = pass1 || (!p.pass2.empty() && changed("jobs_pass2.txt", p.pass2));
  bool dropped = false;
  for (const auto& [log, stale] : {std::pair{"joblog", pass1}, std::pair{"joblog-seam", pass2}}) {
    if (!stale) continue;
    std::error_code ec;
    if (fs::remove(p.dir / log, ec)) dropped = true;
    if (ec) return Error("--out " + p.dir.string() + ": cannot remove the stale " + (p.dir / log).string() + ": " + ec.message());
  }
  return dropped;
}

Status writePlan(const Plan& p, const Json& plan) {
  std::error_code ec;
  for (const fs::path& sub : {p.tilesDir(), p.tiling.needsSeamPass ? p.overlapsDir() : p.tilesDir()}) {
    fs::create_directories(sub, ec);
    if (ec) return Error("--out " + p.dir.string() + ": cannot create " + sub.string() + ": " + ec.message());
  }
  auto dropped = dropStaleJoblogs(p);
  if (!dropped) return std::move(dropped).error();
  if (*dropped)
    std::cerr << "plan: the jobs differ from the earlier plan's: its joblogs are dropped (run-parallel.sh runs every "
                 "job; --if-changed skips the tiles that are current)\n";
  OROGEN_TRY(writeText(p.projectFile(), p.projectText));
  OROGEN_TRY(writeText(p.dir / "jobs.txt", lines(p.pass1, false) + lines(p.pass2, false)));
  OROGEN_TRY(writeText(p.dir / "jobs_pass1.txt", lines(p.pass1, false)));
  OROGEN_TRY(writeText(p.dir / "outputs_pass1.txt", lines(p.pass1, true)));
  if (!p.pass2.empty()) {
    OROGEN_TRY(writeText(p.dir / "jobs_pass2.txt", lines(p.pass2, false)));
    OROGEN_TRY(writeText(p.dir / "outputs_pass2.txt", lines(p.pass2, true)));
  }
  if (p.recordsRanges()) OROGEN_TRY(writeText(p.rangesFile(), p.rangesText));
  OROGEN_TRY(writeText(p.dir / "tiles.json", plan.dump(2) + "\n"));
  switch (p.runner) {
    case Runner::Parallel: OROGEN_TRY(writeText(p.dir / "run-parallel.sh", parallelScript(p), true)); break;
    case Runner::Slurm:
      OROGEN_TRY(writeText(p.dir / "run-slurm.sbatch", slurmBatch(p), true));
      OROGEN_TRY(writeText(p.dir / "submit-slurm.sh", slurmSubmit(p), true));
      break;
    case Runner::K8s:
      OROGEN_TRY(writeText(p.dir / "job.yaml", k8sJob(p, 1)));
      if (p.tiling.needsSeamPass) OROGEN_TRY(writeText(p.dir / "job-seam.yaml", k8sJob(p, 2)));
      OROGEN_TRY(writeText(p.dir / "submit-k8s.sh", k8sSubmit(p), true));
      break;
  }
  return {};
}

// The executable the jobs run: --orogen, else this one (a cluster shares its file system).
std::string selfPath() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("orogen") : self.string();
}

bool nameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}
bool validName(const std::string& n) { return !n.empty() && n.size() <= 64 && std::all_of(n.begin(), n.end(), nameChar); }

std::string defaultName(const PlanArgs& a) {
  std::string n = !a.doc.project.empty() ? fs::path(a.doc.project).stem().string()
                  : !a.doc.preset.empty() ? a.doc.preset
                                          : std::string("world");
  for (char& c : n)
    if (!nameChar(c)) c = '_';
  return validName(n) ? n : std::string("world");
}

int run(const PlanArgs& a) {
  Plan p;
  if (a.runner == "parallel") p.runner = Runner::Parallel;
  else if (a.runner == "slurm") p.runner = Runner::Slurm;
  else if (a.runner == "k8s") p.runner = Runner::K8s;
  else return reportError(Error::usage("--runner " + a.runner + ": must be parallel, slurm or k8s"));
  if (a.format != "tif" && a.format != "png" && a.format != "r16" && a.format != "exr")
    return reportError(Error::usage("--format " + a.format + ": must be tif, png, r16 or exr"));
  p.format = a.format;
  p.name = a.name.empty() ? defaultName(a) : a.name;
  if (!validName(p.name))
    return reportError(Error::usage("--name " + a.name + ": letters, digits, '_' and '-' only (at most 64)"));
  if (a.overlap < 0)
    return reportError(Error::usage("--overlap " + std::to_string(a.overlap) + ": must be 0 (the default) or more"));
  auto tiles = parseIntPair("--tiles", a.tiles, "N,M (tiles across and down, e.g. 4,4)");
  if (!tiles) return reportError(tiles.error());
  auto loaded = buildDocument(a.doc);
  if (!loaded) return reportError(loaded.error());
  const Document& doc = loaded->document;
  auto grid = makeTileGrid(doc.terrain, tiles->first, tiles->second, a.tileSize);
  if (!grid) return reportError(grid.error());
  auto tiling = planTiling(doc, *grid, a.overlap);
  if (!tiling) return reportError(tiling.error());
  if (!a.tileNaming.empty()) {
    auto e = io::parseTileEngine(a.tileNaming);
    if (!e) return reportError(e.error());
    p.engine = *e;
    if (auto st = io::checkEnginePack(p.engine, *grid, doc.terrain); !st) return reportError(st.error());
  }
  p.grid = *grid;
  p.tiling = *tiling;
  p.tileSize = a.tileSize;
  p.overlapArg = a.overlap;
  p.threads = loaded->threads;
  p.orogen = a.orogen.empty() ? selfPath() : a.orogen;
  std::error_code ec;
  p.dir = fs::absolute(a.out, ec).lexically_normal();
  if (ec) return reportError(Error::usage("--out " + a.out + ": " + ec.message()));
  if (!p.dir.has_filename() && p.dir != p.dir.root_path()) p.dir = p.dir.parent_path();  // "a/b/" -> "a/b"
  p.projectText = io::projectToXml(doc, loaded->view ? &*loaded->view : nullptr);
  p.textHash = io::xxh64(p.projectText);
  if (auto key = contentKey(doc)) p.contentKey = *key;
  else return reportError(key.error());
  if (auto st = makeJobs(p, doc); !st) return reportError(st.error());

  if (!a.tile.empty()) {  // one tile's commands, for re-running it alone
    auto t = parseIntPair("--tile", a.tile, "I,J (a tile of the plan, from 0,0)");
    if (!t) return reportError(t.error());
    if (auto r = tileRect(p.grid, t->first, t->second); !r) return reportError(r.error());
    const std::size_t k = std::size_t(t->second) * std::size_t(p.grid.tilesX) + std::size_t(t->first);
    std::cout << p.pass1[k].command << "\n";
    if (!p.pass2.empty()) std::cout << p.pass2[k].command << "\n";
    return 0;
  }
  Json plan = planJson(p);
  if (auto st = checkOutFolder(p, plan, a.out); !st) return reportError(st.error());
  printWarnings(*loaded);
  if (auto st = recordRanges(p, doc, plan); !st) return reportError(st.error());
  if (auto st = writePlan(p, plan); !st) return reportError(st.error());
  const std::size_t jobs = p.pass1.size() + p.pass2.size();
  std::cerr << "plan: " << p.grid.tilesX << "x" << p.grid.tilesY << " tiles of a " << p.grid.worldWidth << "x"
            << p.grid.worldHeight << " world, " << jobs << " jobs" << (p.pass2.empty() ? "" : " (tiles, then the seam pass)")
            << ", up to " << p.requestMiB() << " MiB each; written to " << p.dir.string() << "\n";
  return 0;
}

}  // namespace

Subcommand addPlanCommand(CLI::App& root) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = root.add_subcommand(
      "plan", "Write the jobs of a tiled world for GNU parallel, Slurm or Kubernetes (see docs/tiles.md)");
  addDocumentOptions(*cmd, args->doc);
  cmd->add_option("--tiles", args->tiles, "N,M: tiles across (west to east) and down (north to south)")->required();
  cmd->add_option("--out", args->out, "DIR: the plan folder (new, empty, or an earlier plan of this document)")
      ->required();
  cmd->add_option("--runner", args->runner, "parallel (GNU parallel), slurm (sbatch job arrays) or k8s (Indexed Job)")
      ->required();
  cmd->add_option("--tile-size", args->tileSize,
                  "S: samples on a side of every tile (the world is N*(S-1)+1 by M*(S-1)+1); default: the "
                  "document's size is the world's");
  cmd->add_option("--name", args->name, "NAME: tile files DIR/tiles/NAME_I_J.EXT (default: the project's name)");
  cmd->add_option("--format", args->format, "Tile files: tif (GeoTIFF, default), png, r16 or exr");
  cmd->add_option("--tile-naming", args->tileNaming,
                  "unreal, unity or godot: the tiles named, sized and encoded as that engine's tiled import expects, "
                  "with DIR/tiles/NAME.pack.json (replaces --format; docs/engine-tiles.md)");
  cmd->add_option("--overlap", args->overlap, "K: overlap samples of the seam pass (default: the global nodes' reach, e.g. a droplet's lifetime; "
                  "required for nodes without a bounded reach such as stream-power, whose tiles are then approximate)");
  cmd->add_option("--orogen", args->orogen, "PATH: the orogen the jobs run (default: this one)");
  cmd->add_option("--tile", args->tile, "I,J: print that tile's job commands (to re-run it alone); writes nothing");
  return {cmd, [args]() -> int { return run(*args); }};
}

}  // namespace orogen::app
