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
#include "core/evaluator.hpp"
#include "core/parallel.hpp"
#include "io/export.hpp"
#include "io/file_util.hpp"
#include "io/image_import.hpp"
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

int lineAt(const std::string& text, std::size_t byte) {
  int line = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

// The sidecar's text and its parsed JSON; field() names what is wrong with FILE:LINE.
struct Sidecar {
  fs::path path;
  std::string text;
  Json json;

  // The line of `"key":` in the text (the first one), for messages; 0 if absent.
  int lineOf(std::string_view key) const {
    const std::size_t at = text.find("\"" + std::string(key) + "\"");
    return at == std::string::npos ? 0 : lineAt(text, at);
  }
  Error malformed(const std::string& what, std::string_view key) const {
    return Error::usage("malformed sidecar: " + what).inFile(path.string(), lineOf(key));
  }
  // json[group][key] (group empty: top level), of the JSON type `isType` checks.
  template <class Check>
  Result<const Json*> field(std::string_view group, std::string_view key, Check isType,
                            const char* typeName) const {
    const Json* parent = &json;
    if (!group.empty()) {
      auto g = json.find(std::string(group));
      if (g == json.end() || !g->is_object())
        return malformed("'" + std::string(group) + "' is missing or not an object", group);
      parent = &*g;
    }
    const std::string name = group.empty() ? std::string(key) : std::string(group) + "." + std::string(key);
    auto f = parent->find(std::string(key));
    if (f == parent->end()) return malformed("'" + name + "' is missing", group.empty() ? key : group);
    if (!isType(*f)) return malformed("'" + name + "' must be " + typeName, key);
    return &*f;
  }
  Result<std::string> string(std::string_view group, std::string_view key) const {
    auto f = field(
        group, key, [](const Json& v) { return v.is_string(); }, "a string");
    if (!f) return std::move(f).error();
    return (*f)->get<std::string>();
  }
  Result<bool> boolean(std::string_view group, std::string_view key) const {
    auto f = field(
        group, key, [](const Json& v) { return v.is_boolean(); }, "true or false");
    if (!f) return std::move(f).error();
    return (*f)->get<bool>();
  }
  Result<long long> integer(std::string_view group, std::string_view key) const {
    auto f = field(
        group, key, [](const Json& v) { return v.is_number_integer(); }, "a whole number");
    if (!f) return std::move(f).error();
    return (*f)->get<long long>();
  }
  Result<double> number(std::string_view group, std::string_view key) const {
    auto f = field(
        group, key, [](const Json& v) { return v.is_number(); }, "a number");
    if (!f) return std::move(f).error();
    return (*f)->get<double>();
  }
  Result<std::uint64_t> hash(std::string_view group, std::string_view key) const {
    auto s = string(group, key);
    if (!s) return std::move(s).error();
    std::uint64_t h = 0;
    if (!io::parseHashHex(*s, h))
      return malformed("'" + std::string(group) + "." + std::string(key) + "' must be 16 hex digits", key);
    return h;
  }
};

Result<Sidecar> readSidecar(const fs::path& file) {
  Sidecar s;
  s.path = io::sidecarPath(file);
  std::error_code ec;
  if (!fs::is_regular_file(s.path, ec))
    return Error::usage(
        file.string() + ": no sidecar " + s.path.filename().string() +
        " beside it (orogen generate writes one unless --no-sidecar): nothing to verify against");
  auto text = io::readFileBytes(s.path, std::uintmax_t(256) << 20);
  if (!text) return std::move(text).error().withKind(Error::Kind::Usage);
  s.text = std::move(text).value();
  try {
    s.json = Json::parse(s.text);
  } catch (const Json::parse_error& e) {
    std::string what = e.what();
    if (const auto colon = what.rfind(": "); colon != std::string::npos) what = what.substr(colon + 2);
    return Error::usage("malformed sidecar: " + what)
        .inFile(s.path.string(), lineAt(s.text, e.byte ? e.byte - 1 : 0));
  }
  if (!s.json.is_object())
    return Error::usage("malformed sidecar: not a JSON object").inFile(s.path.string(), 1);
  return s;
}

// What the recorded export options were.
struct Recorded {
  std::string kind, format;
  int width = 0, height = 0;
  io::HeightExportOptions options;
  std::string source;  // empty: the final terrain; else NODE[:PORT]
  io::SampleType type = io::SampleType::UInt16;
  std::uint64_t samplesHash = 0;
  std::uint64_t textHash = 0, contentKey = 0;
  std::string project, baseDir;
  double metresAtZero = 0.0, metresPerValue = 1.0;
  std::optional<TileArgs> tile;  // a tile of a tiled world (generate --tiles): the flags that made it
};

Result<Recorded> readRecord(const Sidecar& s, const fs::path& file, io::ExportFormat format) {
  Recorded r;
  const std::string side = s.path.filename().string();
  auto generator = s.string("", "generator");
  if (!generator) return std::move(generator).error();
  if (*generator != "orogen")
    return s.malformed("generator is '" + *generator + "', not orogen", "generator");
  auto kind = s.string("", "kind");
  if (!kind) return std::move(kind).error();
  r.kind = *kind;
  if (r.kind != "heightmap" && r.kind != "mask")
    return Error::usage(
        file.string() + ": a " + r.kind +
        " export: orogen verify checks heightmaps and node masks (.png .tif .exr .r16 .raw .asc) only");
  auto fmt = s.string("", "format");
  if (!fmt) return std::move(fmt).error();
  if (*fmt != io::exportFormatName(format))
    return Error::usage(file.string() + ": its sidecar describes a " + *fmt + " file, not " +
                        std::string(io::exportFormatName(format)));
  r.format = *fmt;
  if (!s.json.contains("samples"))
    return Error::usage(side +
                        " has no sample hash: written by an Orogen from before `orogen verify` "
                        "(sidecar_version 1); export the file again to verify it");
  if (!s.json.contains("document"))
    return Error::usage(side +
                        " records no document (written by the editor or orogen render --heightmap): "
                        "only files written by `orogen generate` can be recomputed and verified");
  auto w = s.integer("", "width");
  if (!w) return std::move(w).error();
  auto h = s.integer("", "height");
  if (!h) return std::move(h).error();
  if (*w < kMinSize || *w > kMaxSize || *h < kMinSize || *h > kMaxSize)
    return s.malformed("width/height " + std::to_string(*w) + "x" + std::to_string(*h) + " out of range",
                       "width");
  r.width = int(*w);
  r.height = int(*h);

  // null: the document's final terrain; else the --export output NODE or NODE:PORT
  auto source = s.field(
      "export", "source", [](const Json& v) { return v.is_null() || v.is_string(); }, "null or a string");
  if (!source) return std::move(source).error();
  if ((*source)->is_string()) {
    r.source = (*source)->get<std::string>();
    if (r.source.empty()) return s.malformed("'export.source' is empty", "source");
  }
  auto mask = s.boolean("export", "mask");
  if (!mask) return std::move(mask).error();
  auto bits = s.integer("export", "bits");
  if (!bits) return std::move(bits).error();
  auto normalise = s.string("export", "normalise");
  if (!normalise) return std::move(normalise).error();
  if (*normalise != "minmax" && *normalise != "range")
    return s.malformed("'export.normalise' must be minmax or range", "normalise");
  auto flip = s.boolean("export", "flip_y");
  if (!flip) return std::move(flip).error();
  auto big = s.boolean("export", "big_endian");
  if (!big) return std::move(big).error();
  r.options.mask = *mask;
  r.options.bits = int(*bits);
  r.options.normalisation = *normalise == "range" ? io::Normalisation::Range : io::Normalisation::MinMax;
  r.options.flipY = *flip;
  r.options.bigEndian = *big;
  r.options.source = r.source;
  if (auto v = s.number("export", "height_at_value_0_m")) r.metresAtZero = *v;
  if (auto v = s.number("export", "metres_per_value")) r.metresPerValue = *v;

  auto algorithm = s.string("samples", "algorithm");
  if (!algorithm) return std::move(algorithm).error();
  if (*algorithm != io::kSampleHashAlgorithm)
    return s.malformed("'samples.algorithm' is '" + *algorithm + "'; this build knows xxh64", "algorithm");
  auto type = s.string("samples", "type");
  if (!type) return std::move(type).error();
  if (*type == "uint8")
    r.type = io::SampleType::UInt8;
  else if (*type == "uint16")
    r.type = io::SampleType::UInt16;
  else if (*type == "float32")
    r.type = io::SampleType::Float32;
  else
    return s.malformed("'samples.type' must be uint8, uint16 or float32", "type");
  auto hash = s.hash("samples", "hash");
  if (!hash) return std::move(hash).error();
  r.samplesHash = *hash;

  auto project = s.string("document", "project");
  if (!project) return std::move(project).error();
  r.project = *project;
  auto textHash = s.hash("document", "text_hash");
  if (!textHash) return std::move(textHash).error();
  r.textHash = *textHash;
  auto key = s.hash("document", "content_key");
  if (!key) return std::move(key).error();
  r.contentKey = *key;
  if (auto base = s.string("document", "base_dir")) r.baseDir = *base;
  if (s.json.contains("tile")) {
    const auto& t = s.json["tile"];
    try {
      if (t.at("pass") != "single")
        return Error::usage(file.string() + ": a tile blended by the seam pass: verify it by running the plan's "
                            "passes again (orogen verify re-runs single-pass tiles only)");
      TileArgs a;
      a.tiles = std::to_string(int(t.at("tiles").at(0))) + "," + std::to_string(int(t.at("tiles").at(1)));
      a.tile = std::to_string(int(t.at("index").at(0))) + "," + std::to_string(int(t.at("index").at(1)));
      a.tileSize = t.at("tile_size");
      a.rangePassSize = t.at("range_pass_size");
      r.tile = a;
    } catch (const nlohmann::json::exception&) {
      return s.malformed("'tile' must have tiles, index, pass, tile_size and range_pass_size", "tile");
    }
  }
  return r;
}

// The file's samples as stored, through the image importer (io/image_import.hpp).
Result<io::EncodedSamples> readFileSamples(const fs::path& file, const Recorded& r,
                                           std::size_t& notIntegral) {
  ImageLoadRequest req;
  req.path = file.string();
  req.rawWidth = r.width;
  req.rawHeight = r.height;
  req.rawBigEndian = r.options.bigEndian;
  auto map = io::importHeightmap(req);
  if (!map) return std::move(map).error();
  io::EncodedSamples s;
  s.format = r.format;
  s.width = map->width();
  s.height = map->height();
  s.type = r.type;
  s.resize();
  const double maxValue = r.type == io::SampleType::UInt8 ? 255.0 : 65535.0;
  const std::span<const float> v = map->data();
  for (std::size_t i = 0; i < s.count(); ++i) {
    if (r.type == io::SampleType::Float32) {
      s.setValue(i, double(v[i]));
      continue;
    }
    const double u = double(v[i]) * maxValue;
    const double k = std::clamp(std::nearbyint(u), 0.0, maxValue);
    notIntegral += std::abs(u - k) > 0.02;  // the importer's float holds v / max to within 0.004 of v
    s.setValue(i, k);
  }
  return s;
}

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
    auto job = prepareTileJob(*r.tile, doc);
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
              << (key && *key != r.contentKey
                      ? "; the document's content key changed too (this Orogen reads it differently)"
                      : "")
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
