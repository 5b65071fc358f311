#include "io/result_cache.hpp"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>
#include <vector>

#include "core/hash.hpp"
#include "io/atomic_file.hpp"
#include "core/evaluator.hpp"

namespace fs = std::filesystem;

namespace orogen::io {

namespace {

constexpr char kMagic[8] = {'O', 'R', 'O', 'G', 'E', 'N', 'R', 'C'};
constexpr std::uint32_t kVersion = 1;

#pragma pack(push, 1)
struct Header {
  char magic[8];
  std::uint32_t version;
  std::uint32_t reserved;
  std::uint64_t key;
  std::int32_t width, height;
  double sizeMetres, maxHeightMetres;
  float min, max;
  double mean, stddev;
  std::uint32_t histogram[HeightStats::kBins];
};
#pragma pack(pop)

std::uint64_t checksum(const char* data, std::size_t n) {
  // FNV-1a over 8-byte words (fast enough for 64 MiB files), then mixed.
  std::uint64_t h = 0xcbf29ce484222325ull;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, data + i, 8);
    h = (h ^ w) * 0x100000001b3ull;
  }
  for (; i < n; ++i) h = (h ^ static_cast<unsigned char>(data[i])) * 0x100000001b3ull;
  return mix64(h);
}

}  // namespace

Result<std::uint64_t> resultCacheKey(const Document& document) {
  auto key = contentKey(document);
  if (!key) return std::move(key).error();
  Hasher h;
  bool images = false;
  for (const Document::InputFile& f : document.inputFiles()) {
    images = true;
    const fs::path p = f.path;  // canonical: one key however the project spells it
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(p, ec);
    const auto mtime = ec ? fs::file_time_type{} : fs::last_write_time(p, ec);
    h.add(std::string_view(p.string()))
        .add(std::uint64_t(ec ? ~0ull : size))
        .add(std::uint64_t(mtime.time_since_epoch().count()));
  }
  if (!images) return *key;  // the evaluator's content key as it is
  return h.add(*key).value();
}

fs::path resultCacheFile(const fs::path& dir, std::uint64_t key) {
  char name[32];
  std::snprintf(name, sizeof name, "%016" PRIx64 ".orc", key);
  return dir / name;
}

Result<std::optional<CachedResult>> readCachedResult(const fs::path& dir, std::uint64_t key) {
  const fs::path file = resultCacheFile(dir, key);
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::optional<CachedResult>{};
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return Error(file.string() + ": cannot open");
  // One read of the whole file (a byte-wise istreambuf_iterator copy took ~50 ms for a 1025² result).
  const std::streamoff length = in.tellg();
  if (length < 0) return Error(file.string() + ": cannot read");
  std::vector<char> bytes(static_cast<std::size_t>(length));
  in.seekg(0);
  if (!in.read(bytes.data(), length)) return Error(file.string() + ": cannot read");
  const auto damaged = [&](const std::string& why) { return Error(file.string() + ": damaged cache file (" + why + ")"); };
  if (bytes.size() < sizeof(Header) + 8) return damaged("too short");
  Header h;
  std::memcpy(&h, bytes.data(), sizeof h);
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0) return damaged("not an Orogen result");
  if (h.version != kVersion) return damaged("version " + std::to_string(h.version));
  if (h.key != key) return damaged("written for another key");
  if (h.width < 2 || h.height < 2 || h.width > 65536 || h.height > 65536) return damaged("bad size");
  const std::size_t samples = std::size_t(h.width) * std::size_t(h.height);
  if (bytes.size() != sizeof(Header) + samples * sizeof(float) + 8) return damaged("wrong length");
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (stored != checksum(bytes.data(), bytes.size() - 8)) return damaged("checksum mismatch");
  CachedResult r;
  r.heightmap = Heightmap(h.width, h.height, WorldExtent{h.sizeMetres, h.maxHeightMetres});
  std::memcpy(r.heightmap.data().data(), bytes.data() + sizeof(Header), samples * sizeof(float));
  r.stats.min = h.min;
  r.stats.max = h.max;
  r.stats.mean = h.mean;
  r.stats.stddev = h.stddev;
  std::copy(std::begin(h.histogram), std::end(h.histogram), r.stats.histogram.begin());
  fs::last_write_time(file, fs::file_time_type::clock::now(), ec);  // used now (trimResultCache)
  return std::optional<CachedResult>(std::move(r));
}

Status writeCachedResult(const fs::path& dir, std::uint64_t key, const Heightmap& map, const HeightStats& stats) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error("--cache " + dir.string() + ": cannot create the folder: " + ec.message());
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.version = kVersion;
  h.key = key;
  h.width = map.width();
  h.height = map.height();
  h.sizeMetres = map.extent().sizeMetres;
  h.maxHeightMetres = map.extent().maxHeightMetres;
  h.min = stats.min;
  h.max = stats.max;
  h.mean = stats.mean;
  h.stddev = stats.stddev;
  std::copy(stats.histogram.begin(), stats.histogram.end(), std::begin(h.histogram));
  std::vector<char> bytes(sizeof h + map.sampleCount() * sizeof(float));
  std::memcpy(bytes.data(), &h, sizeof h);
  std::memcpy(bytes.data() + sizeof h, map.data().data(), map.sampleCount() * sizeof(float));
  const std::uint64_t sum = checksum(bytes.data(), bytes.size());
  return writeFileAtomically(resultCacheFile(dir, key), [&](std::ostream& out) -> Status {
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
    return {};
  }, {.outsideBatch = true});  // a cache entry, not an output of the run: stored at once
}

int trimResultCache(const fs::path& dir, std::uint64_t maxBytes, std::uint64_t keep) {
  struct F {
    fs::path path;
    std::uintmax_t size;
    fs::file_time_type used;
  };
  std::vector<F> files;
  std::uint64_t total = 0;
  std::error_code ec;
  const fs::path kept = resultCacheFile(dir, keep);
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() != ".orc" || !e.is_regular_file(ec)) continue;
    F f{e.path(), e.file_size(ec), e.last_write_time(ec)};
    total += f.size;
    if (f.path != kept) files.push_back(std::move(f));
  }
  std::sort(files.begin(), files.end(), [](const F& a, const F& b) { return a.used < b.used; });
  int removed = 0;
  for (const F& f : files) {
    if (total <= maxBytes) break;
    if (fs::remove(f.path, ec)) {
      total -= f.size;
      ++removed;
    }
  }
  return removed;
}

}  // namespace orogen::io
