// Mesh files (.obj, .glb) for exportHeightmap() (internal to src/io; export.cpp writes the sidecar).
//
// Both formats are written as they are produced, in blocks of vertices and triangles formatted in parallel
// on the RowRunner and appended to the file in order, so memory stays a few blocks whatever the mesh's size.
// .glb is written directly (the binary glTF container: 12-byte header, a JSON chunk, a BIN chunk with
// positions, normals, UVs and uint32 indices, in that order); its JSON is what tinygltf writes for the same
// model, so the files are byte-identical to the earlier tinygltf exports. .obj numbers are std::to_chars's
// shortest round-trip forms.
#pragma once

#include <cstddef>
#include <filesystem>

#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "io/export.hpp"

namespace orogen::io {

struct MeshFileInfo {
  int gridWidth = 0, gridHeight = 0;  // the sample grid the vertices come from (after meshResolution)
  std::size_t vertices = 0, triangles = 0;
  bool errorBounded = false;          // HeightExportOptions::meshErrorMetres > 0: an RTIN mesh
  double measuredErrorMetres = 0.0;   // error-bounded: the largest distance of a sample from the surface
};

// Writes `map` as a mesh to `path` (atomically, io/atomic_file.hpp) in `format` (Obj or Glb), with
// opt.meshResolution, opt.meshErrorMetres and opt.progress. Checks those options (usage errors).
Result<MeshFileInfo> writeMeshFile(const Heightmap& map, const std::filesystem::path& path, ExportFormat format,
                                   const HeightExportOptions& opt, RowRunner* rows);

}  // namespace orogen::io
