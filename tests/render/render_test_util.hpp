// Shared helpers for the render tests: one validated lavapipe Context per test process (checked for zero
// validation messages after it is destroyed, leak reports included), synthetic heightmaps, pixel helpers.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>

#include "core/heightmap.hpp"
#include "render/context.hpp"
#include "render/headless.hpp"

namespace orogen::render::test {

// The process-wide Context (validation on); the test fails if creating it fails.
Context& context();

// A rough synthetic terrain: a few octaves of sines with a ridge, values in about [0, 1].
Heightmap syntheticTerrain(int size, double sizeMetres = 10000.0, double maxHeightMetres = 2000.0);

inline std::array<int, 3> pixel(const Image& img, std::uint32_t x, std::uint32_t y) {
  const std::size_t i = (std::size_t(y) * img.width + x) * 4;
  return {img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]};
}

inline std::array<int, 3> toBytes(const Rgb& c) {
  auto b = [](float v) { return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return {b(c[0]), b(c[1]), b(c[2])};
}

inline int maxDiff(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

// Writes `img` under $OROGEN_TEST_OUTPUT (if set) for a person to look at.
void maybeSave(const Image& img, const std::string& name);

}  // namespace orogen::render::test
