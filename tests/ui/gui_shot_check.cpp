// gui_shot_check SHOT.png SIDEBAR_WIDTH: checks that an editor screenshot shows the UI panels and a terrain.
//   - the sidebar (left SIDEBAR_WIDTH pixels below the menu bar) is mostly ImGui's dark panel colour, with
//     text on it (some bright pixels);
//   - the 3D view (right of the sidebar) is not one flat colour: many distinct colours, and a good share of
//     pixels that differ from the sky/background colour in its top-right corner.
// Prints what it measured; exit 0 when it looks right, 1 when not, 2 on bad usage.
// gui_shot_check SHOT.png --dark-share X Y W H: prints "dark share S", the share of pixels in the rectangle
// (inset by 10 px) whose brightest channel is below 70 (the graph canvas's background is 22,24,28); exit 0.
#include <stb_image.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <set>
#include <string>

int main(int argc, char** argv) {
  const bool darkShareMode = argc == 7 && std::string(argv[2]) == "--dark-share";
  if (argc != 3 && !darkShareMode) {
    std::fprintf(stderr, "usage: gui_shot_check SHOT.png SIDEBAR_WIDTH | SHOT.png --dark-share X Y W H\n");
    return 2;
  }
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load(argv[1], &w, &h, &n, 3);
  if (!px) {
    std::fprintf(stderr, "gui_shot_check: cannot read %s\n", argv[1]);
    return 1;
  }
  if (darkShareMode) {
    const int rx = std::atoi(argv[3]), ry = std::atoi(argv[4]), rw = std::atoi(argv[5]), rh = std::atoi(argv[6]);
    long dark = 0, total = 0;
    for (int y = std::max(ry + 10, 0); y < std::min(ry + rh - 10, h); ++y)
      for (int x = std::max(rx + 10, 0); x < std::min(rx + rw - 10, w); ++x) {
        const unsigned char* p = px + (std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3;
        dark += std::max({p[0], p[1], p[2]}) < 70;
        ++total;
      }
    stbi_image_free(px);
    std::printf("dark share %.3f\n", total ? double(dark) / double(total) : 0.0);
    return 0;
  }
  const int side = std::atoi(argv[2]);
  const auto at = [&](int x, int y) { return px + (std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3; };
  const int top = 30;  // below the menu bar

  long dark = 0, bright = 0, total = 0;
  for (int y = top; y < h - 30; ++y)
    for (int x = 0; x < side && x < w; ++x) {
      const unsigned char* p = at(x, y);
      const int lum = (p[0] + p[1] + p[2]) / 3;
      dark += lum < 80;
      bright += lum > 170;
      ++total;
    }
  const double darkShare = total ? double(dark) / double(total) : 0.0;
  const double textShare = total ? double(bright) / double(total) : 0.0;

  const unsigned char* bg = at(w - 5, top + 5);
  std::set<int> colours;
  long differ = 0, vtotal = 0;
  for (int y = top; y < h - 30; y += 2)
    for (int x = side + 10; x < w; x += 2) {
      const unsigned char* p = at(x, y);
      colours.insert((p[0] >> 2) << 12 | (p[1] >> 2) << 6 | (p[2] >> 2));
      differ += std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 30;
      ++vtotal;
    }
  const double terrainShare = vtotal ? double(differ) / double(vtotal) : 0.0;
  stbi_image_free(px);

  std::printf("gui_shot_check: %dx%d, sidebar dark %.2f text %.3f, view colours %zu, terrain share %.2f\n", w, h,
              darkShare, textShare, colours.size(), terrainShare);
  const bool panels = darkShare > 0.5 && textShare > 0.002;
  const bool terrain = colours.size() > 200 && terrainShare > 0.15;
  if (!panels) std::printf("gui_shot_check: the sidebar does not look like ImGui panels\n");
  if (!terrain) std::printf("gui_shot_check: the 3D view does not show a terrain\n");
  return panels && terrain ? 0 : 1;
}
