// Viewport3D's live brush regions (updateRegion): a rectangle of the shown terrain re-uploaded into the fine
// renderer and redrawn in the front picture, at a cost that follows the rectangle.
#include <algorithm>
#include <chrono>

#include "ui/viewport.hpp"

namespace orogen::ui {

Viewport3D::GridRect Viewport3D::grownByMesh(const GridRect& c, const Heightmap& map, int reach) const {
  GridRect g{std::max(0, c.x0 - reach), std::max(0, c.y0 - reach), std::min(map.width() - 1, c.x1 + reach),
             std::min(map.height() - 1, c.y1 + reach)};
  const render::MeshData& mesh = fine_.mesh();
  const auto inside = [&](std::uint32_t v) {
    const int x = mesh.vertices[2 * v], y = mesh.vertices[2 * v + 1];
    return x >= c.x0 && x <= c.x1 && y >= c.y0 && y <= c.y1;
  };
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], e = mesh.indices[t + 2];
    if (!inside(a) && !inside(b) && !inside(e)) continue;
    for (std::uint32_t v : {a, b, e}) {
      const int x = mesh.vertices[2 * v], y = mesh.vertices[2 * v + 1];
      g = {std::min(g.x0, x), std::min(g.y0, y), std::max(g.x1, x), std::max(g.y1, y)};
    }
  }
  return g;
}

void Viewport3D::detachLiveSurface() {
  if (!liveSurface_) return;
  std::shared_ptr<const Heightmap> copy;
  for (std::shared_ptr<const Heightmap>* p : {&map_, &fineMap_})
    if (p->get() == liveSurface_) {
      if (!copy) copy = std::make_shared<const Heightmap>(**p);
      *p = copy;
    }
  liveSurface_ = nullptr;
}

bool Viewport3D::liveReady() const {
  // No helper job may hold map_ (the caller goes on changing `map`), none may be due to start, and the front
  // picture must be the fine one of this terrain with the current mesh (only its pixels are redrawn).
  const bool quiet = !building_ && !retexture_ && !relight_ && !fineQueued_ && !fineMeshStale_ && !mapIsPreview_;
  const bool frontCurrent = frontKey_ && frontFine_ && frontKey_->fine && frontKey_->terrain == terrainVersion_ &&
                            frontKey_->mesh == fineMeshSerial_ && fineVersion_ == terrainVersion_ &&
                            fine_.hasTerrain();
  return quiet && frontCurrent;
}

void Viewport3D::addLiveRect(const GridRect& r, std::shared_ptr<const Heightmap> before) {
  if (live_) {
    const GridRect& o = live_->rect;
    live_->rect = {std::min(o.x0, r.x0), std::min(o.y0, r.y0), std::max(o.x1, r.x1), std::max(o.y1, r.y1)};
  } else {
    live_ = LiveRegion{r, std::move(before)};
  }
  ++regionSerial_;
  busy_ = true;  // the caller draws a frame for it
}

bool Viewport3D::updateTint(const Heightmap& mask, int x0, int y0, int x1, int y1) {
  if (!map_ || mask.width() != map_->width() || mask.height() != map_->height() || !liveReady()) return false;
  if (x1 <= x0 || y1 <= y0) return true;
  if (!fine_.updateTint(mask, x0, y0, x1, y1)) return false;
  addLiveRect({std::max(0, x0), std::max(0, y0), std::min(map_->width() - 1, x1 - 1), std::min(map_->height() - 1, y1 - 1)},
              map_);
  return true;
}

void Viewport3D::clearTint() {
  if (!fine_.clearTint()) return;
  frontKey_.reset();  // the whole picture is drawn again
  busy_ = true;
}

bool Viewport3D::updateRegion(std::shared_ptr<const Heightmap> map, std::shared_ptr<const Heightmap> before, int x0,
                              int y0, int x1, int y1, int stride) {
  if (!map || !map_ || map->width() != map_->width() || map->height() != map_->height()) return false;
  if (!liveReady()) return false;
  if (x1 <= x0 || y1 <= y0) return true;
  const auto t0 = std::chrono::steady_clock::now();
  if (!fine_.updateRegion(*map, x0, y0, x1, y1, stride)) return false;
  stats_.lastRegionUploadMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ++stats_.liveRegions;
  map_ = map;
  fineMap_ = map;
  liveSurface_ = map.get();
  const int grown = stride > 1 ? stride : 0;  // the renderer's whole blocks around the rectangle
  const GridRect r{std::max(0, x0 - grown), std::max(0, y0 - grown), std::min(map->width() - 1, x1 - 1 + grown),
                   std::min(map->height() - 1, y1 - 1 + grown)};
  addLiveRect(r, std::move(before));
  return true;
}

bool Viewport3D::redrawRegion(VkCommandBuffer cmd, const ViewSettings& resolved, std::uint32_t width,
                              std::uint32_t height, const Key& wanted) {
  if (!live_) return false;
  Key drawn = wanted;
  drawn.region = frontKey_ ? frontKey_->region : 0;
  if (!frontKey_ || !(*frontKey_ == drawn) || !frontFine_ || !wanted.fine) {
    live_.reset();  // the picture changed otherwise: record() draws it whole
    return false;
  }
  // The pixels the moved surface covers: every mesh triangle with a vertex in the region (its face moves) and
  // the fragment stage's reads around it, as for a retextured terrain's partial redraw.
  DirtyRegion d;
  d.rect = grownByMesh(live_->rect, *map_, kFragmentReach);
  d.old = live_->before;
  live_.reset();
  const std::optional<VkRect2D> px = dirtyPixels(d, resolved, width, height);
  const VkRect2D all{{0, 0}, {width, height}};
  if (!px || px->extent.width > 0) fine_.record(cmd, front_->target(), resolved, {}, true, px ? &*px : &all);
  frontKey_ = wanted;
  frontExact_ = false;
  ++stats_.liveRedraws;
  busy_ = building_.has_value() || fineQueued_;
  return true;
}

}  // namespace orogen::ui
