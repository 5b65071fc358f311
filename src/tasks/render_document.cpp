#include "tasks/render_document.hpp"

#include <span>

#include "core/materials/materials.hpp"
#include "render/camera.hpp"

namespace orogen::tasks {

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
