// Shared parts of the noise generator nodes (perlin, fbm, ridged, inverse-ridged): parameter specs that
// several of them use and the row-parallel driver around noise::fractalRow().
#pragma once

#include "core/node.hpp"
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

// Reads the parameters present in ctx.params (frequency, amplitude, elevation, offset_x, offset_y and,
// if present, octaves, lacunarity, persistence, offset, sharpness) into settings of the given kind.
noise::FractalSettings fractalSettings(const NodeRunContext& ctx, noise::FractalKind kind);

// Fills `out` row by row in parallel. Returns Error::cancelled() if cancelled.
Status runFractal(const NodeRunContext& ctx, const noise::FractalSettings& s, Heightmap& out);

}  // namespace orogen::nodes
