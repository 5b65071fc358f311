// Viewport3D: the editor's 3D view, rendered on demand into a cached offscreen image.
//
// Nothing is drawn while nothing changes. When the terrain, the view settings or the viewport size change,
// a new picture is rendered into the back image while the front image stays on screen:
//   1. a quick picture with the coarse renderer (a 97-sample grid mesh over a 257² copy of the heightmap,
//      one frame), shown at once, then
//   2. the full adaptive mesh, split across frames (at most `triangleBudget` triangles per frame, adapted to
//      keep frames near 25 ms on a CPU renderer), shown when complete.
// The full mesh is view-dependent (render::viewMeshOptions: 0.5 px at every distance for this camera and
// viewport size), built on a helper thread, so a new terrain reaches the screen after one small upload and
// one cheap frame; when the camera stops at a new place only the mesh is rebuilt and uploaded.
// A full terrain of the same size as the one on screen, for the same view (an edit such as a path point moved),
// skips step 1: its textures are prepared on a helper thread and given to the fine renderer, which draws the
// new surface at full resolution over its current mesh (step 2, while the old picture stays on screen); the
// mesh for the new heights is built afterwards and the picture redrawn with it.
// While the camera is dragged only step 1 runs (at the coarse mesh and half resolution).
// Slider previews (low-resolution heightmaps) go to the coarse renderer only, on a 65-sample grid at a third
// of the resolution (drawn every frame of a drag).
//
// Threads: render thread. The Context must outlive the viewport.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <optional>

#include <glm/glm.hpp>

#include "core/document.hpp"
#include "core/heightmap.hpp"
#include "core/materials/materials.hpp"
#include "core/view_settings.hpp"
#include "render/render_target.hpp"
#include "render/terrain_renderer.hpp"

namespace orogen::ui {

struct ViewportStats {
  double meshMs = 0.0, uploadMs = 0.0;  // last terrain upload (both renderers)
  std::size_t fineTriangles = 0, coarseTriangles = 0;
  double lastPictureMs = 0.0;           // first chunk to completion of the last fine picture
  int lastPictureFrames = 0;
  std::uint32_t triangleBudget = 0;
  int retextures = 0;      // full terrains drawn first over the previous fine mesh (retexture())
  int retextureMisses = 0;  // ... of them the fine renderer did not take (another size)
  int partialRedraws = 0;   // ... of them redrawn only where they changed
  double lastPartialPixels = 0.0;  // the last one's share of the picture (0..1)
  int liveRegions = 0, liveRedraws = 0;  // brush regions uploaded (updateRegion) and redrawn
  double lastRegionUploadMs = 0.0;
};

class Viewport3D {
 public:
  explicit Viewport3D(const render::Context& ctx);
  ~Viewport3D();

  // New terrain. Preview maps go to the coarse renderer only; full ones also start a fine mesh build.
  // Waits for the GPU (the coarse renderer's resources are replaced).
  void setTerrain(const std::shared_ptr<const Heightmap>& map, bool preview, float exaggeration);
  // The same with the lakes' and rivers' water surface (TerrainResult::water; null: none) and the material
  // layers slope shading paints (null or no layers: the view's palette).
  struct Materials {
    std::vector<MaterialLayer> layers;
    std::vector<std::shared_ptr<const Heightmap>> masks;  // per layer, of `map`'s size (null: none)
    TerrainSettings terrain;
    // Instead of the layers: this albedo (0..1 RGB, 3 floats per sample, row-major) for a map of width x height
    // (the full terrain or its quick copy), computed on the helper threads; e.g. the comparison's difference.
    std::function<std::vector<float>(int width, int height)> paint;
  };
  void setTerrain(const std::shared_ptr<const Heightmap>& map, const std::shared_ptr<const Heightmap>& water,
                  bool preview, float exaggeration, std::shared_ptr<const Materials> materials = nullptr);
  bool hasTerrain() const { return coarse_.hasTerrain(); }
  // The document's sea (nullopt: none); drawn from the next frame on.
  void setSeaLevel(std::optional<double> metres) {
    coarse_.setSeaLevel(metres);
    fine_.setSeaLevel(metres);
  }
  // Colour format of the pictures (the window's, so they are copied into it without a blit).
  // Also compiles both renderers' pipelines for it now (tens of ms each on a CPU device), not mid-session.
  void setColorFormat(VkFormat format);

  // Records this frame's share of the picture for `view` at `width` x `height` pixels into `cmd` (outside
  // any render pass). `cameraMoving`: camera being dragged (cheap pictures only). Returns true when the
  // front image changed this frame.
  bool record(VkCommandBuffer cmd, const ViewSettings& view, std::uint32_t width, std::uint32_t height,
              bool cameraMoving);
  // True while a picture is still being refined (the caller keeps drawing frames).
  bool busy() const { return busy_; }
  // Busy only until a helper thread's job (a mesh, textures) ends: nothing to draw before then, so the caller
  // may sleep; the wake callback is called from that thread when the job ends.
  bool waitingOnJob() const { return busy_ && waitingOnJob_; }
  // Called from helper threads (e.g. glfwPostEmptyEvent); set before the first setTerrain().
  void setWakeCallback(std::function<void()> wake) { wake_ = std::move(wake); }
  // The image to show (null before the first picture).
  const render::GpuImage* frontImage() const { return front_ ? &front_->colorImage() : nullptr; }
  // Terrain serial-like counter of what the front image shows (incremented on setTerrain()).
  std::uint64_t frontTerrainVersion() const { return frontVersion_; }
  std::uint64_t terrainVersion() const { return terrainVersion_; }
  bool frontIsFine() const { return frontFine_; }
  // The front picture is fine and drawn with a mesh built for its own heights (not an earlier terrain's).
  bool frontIsExact() const { return frontFine_ && frontExact_; }

  // The material layers' albedo of the current terrain as the view paints it (the full-resolution one once the
  // fine mesh has it, the quick copy's before; level 0 of the texels is width x height RGBA8), or null (no
  // layers, or not computed yet). For the 2D preview and screenshots, so they show the same colours.
  const render::TerrainAlbedo* albedo() const;

  // Tests: the front picture as RGBA8 (waits for the GPU); partial redraws off (a retextured terrain is then
  // redrawn whole, in the back image, as any other).
  std::vector<std::uint8_t> readFront() const { return front_ ? front_->readback() : std::vector<std::uint8_t>{}; }
  void setPartialRedraws(bool on) { partialRedraws_ = on; }

  // Feedback for the per-frame triangle budget: the last frame's wall time in ms.
  void frameTime(double ms);
  const ViewportStats& stats() const { return stats_; }

  // A brush stroke drawn live (ui/brush_stroke.hpp, viewport_region.cpp): `map` is the shown terrain (same size)
  // with samples [x0, x1) x [y0, y1) changed, `before` the terrain the front picture shows. Only those samples
  // are re-uploaded (TerrainRenderer::updateRegion) and only their pixels redrawn on the next record(): the cost
  // follows the region. The viewport shows `map` from then on; the caller must not change a map it handed over
  // while a helper job may read it, so this refuses (false: nothing done, try again next frame) while a job
  // runs or would start, or while the front picture is not the fine picture of the current terrain.
  // stride > 1: the live preview of a big brush (TerrainRenderer::updateRegion's stride: its gradients per block).
  bool updateRegion(std::shared_ptr<const Heightmap> map, std::shared_ptr<const Heightmap> before, int x0, int y0,
                    int x1, int y1, int stride = 1);
  // A paint stroke drawn live: the terrain tinted by `mask` (0..1, the shown terrain's size) over samples [x0, x1)
  // x [y0, y1) (TerrainRenderer::updateTint), only their pixels redrawn; refused (false) when updateRegion would be.
  // clearTint(): the tint taken off (its pixels redrawn with the next picture).
  bool updateTint(const Heightmap& mask, int x0, int y0, int x1, int y1);
  void clearTint();
  // The terrain the view shows (null before the first).
  const std::shared_ptr<const Heightmap>& shownMap() const { return map_; }

  // Camera helpers for the controller (use the full terrain when present).
  OrbitCamera resolvedCamera(const ViewSettings& view, float aspect) const;
  // Ray cast from normalised viewport coordinates (0..1, y down) against the heightmap. World metres.
  std::optional<glm::vec3> pick(const ViewSettings& view, float aspect, float u, float v) const;
  // The scene point on the shown terrain over world metres (x east, y south, from the north-west corner).
  std::optional<glm::vec3> surfacePoint(const ViewSettings& view, double xMetres, double yMetres) const;
  // The view-projection matrix of this frame's camera (compute it once, then project() each point with it).
  glm::mat4 viewProjection(const ViewSettings& view, float aspect) const;
  // Where a scene point lands in the view (0..1 across and down); nullopt behind the camera.
  static std::optional<glm::vec2> project(const glm::mat4& viewProjection, const glm::vec3& scene);
  // World metres of a scene point (the inverse of surfacePoint's placement).
  glm::dvec2 worldMetres(const glm::vec3& scene) const;

 private:
  struct Key {
    ViewSettings view;
    std::uint32_t width = 0, height = 0;
    std::uint64_t terrain = 0;
    bool fine = false;
    std::uint64_t mesh = 0;  // fine: fineMeshSerial_ of the mesh drawn
    std::uint64_t region = 0;  // regionSerial_: live brush regions drawn
    bool operator==(const Key&) const = default;
  };
  void ensureTarget(std::unique_ptr<render::OffscreenTarget>& t, std::uint32_t w, std::uint32_t h);
  void startFineBuild();
  void pollFineBuild();
  // Starts the retexture job for map_ if the fine renderer can take it (same size, same exaggeration, a
  // finished mesh for the current view); false if not.
  bool startRetexture();
  void pollRetexture();
  ViewSettings withCamera(const ViewSettings& view, float aspect) const;

  struct FineJob {
    std::shared_ptr<const Heightmap> map;
    float exaggeration = 1.0f;
    std::uint64_t version = 0;
    render::MeshOptions options;  // view-dependent: for one camera and viewport size
    render::LightingParams light;  // the light it computes, if it does
    struct Result {
      render::MeshData mesh;
      std::optional<render::TerrainTextures> textures;  // when the fine renderer holds another heightmap
      std::optional<render::TerrainLighting> lighting;  // when its light is not for these heights and view
      std::optional<render::TerrainAlbedo> albedo;      // when its albedo is not for this terrain (empty: none)
      double ms = 0.0;                                  // build time
    };
    std::future<Result> mesh;
  };
  std::optional<FineJob> building_;
  // Samples [x0, x1] x [y0, y1] (inclusive) of a heightmap; empty when x0 > x1.
  struct GridRect {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    bool empty() const { return x0 > x1 || y0 > y1; }
  };
  struct RetextureJob {
    std::shared_ptr<const Heightmap> map;
    std::uint64_t version = 0;
    struct Result {
      render::TerrainTextures textures;
      std::optional<GridRect> changed;  // samples whose height or water level differ from the fine renderer's
                                        // current map; nullopt: not comparable (redraw everything)
    };
    std::future<Result> result;
  };
  // Where the retextured terrain differs from the picture on screen: the part of it to redraw.
  struct DirtyRegion {
    std::uint64_t version = 0;   // terrainVersion_ of the retextured terrain
    std::uint64_t base = 0;      // the terrain version the front picture must show (fine, mesh baseMesh)
    std::uint64_t baseMesh = 0;
    GridRect rect;               // samples whose pixels may change (empty: none)
    std::shared_ptr<const Heightmap> old;  // the map the front picture shows
  };
  std::optional<DirtyRegion> dirty_;
  // The pixels of a `width` x `height` picture of `view` the dirty region covers (with a margin); nullopt
  // when it is most of the picture or partly behind the camera (redraw it all).
  std::optional<VkRect2D> dirtyPixels(const DirtyRegion& d, const ViewSettings& view, std::uint32_t width,
                                      std::uint32_t height) const;
  // Live brush regions uploaded since the front picture (updateRegion), redrawn by redrawRegion().
  struct LiveRegion {
    GridRect rect;
    std::shared_ptr<const Heightmap> before;
  };
  std::optional<LiveRegion> live_;
  std::uint64_t regionSerial_ = 0;
  // record()'s step for live_: redraws its pixels in the front picture when it shows `wanted` but for them.
  bool redrawRegion(VkCommandBuffer cmd, const ViewSettings& resolved, std::uint32_t width, std::uint32_t height,
                    const Key& wanted);
  // updateRegion() shares the brush's live surface as map_ and fineMap_ while the brush goes on writing it (on the
  // UI thread): before a helper job reads either, they become a copy of it that nobody writes.
  void detachLiveSurface();
  bool liveReady() const;             // updateRegion()'s conditions: no helper job, the front picture fine and current
  void addLiveRect(const GridRect& r, std::shared_ptr<const Heightmap> before);  // to live_, for redrawRegion()
  const Heightmap* liveSurface_ = nullptr;
  // `c` grown over every fine-mesh triangle with a vertex in it and by `reach` samples (clipped to `map`).
  // How far around a changed sample the fragment stage reads (the ray correction's 8 samples, the gradients'
  // stencil; the coarse gradient mips add a pixel or two, the screen margin of dirtyPixels()).
  static constexpr int kFragmentReach = 10;
  GridRect grownByMesh(const GridRect& c, const Heightmap& map, int reach) const;
  std::shared_ptr<const Heightmap> fineMap_, fineWater_;  // what the fine renderer's textures hold
  std::optional<RetextureJob> retexture_;
  // The fine renderer's light for a new sun or exaggeration (same heights).
  struct RelightJob {
    std::uint64_t version = 0;  // fineVersion_ it is for
    render::LightingParams params;
    std::future<render::TerrainLighting> lighting;
  };
  std::optional<RelightJob> relight_;
  void startRelight();
  void pollRelight();
  render::LightingParams lightWanted_;  // the last record()'s view's
  std::uint64_t fineLightVersion_ = 0;  // the terrain version the fine renderer's light was computed for
  std::uint64_t fineAlbedoVersion_ = 0;  // ... and its albedo
  std::shared_ptr<const Materials> materials_;  // map_'s
  std::shared_ptr<const render::TerrainAlbedo> fineAlbedo_, quickAlbedo_;  // what the renderers hold
  // The albedo texture of `map` (its size) for `materials` (masks resampled to the map's size); empty
  // texels without layers.
  static render::TerrainAlbedo albedoFor(const Heightmap& map, const Materials* materials);
  std::shared_ptr<const Heightmap> quickMap_;  // what the coarse renderer holds
  // The coarse renderer's light and albedo for the quick copy (a few ms: off the render thread too).
  struct QuickJob {
    std::uint64_t version = 0;
    std::shared_ptr<const Heightmap> map;
    struct Result {
      std::optional<render::TerrainLighting> lighting;
      std::optional<render::TerrainAlbedo> albedo;
    };
    std::future<Result> result;
  };
  std::optional<QuickJob> quick_;
  std::uint64_t coarseLightVersion_ = 0, coarseAlbedoVersion_ = 0;
  std::uint64_t coarseSerial_ = 0;  // incremented when the coarse renderer's light or albedo changes
  // Applies a finished quick job; starts one when the coarse renderer's light or albedo is out of date.
  void pollQuick();
  bool fineMeshStale_ = false;  // the fine mesh was built for an earlier terrain (retextured since)
  std::uint64_t fineMeshSerial_ = 0;  // incremented when the fine renderer's mesh or light changes
  bool fineQueued_ = false;  // a newer full terrain waits for building_ to finish
  std::uint64_t fineVersion_ = 0;  // terrainVersion_ the fine renderer holds
  render::MeshOptions fineOptions_;  // the view its mesh was built for
  render::MeshOptions fineDesired_;  // the view the next build is for
  render::TerrainBounds bounds_;   // of map_ at meshExaggeration_ (camera fitting)

  const render::Context& ctx_;
  render::TerrainRenderer coarse_;
  render::TerrainRenderer fine_;
  std::shared_ptr<const Heightmap> water_;  // its lakes' and rivers' water surface (null: none)
  std::shared_ptr<const Heightmap> map_;  // what the renderers show (the fine one when available)
  bool mapIsPreview_ = false;
  float meshExaggeration_ = 1.0f;
  VkFormat format_ = VK_FORMAT_R8G8B8A8_UNORM;
  std::unique_ptr<render::OffscreenTarget> front_, back_, spare_;
  std::optional<Key> frontKey_;
  std::optional<Key> backKey_;   // the fine picture in progress in back_
  std::uint32_t progress_ = 0;   // triangles of backKey_ drawn so far
  int pictureFrames_ = 0;
  std::uint64_t pictureStart_ = 0;
  bool busy_ = false;
  bool waitingOnJob_ = false;
  bool partialRedraws_ = true;
  std::function<void()> wake_;
  bool frontFine_ = false;
  bool frontExact_ = false;
  std::uint64_t terrainVersion_ = 0, frontVersion_ = 0;
  std::uint32_t budget_ = 16000;
  bool chunkedLastFrame_ = false;
  ViewportStats stats_;
};

}  // namespace orogen::ui
