#include "render/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace orogen::render {

TerrainBounds terrainBounds(const Heightmap& map, float exaggeration) {
  float lo = 0.0f, hi = 0.0f;
  if (!map.empty()) {
    const auto [mn, mx] = std::minmax_element(map.data().begin(), map.data().end());
    lo = *mn;
    hi = *mx;
  }
  const float scale = float(map.extent().maxHeightMetres) * exaggeration;
  float y0 = lo * scale, y1 = hi * scale;
  if (y0 > y1) std::swap(y0, y1);
  if (y1 - y0 < 1e-3f) y1 = y0 + 1e-3f;
  const float hx = 0.5f * float(map.extent().sizeMetres), hz = 0.5f * float(map.depthMetres());
  TerrainBounds b{{-hx, y0, -hz}, {hx, y1, hz}, terrainFitPoints(map)};
  for (glm::vec3& p : b.fitPoints) p.y *= scale;
  return b;
}

std::vector<glm::vec3> terrainFitPoints(const Heightmap& map) {
  std::vector<glm::vec3> pts;
  if (map.empty()) return pts;
  constexpr int kBlocks = 16;
  const int w = map.width(), h = map.height();
  const float spacing = float(map.spacingMetres());
  const float hx = 0.5f * float(map.extent().sizeMetres), hz = 0.5f * float(map.depthMetres());
  for (int by = 0; by <= kBlocks; ++by)
    for (int bx = 0; bx <= kBlocks; ++bx) {
      // The highest sample around grid point (bx, by) of a kBlocks x kBlocks lattice.
      const int cx = bx * (w - 1) / kBlocks, cy = by * (h - 1) / kBlocks;
      const int rx = std::max(1, (w - 1) / (2 * kBlocks)), ry = std::max(1, (h - 1) / (2 * kBlocks));
      float best = -1e30f;
      for (int y = std::max(0, cy - ry); y <= std::min(h - 1, cy + ry); y += std::max(1, ry / 4))
        for (int x = std::max(0, cx - rx); x <= std::min(w - 1, cx + rx); x += std::max(1, rx / 4))
          best = std::max(best, map.at(x, y));
      pts.emplace_back(float(cx) * spacing - hx, best, float(cy) * spacing - hz);
    }
  return pts;
}

glm::vec3 orbitDirection(float yawDegrees, float pitchDegrees) {
  const float yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
  return {-std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
}

namespace {
void basis(const OrbitCamera& c, glm::vec3& dir, glm::vec3& right, glm::vec3& up) {
  dir = orbitDirection(c.yawDegrees, std::clamp(c.pitchDegrees, -89.5f, 89.5f));
  const glm::vec3 forward = -dir;
  right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
  up = glm::cross(right, forward);
}
}  // namespace

OrbitCamera resolveCamera(const OrbitCamera& camera, const TerrainBounds& b, float aspect) {
  OrbitCamera c = camera;
  if (c.distance > 0.0f) return c;
  const glm::vec3 target = b.centre();
  c.targetX = target.x;
  c.targetY = target.y;
  c.targetZ = target.z;
  glm::vec3 dir, right, up;
  basis(c, dir, right, up);
  const float tanY = std::tan(glm::radians(std::clamp(c.fovYDegrees, 1.0f, 170.0f)) * 0.5f);
  const float tanX = tanY * std::max(aspect, 1e-3f);
  float d = 0.0f;
  std::vector<glm::vec3> pts = b.fitPoints;
  for (int i = 0; i < 8; ++i) {  // the box's floor always; its top only when there are no fit points
    const bool top = (i & 2) != 0;
    if (top && !b.fitPoints.empty()) continue;
    pts.emplace_back((i & 1) ? b.max.x : b.min.x, top ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
  }
  for (const glm::vec3& p : pts) {
    const glm::vec3 o = p - target;
    const float depthOffset = glm::dot(o, -dir);
    d = std::max({d, std::fabs(glm::dot(o, right)) / tanX - depthOffset, std::fabs(glm::dot(o, up)) / tanY - depthOffset});
  }
  c.distance = std::max(d * 1.04f, 1.0f);
  return c;
}

CameraMatrices cameraMatrices(const OrbitCamera& c, const TerrainBounds& b, float aspect) {
  CameraMatrices m;
  glm::vec3 dir, right, up;
  basis(c, dir, right, up);
  const glm::vec3 target(c.targetX, c.targetY, c.targetZ);
  m.eye = target + dir * std::max(c.distance, 1e-3f);
  m.view = glm::lookAt(m.eye, target, up);
  float nearest = 1e30f, farthest = 0.0f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 p((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
    const float depth = glm::dot(p - m.eye, -dir);
    nearest = std::min(nearest, depth);
    farthest = std::max(farthest, depth);
  }
  m.farPlane = std::max(farthest * 1.02f, 10.0f);
  m.nearPlane = std::max(nearest * 0.98f, m.farPlane * 1e-4f);
  m.proj = glm::perspective(glm::radians(std::clamp(c.fovYDegrees, 1.0f, 170.0f)), std::max(aspect, 1e-3f), m.nearPlane,
                            m.farPlane);
  m.proj[1][1] *= -1.0f;  // Vulkan clip space is y-down
  m.viewProj = m.proj * m.view;
  const float centreDistance = glm::length(b.centre() - m.eye);
  m.fogStart = std::max(0.0f, centreDistance - b.radius());
  m.fogEnd = centreDistance + b.radius();
  return m;
}

glm::mat4 tileClip(std::uint32_t pictureWidth, std::uint32_t pictureHeight, std::int32_t offsetX, std::int32_t offsetY,
                   std::uint32_t tileWidth, std::uint32_t tileHeight) {
  // Picture NDC x maps to pixel (x + 1) / 2 * W; the tile's NDC is that pixel, less the offset, over the
  // tile's width: x * W / w + (W - 2 * offset - w) / w (times clip w, so the matrix works in clip space).
  // The same for y (Vulkan NDC y = -1 is the top row).
  glm::mat4 m(1.0f);
  const double W = pictureWidth, H = pictureHeight, w = tileWidth, h = tileHeight;
  m[0][0] = float(W / w);
  m[3][0] = float((W - 2.0 * offsetX - w) / w);
  m[1][1] = float(H / h);
  m[3][1] = float((H - 2.0 * offsetY - h) / h);
  return m;
}

MeshOptions viewMeshOptions(const OrbitCamera& camera, const TerrainBounds& b, float aspect, std::uint32_t viewportHeight,
                            float pixels) {
  const glm::vec3 eye = cameraMatrices(camera, b, aspect).eye;
  const float fovY = glm::radians(std::clamp(camera.fovYDegrees, 1.0f, 170.0f));
  MeshOptions o;
  o.mode = MeshOptions::Mode::Adaptive;
  o.viewErrorPerMetre = pixels * 2.0f * std::tan(fovY * 0.5f) / float(std::max(viewportHeight, 1u));
  // The least bound: the one at the terrain point nearest to the eye (never below 0.1 m).
  const float nearest = std::max(glm::length(glm::clamp(eye, b.min, b.max) - eye), 0.01f * b.radius());
  o.maxErrorMetres = std::max(0.1f, pixels * (2.0f * nearest * std::tan(fovY * 0.5f) / float(std::max(viewportHeight, 1u))));
  o.eyeX = eye.x;
  o.eyeY = eye.y;
  o.eyeZ = eye.z;
  return o;
}

}  // namespace orogen::render
