// Subdivision terrains: diamond-square (Fournier, Fussell & Carpenter 1982) and square midpoint
// displacement, on a (2^n + 1)^2 grid.
//
// Size handling: both algorithms only work on a square grid of 2^n + 1 samples. For any other requested
// size W x H the grid is generated at the next 2^n + 1 >= max(W, H) and the top-left W x H samples are kept
// (cropped, not resampled: the roughness and sample spacing stay exactly what was asked for, nothing is
// blurred). A 2^n + 1 square size uses the whole grid.
//
// Randomness: the displacement of a sample is a hash of its position on a fixed 16385-sample reference
// lattice and the seed, not of the order of computation. So results do not depend on the thread count, and a
// 2^n + 1 grid is, at its shared samples, the same terrain as the next finer grid's first levels (the 513^2
// map and a 1025^2 map downsampled to 513^2 show the same landforms). The nodes scale each map by its own
// raw range (subdivisionRange), so heights at shared samples agree up to that scale: within 0.5% at
// roughness <= 0.6, the finer grid a little taller at high roughness (its extra levels add to the swing).
//
// Tileable: neighbours and hashes wrap around the grid, the four corners share one seed and the last
// row/column equals the first, so copies of the (2^n + 1)^2 map placed side by side join seamlessly
// (sharing their edge samples). With cropping only 2^n + 1 sizes tile.
#pragma once

#include <cstdint>

namespace orogen {
class RowRunner;
}

namespace orogen::noise {

struct SubdivisionSettings {
  bool diamondSquare = true;  // false: midpoint displacement (edge midpoints from their two endpoints)
  double roughness = 0.5;     // displacement amplitude ratio between successive levels, [0, 1]
  bool tileable = false;
  std::uint64_t seed = 0;
};

inline constexpr int kReferenceLattice = 16384;  // reference lattice cells (kMaxSize - 1)

// The grid size used for a W x H request: the smallest 2^n + 1 >= max(w, h).
int subdivisionGridSize(int width, int height);

// Uniform pseudo-random value in [-1, 1) for reference-lattice position (x, y).
float latticeRandom(std::uint32_t x, std::uint32_t y, std::uint64_t seed);

// Bound on |raw value| for the given roughness (sum of all level amplitudes of a 16385 grid). A worst case
// that real maps never come near (their raw swing is 0.4-0.95 times it, not the 2 times it spans; the
// rougher, the less): the nodes used to divide by it, which gave the default diamond-square map about a
// third of the swing `amplitude` promised. Scaling now uses subdivisionRange().
double subdivisionBound(double roughness);

struct SubdivisionRange {
  float lo = 0.0f, hi = 0.0f;  // min and max raw value
};

// Min and max of the w x h samples grid[y * stride + x]: the range the nodes map onto elevation -/+
// amplitude, so `amplitude` is the half swing of the heights the user gets (exactly, for every size, seed
// and roughness). Rows are scanned in parallel and reduced in row order (min/max: exact for any thread
// count). Returns false if cancelled.
bool subdivisionRange(const float* grid, int stride, int w, int h, RowRunner& rows, SubdivisionRange& out);

// Fills grid[y * n + x] (n = 2^k + 1) with raw heights: corners are latticeRandom() of the corner
// positions (amplitude 1) and are never changed afterwards; level l adds displacements of amplitude
// roughness^l. Returns false if cancelled.
bool subdivide(const SubdivisionSettings& s, int n, float* grid, RowRunner& rows);

}  // namespace orogen::noise
