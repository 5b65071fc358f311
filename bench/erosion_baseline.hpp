// Baseline for bench/erosion_particle_bench.cpp: a faithful scalar C++ port of Sebastian Lague's public
// droplet erosion (github.com/SebLague/Hydraulic-Erosion, Assets/Scripts/Erosion.cs, after Beyer 2015),
// single thread, with its default parameters. Kept as in the original, including its quirks:
//   - System.Random (the .NET legacy subtractive generator) and integer start positions;
//   - jagged per-cell brush arrays (erosionBrushIndices / erosionBrushWeights), built once per map size
//     (like the component's cache; the bench builds them outside the timed loop);
//   - the brush is centred on the cell's north-west node, erosion clamps at height 0;
//   - speed = sqrt(speed^2 + deltaHeight * gravity) (its sign and possible NaN are kept);
//   - Mathf.Max/Min semantics ((a > b) ? a : b), Mathf.Sqrt through double.
// Heights are the map's own units (Lague's maps are 0..1), steps are one cell.
#pragma once

#include <cmath>
#include <cstdlib>
#include <vector>

namespace orogen::bench {

// .NET System.Random (legacy Knuth subtractive generator, as seeded by new System.Random(seed)).
class DotNetRandom {
 public:
  explicit DotNetRandom(int seed) {
    const int subtraction = (seed == -2147483647 - 1) ? 2147483647 : std::abs(seed);
    int mj = 161803398 - subtraction;
    seedArray_[55] = mj;
    int mk = 1;
    for (int i = 1; i < 55; ++i) {
      const int ii = (21 * i) % 55;
      seedArray_[ii] = mk;
      mk = mj - mk;
      if (mk < 0) mk += kMBig;
      mj = seedArray_[ii];
    }
    for (int k = 1; k < 5; ++k)
      for (int i = 1; i < 56; ++i) {
        seedArray_[i] -= seedArray_[1 + (i + 30) % 55];
        if (seedArray_[i] < 0) seedArray_[i] += kMBig;
      }
  }
  int next(int minValue, int maxValue) {
    const long long range = (long long)maxValue - minValue;
    return int(sample() * double(range)) + minValue;
  }

 private:
  static constexpr int kMBig = 2147483647;
  double sample() { return internalSample() * (1.0 / kMBig); }
  int internalSample() {
    int locINext = inext_, locINextp = inextp_;
    if (++locINext >= 56) locINext = 1;
    if (++locINextp >= 56) locINextp = 1;
    int retVal = seedArray_[locINext] - seedArray_[locINextp];
    if (retVal == kMBig) retVal--;
    if (retVal < 0) retVal += kMBig;
    seedArray_[locINext] = retVal;
    inext_ = locINext;
    inextp_ = locINextp;
    return retVal;
  }
  int seedArray_[56] = {};
  int inext_ = 0, inextp_ = 21;
};

class LagueErosion {
 public:
  int seed = 0;
  int erosionRadius = 3;
  float inertia = .05f;
  float sedimentCapacityFactor = 4;
  float minSedimentCapacity = .01f;
  float erodeSpeed = .3f;
  float depositSpeed = .3f;
  float evaporateSpeed = .01f;
  float gravity = 4;
  int maxDropletLifetime = 30;
  float initialWaterVolume = 1;
  float initialSpeed = 1;

  // Builds the brush (Initialize with resetSeed = true).
  void initialize(int mapSize) {
    prng_ = DotNetRandom(seed);
    initializeBrushIndices(mapSize, erosionRadius);
  }

  // Restarts the generator (Initialize with resetSeed = true, same map size).
  void reseed() { prng_ = DotNetRandom(seed); }

  void erode(float* map, int mapSize, int numIterations) {
    for (int iteration = 0; iteration < numIterations; iteration++) {
      float posX = float(prng_.next(0, mapSize - 1));
      float posY = float(prng_.next(0, mapSize - 1));
      float dirX = 0, dirY = 0;
      float speed = initialSpeed;
      float water = initialWaterVolume;
      float sediment = 0;

      for (int lifetime = 0; lifetime < maxDropletLifetime; lifetime++) {
        const int nodeX = int(posX), nodeY = int(posY);
        const int dropletIndex = nodeY * mapSize + nodeX;
        const float cellOffsetX = posX - float(nodeX);
        const float cellOffsetY = posY - float(nodeY);

        const HeightAndGradient hg = calculateHeightAndGradient(map, mapSize, posX, posY);
        dirX = (dirX * inertia - hg.gradientX * (1 - inertia));
        dirY = (dirY * inertia - hg.gradientY * (1 - inertia));
        const float len = sqrtf(dirX * dirX + dirY * dirY);
        if (len != 0) {
          dirX /= len;
          dirY /= len;
        }
        posX += dirX;
        posY += dirY;
        if ((dirX == 0 && dirY == 0) || posX < 0 || posX >= float(mapSize - 1) || posY < 0 ||
            posY >= float(mapSize - 1))
          break;

        const float newHeight = calculateHeightAndGradient(map, mapSize, posX, posY).height;
        const float deltaHeight = newHeight - hg.height;
        const float sedimentCapacity =
            max(-deltaHeight * speed * water * sedimentCapacityFactor, minSedimentCapacity);

        if (sediment > sedimentCapacity || deltaHeight > 0) {
          const float amountToDeposit =
              (deltaHeight > 0) ? min(deltaHeight, sediment) : (sediment - sedimentCapacity) * depositSpeed;
          sediment -= amountToDeposit;
          map[dropletIndex] += amountToDeposit * (1 - cellOffsetX) * (1 - cellOffsetY);
          map[dropletIndex + 1] += amountToDeposit * cellOffsetX * (1 - cellOffsetY);
          map[dropletIndex + mapSize] += amountToDeposit * (1 - cellOffsetX) * cellOffsetY;
          map[dropletIndex + mapSize + 1] += amountToDeposit * cellOffsetX * cellOffsetY;
        } else {
          const float amountToErode = min((sedimentCapacity - sediment) * erodeSpeed, -deltaHeight);
          const std::vector<int>& indices = erosionBrushIndices_[std::size_t(dropletIndex)];
          const std::vector<float>& weights = erosionBrushWeights_[std::size_t(dropletIndex)];
          for (std::size_t b = 0; b < indices.size(); b++) {
            const int nodeIndex = indices[b];
            const float weighedErodeAmount = amountToErode * weights[b];
            const float deltaSediment = (map[nodeIndex] < weighedErodeAmount) ? map[nodeIndex] : weighedErodeAmount;
            map[nodeIndex] -= deltaSediment;
            sediment += deltaSediment;
          }
        }
        speed = sqrtf(speed * speed + deltaHeight * gravity);
        water *= (1 - evaporateSpeed);
      }
    }
  }

 private:
  struct HeightAndGradient {
    float height, gradientX, gradientY;
  };
  static float max(float a, float b) { return (a > b) ? a : b; }  // Mathf.Max
  static float min(float a, float b) { return (a < b) ? a : b; }  // Mathf.Min
  static float sqrtf(float x) { return float(std::sqrt(double(x))); }  // Mathf.Sqrt

  static HeightAndGradient calculateHeightAndGradient(const float* nodes, int mapSize, float posX, float posY) {
    const int coordX = int(posX), coordY = int(posY);
    const float x = posX - float(coordX), y = posY - float(coordY);
    const int nodeIndexNW = coordY * mapSize + coordX;
    const float heightNW = nodes[nodeIndexNW];
    const float heightNE = nodes[nodeIndexNW + 1];
    const float heightSW = nodes[nodeIndexNW + mapSize];
    const float heightSE = nodes[nodeIndexNW + mapSize + 1];
    const float gradientX = (heightNE - heightNW) * (1 - y) + (heightSE - heightSW) * y;
    const float gradientY = (heightSW - heightNW) * (1 - x) + (heightSE - heightNE) * x;
    const float height = heightNW * (1 - x) * (1 - y) + heightNE * x * (1 - y) + heightSW * (1 - x) * y + heightSE * x * y;
    return {height, gradientX, gradientY};
  }

  void initializeBrushIndices(int mapSize, int radius) {
    const std::size_t n = std::size_t(mapSize) * std::size_t(mapSize);
    erosionBrushIndices_.assign(n, {});
    erosionBrushWeights_.assign(n, {});
    std::vector<int> xOffsets(std::size_t(radius * radius * 4)), yOffsets(xOffsets.size());
    std::vector<float> weights(xOffsets.size());
    float weightSum = 0;
    int addIndex = 0;
    for (std::size_t i = 0; i < n; i++) {
      const int centreX = int(i % std::size_t(mapSize)), centreY = int(i / std::size_t(mapSize));
      if (centreY <= radius || centreY >= mapSize - radius || centreX <= radius + 1 || centreX >= mapSize - radius) {
        weightSum = 0;
        addIndex = 0;
        for (int y = -radius; y <= radius; y++)
          for (int x = -radius; x <= radius; x++) {
            const float sqrDst = float(x * x + y * y);
            if (sqrDst < float(radius * radius)) {
              const int coordX = centreX + x, coordY = centreY + y;
              if (coordX >= 0 && coordX < mapSize && coordY >= 0 && coordY < mapSize) {
                const float weight = 1 - sqrtf(sqrDst) / float(radius);
                weightSum += weight;
                weights[std::size_t(addIndex)] = weight;
                xOffsets[std::size_t(addIndex)] = x;
                yOffsets[std::size_t(addIndex)] = y;
                addIndex++;
              }
            }
          }
      }
      const int numEntries = addIndex;
      erosionBrushIndices_[i].resize(std::size_t(numEntries));
      erosionBrushWeights_[i].resize(std::size_t(numEntries));
      for (int j = 0; j < numEntries; j++) {
        erosionBrushIndices_[i][std::size_t(j)] =
            (yOffsets[std::size_t(j)] + centreY) * mapSize + xOffsets[std::size_t(j)] + centreX;
        erosionBrushWeights_[i][std::size_t(j)] = weights[std::size_t(j)] / weightSum;
      }
    }
  }

  DotNetRandom prng_{0};
  std::vector<std::vector<int>> erosionBrushIndices_;
  std::vector<std::vector<float>> erosionBrushWeights_;
};

}  // namespace orogen::bench
