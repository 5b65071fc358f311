#include "ui/viewport.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "render/camera.hpp"
#include "render/context.hpp"

namespace orogen::ui {

namespace {
std::uint64_t nowNs() {
  return std::uint64_t(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
}
constexpr int kCoarseGrid = 97;  // ~18k triangles: one cheap frame on lavapipe
}  // namespace

Viewport3D::Viewport3D(const render::Context& ctx) : ctx_(ctx), coarse_(ctx), fine_(ctx) {}

Viewport3D::~Viewport3D() {
  if (building_ && building_->mesh.valid()) building_->mesh.wait();
  (void)vkDeviceWaitIdle(ctx_.device());  // not ctx_.waitIdle(): a destructor must not throw (device lost)
}

void Viewport3D::setTerrain(const std::shared_ptr<const Heightmap>& map, bool preview, float exaggeration) {
  setTerrain(map, nullptr, preview, exaggeration);
}

void Viewport3D::setTerrain(const std::shared_ptr<const Heightmap>& map, const std::shared_ptr<const Heightmap>& water,
                            bool preview, float exaggeration) {
  if (!map) return;
  fine_.setWaterLevels(water);  // taken by the fine renderer's next upload, which is of this map
  // Quick picture: a coarse grid over a small copy (the upload of a 257² map is cheap).
  constexpr int kQuickSide = 257;
  const Heightmap* quick = map.get();
  Heightmap small;
  if (std::max(map->width(), map->height()) > kQuickSide) {
    const double s = double(kQuickSide - 1) / double(std::max(map->width(), map->height()) - 1);
    small = map->resampled(std::max(2, int(std::lround((map->width() - 1) * s)) + 1),
                           std::max(2, int(std::lround((map->height() - 1) * s)) + 1));
    quick = &small;
  }
  coarse_.setWaterLevels(water && (water->width() != quick->width() || water->height() != quick->height())
                             ? std::make_shared<const Heightmap>(water->resampled(quick->width(), quick->height()))
                             : water);
  render::MeshOptions coarse;
  coarse.mode = render::MeshOptions::Mode::Grid;
  coarse.gridResolution = std::min(kCoarseGrid, quick->width());
  const render::TerrainUploadStats c = coarse_.setTerrain(*quick, coarse, exaggeration);
  stats_.coarseTriangles = c.triangles;
  map_ = map;
  mapIsPreview_ = preview;
  meshExaggeration_ = exaggeration;
  bounds_ = render::terrainBounds(*map, exaggeration);
  ++terrainVersion_;
  backKey_.reset();
  // The fine mesh is built once the quick picture is on its way (record() queues it, pollFineBuild starts
  // it), so the build does not compete with it for the CPU (on lavapipe the GPU is the CPU too).
  fineQueued_ = false;
}

void Viewport3D::setColorFormat(VkFormat format) {
  format_ = format;
  coarse_.preparePipelines(format, ctx_.deviceInfo().depthFormat);
  fine_.preparePipelines(format, ctx_.deviceInfo().depthFormat);
}

void Viewport3D::startFineBuild() {
  fineQueued_ = false;
  FineJob job;
  job.map = map_;
  job.exaggeration = meshExaggeration_;
  job.version = terrainVersion_;
  job.options = fineDesired_;
  std::shared_ptr<const Heightmap> map = map_;
  const float ex = meshExaggeration_;
  const bool textures = fineVersion_ != terrainVersion_ || !fine_.hasTerrain();
  // The CPU work of the whole upload happens here, off the render thread; it only copies afterwards.
  job.mesh = std::async(std::launch::async, [map, ex, textures, options = job.options] {
    const auto t0 = std::chrono::steady_clock::now();
    FineJob::Result r;
    r.mesh = render::buildTerrainMesh(*map, options, ex);
    if (textures) r.textures = render::TerrainRenderer::prepareTextures(*map);
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return r;
  });
  building_ = std::move(job);
}

void Viewport3D::pollFineBuild() {
  const bool quickShown = frontKey_ && frontKey_->terrain == terrainVersion_;
  if (!building_ && fineQueued_ && !mapIsPreview_ && quickShown) startFineBuild();
  if (!building_ || building_->mesh.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  // Take the job out first: if the upload below throws (a device error), no consumed future stays behind for
  // the destructor to wait on.
  FineJob job = std::move(*building_);
  building_.reset();
  FineJob::Result r = job.mesh.get();
  if (job.version == terrainVersion_ && job.options == fineDesired_) {
    // Same heightmap as the fine renderer holds (the camera moved): the mesh alone.
    const render::TerrainUploadStats f =
        fineVersion_ == job.version && fine_.hasTerrain() ? fine_.updateMesh(std::move(r.mesh))
        : r.textures ? fine_.setTerrain(*job.map, std::move(r.mesh), *r.textures)
                     : fine_.setTerrain(*job.map, std::move(r.mesh));
    stats_.fineTriangles = f.triangles;
    stats_.meshMs = r.ms;
    stats_.uploadMs = f.uploadMs;
    fineVersion_ = job.version;
    fineOptions_ = job.options;
  }
}

ViewSettings Viewport3D::withCamera(const ViewSettings& view, float aspect) const {
  // Resolve a fitted camera once from the full map, so the quick and the fine pictures agree exactly.
  ViewSettings v = view;
  if (v.camera.distance <= 0.0f && map_) v.camera = render::resolveCamera(v.camera, bounds_, aspect);
  return v;
}

void Viewport3D::ensureTarget(std::unique_ptr<render::OffscreenTarget>& t, std::uint32_t w, std::uint32_t h) {
  const auto fits = [&](const std::unique_ptr<render::OffscreenTarget>& x) {
    return x && x->width() == w && x->height() == h && x->target().colorFormat == format_;
  };
  if (fits(t)) return;
  // Half-resolution previews and full pictures alternate: keep the other size as a spare, so switching
  // costs no allocation (fresh image memory is slow to fault in on a CPU device).
  if (fits(spare_)) {
    std::swap(t, spare_);
    return;
  }
  ctx_.waitIdle();  // the old images may still be read by an earlier frame
  spare_ = std::move(t);
  t = std::make_unique<render::OffscreenTarget>(ctx_, w, h, format_);
}

void Viewport3D::frameTime(double ms) {
  if (!chunkedLastFrame_) return;
  // Keep chunked frames near 25 ms (>= 30 fps). Frame time also holds the UI and the present, so shrink the
  // budget only when frames are too long, and never below what a CPU renderer draws in a few ms.
  if (ms > 30.0) budget_ = std::max<std::uint32_t>(8000, std::uint32_t(budget_ * 0.7));
  else if (ms < 15.0) budget_ = std::min<std::uint32_t>(4000000, std::uint32_t(budget_ * 1.25));
  stats_.triangleBudget = budget_;
}

bool Viewport3D::record(VkCommandBuffer cmd, const ViewSettings& view, std::uint32_t width, std::uint32_t height,
                        bool cameraMoving) {
  chunkedLastFrame_ = false;
  stats_.triangleBudget = budget_;
  if (!hasTerrain() || width == 0 || height == 0) {
    busy_ = false;
    return false;
  }
  if (view.exaggeration != meshExaggeration_ && map_) {
    // The adaptive mesh's error bound is in displayed metres: rebuild for the new exaggeration.
    setTerrain(map_, mapIsPreview_, view.exaggeration);
  }
  const float aspect = float(width) / float(height);
  const ViewSettings resolved = withCamera(view, aspect);
  std::optional<render::MeshOptions> desired;  // the fine mesh for this view (none while the camera moves)
  if (!cameraMoving && map_) {
    desired = render::viewMeshOptions(resolved.camera, bounds_, aspect, height, render::kDefaultMaxErrorPixels);
    const bool ready = fineVersion_ == terrainVersion_ && fineOptions_ == *desired && fine_.hasTerrain();
    const bool underway = building_ && building_->version == terrainVersion_ && building_->options == *desired;
    if (!ready && !underway && !mapIsPreview_) {
      fineDesired_ = *desired;
      fineQueued_ = true;
    }
  }
  pollFineBuild();
  const bool fineWanted =
      desired && fineVersion_ == terrainVersion_ && fineOptions_ == *desired && fine_.hasTerrain();
  Key wanted{resolved, width, height, terrainVersion_, fineWanted};

  Key quick = wanted;
  quick.fine = false;
  if (frontKey_ && *frontKey_ == wanted) {
    busy_ = building_.has_value() || fineQueued_;  // keep polling until the fine mesh arrives
    return false;
  }
  if (!frontKey_ || !(*frontKey_ == quick)) {
    // The screen shows an outdated picture: replace it this frame.
    backKey_.reset();
    if (fineWanted && fine_.triangleCount() <= budget_) {  // small enough for one frame: draw it directly
      ensureTarget(back_, width, height);
      fine_.record(cmd, back_->target(), resolved, {}, true);
      std::swap(front_, back_);
      frontKey_ = wanted;
      frontFine_ = true;
      frontVersion_ = terrainVersion_;
      busy_ = false;
      return true;
    }
    // Camera drags and slider previews change the picture every frame: half resolution (a quarter of the
    // fragment work, which dominates on a CPU renderer), scaled up when shown.
    const bool cheap = cameraMoving || mapIsPreview_;
    ensureTarget(back_, cheap ? std::max(1u, width / 2) : width, cheap ? std::max(1u, height / 2) : height);
    coarse_.record(cmd, back_->target(), resolved, {}, true);
    std::swap(front_, back_);
    frontKey_ = quick;
    frontFine_ = false;
    frontVersion_ = terrainVersion_;
    busy_ = fineWanted || building_.has_value() || fineQueued_;
    return true;
  }

  // Refine: continue (or start) the fine picture in the back image.
  if (!backKey_ || !(*backKey_ == wanted)) {
    ensureTarget(back_, width, height);
    backKey_ = wanted;
    progress_ = 0;
    pictureFrames_ = 0;
    pictureStart_ = nowNs();
  }
  const std::uint32_t total = std::uint32_t(fine_.triangleCount());
  fine_.record(cmd, back_->target(), resolved, {progress_, budget_}, progress_ == 0);
  progress_ = std::min(total, progress_ + budget_);
  ++pictureFrames_;
  chunkedLastFrame_ = true;
  if (progress_ < total) {
    busy_ = true;
    return false;
  }
  std::swap(front_, back_);
  frontKey_ = wanted;
  frontFine_ = true;
  frontVersion_ = terrainVersion_;
  backKey_.reset();
  busy_ = false;
  stats_.lastPictureFrames = pictureFrames_;
  stats_.lastPictureMs = double(nowNs() - pictureStart_) * 1e-6;
  return true;
}

std::optional<glm::vec3> Viewport3D::surfacePoint(const ViewSettings& view, double xMetres, double yMetres) const {
  if (!map_) return std::nullopt;
  const Heightmap& map = *map_;
  const double spacing = map.spacingMetres();
  const double gx = std::clamp(xMetres / spacing, 0.0, double(map.width() - 1));
  const double gy = std::clamp(yMetres / spacing, 0.0, double(map.height() - 1));
  const float h = map.sampleBilinear(gx, gy) * float(map.extent().maxHeightMetres) * view.exaggeration;
  return glm::vec3(float(xMetres - map.extent().sizeMetres / 2), h, float(yMetres - map.depthMetres() / 2));
}

glm::dvec2 Viewport3D::worldMetres(const glm::vec3& scene) const {
  if (!map_) return {0.0, 0.0};
  return {double(scene.x) + map_->extent().sizeMetres / 2, double(scene.z) + map_->depthMetres() / 2};
}

glm::mat4 Viewport3D::viewProjection(const ViewSettings& view, float aspect) const {
  return render::cameraMatrices(withCamera(view, aspect).camera, bounds_, aspect).viewProj;
}

std::optional<glm::vec2> Viewport3D::project(const glm::mat4& viewProjection, const glm::vec3& scene) {
  const glm::vec4 c = viewProjection * glm::vec4(scene, 1.0f);
  if (c.w <= 1e-6f) return std::nullopt;
  return glm::vec2(c.x / c.w * 0.5f + 0.5f, c.y / c.w * 0.5f + 0.5f);  // Vulkan clip space: y down
}

OrbitCamera Viewport3D::resolvedCamera(const ViewSettings& view, float aspect) const {
  return withCamera(view, aspect).camera;
}

std::optional<glm::vec3> Viewport3D::pick(const ViewSettings& view, float aspect, float u, float v) const {
  if (!map_) return std::nullopt;
  const render::TerrainBounds& b = bounds_;
  const OrbitCamera cam = withCamera(view, aspect).camera;
  const render::CameraMatrices m = render::cameraMatrices(cam, b, aspect);
  const glm::mat4 inv = glm::inverse(m.viewProj);
  const float x = u * 2.0f - 1.0f, y = v * 2.0f - 1.0f;  // Vulkan clip space: y down
  glm::vec4 p0 = inv * glm::vec4(x, y, 0.0f, 1.0f), p1 = inv * glm::vec4(x, y, 1.0f, 1.0f);
  const glm::vec3 a = glm::vec3(p0) / p0.w, bpt = glm::vec3(p1) / p1.w;
  const glm::vec3 dir = glm::normalize(bpt - a);

  const Heightmap& map = *map_;
  const double spacing = map.spacingMetres();
  const float scale = float(map.extent().maxHeightMetres) * view.exaggeration;
  const auto heightAt = [&](const glm::vec3& p, bool& inside) {
    const glm::dvec2 m = worldMetres(p);
    const double gx = m.x / spacing, gy = m.y / spacing;
    inside = gx >= 0 && gy >= 0 && gx <= map.width() - 1 && gy <= map.height() - 1;
    return inside ? map.sampleBilinear(gx, gy) * scale : 0.0f;
  };
  // March from the near plane through the terrain's bounding box, then bisect the crossing.
  const float step = float(spacing) * 0.5f;
  const float maxT = glm::length(bpt - a);
  float prevT = 0.0f;
  bool wasAbove = true;
  for (float t = 0.0f; t < maxT; t += step) {
    const glm::vec3 p = a + dir * t;
    if (p.y < b.min.y - 1.0f && dir.y < 0.0f) break;  // below the terrain's lowest point
    bool inside = false;
    const float h = heightAt(p, inside);
    const bool above = !inside || p.y > h;
    if (!above && wasAbove && inside) {
      float lo = prevT, hi = t;
      for (int i = 0; i < 20; ++i) {
        const float mid = 0.5f * (lo + hi);
        bool in = false;
        const glm::vec3 q = a + dir * mid;
        (q.y > heightAt(q, in) ? lo : hi) = mid;
      }
      return a + dir * hi;
    }
    wasAbove = above;
    prevT = t;
  }
  return std::nullopt;
}

}  // namespace orogen::ui
