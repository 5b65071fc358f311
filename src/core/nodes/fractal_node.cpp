#include "core/nodes/fractal_node.hpp"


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

Status runFractal(const NodeRun& r, const FractalParams& f) {
  noise::FractalSettings s;
  s.kind = f.kind;
  s.frequencyPerKm = r[f.frequency];
  s.elevation = r[f.elevation];
  s.offsetXMetres = r[f.offsetX];
  s.offsetYMetres = r[f.offsetY];
  s.seed = r.seed();
  if (f.octaves.index >= 0) s.octaves = r[f.octaves];
  if (f.lacunarity.index >= 0) s.lacunarity = r[f.lacunarity];
  if (f.persistence.index >= 0) s.persistence = r[f.persistence];
  if (f.ridgeOffset.index >= 0) s.ridgeOffset = r[f.ridgeOffset];
  if (f.sharpness.index >= 0) s.ridgeGain = r[f.sharpness];
  const RowField amplitude = r.field(f.amplitude);
  s.amplitude = amplitude.value();
  Heightmap& out = r.height();
  const double spacing = r.spacing();
  const int w = r.width();
  return r.forEachRow([&](int y) {
    noise::fractalRow(s, spacing, r.worldY(y), w, out.row(y), r.worldX(0), amplitude.varies() ? amplitude.row(y) : nullptr);
  });
}

}  // namespace orogen::nodes
