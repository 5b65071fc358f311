// An export's sidecar (FILE.json, written by io::exportHeightmap; docs/export.md) read back: its JSON with
// FILE:LINE messages, the export it records (options, sample hash, document) and the file's samples as
// stored. Shared by `orogen verify` (cmd_verify.cpp) and `generate --if-changed` (tile_resume.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "app/tile_jobs.hpp"
#include "core/error.hpp"
#include "io/export.hpp"
#include "io/sample_hash.hpp"

namespace orogen::app {

// The 1-based line of byte `byte` in `text`.
int lineAt(const std::string& text, std::size_t byte);

// The sidecar's text and its parsed JSON; field() names what is wrong with FILE:LINE.
struct Sidecar {
  std::filesystem::path path;
  std::string text;
  nlohmann::json json;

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
  Result<const nlohmann::json*> field(std::string_view group, std::string_view key, Check isType,
                                        const char* typeName) const {
    const nlohmann::json* parent = &json;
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
        group, key, [](const nlohmann::json& v) { return v.is_string(); }, "a string");
    if (!f) return std::move(f).error();
    return (*f)->get<std::string>();
  }
  Result<bool> boolean(std::string_view group, std::string_view key) const {
    auto f = field(
        group, key, [](const nlohmann::json& v) { return v.is_boolean(); }, "true or false");
    if (!f) return std::move(f).error();
    return (*f)->get<bool>();
  }
  Result<long long> integer(std::string_view group, std::string_view key) const {
    auto f = field(
        group, key, [](const nlohmann::json& v) { return v.is_number_integer(); }, "a whole number");
    if (!f) return std::move(f).error();
    return (*f)->get<long long>();
  }
  Result<double> number(std::string_view group, std::string_view key) const {
    auto f = field(
        group, key, [](const nlohmann::json& v) { return v.is_number(); }, "a number");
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

// FILE's sidecar, parsed. Usage errors (exit 2): no sidecar, unreadable, not JSON (FILE.json:LINE).
Result<Sidecar> readSidecar(const std::filesystem::path& file);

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
  std::string tilePass;          // its sidecar's tile.pass: "single", or "seam" (blended by the seam pass)
  std::optional<std::uint64_t> optionsKey;  // export.options_key (io::exportOptionsKey); absent in older sidecars
  std::optional<std::vector<io::ExportDocument::Input>> inputs;  // document.inputs; absent in older sidecars
};

// The first input of `recorded` whose file is not as it was at export (another size or hash, unreadable, or
// no longer read by the document: `now` is exportInputs() of the document as it is), as a sentence for an
// error ("input file /p/dem.png (node 'dem', parameter 'path') changed since the export: ..."); empty when
// every input is as recorded.
std::string changedInput(const std::vector<io::ExportDocument::Input>& recorded,
                         const std::vector<io::ExportDocument::Input>& now);

// What the sidecar records of FILE, an export in `format`. Usage errors for sidecars verify cannot use
// (another kind, no samples hash, no document) and malformed fields (FILE.json:LINE).
Result<Recorded> readRecord(const Sidecar& s, const std::filesystem::path& file, io::ExportFormat format);

// The file's samples as stored, through the image importer (io/image_import.hpp), in the recorded sample
// type; `notIntegral` counts integer samples that did not decode to a whole value.
Result<io::EncodedSamples> readFileSamples(const std::filesystem::path& file, const Recorded& r,
                                           std::size_t& notIntegral);

}  // namespace orogen::app
