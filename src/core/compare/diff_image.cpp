#include "core/compare/diff_image.hpp"

#include <algorithm>
#include <array>

#include "core/compare/compare.hpp"

namespace orogen::compare {
namespace {

struct Glyph {
  char c;
  std::array<std::uint8_t, 7> rows;  // 5 bits each, bit 4 = the leftmost pixel
};

// 5x7 glyphs of the characters a legend needs.
constexpr Glyph kFont[] = {
    {'0', {0b01110, 0b10001, 0b10011, 0b10101, 0b11001, 0b10001, 0b01110}},
    {'1', {0b00100, 0b01100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110}},
    {'2', {0b01110, 0b10001, 0b00001, 0b00010, 0b00100, 0b01000, 0b11111}},
    {'3', {0b11110, 0b00001, 0b00001, 0b01110, 0b00001, 0b00001, 0b11110}},
    {'4', {0b00010, 0b00110, 0b01010, 0b10010, 0b11111, 0b00010, 0b00010}},
    {'5', {0b11111, 0b10000, 0b11110, 0b00001, 0b00001, 0b10001, 0b01110}},
    {'6', {0b00110, 0b01000, 0b10000, 0b11110, 0b10001, 0b10001, 0b01110}},
    {'7', {0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b01000, 0b01000}},
    {'8', {0b01110, 0b10001, 0b10001, 0b01110, 0b10001, 0b10001, 0b01110}},
    {'9', {0b01110, 0b10001, 0b10001, 0b01111, 0b00001, 0b00010, 0b01100}},
    {'-', {0b00000, 0b00000, 0b00000, 0b11111, 0b00000, 0b00000, 0b00000}},
    {'+', {0b00000, 0b00100, 0b00100, 0b11111, 0b00100, 0b00100, 0b00000}},
    {'.', {0b00000, 0b00000, 0b00000, 0b00000, 0b00000, 0b01100, 0b01100}},
    {'e', {0b00000, 0b00000, 0b01110, 0b10001, 0b11111, 0b10000, 0b01110}},
    {'m', {0b00000, 0b00000, 0b11010, 0b10101, 0b10101, 0b10101, 0b10101}},
    {'A', {0b01110, 0b10001, 0b10001, 0b11111, 0b10001, 0b10001, 0b10001}},
    {'B', {0b11110, 0b10001, 0b10001, 0b11110, 0b10001, 0b10001, 0b11110}},
    {'(', {0b00010, 0b00100, 0b01000, 0b01000, 0b01000, 0b00100, 0b00010}},
    {')', {0b01000, 0b00100, 0b00010, 0b00010, 0b00010, 0b00100, 0b01000}},
    {' ', {0, 0, 0, 0, 0, 0, 0}},
};

const Glyph* glyph(char c) {
  for (const Glyph& g : kFont)
    if (g.c == c) return &g;
  return nullptr;
}

constexpr std::uint8_t kBackground[3] = {40, 40, 40};
constexpr std::uint8_t kInk[3] = {235, 235, 235};

void put(RgbaImage& im, int x, int y, const std::uint8_t rgb[3]) {
  if (x < 0 || y < 0 || x >= im.width || y >= im.height) return;
  std::uint8_t* p = im.rgba.data() + (std::size_t(y) * std::size_t(im.width) + std::size_t(x)) * 4;
  p[0] = rgb[0];
  p[1] = rgb[1];
  p[2] = rgb[2];
  p[3] = 255;
}

}  // namespace

bool fontHas(char c) { return glyph(c) != nullptr; }

int drawText(RgbaImage& im, int x, int y, std::string_view text, int scale, const std::uint8_t rgb[3]) {
  for (char c : text) {
    if (const Glyph* g = glyph(c))
      for (int r = 0; r < 7; ++r)
        for (int col = 0; col < 5; ++col)
          if (g->rows[std::size_t(r)] & (1u << (4 - col)))
            for (int dy = 0; dy < scale; ++dy)
              for (int dx = 0; dx < scale; ++dx) put(im, x + col * scale + dx, y + r * scale + dy, rgb);
    x += 6 * scale;
  }
  return x;
}

RgbaImage renderDifferenceImage(const Heightmap& d, double range, DiffImageLayout* layoutOut) {
  DiffImageLayout L;
  const int longSide = std::max(d.width(), d.height());
  L.mapScale = std::max(1, (256 + longSide - 1) / longSide);
  L.mapWidth = d.width() * L.mapScale;
  L.mapHeight = d.height() * L.mapScale;
  constexpr int kText = 2;                 // font scale
  constexpr int kMargin = 16;
  const int titleH = 7 * kText + 14;
  L.barWidth = 24;
  L.barHeight = std::clamp(L.mapHeight - titleH - 2 * kMargin, 160, 512);
  L.barX = L.mapWidth + kMargin;
  L.barY = kMargin + titleH;
  const int panelW = kMargin + L.barWidth + 14 + 8 * 6 * kText + kMargin;  // bar, tick, 8 characters
  RgbaImage im;
  im.width = L.mapWidth + panelW;
  im.height = std::max(L.mapHeight, L.barY + L.barHeight + kMargin + 7 * kText / 2);
  im.rgba.resize(std::size_t(im.width) * std::size_t(im.height) * 4);
  for (std::size_t i = 0; i < im.rgba.size(); i += 4) {
    im.rgba[i] = kBackground[0];
    im.rgba[i + 1] = kBackground[1];
    im.rgba[i + 2] = kBackground[2];
    im.rgba[i + 3] = 255;
  }
  // The map, each sample a block of mapScale^2 pixels.
  for (int y = 0; y < d.height(); ++y)
    for (int x = 0; x < d.width(); ++x) {
      const Rgb8 c = divergingColour(d.at(x, y), range);
      for (int dy = 0; dy < L.mapScale; ++dy)
        for (int dx = 0; dx < L.mapScale; ++dx) put(im, x * L.mapScale + dx, y * L.mapScale + dy, c.data());
    }
  // The bar: its top row +range, its bottom row -range.
  for (int r = 0; r < L.barHeight; ++r) {
    const double v = range - 2.0 * range * double(r) / double(L.barHeight - 1);
    const Rgb8 c = divergingColour(v, range);
    for (int x = 0; x < L.barWidth; ++x) put(im, L.barX + x, L.barY + r, c.data());
  }
  drawText(im, L.barX, kMargin, "B-A (m)", kText, kInk);
  for (int k = 0; k <= 4; ++k) {
    const double v = range * (1.0 - 0.5 * double(k));
    const int r = int(double(L.barHeight - 1) * double(k) / 4.0 + 0.5);
    for (int x = 0; x < 6; ++x) {
      put(im, L.barX + L.barWidth + x, L.barY + r, kInk);
      if (r + 1 < L.barHeight) put(im, L.barX + L.barWidth + x, L.barY + r + 1, kInk);
    }
    drawText(im, L.barX + L.barWidth + 14, L.barY + r - 7 * kText / 2, tickLabel(v), kText, kInk);
  }
  if (layoutOut) *layoutOut = L;
  return im;
}

}  // namespace orogen::compare
