// Orbit camera maths: world placement of the terrain, framing, and view/projection matrices.
//
// World space: metres, x east, y up, z south; the terrain is centred on x = z = 0, sample (gx, gy) sits at
// (gx * spacing - X/2, height * maxHeight * exaggeration, gy * spacing - Z/2). Projection: Vulkan clip space
// (depth 0..1, y down), near/far fitted to the terrain's bounding box.
#pragma once

#include <glm/glm.hpp>

#include "core/heightmap.hpp"
#include "core/view_settings.hpp"

namespace orogen::render {

struct TerrainBounds {
  glm::vec3 min{0.0f}, max{0.0f};
  glm::vec3 centre() const { return 0.5f * (min + max); }
  float radius() const { return 0.5f * glm::length(max - min); }
};

// Bounds of the displayed terrain (heights scaled by maxHeight * exaggeration).
TerrainBounds terrainBounds(const Heightmap& map, float exaggeration);

// The camera as it will be used: when camera.distance <= 0, target = the bounds' centre and distance such
// that the whole box is in view at this yaw/pitch (a small margin around it).
OrbitCamera resolveCamera(const OrbitCamera& camera, const TerrainBounds& bounds, float aspect);

struct CameraMatrices {
  glm::mat4 view{1.0f}, proj{1.0f}, viewProj{1.0f};
  glm::vec3 eye{0.0f};
  float nearPlane = 1.0f, farPlane = 1000.0f;
  float fogStart = 0.0f, fogEnd = 1.0f;  // distance range the terrain spans from the eye (for fog)
};

// Matrices of a resolved camera (see resolveCamera) for an aspect ratio width / height.
CameraMatrices cameraMatrices(const OrbitCamera& camera, const TerrainBounds& bounds, float aspect);

// Unit vector from the target towards the eye for yaw/pitch in degrees (yaw 0: eye to the south).
glm::vec3 orbitDirection(float yawDegrees, float pitchDegrees);

}  // namespace orogen::render
