#include "app/export_sidecar.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "core/heightmap.hpp"
#include "io/file_util.hpp"
#include "io/image_import.hpp"

namespace orogen::app {
namespace fs = std::filesystem;
using Json = nlohmann::json;

int lineAt(const std::string& text, std::size_t byte) {
  int line = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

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
  if (s.json.contains("export") && s.json["export"].contains("options_key")) {
    auto optionsKey = s.hash("export", "options_key");
    if (!optionsKey) return std::move(optionsKey).error();
    r.optionsKey = *optionsKey;
  }
  if (s.json["document"].contains("inputs")) {
    std::vector<io::ExportDocument::Input> inputs;
    try {
      for (const Json& in : s.json["document"].at("inputs")) {
        io::ExportDocument::Input i{in.at("node"), in.at("parameter"), in.at("path"), std::nullopt};
        std::uint64_t hash = 0;
        if (!in.at("bytes").is_null() && io::parseHashHex(in.at("xxh64").get<std::string>(), hash))
          i.digest = io::FileDigest{in.at("bytes").get<std::uint64_t>(), hash};
        inputs.push_back(std::move(i));
      }
    } catch (const nlohmann::json::exception&) {
      return s.malformed("'document.inputs' must list node, parameter, path, bytes and xxh64", "inputs");
    }
    r.inputs = std::move(inputs);
  }
  if (s.json.contains("tile")) {
    const auto& t = s.json["tile"];
    try {
      r.tilePass = t.at("pass");
      TileArgs a;
      a.tiles = std::to_string(int(t.at("tiles").at(0))) + "," + std::to_string(int(t.at("tiles").at(1)));
      a.tile = std::to_string(int(t.at("index").at(0))) + "," + std::to_string(int(t.at("index").at(1)));
      a.tileSize = t.at("tile_size");
      a.rangePassSize = t.at("range_pass_size");
      // The overlap the tile was made with (0 without a global node): a global node without a bounded reach
      // has no default (core/tiling.hpp), and the window depends on it.
      a.overlap = t.value("overlap", 0);
      r.tile = a;
    } catch (const nlohmann::json::exception&) {
      return s.malformed("'tile' must have tiles, index, pass, tile_size and range_pass_size", "tile");
    }
  }
  return r;
}

std::string changedInput(const std::vector<io::ExportDocument::Input>& recorded,
                         const std::vector<io::ExportDocument::Input>& now) {
  const auto name = [](const io::ExportDocument::Input& in) {
    return "input file " + in.path + " (node '" + in.node + "', parameter '" + in.parameter + "')";
  };
  const auto digest = [](const std::optional<io::FileDigest>& d) {
    return d ? std::to_string(d->bytes) + " bytes, xxh64 " + io::hashHex(d->hash) : std::string("unreadable");
  };
  for (const io::ExportDocument::Input& r : recorded) {
    const auto it = std::find_if(now.begin(), now.end(), [&](const io::ExportDocument::Input& n) {
      return n.node == r.node && n.parameter == r.parameter;
    });
    if (it == now.end()) return name(r) + " is no longer read by the document";
    if (it->path != r.path) return name(r) + " is now " + it->path;
    if (it->digest != r.digest || !r.digest)
      return name(r) + " changed since the export: " + digest(it->digest) + ", recorded " + digest(r.digest);
  }
  for (const io::ExportDocument::Input& n : now)
    if (std::none_of(recorded.begin(), recorded.end(), [&](const io::ExportDocument::Input& r) {
          return n.node == r.node && n.parameter == r.parameter;
        }))
      return name(n) + " was not read at the export";
  return {};
}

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

}  // namespace orogen::app
