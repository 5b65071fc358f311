// orogen verify FILE: recompute an export's heights from the document its sidecar records and check that the
// file still holds exactly those samples (docs/export.md, "Verifying exports").
//
//   exit 0: "ok: FILE matches its document (samples xxh64 HASH, N samples)"
//   exit 1: the file was changed after export (its samples no longer hash to the recorded hash), the
//           sidecar's document was edited, or the document now gives other heights (how many samples differ
//           and by how much); also a file that no longer decodes
//   exit 2: no such file, no sidecar, a sidecar without hashes (older Orogen) or without a document, a
//           malformed sidecar (FILE:LINE), a mesh, normal or colour map
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "app/commands.hpp"
#include "app/tile_jobs.hpp"
#include "app/document_args.hpp"
#include "app/export_sidecar.hpp"
#include "core/evaluator.hpp"
#include "core/parallel.hpp"
#include "io/export.hpp"
#include "io/project.hpp"
#include "io/sample_hash.hpp"

namespace orogen::app {
namespace fs = std::filesystem;
namespace {

using Json = nlohmann::json;

struct VerifyArgs {
  std::string file;
  bool json = false;
  int threads = 0;
};

struct Difference {
  std::size_t count = 0;
  double maxUnits = 0.0;
};

Difference differ(const io::EncodedSamples& a, const io::EncodedSamples& b) {
  Difference d;
  const std::size_t bytes = io::sampleBytes(a.type);
  for (std::size_t i = 0; i < a.count(); ++i) {
    if (std::memcmp(a.bytes.data() + i * bytes, b.bytes.data() + i * bytes, bytes) == 0) continue;
    ++d.count;
    const double diff = std::abs(a.value(i) - b.value(i));
    d.maxUnits = std::max(d.maxUnits, std::isfinite(diff) ? diff : INFINITY);
  }
  return d;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

int run(const VerifyArgs& a) {
  if (auto st = checkThreads(a.threads); !st) return reportError(st.error());
  const fs::path file(a.file);
  auto format = io::exportFormatFor(file);
  if (!format) return reportError(format.error());
  if (io::isMeshFormat(*format))
    return reportError(Error::usage(file.string() +
                                    ": a mesh: orogen verify checks heightmaps and node masks "
                                    "(.png .tif .exr .r16 .raw .asc) only"));
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return reportError(Error::usage(file.string() + ": no such file"));
  auto sidecar = readSidecar(file);
  if (!sidecar) return reportError(sidecar.error());
  auto rec = readRecord(*sidecar, file, *format);
  if (!rec) return reportError(rec.error());
  const Recorded& r = *rec;
  if (r.tile && r.tilePass != "single")
    return reportError(Error::usage(file.string() + ": a tile blended by the seam pass: verify it by running the plan's "
                                    "passes again (orogen verify re-runs single-pass tiles only)"));
  const std::string name = file.string();

  // 1. The file as it is now.
  std::size_t notIntegral = 0;
  auto stored = readFileSamples(file, r, notIntegral);
  if (!stored)
    return reportError(Error("changed after export: it no longer reads as the " + std::to_string(r.width) +
                             "x" + std::to_string(r.height) + " " + r.format + " its sidecar describes (" +
                             stored.error().describe() + ")")
                           .inFile(name));
  if (stored->width != r.width || stored->height != r.height)
    return reportError(Error("changed after export: it is " + std::to_string(stored->width) + "x" +
                             std::to_string(stored->height) + ", its sidecar says " +
                             std::to_string(r.width) + "x" + std::to_string(r.height))
                           .inFile(name));
  const std::uint64_t fileHash = io::sampleHash(*stored);

  // 2. The heights its document gives now, encoded as the export encoded them.
  auto project = io::parseProject(r.project, sidecar->path.string() + " (document)");
  if (!project) return reportError(Error(project.error().describe()));
  Document doc = std::move(project->document);
  const fs::path sideDir = sidecar->path.has_parent_path() ? sidecar->path.parent_path() : fs::path(".");
  doc.baseDir = !r.baseDir.empty() && fs::is_directory(r.baseDir, ec) ? r.baseDir : sideDir.string();
  const std::uint64_t textHash = io::xxh64(r.project);
  std::optional<TileJob> tile;
  if (r.tile) {
    std::vector<PortRef> source;  // an exported port: the plan covers what it reads (its halo), as generate's did
    if (!r.source.empty())
      if (auto ref = doc.findOutput(r.source)) source.push_back(*ref);
    auto job = prepareTileJob(*r.tile, doc, source);
    if (!job) return reportError(Error("its tile does not evaluate: " + job.error().describe()).inFile(name));
    tile = std::move(*job);
  }
  const auto key = tile ? Result<std::uint64_t>(tile->contentKey) : contentKey(doc, doc.terrain.width, doc.terrain.height);
  EvalOptions eo;
  eo.threads = a.threads;
  if (!r.source.empty()) {
    auto ref = doc.findOutput(r.source);
    if (!ref)
      return reportError(
          Error("its document has no output " + r.source + ": " + ref.error().message()).inFile(name));
    eo.outputs.push_back(*ref);
  }
  auto result = tile ? evaluateTileJob(*tile, eo) : evaluate(doc, eo);
  if (!result)
    return reportError(Error("its document does not evaluate: " + result.error().describe()).inFile(name));
  if (tile) {  // the tile out of its window
    result->heightmap = std::make_shared<const Heightmap>(cropTo(*result->heightmap, tile->rect));
    for (auto& m : result->outputs) m = std::make_shared<const Heightmap>(cropTo(*m, tile->rect));
  }
  const Heightmap& map = !r.source.empty() ? *result->outputs.front() : *result->heightmap;
  RowRunner rows(a.threads);
  auto fresh = io::encodeHeightSamples(map, *format, r.options, &rows);
  if (!fresh) return reportError(Error(fresh.error().describe()).inFile(name));
  const std::uint64_t freshHash = io::sampleHash(*fresh);
  const bool sameSize = fresh->width == stored->width && fresh->height == stored->height;
  const Difference diff = sameSize ? differ(*fresh, *stored) : Difference{stored->count(), INFINITY};

  // An input file that is not as it was at export explains a difference better than any key.
  const std::string inputChange = r.inputs ? changedInput(*r.inputs, io::exportInputs(doc)) : std::string();
  const bool fileOk = fileHash == r.samplesHash;
  const bool textOk = textHash == r.textHash;
  const bool freshOk = freshHash == r.samplesHash;
  const bool ok = fileOk && textOk && freshOk;
  const bool isFloat = r.type == io::SampleType::Float32;
  const double perUnit =
      isFloat ? 1.0 : (fresh->metresPerUnit > 0.0 ? fresh->metresPerUnit : r.metresPerValue);
  const std::string unit = r.kind == "mask" ? " (mask 0..1)" : " m";
  const auto howMuch = [&] {
    if (!sameSize)
      return "it gives " + std::to_string(fresh->width) + "x" + std::to_string(fresh->height) +
             " samples, the file has " + std::to_string(stored->width) + "x" + std::to_string(stored->height);
    if (diff.count == 0) return std::string("the heights it gives match the file's samples");
    std::string s =
        std::to_string(diff.count) + " of " + std::to_string(stored->count()) + " samples differ, by up to ";
    if (isFloat) return s + number(diff.maxUnits) + unit;
    return s + number(diff.maxUnits) + (diff.maxUnits == 1.0 ? " file unit (" : " file units (") +
           number(diff.maxUnits * perUnit) + unit + ")";
  };

  if (a.json) {
    nlohmann::ordered_json j;
    j["file"] = name;
    j["ok"] = ok;
    j["algorithm"] = io::kSampleHashAlgorithm;
    j["recorded_samples_hash"] = io::hashHex(r.samplesHash);
    j["file_samples_hash"] = io::hashHex(fileHash);
    j["recomputed_samples_hash"] = io::hashHex(freshHash);
    j["document_text_matches"] = textOk;
    j["content_key_matches"] = key && *key == r.contentKey;
    j["changed_input"] = inputChange.empty() ? Json(nullptr) : Json(inputChange);
    j["samples"] = stored->count();
    j["differing_samples"] = diff.count;
    j["max_difference_file_units"] = std::isfinite(diff.maxUnits) ? Json(diff.maxUnits) : Json(nullptr);
    j["max_difference_m"] =
        std::isfinite(diff.maxUnits) && r.kind != "mask" ? Json(diff.maxUnits * perUnit) : Json(nullptr);
    std::cout << j.dump() << std::endl;
  }
  if (!fileOk) {
    std::cerr << "error: " << name << ": changed after export: its samples hash to " << io::hashHex(fileHash)
              << ", its sidecar recorded " << io::hashHex(r.samplesHash)
              << " (against its document: " << howMuch() << ")"
              << (notIntegral ? "; " + std::to_string(notIntegral) + " samples are not " +
                                    std::string(io::sampleTypeName(r.type)) + " values"
                              : std::string())
              << "\n";
    return 1;
  }
  if (!textOk) {
    std::cerr << "error: " << sidecar->path.string() << ": its document was changed after export (text xxh64 "
              << io::hashHex(textHash) << ", recorded " << io::hashHex(r.textHash) << "): " << howMuch()
              << "\n";
    return 1;
  }
  if (!freshOk) {
    std::cerr << "error: " << name << ": the heights its document gives differ from the export: " << howMuch()
              << " (samples xxh64 " << io::hashHex(freshHash) << ", recorded " << io::hashHex(r.samplesHash)
              << ")"
              << (!inputChange.empty() ? "; " + inputChange
                  : key && *key != r.contentKey
                      ? std::string("; the document's content key changed too (this Orogen reads it differently)")
                      : std::string())
              << "\n";
    return 1;
  }
  if (!a.json)
    std::cout << "ok: " << name << " matches its document (samples " << io::kSampleHashAlgorithm << " "
              << io::hashHex(r.samplesHash) << ", " << stored->count() << " samples)\n";
  return 0;
}

}  // namespace

Subcommand addVerifyCommand(CLI::App& root) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* cmd = root.add_subcommand("verify",
                                      "Check an exported heightmap against the document its sidecar records: "
                                      "recompute the heights and compare "
                                      "the samples (exit 0 match, 1 differ; see docs/export.md)");
  cmd->add_option("file", args->file,
                  "An exported heightmap or mask (.png .tif .exr .r16 .raw .asc) with its FILE.json")
      ->required();
  cmd->add_flag("--json", args->json, "Print one JSON object with the hashes and differences on stdout");
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)");
  return {cmd, [args]() -> int { return run(*args); }};
}

}  // namespace orogen::app
