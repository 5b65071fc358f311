#include "tasks/render_document.hpp"

#include <cmath>
#include <cstdio>
#include <span>

#include "core/materials/materials.hpp"
#include "render/camera.hpp"

namespace orogen::tasks {

Status setCamera(std::span<const float> v, const std::string& text, OrbitCamera& camera) {
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    return Error::usage("--camera " + text + ": expected YAW,PITCH,DISTANCE in degrees, degrees, metres (0 = fit)");
  if (v[1] < -89.0f || v[1] > 89.0f) return Error::usage("--camera " + text + ": pitch must be between -89 and 89");
  if (v[2] < 0.0f) return Error::usage("--camera " + text + ": distance must be >= 0 (0 = fit the terrain)");
  camera.yawDegrees = v[0];
  camera.pitchDegrees = v[1];
  camera.distance = v[2];
  return {};
}

Status parseCamera(const std::string& text, OrbitCamera& camera) {
  float v[3];
  char tail = 0;
  const bool three = std::sscanf(text.c_str(), "%f,%f,%f%c", &v[0], &v[1], &v[2], &tail) == 3;
  return setCamera(std::span<const float>(v, three ? 3 : 0), text, camera);
}

std::vector<PortRef> renderOutputs(const Document& doc) {
  std::vector<PortRef> out = doc.waterSources();  // lakes and rivers, drawn as water
  for (PortRef& m : materialMaskOutputs(doc)) out.push_back(std::move(m));  // layer masks
  return out;
}

render::RenderRequest renderRequest(const Document& doc, const EvalResult& result, std::size_t first,
                                    ViewSettings view, bool cameraGiven, int width, int height, int threads) {
  const Heightmap& map = *result.heightmap;
  // A camera given with a distance orbits the terrain's centre (a fitted camera finds its own target).
  if (view.camera.distance > 0.0f && cameraGiven) {
    OrbitCamera fit = view.camera;
    fit.distance = 0.0f;
    const float aspect = float(width) / float(height);
    fit = render::resolveCamera(fit, render::terrainBounds(map, view.exaggeration), aspect);
    view.camera.targetX = fit.targetX;
    view.camera.targetY = fit.targetY;
    view.camera.targetZ = fit.targetZ;
  }
  const std::size_t waterCount = doc.waterSources().size();
  render::RenderRequest req;
  req.width = std::uint32_t(width);
  req.height = std::uint32_t(height);
  req.view = view;
  if (doc.terrain.hasSea) req.seaLevelMetres = doc.terrain.seaLevelMetres;
  req.water = waterSurface(std::span(result.outputs).subspan(first, waterCount));
  if (!doc.materials.empty()) {
    const std::vector<const Heightmap*> masks = layerMasks(doc, result.outputs, first + waterCount);
    req.albedo = std::make_shared<const std::vector<float>>(materialAlbedo(doc.materials, doc.terrain, map, masks, threads));
  }
  return req;
}

}  // namespace orogen::tasks
