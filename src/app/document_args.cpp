#include "app/document_args.hpp"

#include <CLI/CLI.hpp>

#include <limits.h>
#include <stdlib.h>
#include <unistd.h>

#include <charconv>
#include <filesystem>
#include <iostream>

#include "core/parallel.hpp"
#include "core/terrain_size.hpp"
#include "io/image_import.hpp"
#include "io/presets.hpp"
#include "io/project.hpp"

namespace orogen::app {

void addDocumentOptions(CLI::App& cmd, DocumentArgs& args, bool withThreads) {
  cmd.add_option("project", args.project, "Project file (.xml)");
  cmd.add_option("--preset", args.preset, "Built-in preset (default: " + std::string(io::kDefaultPreset) + ")");
  cmd.add_option("--size", args.size, "N, WxH or an engine preset (unreal-2017, unity-1025, ...)");
  cmd.add_option("--seed", args.seed, "Global seed (0-4294967295)");
  cmd.add_option("--sea-level", args.seaLevel, "Sea level in metres (-100000 to 100000), or none");
  cmd.add_option("--set", args.sets, "NODE.KEY=VALUE (node id or unique name); repeatable")
      ->allow_extra_args(false);
  cmd.add_option("--link", args.links,
                 "NODE.KEY=OTHER[:PORT][,MIN,MAX]: link input KEY of NODE to OTHER's output, or drive a per-sample "
                 "parameter KEY by that map (MIN where it is 0, MAX where it is 1; default: the parameter's minimum "
                 "to its value); an empty OTHER unlinks; after every --set; repeatable")
      ->allow_extra_args(false);
  if (withThreads) cmd.add_option("--threads", args.threads, "Worker threads (default: all cores)");
}

bool hasDocumentChanges(const DocumentArgs& args) {
  return !args.size.empty() || !args.seed.empty() || !args.seaLevel.empty() || !args.sets.empty() ||
         !args.links.empty();
}

Status checkThreads(int threads) {
  if (threads < 0 || threads > kMaxThreads)
    return Error::usage("--threads " + std::to_string(threads) + ": must be between 0 (all cores) and " +
                        std::to_string(kMaxThreads));
  return {};
}

Result<LoadedDocument> buildDocument(const DocumentArgs& args) {
  if (!args.project.empty() && !args.preset.empty())
    return Error::usage("give either a project file or --preset, not both");
  OROGEN_TRY(checkThreads(args.threads));

  LoadedDocument out;
  out.threads = args.threads;
  Result<io::Project> project = Error("");
  std::string baseDir;  // a preset has none: relative paths resolve against the current folder
  if (!args.project.empty()) {
    project = io::loadProject(args.project);
    out.source = args.project;
    baseDir = std::filesystem::path(args.project).parent_path().string();
  } else {
    const std::string name = args.preset.empty() ? std::string(io::kDefaultPreset) : args.preset;
    project = io::loadPreset(name);
    out.source = "preset " + name;
    if (!project && project.error().kind() == Error::Kind::Usage && project.error().context().file.empty())
      return Error::usage("--preset " + project.error().message());
  }
  if (!project) return std::move(project).error();
  out.document = std::move(project->document);
  out.document.baseDir = std::move(baseDir);
  out.view = project->view;
  Document& doc = out.document;

  if (!args.size.empty()) {
    auto size = parseTerrainSize(args.size);
    if (!size) return Error::usage("--size " + size.error().message());
    doc.terrain.width = size->width;
    doc.terrain.height = size->height;
    if (std::string w = engineSizeWarning(*size); !w.empty()) out.warnings.push_back(w);
  }
  if (!args.seed.empty()) {
    std::uint32_t seed = 0;
    const char* b = args.seed.data();
    const char* e = b + args.seed.size();
    auto [p, ec] = std::from_chars(b, e, seed);
    if (ec != std::errc() || p != e) return Error::usage("--seed " + args.seed + ": must be a whole number between 0 and 4294967295");
    doc.terrain.seed = seed;
  }
  if (args.seaLevel == "none") {
    doc.terrain.hasSea = false;
  } else if (!args.seaLevel.empty()) {
    double m = 0.0;
    const char* b = args.seaLevel.data();
    const char* e = b + args.seaLevel.size();
    auto [p, ec] = std::from_chars(b, e, m);
    if (ec != std::errc() || p != e || !(m >= kMinSeaLevelMetres && m <= kMaxSeaLevelMetres))
      return Error::usage("--sea-level " + args.seaLevel + ": must be a number of metres between -100000 and 100000, or none");
    doc.terrain.hasSea = true;
    doc.terrain.seaLevelMetres = m;
  }
  for (const std::string& s : args.sets) {
    Status st = doc.applySetting(s);
    if (!st) {
      Error err = std::move(st.error());
      return Error::usage("--set " + s + ": " + err.describe());
    }
  }
  for (const std::string& s : args.links) {
    Status st = doc.applyLink(s);
    if (!st) {
      Error err = std::move(st.error());
      return Error::usage("--link " + s + ": " + err.describe());
    }
  }
  return out;
}

Status checkWritable(const std::string& flag, const std::string& file) {
  namespace fs = std::filesystem;
  const fs::path p(file);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Error(flag + " " + file + ": folder " + dir.string() + " does not exist");
  if (fs::is_directory(p, ec)) return Error(flag + " " + file + ": is a folder");
  if (p.filename().string().size() > NAME_MAX)
    return Error(flag + " " + file + ": file name too long (at most " + std::to_string(NAME_MAX) + " bytes)");
  // access(W_OK) says yes to root everywhere (/proc too): create and remove a file there instead.
  std::string probe = (dir / ".orogen-write-check-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) return Error(flag + " " + file + ": folder " + dir.string() + " is not writable");
  ::close(fd);
  ::unlink(probe.c_str());
  return {};
}

void addGpuOption(CLI::App& cmd, int& gpu) {
  cmd.add_option("--gpu", gpu, "Vulkan device index (also OROGEN_GPU); default: prefer a discrete GPU")
      ->check(CLI::NonNegativeNumber);
}

void printWarnings(const LoadedDocument& doc) {
  for (const std::string& w : doc.warnings) std::cerr << "warning: " << w << "\n";
}

}  // namespace orogen::app
