#include "core/materials/materials.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <numeric>

#include "core/document.hpp"
#include "core/hash.hpp"
#include "core/parallel.hpp"
#include "core/shading.hpp"

namespace orogen {
namespace {

constexpr float kDegreesPerRadian = 57.29577951308232f;

// 1 inside [lo, hi], soft edges of width `soft` centred on lo and hi.
float band(float lo, float hi, float soft, float x) {
  const float s = std::max(soft, 0.0f) * 0.5f;
  return shaderSmoothstep(lo - s, lo + s, x) * (1.0f - shaderSmoothstep(hi - s, hi + s, x));
}

// Value noise on the integer lattice, 0..1, smoothly interpolated; fbm of four octaves, 0..1.
float lattice(std::uint64_t seed, std::int64_t x, std::int64_t y) {
  const std::uint64_t h = mix64(seed ^ mix64(std::uint64_t(x) * 0x9e3779b97f4a7c15ull ^ std::uint64_t(y)));
  return float(h >> 40) * (1.0f / 16777216.0f);
}
float valueNoise(std::uint64_t seed, double x, double y) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = std::int64_t(fx), iy = std::int64_t(fy);
  float tx = float(x - fx), ty = float(y - fy);
  tx = tx * tx * (3.0f - 2.0f * tx);
  ty = ty * ty * (3.0f - 2.0f * ty);
  const float a = lattice(seed, ix, iy), b = lattice(seed, ix + 1, iy);
  const float c = lattice(seed, ix, iy + 1), d = lattice(seed, ix + 1, iy + 1);
  const float top = a + (b - a) * tx, bottom = c + (d - c) * tx;
  return top + (bottom - top) * ty;
}
float fbm(std::uint64_t seed, double x, double y) {
  float sum = 0.0f, amp = 0.5f, norm = 0.0f;
  for (int o = 0; o < 4; ++o) {
    sum += amp * valueNoise(mix64(seed + std::uint64_t(o)), x, y);
    norm += amp;
    amp *= 0.5f;
    x *= 2.0;
    y *= 2.0;
  }
  return sum / norm;
}

std::uint64_t layerSeed(std::uint64_t seed, std::string_view name, std::uint64_t salt) {
  return Hasher().add(seed).add(name).add(salt).value();
}

// Shortest text that reads back to the same float; whole numbers without an exponent ("100000", not "1e+05").
std::string numberText(float v) {
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e9f) return std::to_string((long long)v);
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Runs fn(y0, y1) over the rows, in parallel; rows are independent, so any thread count gives the same bits.
void eachRow(int threads, int rows, const std::function<void(int, int)>& fn) {
  RowRunner runner(threads);
  runner.forRows(rows, fn);
}

}  // namespace

std::span<const MaterialField> materialFields() {
  using M = MaterialLayer;
  static const MaterialField fields[] = {
      {"tint", "Tint", "amplitude of a low-frequency brightness variation of the colour", 0.0f, 1.0f, &M::tint},
      {"height-min-m", "Height min", "lowest height in metres (same datum as the terrain's max height)", -1e5f, 1e5f,
       &M::heightMinMetres},
      {"height-max-m", "Height max", "highest height in metres", -1e5f, 1e5f, &M::heightMaxMetres},
      {"height-soft-m", "Height soft", "width in metres of the soft edges, centred on min and max", 0.0f, 1e5f,
       &M::heightSoftMetres},
      {"slope-min-deg", "Slope min", "least slope in degrees of the real surface (no view exaggeration)", 0.0f,
       90.0f, &M::slopeMinDegrees},
      {"slope-max-deg", "Slope max", "steepest slope in degrees", 0.0f, 90.0f, &M::slopeMaxDegrees},
      {"slope-soft-deg", "Slope soft", "width in degrees of the soft edges, centred on min and max", 0.0f, 90.0f,
       &M::slopeSoftDegrees},
      {"noise", "Noise", "breakup of the soft edges by fbm noise: 0 none, 1 a hard noisy edge", 0.0f, 1.0f,
       &M::noise},
      {"noise-scale-m", "Noise scale", "size in metres of the noise features (tint: 8 times this)", 0.1f, 1e6f,
       &M::noiseScaleMetres},
      {"opacity", "Opacity", "coverage where every rule holds: 1 covers the layers below fully", 0.0f, 1.0f,
       &M::opacity},
  };
  return fields;
}

float materialFieldDefault(const MaterialField& f) { return MaterialLayer{}.*f.member; }

std::vector<std::string_view> materialAttributeKeys() {
  std::vector<std::string_view> keys = {"name", "colour"};
  for (const MaterialField& f : materialFields()) keys.push_back(f.key);
  keys.push_back("mask");
  keys.push_back("invert-mask");
  return keys;
}

std::vector<std::pair<std::string_view, std::string>> materialAttributes(const MaterialLayer& m) {
  std::vector<std::pair<std::string_view, std::string>> out;
  out.emplace_back("name", m.name);
  out.emplace_back("colour", numberText(m.colour[0]) + " " + numberText(m.colour[1]) + " " + numberText(m.colour[2]));
  for (const MaterialField& f : materialFields())
    if (m.*f.member != materialFieldDefault(f)) out.emplace_back(f.key, numberText(m.*f.member));
  if (!m.mask.empty()) out.emplace_back("mask", m.mask.text());
  if (m.invertMask) out.emplace_back("invert-mask", "true");
  return out;
}

Status setMaterialAttribute(MaterialLayer& m, std::string_view key, std::string_view text) {
  const auto parse = [&](std::string_view t, float& v) {
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return !t.empty() && ec == std::errc() && p == t.data() + t.size() && std::isfinite(v);
  };
  const auto quoted = std::string(key) + "=\"" + std::string(text) + "\"";
  if (key == "name") {
    if (!isValidMaterialName(text))
      return Error::usage(quoted + ": use 1-40 letters, digits, '_' or '-' (it names the splat-map files)");
    m.name = std::string(text);
    return {};
  }
  if (key == "colour") {
    Rgb c{};
    std::size_t pos = 0;
    for (int i = 0; i < 3; ++i) {
      while (pos < text.size() && text[pos] == ' ') ++pos;
      std::size_t end = text.find(' ', pos);
      if (end == std::string_view::npos) end = text.size();
      if (!parse(text.substr(pos, end - pos), c[std::size_t(i)]) || c[std::size_t(i)] < 0.0f || c[std::size_t(i)] > 1.0f)
        return Error::usage(quoted + ": must be three numbers between 0 and 1 (\"R G B\")");
      pos = end;
    }
    while (pos < text.size() && text[pos] == ' ') ++pos;
    if (pos != text.size()) return Error::usage(quoted + ": must be three numbers between 0 and 1 (\"R G B\")");
    m.colour = c;
    return {};
  }
  if (key == "mask") {
    m.mask = PortRef::parse(text);
    return {};
  }
  if (key == "invert-mask") {
    if (text != "true" && text != "false") return Error::usage(quoted + ": must be true or false");
    m.invertMask = text == "true";
    return {};
  }
  for (const MaterialField& f : materialFields()) {
    if (f.key != key) continue;
    float v = 0.0f;
    if (!parse(text, v) || v < f.min || v > f.max)
      return Error::usage(quoted + ": must be a number between " + numberText(f.min) + " and " + numberText(f.max));
    m.*f.member = v;
    return {};
  }
  std::string known;
  for (std::string_view k : materialAttributeKeys()) known += (known.empty() ? "" : ", ") + std::string(k);
  return Error::usage("unknown material attribute '" + std::string(key) + "' (known: " + known + ")");
}

std::string materialFieldsMarkdown() {
  std::string s = "| attribute | allowed | default | meaning |\n| --- | --- | --- | --- |\n";
  const MaterialLayer d;
  s += "| `name` | 1-40 of `A-Z a-z 0-9 _ -`, unique | (required) | the layer's name; part of the splat-map file names |\n";
  s += "| `colour` | three numbers between 0 and 1 (\"R G B\") | `" + numberText(d.colour[0]) + " " + numberText(d.colour[1]) +
       " " + numberText(d.colour[2]) + "` | linear colour (always written) |\n";
  for (const MaterialField& f : materialFields()) {
    std::string allowed = "a number between " + numberText(f.min) + " and " + numberText(f.max);
    if (f.key == "height-max-m") allowed += ", at least `height-min-m`";
    if (f.key == "slope-max-deg") allowed += ", at least `slope-min-deg`";
    s += "| `" + std::string(f.key) + "` | " + allowed + " | `" + numberText(materialFieldDefault(f)) + "` | " +
         std::string(f.help) + " |\n";
  }
  s += "| `mask` | a link `NODE` or `NODE:PORT` to any node's output (by id; a hand-written unique display name is "
       "read and saved as the id) | none | 0..1, multiplies the coverage, e.g. `hydraulic:flow` |\n";
  s += "| `invert-mask` | `true` or `false` | `false` | use 1 - mask |\n";
  return s;
}

bool isValidMaterialName(std::string_view name) {
  if (name.empty() || name.size() > kMaxMaterialNameLength) return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-'))
      return false;
  return true;
}

Status validateMaterials(std::span<const MaterialLayer> layers) {
  if (layers.size() > kMaxMaterialLayers)
    return Error::usage(std::to_string(layers.size()) + " material layers: at most " +
                        std::to_string(kMaxMaterialLayers));
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const MaterialLayer& m = layers[i];
    if (!isValidMaterialName(m.name))
      return Error::usage("material layer " + std::to_string(i + 1) + " name '" + m.name +
                          "' is not valid: use 1-40 letters, digits, '_' or '-' (it names the splat-map files)");
    for (std::size_t j = 0; j < i; ++j)
      if (layers[j].name == m.name) return Error::usage("material layer '" + m.name + "': duplicate name");
    const std::string who = "material layer '" + m.name + "': ";
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(m.colour[std::size_t(c)]) || m.colour[std::size_t(c)] < 0.0f ||
          m.colour[std::size_t(c)] > 1.0f)
        return Error::usage(who + "colour " + numberText(m.colour[0]) + " " + numberText(m.colour[1]) + " " +
                            numberText(m.colour[2]) + ": each of R G B must be between 0 and 1");
    for (const MaterialField& f : materialFields()) {
      const float v = m.*f.member;
      if (!std::isfinite(v) || v < f.min || v > f.max)
        return Error::usage(who + std::string(f.key) + " " + numberText(v) + ": must be between " +
                            numberText(f.min) + " and " + numberText(f.max));
    }
    if (m.heightMinMetres > m.heightMaxMetres)
      return Error::usage(who + "height-min-m " + numberText(m.heightMinMetres) + " is above height-max-m " +
                          numberText(m.heightMaxMetres));
    if (m.slopeMinDegrees > m.slopeMaxDegrees)
      return Error::usage(who + "slope-min-deg " + numberText(m.slopeMinDegrees) + " is above slope-max-deg " +
                          numberText(m.slopeMaxDegrees));
  }
  return {};
}

LayerWeights cropWeights(const LayerWeights& w, int x0, int y0, int width, int height) {
  LayerWeights out;
  out.width = width;
  out.height = height;
  out.layers = w.layers;
  out.weights.resize(std::size_t(width) * std::size_t(height) * std::size_t(w.layers));
  for (int l = 0; l < w.layers; ++l) {
    const std::span<const float> src = w.layer(l);
    float* dst = out.weights.data() + std::size_t(l) * std::size_t(width) * std::size_t(height);
    for (int y = 0; y < height; ++y)
      std::copy_n(src.data() + std::size_t(y0 + y) * std::size_t(w.width) + std::size_t(x0), width,
                  dst + std::size_t(y) * std::size_t(width));
  }
  return out;
}

LayerWeights computeLayerWeights(std::span<const MaterialLayer> layers, const TerrainSettings& terrain,
                                 const Heightmap& height, std::span<const Heightmap* const> masks, int threads) {
  LayerWeights out;
  if (layers.empty() || height.empty()) return out;
  const int w = height.width(), h = height.height();
  const std::size_t n = height.sampleCount();
  const int L = int(layers.size());
  out.width = w;
  out.height = h;
  out.layers = L;
  out.weights.assign(n * std::size_t(L), 0.0f);
  for (std::size_t l = 0; l < masks.size() && l < layers.size(); ++l)
    assert((!masks[l] || (masks[l]->width() == w && masks[l]->height() == h)) &&
           "computeLayerWeights: a mask must have the heightmap's size");
  const float mh = float(terrain.maxHeightMetres);
  const double spacing = height.spacingMetres();
  std::vector<std::uint64_t> seeds(layers.size());
  for (std::size_t l = 0; l < layers.size(); ++l) seeds[l] = layerSeed(terrain.seed, layers[l].name, 1);

  eachRow(threads, h, [&](int y0, int y1) {
    std::vector<float> cover(std::size_t(L), 0.0f);
    for (int y = y0; y < y1; ++y) {
      const int ya = std::max(0, y - 1), yb = std::min(h - 1, y + 1);
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
        const int xa = std::max(0, x - 1), xb = std::min(w - 1, x + 1);
        const float metres = height.at(x, y) * mh;
        const float dx = (height.at(xb, y) - height.at(xa, y)) * mh / float(double(xb - xa) * spacing);
        const float dz = (height.at(x, yb) - height.at(x, ya)) * mh / float(double(yb - ya) * spacing);
        const float slope = std::atan(std::sqrt(dx * dx + dz * dz)) * kDegreesPerRadian;
        for (int l = 1; l < L; ++l) {
          const MaterialLayer& m = layers[std::size_t(l)];
          float r = band(m.heightMinMetres, m.heightMaxMetres, m.heightSoftMetres, metres) *
                    band(m.slopeMinDegrees, m.slopeMaxDegrees, m.slopeSoftDegrees, slope);
          if (std::size_t(l) < masks.size() && masks[std::size_t(l)]) {
            const float v = masks[std::size_t(l)]->data()[i];
            const float k = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
            r *= m.invertMask ? 1.0f - k : k;
          }
          if (m.noise > 0.0f && r > 0.0f && r < 1.0f) {
            const double s = 1.0 / std::max(double(m.noiseScaleMetres), 1e-3);
            // At world positions: a tile's window breaks its edges up as the whole world does.
            const float nv = fbm(seeds[std::size_t(l)], double(height.originX() + x) * spacing * s,
                                 double(height.originY() + y) * spacing * s);
            r = m.noise >= 1.0f ? (r > nv ? 1.0f : 0.0f)
                                : std::clamp((r - m.noise * nv) / (1.0f - m.noise), 0.0f, 1.0f);
          }
          cover[std::size_t(l)] = std::clamp(m.opacity, 0.0f, 1.0f) * r;
        }
        // From the top layer down: each takes its coverage of what the layers above left.
        float left = 1.0f;
        for (int l = L - 1; l >= 1; --l) {
          out.weights[std::size_t(l) * n + i] = cover[std::size_t(l)] * left;
          left *= 1.0f - cover[std::size_t(l)];
        }
        out.weights[i] = left;
      }
    }
  });
  return out;
}

std::vector<float> materialAlbedo(std::span<const MaterialLayer> layers, const TerrainSettings& terrain,
                                  const Heightmap& height, std::span<const Heightmap* const> masks, int threads) {
  if (layers.empty()) return {};
  const LayerWeights w = computeLayerWeights(layers, terrain, height, masks, threads);
  return layerAlbedo(layers, w, terrain.seed, height.spacingMetres(), threads, height.originX(), height.originY());
}

std::vector<float> layerAlbedo(std::span<const MaterialLayer> layers, const LayerWeights& weights,
                               std::uint32_t seed, double spacingMetres, int threads, int originX, int originY) {
  assert(std::size_t(weights.layers) == layers.size() && "layerAlbedo: weights of other layers");
  const int w = weights.width, h = weights.height;
  const std::size_t n = std::size_t(w) * std::size_t(h);
  std::vector<float> rgb(n * 3, 0.0f);
  if (layers.empty()) return rgb;
  std::vector<std::uint64_t> seeds(layers.size());
  for (std::size_t l = 0; l < layers.size(); ++l) seeds[l] = layerSeed(seed, layers[l].name, 2);
  eachRow(threads, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
        float c[3] = {0.0f, 0.0f, 0.0f};
        for (std::size_t l = 0; l < layers.size(); ++l) {
          const float wl = weights.weights[l * n + i];
          if (wl <= 0.0f) continue;
          const MaterialLayer& m = layers[l];
          float f = 1.0f;
          if (m.tint > 0.0f) {
            const double s = 1.0 / (8.0 * std::max(double(m.noiseScaleMetres), 1e-3));
            f = 1.0f + m.tint * (2.0f * fbm(seeds[l], double(x + originX) * spacingMetres * s,
                                            double(y + originY) * spacingMetres * s) - 1.0f);
          }
          for (int k = 0; k < 3; ++k) c[k] += wl * std::clamp(m.colour[std::size_t(k)] * f, 0.0f, 1.0f);
        }
        for (int k = 0; k < 3; ++k) rgb[i * 3 + std::size_t(k)] = std::clamp(c[k], 0.0f, 1.0f);
      }
  });
  return rgb;
}

std::vector<PortRef> materialMaskOutputs(const Document& document) {
  std::vector<PortRef> out;
  for (const MaterialLayer& m : document.materials) {
    if (m.mask.empty()) continue;
    const Node* node = document.findNode(m.mask.node);
    if (node && node->enabled) out.push_back(m.mask);
  }
  return out;
}

std::vector<const Heightmap*> layerMasks(const Document& document,
                                         std::span<const std::shared_ptr<const Heightmap>> outputs,
                                         std::size_t first) {
  std::vector<const Heightmap*> out(document.materials.size(), nullptr);
  std::size_t k = first;
  for (std::size_t l = 0; l < document.materials.size(); ++l) {
    const MaterialLayer& m = document.materials[l];
    if (m.mask.empty()) continue;
    const Node* node = document.findNode(m.mask.node);
    if (!node || !node->enabled) continue;
    if (k < outputs.size()) out[l] = outputs[k].get();
    ++k;
  }
  return out;
}

void quantiseWeights(std::span<const float> weights, std::span<std::uint8_t> out) {
  assert(weights.size() == out.size() && weights.size() <= kMaxMaterialLayers && "quantiseWeights: sizes");
  const std::size_t L = weights.size();
  if (L == 0) return;
  std::array<float, kMaxMaterialLayers> rest{};
  int sum = 0;
  for (std::size_t l = 0; l < L; ++l) {
    const float v = std::clamp(std::isfinite(weights[l]) ? weights[l] : 0.0f, 0.0f, 1.0f) * 255.0f;
    const float f = std::floor(v);
    out[l] = std::uint8_t(f);
    rest[l] = v - f;
    sum += int(f);
  }
  // Hand the missing units to the largest remainders (ties: the earlier layer); weights summing above 1
  // by rounding lose units from the smallest remainders among non-zero layers.
  while (sum < 255) {
    std::size_t best = 0;
    for (std::size_t l = 1; l < L; ++l)
      if (rest[l] > rest[best]) best = l;
    if (out[best] == 255) break;  // cannot happen for weights summing to ~1
    ++out[best];
    rest[best] = -1.0f;
    ++sum;
  }
  while (sum > 255) {
    std::size_t worst = L;
    for (std::size_t l = 0; l < L; ++l)
      if (out[l] > 0 && (worst == L || rest[l] < rest[worst])) worst = l;
    --out[worst];
    rest[worst] = 2.0f;
    --sum;
  }
}

}  // namespace orogen
