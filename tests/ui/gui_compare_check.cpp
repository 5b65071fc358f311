// gui_compare_check: checks of editor screenshots in comparison mode (tests/ui/gui_compare.sh).
//   legend SHOT X Y W H        the difference legend's colour bar at (X, Y) W x H: its top row is the ramp's
//                              red, its middle white, its bottom row blue (core/compare kRampHigh/Zero/Low,
//                              within 12 per channel);
//   halves SHOT X0 Y0 X1 Y1    the view rectangle split at its middle: both halves show a terrain (many colours,
//                              a good share differing from the half's top-right corner) and the halves differ
//                              (A and B are different terrains);
//   saturation SHOT X0 Y0 X1 Y1 MIN MAX
//                              the mean saturation (max - min channel) in the rectangle is in [MIN, MAX] (a
//                              terrain painted white is grey in the light; the palette's grass and rock are not);
//   tinted SHOT ZERO X0 Y0 X1 Y1 MIN
//                              against ZERO (the same view of a zero difference: the same geometry and light,
//                              white paint), at least MIN of the rectangle's pixels are redder (R - B up by > 12)
//                              and at least MIN bluer: B above and below A coloured as the ramp says.
//   moved SHOT OTHER X0 Y0 X1 Y1
//                              the two screenshots differ in the rectangle (mean |difference| > 2 per pixel);
//   same SHOT OTHER X0 Y0 X1 Y1  ... or do not (mean |difference| < 2).
// Prints what it measured; exit 0 when it holds, 1 when not, 2 on bad usage.
#include <stb_image.h>

#include <algorithm>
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
  } else if (mode == "saturation" && argc == 9) {
    const int x0 = arg(3), y0 = arg(4), x1 = arg(5), y1 = arg(6);
    const double lo = std::atof(argv[7]), hi = std::atof(argv[8]);
    double sum = 0.0;
    long total = 0;
    for (int y = y0; y < y1; y += 2)
      for (int x = x0; x < x1; x += 2) {
        const unsigned char* p = at(x, y);
        sum += std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]});
        ++total;
      }
    const double mean = total ? sum / double(total) : 0.0;
    std::printf("gui_compare_check: mean saturation (max - min channel) %.1f (want %.1f..%.1f)\n", mean, lo, hi);
    ok = mean >= lo && mean <= hi;
  } else if (mode == "tinted" && argc == 9) {
    int w2 = 0, h2 = 0, n2 = 0;
    unsigned char* zero = stbi_load(argv[3], &w2, &h2, &n2, 3);
    if (!zero || w2 != w || h2 != h) {
      std::fprintf(stderr, "gui_compare_check: cannot read %s (or another size)\n", argv[3]);
      stbi_image_free(px);
      return 1;
    }
    const int x0 = arg(4), y0 = arg(5), x1 = arg(6), y1 = arg(7);
    const double lo = std::atof(argv[8]);
    long redder = 0, bluer = 0, total = 0;
    for (int y = y0; y < y1; y += 2)
      for (int x = x0; x < x1; x += 2) {
        const unsigned char *p = at(x, y), *q = zero + (std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3;
        const int t = (p[0] - p[2]) - (q[0] - q[2]);
        redder += t > 12;
        bluer += t < -12;
        ++total;
      }
    stbi_image_free(zero);
    const double r = total ? double(redder) / double(total) : 0.0, b = total ? double(bluer) / double(total) : 0.0;
    std::printf("gui_compare_check: against the zero difference: redder %.3f, bluer %.3f (want each >= %.3f)\n", r, b, lo);
    ok = r >= lo && b >= lo;
  } else if ((mode == "moved" || mode == "same") && argc == 8) {
    int w2 = 0, h2 = 0, n2 = 0;
    unsigned char* other = stbi_load(argv[3], &w2, &h2, &n2, 3);
    if (!other || w2 != w || h2 != h) {
      std::fprintf(stderr, "gui_compare_check: cannot read %s (or another size)\n", argv[3]);
      stbi_image_free(px);
      return 1;
    }
    const int x0 = arg(4), y0 = arg(5), x1 = arg(6), y1 = arg(7);
    double diff = 0.0;
    long cnt = 0;
    for (int y = y0; y < y1; y += 2)
      for (int x = x0; x < x1; x += 2) {
        const unsigned char *p = at(x, y), *q = other + (std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3;
        diff += std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]);
        ++cnt;
      }
    stbi_image_free(other);
    diff = cnt ? diff / double(cnt) : 0.0;
    std::printf("gui_compare_check: mean |difference| of the two pictures in %d,%d..%d,%d: %.1f\n", x0, y0, x1, y1, diff);
    ok = mode == "moved" ? diff > 2.0 : diff < 2.0;
  } else {
    std::fprintf(stderr, "gui_compare_check: bad arguments for %s\n", mode.c_str());
    stbi_image_free(px);
    return 2;
  }
  stbi_image_free(px);
  return ok ? 0 : 1;
}
