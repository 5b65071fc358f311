// Material layers: the document's ordered list of surface materials (sand, grass, rock, snow, ...), each with
// a colour and rules (height, slope, an optional mask from any node port, noise breakup) that say where it
// lies. Layers never change the heightmap: they are not part of any node's cache key. The viewport, the
// colour-map export, the 2D preview and the splat-map export all read the same weights (computeLayerWeights).
// The user-facing guide is docs/materials.md.
//
// Coverage of layer l at a sample (every factor 0..1; ss = smoothstep, a step where its edges coincide):
//   heightRule = ss(min - soft/2, min + soft/2, h) * (1 - ss(max - soft/2, max + soft/2, h))   h in metres
//   slopeRule  = the same with the slope in degrees and slopeSoftDegrees
//   maskRule   = clamp(mask, 0, 1), or 1 - that when invertMask (1 without a mask)
//   r          = heightRule * slopeRule * maskRule
//   breakup    = noise == 0 ? r : clamp((r - noise * n) / (1 - noise)), n = fbm value noise 0..1 at the
//                sample's position / noiseScaleMetres (for noise >= 1: r > n ? 1 : 0); it eats into the soft
//                edge band only: r = 1 stays 1, r = 0 stays 0
//   c_l        = opacity * breakup
// Weights: w_l = c_l * prod_{k>l} (1 - c_k) for l >= 1, and w_0 = prod_{k>0} (1 - c_k) (the first layer is the
// base and takes whatever the others leave), so the weights sum to 1 at every sample.
//
// Every field of a layer is declared once in materialFields() (key, label, range, default): the project
// file's <layer> reader and writer, validateMaterials(), the editor's Materials panel and docs/file-format.md
// use that table.
//
// Thread safety: pure functions; computeLayerWeights and layerAlbedo are parallel over rows and bit-identical
// for any thread count.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/port_ref.hpp"
#include "core/view_settings.hpp"

namespace orogen {

struct TerrainSettings;
class Document;

struct MaterialLayer {
  std::string name;  // unique, a valid file name part: [A-Za-z0-9_-]+, 1..40 chars
  Rgb colour{0.5f, 0.5f, 0.5f};  // linear 0..1
  float tint = 0.0f;             // 0..1: amplitude of a low-frequency colour variation (noise)
  // height rule in metres (same datum as TerrainSettings::maxHeightMetres), soft edges of heightSoftMetres
  float heightMinMetres = -1e5f, heightMaxMetres = 1e5f, heightSoftMetres = 0.0f;
  // slope rule in degrees of the REAL surface (no view exaggeration), soft edges of slopeSoftDegrees
  float slopeMinDegrees = 0.0f, slopeMaxDegrees = 90.0f, slopeSoftDegrees = 0.0f;
  PortRef mask;  // optional: any node output, e.g. "erode:flow", "road:path"; 0..1 multiplies coverage
  bool invertMask = false;
  float noise = 0.0f;  // 0..1: breakup of the layer's edge by value/fbm noise
  float noiseScaleMetres = 50.0f;
  float opacity = 1.0f;  // 0..1
  bool operator==(const MaterialLayer&) const = default;
};

inline constexpr std::size_t kMaxMaterialNameLength = 40;
inline constexpr std::size_t kMaxMaterialLayers = 64;

// One number field of a layer, declared once (see the header comment).
struct MaterialField {
  std::string_view key;    // project file attribute, e.g. "height-min-m"
  std::string_view label;  // editor label
  std::string_view help;   // one line for the panel's tooltip and docs/file-format.md
  float min, max;          // allowed range (validateMaterials, the reader, the panel's Ctrl+click)
  float MaterialLayer::*member;
};
std::span<const MaterialField> materialFields();
// The default value of a field (a default-constructed MaterialLayer's).
float materialFieldDefault(const MaterialField& f);

// The project file's <layer> attributes: every key in file order (name, colour, the fields, mask,
// invert-mask); a layer's attributes as text, only those that differ from the defaults (name and colour
// always); and one attribute set from text (the mask as written: the reader resolves it against the nodes).
// Errors: "opacity=\"2\": must be a number between 0 and 1".
std::vector<std::string_view> materialAttributeKeys();
std::vector<std::pair<std::string_view, std::string>> materialAttributes(const MaterialLayer& layer);
Status setMaterialAttribute(MaterialLayer& layer, std::string_view key, std::string_view text);

// The <layer> attribute table of docs/file-format.md (attribute, allowed, default, meaning), from the field
// table; a test keeps the doc in step (OROGEN_UPDATE_DOCS=1 regenerates it).
std::string materialFieldsMarkdown();

// A name is 1..40 of A-Z a-z 0-9 _ - (it becomes part of the splat-map file names).
bool isValidMaterialName(std::string_view name);
// Checks names (valid, unique), ranges (min <= max, finite, softness >= 0, 0..1 fields) and colours; errors
// name the layer and field and the allowed range, e.g. "material layer 'snow': opacity 1.5: must be between
// 0 and 1". Masks are checked against the nodes by Document::validate().
Status validateMaterials(std::span<const MaterialLayer> layers);

// Per-sample normalised weights of the layers, layer-major: weights[l * width * height + i], i = y * width + x.
struct LayerWeights {
  int width = 0, height = 0, layers = 0;
  std::vector<float> weights;
  std::span<const float> layer(int l) const {
    const std::size_t n = std::size_t(width) * std::size_t(height);
    return std::span<const float>(weights).subspan(std::size_t(l) * n, n);
  }
};

// The weights of `layers` over `height` (normalised; metres = value * terrain.maxHeightMetres; slopes from
// central differences in real metres, one-sided at the edges, sample spacing height.spacingMetres()).
// masks[l]: the evaluated map of layer l's mask, the same size as `height` (null where the layer has none
// or its node is disabled; masks may be shorter than layers). The noise is seeded by terrain.seed and the
// layer's name. threads <= 0: all hardware threads. No layers: an empty result (layers = 0).
LayerWeights computeLayerWeights(std::span<const MaterialLayer> layers, const TerrainSettings& terrain,
                                 const Heightmap& height, std::span<const Heightmap* const> masks,
                                 int threads = 0);

// The weights of the width x height samples from column x0, row y0 of `w` (a tile cut from its window).
LayerWeights cropWeights(const LayerWeights& w, int x0, int y0, int width, int height);

// The albedo (linear RGB 0..1, 3 floats per sample, row-major) of the weights: sum_l w_l * colour_l, each
// layer's colour varied by its tint: colour * (1 + tint * (2 n - 1)), clamped to 0..1, where n is a
// low-frequency fbm (features of 8 * noiseScaleMetres) seeded by `seed` and the layer's name.
// `spacingMetres`: metres between samples (Heightmap::spacingMetres()); `originX`, `originY`: the world sample
// of the weights' first one (Heightmap::originX/Y(): a tile or window), so a tile's tint is the world's there.
std::vector<float> layerAlbedo(std::span<const MaterialLayer> layers, const LayerWeights& weights,
                               std::uint32_t seed, double spacingMetres, int threads = 0, int originX = 0,
                               int originY = 0);

// The albedo of `layers` over `height` in one call: layerAlbedo(layers, computeLayerWeights(...), terrain.seed,
// height.spacingMetres(), threads, height.originX(), height.originY()); empty without layers. What the renderer paints (orogen render, the editor's view).
std::vector<float> materialAlbedo(std::span<const MaterialLayer> layers, const TerrainSettings& terrain,
                                  const Heightmap& height, std::span<const Heightmap* const> masks, int threads = 0);

// The mask ports to evaluate for the document's layers, in layer order: one per layer whose mask is set and
// names an enabled node (append them to EvalOptions::outputs).
std::vector<PortRef> materialMaskOutputs(const Document& document);
// Maps the evaluated outputs back to one pointer per layer (null where a layer has no evaluated mask):
// `outputs` are EvalResult::outputs and `first` the index where materialMaskOutputs(document) was appended.
std::vector<const Heightmap*> layerMasks(const Document& document,
                                         std::span<const std::shared_ptr<const Heightmap>> outputs,
                                         std::size_t first = 0);

// The 8-bit weights of one sample's layers (largest-remainder rounding, ties to the earlier layer): they sum
// to exactly 255. `weights` sum to ~1; `out` has the same size.
void quantiseWeights(std::span<const float> weights, std::span<std::uint8_t> out);

}  // namespace orogen
