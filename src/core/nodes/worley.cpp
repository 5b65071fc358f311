// Worley (cellular) noise: distance to the nearest (F1) or second-nearest (F2) jittered feature point, or
// F2 - F1 (ridge lines along the cell borders). SIMD: toolbox_noise_simd.cpp.
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/fractal_node.hpp"
#include "core/nodes/toolbox_noise.hpp"
#include "core/nodes/toolbox_params.hpp"
#include "core/nodes/toolbox_util.hpp"

namespace orogen::nodes {

const NodeType& worleyNode() {
  static const auto type = [] {
    NodeTypeBuilder b("worley", "Worley (cellular)", NodeCategory::Generator,
                      "Distance to scattered feature points: cells (F1), pillows (F2) or crest lines along cell borders (F2-F1)");
    toolbox::NoiseParams p;
    p.basis = toolbox::Basis::Worley;
    p.value = b.enumParam<toolbox::CellValue>(
        "value", "Value", {"f1", "f2", "f2_minus_f1"}, 0,
        "f1: distance to the nearest point; f2: to the second nearest; f2_minus_f1: ridges on borders");
    p.metric = b.enumParam<toolbox::Metric>("metric", "Distance", {"euclidean", "manhattan", "chebyshev"}, 0,
                                            "How distance is measured: round, diamond or square cells");
    p.cellSize =
        b.param("cell_size", "Cell size", 1.0, 100000.0, 500.0, "m", "Size of one lattice cell (one point each)");
    p.jitter = b.spec<float>(
        floatParam("jitter", "Jitter", 0.0, 1.0, 1.0, "", "How far points stray from their cell's centre (0 = grid)"));
    p.octaves = b.spec<int>(octavesParam(1));
    p.lacunarity = b.spec<double>(lacunarityParam());
    p.persistence = b.spec<double>(persistenceParam());
    p.amplitude = b.spec<double>(amplitudeParam(1.0));
    p.elevation = b.spec<double>(elevationParam(0.0));
    p.warp = b.spec<double>(toolbox::warpParam());
    p.warpFrequency = b.spec<double>(toolbox::warpFrequencyParam());
    p.offsetX = b.spec<double>(offsetXParam());
    p.offsetY = b.spec<double>(offsetYParam());
    b.seed();
    b.notes("One feature point per square cell of `cell_size` metres, at the cell centre moved by up to ±`jitter`/2 "
            "cells (seeded hash). The 3×3 cells around a sample are searched (exact for F1; F2 can miss a point "
            "two cells away when jitter is high, as in most cellular noise). Distances are in cells, scaled so "
            "the usual range fills [0, 1] (F1 ×1, F2 ×0.75, F2-F1 ×1; Manhattan ×0.7) and clamped to 1. "
            "Octaves sum finer layers (cell size / `lacunarity`^k, weight `persistence`^k) and divide by the "
            "weights. Output = `elevation` + `amplitude` × value, so with the defaults F1 is exactly 0 at the "
            "feature points.");
    b.reach(Reach::Local);
    b.run([=](const NodeRun& r) { return toolbox::runNoise(r.context(), toolbox::noiseSettings(r, p), r.height()); });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
