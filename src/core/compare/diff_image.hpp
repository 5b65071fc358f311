// The picture `orogen compare` writes: the signed difference B - A coloured by the diverging ramp
// (compare.hpp divergingColour), with a legend: a colour bar from +range (top, red) through 0 (white) to
// -range (bottom, blue), ticks at +-range, +-range/2 and 0 labelled in metres, and the title "B-A (m)". Text
// is drawn with a built-in 5x7 bitmap font (digits, + - . e m A B ( ) and space), at twice its size.
//
// Layout: the map (scaled up by a whole factor to at least 256 px on its long side, nearest sample, so
// every map pixel is exactly a ramp colour) at the top left, the legend panel to its right.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "core/heightmap.hpp"

namespace orogen::compare {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // row-major, top row first
};

struct DiffImageLayout {
  int mapScale = 1;               // map pixels per sample
  int mapWidth = 0, mapHeight = 0;  // pixels of the map
  int barX = 0, barY = 0, barWidth = 0, barHeight = 0;  // the colour bar
};

// `differenceMetres`: B - A per sample in metres (differenceMetres()); `rangeMetres` > 0: the ramp's +-range.
RgbaImage renderDifferenceImage(const Heightmap& differenceMetres, double rangeMetres, DiffImageLayout* layout = nullptr);

// Text in the built-in font at `scale` (pixels per font pixel) with its top-left at (x, y); unknown characters
// draw as spaces. Returns the x after the text (6 font pixels per character).
int drawText(RgbaImage& image, int x, int y, std::string_view text, int scale, const std::uint8_t rgb[3]);
// True for the characters the font has.
bool fontHas(char c);

}  // namespace orogen::compare
