// Heightmap: the core's one data type for terrain.
//
// Memory layout: float32, row-major, data[y * width + x]. Row 0 is the north edge (world -Z), column 0 the
// west edge (world -X). Heights are normalised: 1.0 == the document's maximum height (maxHeightMetres);
// values may leave [0, 1] (a filter can push them out), exporters and the UI convert to metres.
//
// World extents: the terrain is sizeMetres wide along X; pixels are square, so the spacing between samples
// is sizeMetres / (width - 1) and the Z extent is spacing * (height - 1).
//
// Thread safety: a const Heightmap may be read from any number of threads.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/huge_pages.hpp"

namespace orogen {

inline constexpr int kMinSize = 2;
inline constexpr int kMaxSize = 16385;

struct WorldExtent {
  double sizeMetres = 10000.0;      // X extent of the world (west to east)
  double maxHeightMetres = 2000.0;  // metres that height 1.0 stands for
  // A map that is a window of a larger world (a tile and its halo, core/tiling.hpp): the world's samples on a
  // side (0: the map is the whole world) and the world column and row of the map's sample (0, 0). The spacing
  // is the world's, so a window's samples sit exactly where the whole world's do.
  int worldWidth = 0, worldHeight = 0;
  int originX = 0, originY = 0;
};

class Heightmap {
 public:
  Heightmap() = default;
  // Allocates width x height samples set to `fill`. Sizes must be in [kMinSize, kMaxSize] (asserted).
  Heightmap(int width, int height, WorldExtent extent = {}, float fill = 0.0f);
  // Allocates width x height samples and leaves them unwritten: for maps that are written whole before they
  // are read (the evaluator's node outputs). A map of 4 MiB or more sits on transparent huge pages, so
  // writing it first costs one page fault per 2 MiB, taken by the threads that write it.
  struct Uninitialised {};
  Heightmap(int width, int height, WorldExtent extent, Uninitialised);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t sampleCount() const { return data_.size(); }
  bool empty() const { return data_.empty(); }
  const WorldExtent& extent() const { return extent_; }
  void setExtent(const WorldExtent& extent) { extent_ = extent; }

  // Metres between neighbouring samples (same along X and Z): the world's.
  double spacingMetres() const { return extent_.sizeMetres / double(worldWidth() - 1); }
  // This map's own extents: Z always, X for a window (the whole world's is sizeMetres).
  double depthMetres() const { return spacingMetres() * double(height_ - 1); }
  double widthMetres() const { return isWindow() ? spacingMetres() * double(width_ - 1) : extent_.sizeMetres; }

  // Where the map sits in its world (a whole-world map: at 0, 0 with the world's size).
  bool isWindow() const { return extent_.worldWidth > 0; }
  int worldWidth() const { return isWindow() ? extent_.worldWidth : width_; }
  int worldHeight() const { return isWindow() ? extent_.worldHeight : height_; }
  int originX() const { return extent_.originX; }
  int originY() const { return extent_.originY; }
  double worldDepthMetres() const { return spacingMetres() * double(worldHeight() - 1); }

  float& at(int x, int y) { return data_[std::size_t(y) * std::size_t(width_) + std::size_t(x)]; }
  float at(int x, int y) const { return data_[std::size_t(y) * std::size_t(width_) + std::size_t(x)]; }
  float* row(int y) { return data_.data() + std::size_t(y) * std::size_t(width_); }
  const float* row(int y) const { return data_.data() + std::size_t(y) * std::size_t(width_); }
  std::span<float> data() { return data_; }
  std::span<const float> data() const { return data_; }

  // Bilinear sample at fractional pixel coordinates, clamped to the edges.
  float sampleBilinear(double x, double y) const;
  // A copy resampled to a new size (bilinear), keeping the world extent (a window's own extent, as a whole).
  Heightmap resampled(int width, int height) const;

  bool operator==(const Heightmap& other) const {
    return width_ == other.width_ && height_ == other.height_ && data_ == other.data_;
  }

 private:
  int width_ = 0;
  int height_ = 0;
  WorldExtent extent_;
  std::vector<float, UninitHugePageAllocator<float>> data_;
};

}  // namespace orogen
