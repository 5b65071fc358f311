// Shared parts of the noise generator nodes (perlin, fbm, ridged, inverse-ridged): parameter specs that
// several of them use and the row-parallel driver around noise::fractalRow().
#pragma once

#include "core/node.hpp"
#include "core/node_builder.hpp"
#include "core/noise/fractal.hpp"

namespace orogen::nodes {

ParamSpec frequencyParam(double def);
ParamSpec amplitudeParam(double def);
ParamSpec elevationParam(double def);
ParamSpec offsetXParam();
ParamSpec offsetYParam();
ParamSpec octavesParam(int def);
ParamSpec lacunarityParam();
ParamSpec persistenceParam();
ParamSpec ridgeOffsetParam();
ParamSpec sharpnessParam();

// The parameters of a fractal node, as its builder declared them (index -1: the type has none; the
// FractalSettings default then applies). The amplitude varies per sample: a map may drive it.
struct FractalParams {
  noise::FractalKind kind = noise::FractalKind::Fbm;
  ParamHandle<double> frequency, elevation, offsetX, offsetY, lacunarity, persistence, ridgeOffset, sharpness;
  ParamHandle<int> octaves;
  FieldHandle amplitude;
};

// Fills the node's height row by row in parallel, each row's amplitude from its field. Error::cancelled() if
// cancelled.
Status runFractal(const NodeRun& r, const FractalParams& f);

}  // namespace orogen::nodes
