// Orbit camera maths: world placement of the terrain, framing, and view/projection matrices.
//
// World space: metres, x east, y up, z south; the terrain is centred on x = z = 0, sample (gx, gy) sits at
// (gx * spacing - X/2, height * maxHeight * exaggeration, gy * spacing - Z/2). Projection: Vulkan clip space
// (depth 0..1, y down), near/far fitted to the terrain's bounding box.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "core/heightmap.hpp"
#include "core/view_settings.hpp"
#include "render/terrain_mesh.hpp"

namespace orogen::render {

struct TerrainBounds {
  glm::vec3 min{0.0f}, max{0.0f};
  // Points on the terrain surface (a coarse grid of local maxima) used to frame it tightly; may be empty.
  std::vector<glm::vec3> fitPoints;
  glm::vec3 centre() const { return 0.5f * (min + max); }
  float radius() const { return 0.5f * glm::length(max - min); }
};

// Bounds of the displayed terrain (heights scaled by maxHeight * exaggeration).
TerrainBounds terrainBounds(const Heightmap& map, float exaggeration);
// Fit points in normalised height units (y = height, not metres): scale y with maxHeight * exaggeration.
std::vector<glm::vec3> terrainFitPoints(const Heightmap& map);

// The camera as it will be used: when camera.distance <= 0, target = the bounds' centre and distance such
// that the whole terrain (its fit points and the box's floor) is in view at this yaw/pitch, with a margin.
OrbitCamera resolveCamera(const OrbitCamera& camera, const TerrainBounds& bounds, float aspect);

struct CameraMatrices {
  glm::mat4 view{1.0f}, proj{1.0f}, viewProj{1.0f};
  glm::vec3 eye{0.0f};
  float nearPlane = 1.0f, farPlane = 1000.0f;
  float fogStart = 0.0f, fogEnd = 1.0f;  // distance range the terrain spans from the eye (for fog)
};

// Matrices of a resolved camera (see resolveCamera) for an aspect ratio width / height.
CameraMatrices cameraMatrices(const OrbitCamera& camera, const TerrainBounds& bounds, float aspect);

// The view-dependent Adaptive mesh for a resolved `camera` and a viewport `viewportHeight` pixels tall: every
// sample's error bound projects to at most `pixels` pixels at its distance from the eye (maxErrorMetres: the
// bound at the terrain point nearest to the eye, never below 0.1 m).
MeshOptions viewMeshOptions(const OrbitCamera& camera, const TerrainBounds& bounds, float aspect,
                            std::uint32_t viewportHeight, float pixels);

// Clip-space transform from a projection for a whole picture (pictureWidth x pictureHeight pixels) to the
// projection of its tile of tileWidth x tileHeight pixels whose top-left pixel is (offsetX, offsetY): an
// off-centre frustum, multiplied on the left of viewProj. Rasterising the tiles gives the picture's pixels
// (up to rounding of the positions); the identity when the tile is the picture.
glm::mat4 tileClip(std::uint32_t pictureWidth, std::uint32_t pictureHeight, std::int32_t offsetX, std::int32_t offsetY,
                   std::uint32_t tileWidth, std::uint32_t tileHeight);

// Unit vector from the target towards the eye for yaw/pitch in degrees (yaw 0: eye to the south).
glm::vec3 orbitDirection(float yawDegrees, float pitchDegrees);

}  // namespace orogen::render
