#include "core/nodes/fractal_node.hpp"

#include "core/parallel.hpp"

namespace orogen::nodes {

ParamSpec frequencyParam(double def) {
  return floatParam("frequency", "Frequency", 0.01, 200.0, def, "per km",
                    "Base frequency: noise cells per kilometre of world size");
}
ParamSpec amplitudeParam(double def) {
  return floatParam("amplitude", "Amplitude", 0.0, 4.0, def, "× max height",
                    "Height of the noise's full swing (1 = max height)");
}
ParamSpec elevationParam(double def) {
  return floatParam("elevation", "Base height", -2.0, 2.0, def, "× max height",
                    "Height the noise is centred on or starts from (1 = max height)");
}
ParamSpec offsetXParam() {
  return floatParam("offset_x", "Offset X", -1.0e7, 1.0e7, 0.0, "m",
                    "Shifts the sampled window east (metres)");
}
ParamSpec offsetYParam() {
  return floatParam("offset_y", "Offset Y", -1.0e7, 1.0e7, 0.0, "m",
                    "Shifts the sampled window south (metres)");
}
ParamSpec octavesParam(int def) {
  return intParam("octaves", "Octaves", 1, noise::kMaxOctaves, def,
                  "Number of noise layers, each finer than the one before");
}
ParamSpec lacunarityParam() {
  return floatParam("lacunarity", "Lacunarity", 1.0, 4.0, 2.0, "",
                    "Frequency ratio between successive octaves");
}
ParamSpec persistenceParam() {
  return floatParam("persistence", "Persistence", 0.0, 1.0, 0.5, "",
                    "Amplitude ratio between successive octaves (gain)");
}
ParamSpec ridgeOffsetParam() {
  return floatParam("offset", "Ridge offset", 0.5, 1.5, 1.0, "",
                    "Ridge signal is (offset - |noise|)^2: higher values give broader, higher ridges");
}
ParamSpec sharpnessParam() {
  return floatParam("sharpness", "Sharpness", 0.0, 8.0, 2.0, "",
                    "Weights each octave by the previous one (Musgrave's gain): higher = sharper ridges, "
                    "smoother valleys");
}

noise::FractalSettings fractalSettings(const NodeRunContext& ctx, noise::FractalKind kind) {
  const ParamSet& p = ctx.params;
  noise::FractalSettings s;
  s.kind = kind;
  s.frequencyPerKm = p.get("frequency");
  s.amplitude = p.get("amplitude");
  s.elevation = p.get("elevation");
  s.offsetXMetres = p.get("offset_x");
  s.offsetYMetres = p.get("offset_y");
  s.seed = ctx.seed;
  if (p.indexOf("octaves") >= 0) s.octaves = p.getInt("octaves");
  if (p.indexOf("lacunarity") >= 0) s.lacunarity = p.get("lacunarity");
  if (p.indexOf("persistence") >= 0) s.persistence = p.get("persistence");
  if (p.indexOf("offset") >= 0) s.ridgeOffset = p.get("offset");
  if (p.indexOf("sharpness") >= 0) s.ridgeGain = p.get("sharpness");
  return s;
}

Status runFractal(const NodeRunContext& ctx, const noise::FractalSettings& s, Heightmap& out) {
  const double spacing = out.spacingMetres();
  const int w = out.width(), ox = out.originX(), oy = out.originY();
  if (!ctx.rows.forRows(out.height(), [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) noise::fractalRow(s, spacing, oy + y, w, out.row(y), ox);
      }))
    return Error::cancelled();
  return {};
}

}  // namespace orogen::nodes
