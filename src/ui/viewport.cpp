#include "ui/viewport.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "render/camera.hpp"
#include "render/context.hpp"

namespace orogen::ui {

namespace {
std::uint64_t nowNs() {
  return std::uint64_t(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
}
constexpr int kCoarseGrid = 97;  // ~18k triangles: one cheap frame on lavapipe
constexpr int kPreviewGrid = 65;  // ~8k: slider previews, drawn every frame of a drag

// The same footprint, and floor and top within 1 % of the height span.
bool closeBounds(const render::TerrainBounds& a, const render::TerrainBounds& b) {
  const float tol = 0.01f * std::max(a.max.y - a.min.y, 1e-3f);
  return a.min.x == b.min.x && a.max.x == b.max.x && a.min.z == b.min.z && a.max.z == b.max.z &&
         std::abs(a.min.y - b.min.y) <= tol && std::abs(a.max.y - b.max.y) <= tol;
}
}  // namespace

Viewport3D::Viewport3D(const render::Context& ctx) : ctx_(ctx), coarse_(ctx), fine_(ctx) {}

Viewport3D::~Viewport3D() {
  if (building_ && building_->mesh.valid()) building_->mesh.wait();
  if (retexture_ && retexture_->result.valid()) retexture_->result.wait();
  if (relight_ && relight_->lighting.valid()) relight_->lighting.wait();
  if (quick_ && quick_->result.valid()) quick_->result.wait();
  (void)vkDeviceWaitIdle(ctx_.device());  // not ctx_.waitIdle(): a destructor must not throw (device lost)
}

void Viewport3D::setTerrain(const std::shared_ptr<const Heightmap>& map, bool preview, float exaggeration) {
  setTerrain(map, nullptr, preview, exaggeration);
}

render::TerrainAlbedo Viewport3D::albedoFor(const Heightmap& map, const Materials* materials) {
  if (materials && materials->paint)
    return render::TerrainRenderer::prepareAlbedo(map.width(), map.height(), materials->paint(map.width(), map.height()));
  if (!materials || materials->layers.empty()) return {map.width(), map.height(), {}};
  std::vector<Heightmap> resampled;  // masks of another size (the quick copy's)
  resampled.reserve(materials->masks.size());
  std::vector<const Heightmap*> masks;
  for (const auto& m : materials->masks) {
    if (m && (m->width() != map.width() || m->height() != map.height())) {
      resampled.push_back(m->resampled(map.width(), map.height()));
      masks.push_back(&resampled.back());
    } else {
      masks.push_back(m.get());
    }
  }
  const std::vector<float> rgb = materialAlbedo(materials->layers, materials->terrain, map, masks);
  return render::TerrainRenderer::prepareAlbedo(map.width(), map.height(), rgb);
}

void Viewport3D::setTerrain(const std::shared_ptr<const Heightmap>& map, const std::shared_ptr<const Heightmap>& water,
                            bool preview, float exaggeration, std::shared_ptr<const Materials> materials) {
  if (!map) return;
  water_ = water;
  materials_ = std::move(materials);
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
  coarse.gridResolution = std::min(preview ? kPreviewGrid : kCoarseGrid, quick->width());
  const render::TerrainUploadStats c = coarse_.setTerrain(*quick, coarse, exaggeration);
  quickMap_ = quick == map.get() ? map : std::make_shared<const Heightmap>(std::move(small));
  stats_.coarseTriangles = c.triangles;
  const bool sameExaggeration = exaggeration == meshExaggeration_;
  const bool hadMap = map_ != nullptr;
  map_ = map;
  mapIsPreview_ = preview;
  meshExaggeration_ = exaggeration;
  // A fitted camera keeps its framing when the new terrain's box barely differs from the shown one (an edit
  // such as a path carved): a view that moved with every edit would jump, and need a new view mesh.
  render::TerrainBounds b = render::terrainBounds(*map, exaggeration);
  const bool reframe = !sameExaggeration || !hadMap || !closeBounds(bounds_, b);
  if (reframe) bounds_ = std::move(b);
  ++terrainVersion_;
  backKey_.reset();
  live_.reset();
  // The fine mesh is built once the quick picture is on its way (record() queues it, pollFineBuild starts
  // it), so the build does not compete with it for the CPU (on lavapipe the GPU is the CPU too).
  fineQueued_ = false;
  if (!preview && sameExaggeration) startRetexture();
  pollQuick();  // the quick copy's light and albedo, on the helper thread
}

const render::TerrainAlbedo* Viewport3D::albedo() const {
  const auto usable = [](const std::shared_ptr<const render::TerrainAlbedo>& a) { return a && !a->texels.empty(); };
  if (fineAlbedoVersion_ == terrainVersion_ && usable(fineAlbedo_)) return fineAlbedo_.get();
  if (coarseAlbedoVersion_ == terrainVersion_ && usable(quickAlbedo_)) return quickAlbedo_.get();
  return nullptr;
}

void Viewport3D::pollQuick() {
  if (quick_ && quick_->result.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    QuickJob job = std::move(*quick_);
    quick_.reset();
    QuickJob::Result r = job.result.get();
    if (job.version == terrainVersion_ && job.map == quickMap_) {
      if (r.lighting) {
        coarse_.setLighting(*r.lighting);
        coarseLightVersion_ = job.version;
      }
      if (r.albedo) {
        quickAlbedo_ = std::make_shared<const render::TerrainAlbedo>(std::move(*r.albedo));
        coarse_.setAlbedo(quickAlbedo_.get());
        coarseAlbedoVersion_ = job.version;
      }
      ++coarseSerial_;  // the quick picture changes with them
    }
  }
  if (quick_ || !quickMap_) return;
  const bool light = coarseLightVersion_ != terrainVersion_ || !(coarse_.lighting() == lightWanted_);
  const bool paint = coarseAlbedoVersion_ != terrainVersion_;
  if (!light && !paint) return;
  QuickJob job;
  job.version = terrainVersion_;
  job.map = quickMap_;
  job.result = std::async(std::launch::async, [map = quickMap_, params = lightWanted_, light, paint,
                                               materials = materials_, wake = wake_] {
    QuickJob::Result r;
    if (light) r.lighting = render::TerrainRenderer::prepareLighting(*map, params);
    if (paint) r.albedo = albedoFor(*map, materials.get());
    if (wake) wake();
    return r;
  });
  quick_ = std::move(job);
}

bool Viewport3D::startRetexture() {
  detachLiveSurface();
  if (retexture_ || !fine_.hasTerrain() || fineOptions_ != fineDesired_ || fine_.mesh().mapWidth != map_->width() ||
      fine_.mesh().mapHeight != map_->height())
    return false;
  RetextureJob job;
  job.map = map_;
  job.version = terrainVersion_;
  job.result = std::async(std::launch::async, [map = map_, water = water_, old = fineMap_, oldWater = fineWater_,
                                               wake = wake_] {
    RetextureJob::Result r;
    struct Wake {  // on every way out
      const std::function<void()>& fn;
      ~Wake() {
        if (fn) fn();
      }
    } wakeAtEnd{wake};
    r.textures = render::TerrainRenderer::prepareTextures(*map);
    const bool comparable = old && old->width() == map->width() && old->height() == map->height() &&
                            (water != nullptr) == (oldWater != nullptr) &&
                            (!water || (water->width() == map->width() && water->height() == map->height() &&
                                        oldWater->width() == map->width() && oldWater->height() == map->height()));
    if (!comparable) return r;
    GridRect c{map->width(), map->height(), -1, -1};
    for (int y = 0; y < map->height(); ++y) {
      const float *a = map->row(y), *b = old->row(y);
      const float *wa = water ? water->row(y) : nullptr, *wb = water ? oldWater->row(y) : nullptr;
      int first = -1, last = -1;
      for (int x = 0; x < map->width(); ++x)
        if (a[x] != b[x] || (wa && wa[x] != wb[x])) {
          if (first < 0) first = x;
          last = x;
        }
      if (first < 0) continue;
      c = {std::min(c.x0, first), std::min(c.y0, y), std::max(c.x1, last), std::max(c.y1, y)};
    }
    r.changed = c;
    return r;
  });
  retexture_ = std::move(job);
  return true;
}

void Viewport3D::pollRetexture() {
  if (!retexture_ || retexture_->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  RetextureJob job = std::move(*retexture_);
  retexture_.reset();
  const RetextureJob::Result r = job.result.get();
  if (job.version != terrainVersion_) return;  // a newer terrain came meanwhile (and took the quick path)
  const std::shared_ptr<const Heightmap> old = fineMap_;
  const std::uint64_t base = fineVersion_;
  const auto f = fine_.retexture(*job.map, r.textures);
  if (!f) {
    ++stats_.retextureMisses;
    return;
  }
  stats_.uploadMs = f->uploadMs;
  fineVersion_ = job.version;
  fineMap_ = job.map;
  fineWater_ = water_;
  fineMeshStale_ = true;  // record() queues the mesh for these heights once their picture is on screen
  ++stats_.retextures;
  dirty_.reset();
  if (!r.changed || !old) return;
  DirtyRegion d;
  d.version = job.version;
  d.base = base;
  d.baseMesh = fineMeshSerial_;
  const Heightmap& map = *job.map;
  if (!r.changed->empty()) {
    // Pixels change where the surface moved: over every mesh triangle with a vertex on a changed sample
    // (its whole face moves), and around the changed samples by the reach of the fragment stage's reads.
    d.rect = grownByMesh(*r.changed, map, kFragmentReach);
    d.old = old;
  }
  dirty_ = d;
}

std::optional<VkRect2D> Viewport3D::dirtyPixels(const DirtyRegion& d, const ViewSettings& view, std::uint32_t width,
                                                std::uint32_t height) const {
  if (d.rect.empty()) return VkRect2D{{0, 0}, {0, 0}};
  const Heightmap& map = *map_;
  const double spacing = map.spacingMetres();
  const float scale = float(map.extent().maxHeightMetres) * meshExaggeration_;
  const glm::mat4 vpm = viewProjection(view, float(width) / float(height));
  const auto scene = [&](double gx, double gy, float h) {
    return glm::vec3(float(gx * spacing - map.extent().sizeMetres / 2), h * scale, float(gy * spacing - map.depthMetres() / 2));
  };
  // Distant pixels shade with coarse gradient mips, whose texels reach further than the changed samples:
  // widen the region by a few texels of the coarsest level its pixels use (samples per pixel, measured at its
  // corners along both grid axes).
  GridRect g = d.rect;
  double footprint = 1.0;
  for (int i = 0; i < 4; ++i) {
    const double gx = (i & 1) ? g.x1 : g.x0, gy = (i & 2) ? g.y1 : g.y0;
    const float h = map.at(int(gx), int(gy));
    const auto p = project(vpm, scene(gx, gy, h)), px = project(vpm, scene(gx + 1, gy, h)),
               py = project(vpm, scene(gx, gy + 1, h));
    if (!p || !px || !py) return std::nullopt;
    const glm::vec2 s{float(width), float(height)};
    const float ax = glm::length((*px - *p) * s), ay = glm::length((*py - *p) * s);  // pixels per sample
    footprint = std::max(footprint, 1.0 / std::max(double(std::min(ax, ay)), 1e-3));
  }
  const int reach = int(std::ceil(4.0 * std::min(footprint, 1e4)));
  g = {std::max(0, g.x0 - reach), std::max(0, g.y0 - reach), std::min(map.width() - 1, g.x1 + reach),
       std::min(map.height() - 1, g.y1 + reach)};
  // The box of the old and new surfaces (and water) over the region.
  float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
  for (const Heightmap* m : {map_.get(), d.old.get(), water_.get()}) {
    if (!m || m->width() != map.width() || m->height() != map.height()) continue;
    for (int y = g.y0; y <= g.y1; ++y) {
      const auto [mn, mx] = std::minmax_element(m->row(y) + g.x0, m->row(y) + g.x1 + 1);
      lo = std::min(lo, *mn);
      hi = std::max(hi, *mx);
    }
  }
  float x0 = 2.0f, y0 = 2.0f, x1 = -1.0f, y1 = -1.0f;
  for (int i = 0; i < 8; ++i) {
    const auto q = project(vpm, scene((i & 1) ? g.x1 : g.x0, (i & 2) ? g.y1 : g.y0, (i & 4) ? hi : lo));
    if (!q) return std::nullopt;  // behind the camera: the box's picture is not bounded by its corners
    x0 = std::min(x0, q->x), x1 = std::max(x1, q->x), y0 = std::min(y0, q->y), y1 = std::max(y1, q->y);
  }
  constexpr float kMarginPx = 2.0f;
  const int px0 = std::max(0, int(std::floor(x0 * float(width) - kMarginPx)));
  const int py0 = std::max(0, int(std::floor(y0 * float(height) - kMarginPx)));
  const int px1 = std::min(int(width), int(std::ceil(x1 * float(width) + kMarginPx)));
  const int py1 = std::min(int(height), int(std::ceil(y1 * float(height) + kMarginPx)));
  if (px1 <= px0 || py1 <= py0) return VkRect2D{{0, 0}, {0, 0}};  // off screen
  if (double(px1 - px0) * double(py1 - py0) > 0.5 * double(width) * double(height)) return std::nullopt;
  return VkRect2D{{px0, py0}, {std::uint32_t(px1 - px0), std::uint32_t(py1 - py0)}};
}

void Viewport3D::startRelight() {
  detachLiveSurface();
  RelightJob job;
  job.version = fineVersion_;
  job.params = lightWanted_;
  job.lighting = std::async(std::launch::async, [map = fineMap_, params = lightWanted_, wake = wake_] {
    render::TerrainLighting l = render::TerrainRenderer::prepareLighting(*map, params);
    if (wake) wake();
    return l;
  });
  relight_ = std::move(job);
}

void Viewport3D::pollRelight() {
  if (!relight_ || relight_->lighting.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  RelightJob job = std::move(*relight_);
  relight_.reset();
  render::TerrainLighting l = job.lighting.get();
  if (job.version != fineVersion_ || !(job.params == lightWanted_)) return;  // outdated: the next frame asks anew
  fine_.setLighting(l);
  ++fineMeshSerial_;
}

void Viewport3D::setColorFormat(VkFormat format) {
  format_ = format;
  coarse_.preparePipelines(format, ctx_.deviceInfo().depthFormat);
  fine_.preparePipelines(format, ctx_.deviceInfo().depthFormat);
}

void Viewport3D::startFineBuild() {
  detachLiveSurface();
  fineQueued_ = false;
  FineJob job;
  job.map = map_;
  job.exaggeration = meshExaggeration_;
  job.version = terrainVersion_;
  job.options = fineDesired_;
  std::shared_ptr<const Heightmap> map = map_;
  const float ex = meshExaggeration_;
  const bool textures = fineVersion_ != terrainVersion_ || !fine_.hasTerrain();
  job.light = lightWanted_;
  const bool light = textures || fineLightVersion_ != terrainVersion_ || !(fine_.lighting() == lightWanted_);
  const bool paint = textures || fineAlbedoVersion_ != terrainVersion_;
  // The CPU work of the whole upload happens here, off the render thread; it only copies afterwards.
  job.mesh = std::async(std::launch::async, [map, ex, textures, light, paint, params = job.light, options = job.options,
                                             materials = materials_, wake = wake_] {
    const auto t0 = std::chrono::steady_clock::now();
    FineJob::Result r;
    r.mesh = render::buildTerrainMesh(*map, options, ex);
    if (textures) r.textures = render::TerrainRenderer::prepareTextures(*map);
    if (light) r.lighting = render::TerrainRenderer::prepareLighting(*map, params);
    if (paint) r.albedo = albedoFor(*map, materials.get());
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (wake) wake();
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
    if (f.meshUploaded) ++fineMeshSerial_;
    if (r.lighting) {
      fine_.setLighting(*r.lighting);
      fineLightVersion_ = job.version;
      ++fineMeshSerial_;  // the picture changes with its light too
    }
    if (r.albedo) {
      fineAlbedo_ = std::make_shared<const render::TerrainAlbedo>(std::move(*r.albedo));
      fine_.setAlbedo(fineAlbedo_.get());
      fineAlbedoVersion_ = job.version;
      ++fineMeshSerial_;
    }
    if (fineVersion_ != job.version) {
      fineMap_ = job.map;
      fineWater_ = water_;
    }
    // An unchanged mesh and light: a picture of these heights drawn with them is exact already.
    if (!f.meshUploaded && !r.lighting && !r.albedo && frontKey_ && frontKey_->terrain == job.version && frontFine_)
      frontExact_ = true;
    fineVersion_ = job.version;
    fineOptions_ = job.options;
    fineMeshStale_ = false;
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
  waitingOnJob_ = false;
  stats_.triangleBudget = budget_;
  if (!hasTerrain() || width == 0 || height == 0) {
    busy_ = false;
    return false;
  }
  if (view.exaggeration != meshExaggeration_ && map_) {
    // The adaptive mesh's error bound is in displayed metres: rebuild for the new exaggeration.
    setTerrain(map_, water_, mapIsPreview_, view.exaggeration, materials_);
  }
  pollRetexture();
  lightWanted_ = render::LightingParams::of(view);
  pollQuick();
  pollRelight();
  const float aspect = float(width) / float(height);
  const ViewSettings resolved = withCamera(view, aspect);
  std::optional<render::MeshOptions> desired;  // the fine mesh for this view (none while the camera moves)
  if (!cameraMoving && map_) {
    desired = render::viewMeshOptions(resolved.camera, bounds_, aspect, height, render::kDefaultMaxErrorPixels);
    const bool ready = fineVersion_ == terrainVersion_ && fineOptions_ == *desired && fine_.hasTerrain() &&
                       !fineMeshStale_ && fineLightVersion_ == terrainVersion_ &&
                       fineAlbedoVersion_ == terrainVersion_;
    const bool underway = building_ && building_->version == terrainVersion_ && building_->options == *desired;
    if (!ready && !underway && !mapIsPreview_) {
      fineDesired_ = *desired;
      fineQueued_ = true;
    }
  }
  pollFineBuild();
  // A new sun (or exaggeration) for the terrain the fine renderer holds: only its light is recomputed.
  if (!relight_ && !building_ && !retexture_ && fine_.hasTerrain() && fineVersion_ == terrainVersion_ &&
      fineLightVersion_ == terrainVersion_ && !(fine_.lighting() == lightWanted_))
    startRelight();
  const bool fineWanted = desired && fineVersion_ == terrainVersion_ && fineOptions_ == *desired &&
                          fine_.hasTerrain() && fine_.lighting() == lightWanted_;
  Key wanted{resolved, width, height, terrainVersion_, fineWanted, fineWanted ? fineMeshSerial_ : coarseSerial_};
  wanted.region = regionSerial_;
  if (redrawRegion(cmd, resolved, width, height, wanted)) return true;  // a live brush stroke's new part

  if (frontKey_ && *frontKey_ == wanted) {
    busy_ = building_.has_value() || fineQueued_ || quick_.has_value();  // keep polling until the jobs end
    waitingOnJob_ = building_.has_value() || quick_.has_value();
    return false;
  }
  const bool sameFrame = frontKey_ && frontKey_->view == resolved && frontKey_->width == width &&
                         frontKey_->height == height;
  if (retexture_ && retexture_->version == terrainVersion_ && sameFrame && frontFine_ && !cameraMoving) {
    busy_ = true;  // the fine renderer gets this terrain's textures in a moment: keep the fine picture up
    waitingOnJob_ = true;
    return false;
  }
  // Refine in the back image while the front stays: the front is this frame's quick picture, or a fine one of
  // this frame drawn with an earlier mesh or of an earlier terrain, and the fine renderer is ready.
  const bool refine = fineWanted && sameFrame &&
                      (frontKey_->terrain == terrainVersion_ ? !frontKey_->fine || frontKey_->mesh != wanted.mesh
                                                             : frontFine_);
  if (!refine) {
    // The screen shows an outdated picture: replace it this frame.
    backKey_.reset();
    if (fineWanted && fine_.triangleCount() <= budget_) {  // small enough for one frame: draw it directly
      ensureTarget(back_, width, height);
      fine_.record(cmd, back_->target(), resolved, {}, true);
      std::swap(front_, back_);
      frontKey_ = wanted;
      frontFine_ = true;
      frontExact_ = !fineMeshStale_ && fineLightVersion_ == terrainVersion_ && fineAlbedoVersion_ == terrainVersion_;
      frontVersion_ = terrainVersion_;
      busy_ = building_.has_value() || fineQueued_;
      return true;
    }
    // Camera drags and slider previews change the picture every frame: half resolution for camera drags (a
    // quarter of the fragment work, which dominates on a CPU renderer), a third for slider previews (with their
    // smaller grid: a drag frame on lavapipe stays near 30 ms), scaled up when shown.
    const std::uint32_t div = mapIsPreview_ ? 3u : cameraMoving ? 2u : 1u;
    ensureTarget(back_, std::max(1u, width / div), std::max(1u, height / div));
    coarse_.record(cmd, back_->target(), resolved, {}, true);
    std::swap(front_, back_);
    Key quick = wanted;
    quick.fine = false;
    quick.mesh = coarseSerial_;
    frontKey_ = quick;
    frontFine_ = false;
    frontVersion_ = terrainVersion_;
    busy_ = fineWanted || building_.has_value() || fineQueued_;
    return true;
  }

  // A retextured terrain whose change covers a small part of the picture: redraw that part of the front
  // picture (it shows the terrain the change was measured against, drawn with the same mesh).
  if (partialRedraws_ && dirty_ && dirty_->version == terrainVersion_ && frontFine_ && frontKey_->terrain == dirty_->base &&
      frontKey_->mesh == dirty_->baseMesh && fineMeshStale_) {
    const std::optional<VkRect2D> px = dirtyPixels(*dirty_, resolved, width, height);
    dirty_.reset();
    if (px && fine_.triangleCount() <= std::size_t(budget_) * 8) {
      if (px->extent.width > 0) fine_.record(cmd, front_->target(), resolved, {}, true, &*px);
      frontKey_ = wanted;
      frontExact_ = false;
      frontVersion_ = terrainVersion_;
      backKey_.reset();
      ++stats_.partialRedraws;
      stats_.lastPartialPixels = double(px->extent.width) * double(px->extent.height) / (double(width) * double(height));
      busy_ = building_.has_value() || fineQueued_;
      return true;
    }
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
  frontExact_ = !fineMeshStale_ && fineLightVersion_ == terrainVersion_ && fineAlbedoVersion_ == terrainVersion_;
  frontVersion_ = terrainVersion_;
  backKey_.reset();
  busy_ = building_.has_value() || fineQueued_;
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
