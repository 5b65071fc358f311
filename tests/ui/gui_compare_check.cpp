// gui_compare_check: checks of editor screenshots in comparison mode (tests/ui/gui_compare.sh).
//   legend SHOT X Y W H        the difference legend's colour bar at (X, Y) W x H: its top row is the ramp's
//                              red, its middle white, its bottom row blue (core/compare kRampHigh/Zero/Low,
//                              within 12 per channel);
//   halves SHOT X0 Y0 X1 Y1    the view rectangle split at its middle: both halves show a terrain (many colours,
//                              a good share differing from the half's top-right corner) and the halves differ
//                              (A and B are different terrains);
//   tint SHOT X0 Y0 X1 Y1 MIN MAX
//                              the share of strongly red or blue pixels (|R - B| > 60 with G below both ends'
//                              mean: the ramp's hues, not the sky's or grass's) in the rectangle is in [MIN, MAX].
// Prints what it measured; exit 0 when it holds, 1 when not, 2 on bad usage.
#include <stb_image.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>

namespace {
int w = 0, h = 0;
unsigned char* px = nullptr;
const unsigned char* at(int x, int y) { return px + (std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3; }

bool near(const unsigned char* p, int r, int g, int b, int tol) {
  return std::abs(p[0] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[2] - b) <= tol;
}

struct Half {
  std::size_t colours = 0;
  double terrainShare = 0.0;
};
Half measure(int x0, int y0, int x1, int y1) {
  const unsigned char* bg = at(x1 - 5, y0 + 5);
  std::set<int> colours;
  long differ = 0, total = 0;
  for (int y = y0; y < y1; y += 2)
    for (int x = x0; x < x1; x += 2) {
      const unsigned char* p = at(x, y);
      colours.insert((p[0] >> 2) << 12 | (p[1] >> 2) << 6 | (p[2] >> 2));
      differ += std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 30;
      ++total;
    }
  return {colours.size(), total ? double(differ) / double(total) : 0.0};
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: gui_compare_check legend|halves|tint SHOT ...\n");
    return 2;
  }
  const std::string mode = argv[1];
  int n = 0;
  px = stbi_load(argv[2], &w, &h, &n, 3);
  if (!px) {
    std::fprintf(stderr, "gui_compare_check: cannot read %s\n", argv[2]);
    return 1;
  }
  const auto arg = [&](int i) { return i < argc ? std::atoi(argv[i]) : -1; };
  bool ok = false;
  if (mode == "legend" && argc == 7) {
    const int x = arg(3) + arg(5) / 2, y0 = arg(4), bh = arg(6);
    const unsigned char* top = at(x, y0 + 1);
    const unsigned char* mid = at(x, y0 + bh / 2);
    const unsigned char* bot = at(x, y0 + bh - 2);
    std::printf("gui_compare_check: legend at x %d: top %d,%d,%d middle %d,%d,%d bottom %d,%d,%d\n", x, top[0], top[1],
                top[2], mid[0], mid[1], mid[2], bot[0], bot[1], bot[2]);
    ok = near(top, 178, 24, 43, 12) && near(mid, 255, 255, 255, 12) && near(bot, 33, 102, 172, 12);
    if (!ok) std::printf("gui_compare_check: the legend is not the red-white-blue ramp\n");
  } else if (mode == "halves" && argc == 7) {
    const int x0 = arg(3), y0 = arg(4), x1 = arg(5), y1 = arg(6), mid = (x0 + x1) / 2;
    const Half l = measure(x0, y0, mid - 2, y1), r = measure(mid + 2, y0, x1, y1);
    double diff = 0.0;
    long cnt = 0;
    for (int y = y0; y < y1; y += 2)
      for (int x = x0; x < mid - 2; x += 2) {
        const unsigned char *p = at(x, y), *q = at(x + (mid - x0), y);
        diff += std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]);
        ++cnt;
      }
    diff = cnt ? diff / double(cnt) : 0.0;
    std::printf("gui_compare_check: left colours %zu terrain %.2f, right colours %zu terrain %.2f, mean |left - right| %.1f\n",
                l.colours, l.terrainShare, r.colours, r.terrainShare, diff);
    ok = l.colours > 150 && l.terrainShare > 0.15 && r.colours > 150 && r.terrainShare > 0.15 && diff > 2.0;
    if (!ok) std::printf("gui_compare_check: the two halves do not both show (different) terrains\n");
  } else if (mode == "tint" && argc == 9) {
    const int x0 = arg(3), y0 = arg(4), x1 = arg(5), y1 = arg(6);
    const double lo = std::atof(argv[7]), hi = std::atof(argv[8]);
    long tinted = 0, total = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const unsigned char* p = at(x, y);
        const bool red = p[0] > p[2] + 60 && p[1] < p[0] - 40;
        const bool blue = p[2] > p[0] + 60 && p[1] < p[2] - 20 && p[1] > p[0];
        tinted += red || blue;
        ++total;
      }
    const double share = total ? double(tinted) / double(total) : 0.0;
    std::printf("gui_compare_check: red or blue share %.3f (want %.3f..%.3f)\n", share, lo, hi);
    ok = share >= lo && share <= hi;
  } else {
    std::fprintf(stderr, "gui_compare_check: bad arguments for %s\n", mode.c_str());
    stbi_image_free(px);
    return 2;
  }
  stbi_image_free(px);
  return ok ? 0 : 1;
}
