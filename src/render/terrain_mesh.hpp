// The renderer's view mesh: the builder lives in core (core/terrain_mesh.hpp, shared with the mesh exports of
// io/export.hpp); this header names it in orogen::render and adds the renderer's screen-space default.
#pragma once

#include "core/terrain_mesh.hpp"

namespace orogen::render {

using mesh::buildTerrainMesh;
using mesh::isRtinSize;
using mesh::kDefaultMaxErrorMetres;
using mesh::MeshData;
using mesh::MeshOptions;
using mesh::parseMeshResolution;

// Default screen-space bound for viewMeshOptions(): the mesh deviates by at most this many pixels (0.5 keeps
// the default 1280x720 view within RMSE 3/255 of the full mesh, docs/rendering.md).
inline constexpr float kDefaultMaxErrorPixels = 0.5f;

}  // namespace orogen::render
