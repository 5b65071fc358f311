// Image layers: the `sculpt` and `paint` nodes' `layer` parameter (docs/sculpting.md, "Images: bake and load").
//
// A layer is a 0..1 image spanning the whole terrain, corner sample to corner sample, read through the image
// node's loader (core/image_source.hpp: any format it reads; 16-bit PNG and EXR are what the bakes write).
// Its values are the file's samples as the loader gives them: integer formats 0..1 over their full range
// (v / 65535), float formats (EXR, float TIFF) as stored; values outside 0..1 clamp to it. The paint node's
// mask starts at the layer; the sculpt node adds (v - 0.5) * 2 * layer_scale metres to its input. A layer is a
// per-sample lookup in world space (each sample reads the image at its world position, bilinearly), so it is
// local on tiles and a window reads exactly what the whole world has there.
//
// The bakes are the nodes' ports: `orogen generate --export NODE:mask=FILE.png` (paint) and
// `--export NODE:delta=FILE.png` (sculpt: (out - in) / (2 * layer_scale) + 0.5, clamped to 0..1).
#pragma once

#include <string>
#include <string_view>

#include "core/error.hpp"
#include "core/heightmap.hpp"

namespace orogen::sculpt {

// Loads `file` (relative to baseDir: Document::baseDir) through the registered image loader, its samples
// clamped to 0..1. Errors (a missing, unreadable or damaged file, one with a non-finite sample, no loader)
// name the file and the `layer` parameter; the evaluator adds the node.
Result<Heightmap> loadLayer(const std::string& file, std::string_view baseDir);

// Row y of `map` (a window's place in its world included) read from `layer`: out[x] for x in [0, map.width()),
// bilinear over the world corner to corner. A layer of the world's size is read sample for sample (exact).
void layerRow(const Heightmap& layer, const Heightmap& map, int y, float* out);

}  // namespace orogen::sculpt
