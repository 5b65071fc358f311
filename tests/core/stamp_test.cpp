// The stamp node (issue 29 item 3; core/stamp/stamp.hpp): each shape against its formula, rotation, resolution
// independence, tiles, blends, image stamps (a pattern loader here; a real 16-bit PNG in tests/io).
#include "core/stamp/stamp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/evaluator.hpp"
#include "core/image_source.hpp"
#include "core/tile_eval.hpp"
#include "core/tiling.hpp"
#include "test_util.hpp"

namespace orogen {
namespace {

using testutil::eval;

double S(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// A stamp on `input` ("" = flat 0, else a generator type with its settings) at w x h over `size` metres.
Document stampDoc(int w, int h, double size, std::vector<std::string> stampSettings, std::string input = "",
                  std::vector<std::string> inputSettings = {}) {
  Document d;
  d.terrain.width = w;
  d.terrain.height = h;
  d.terrain.sizeMetres = size;
  if (!input.empty()) {
    EXPECT_TRUE(d.addNode(input));
    for (const std::string& s : inputSettings) EXPECT_TRUE(d.applySetting(d.nodes.back().id + "." + s)) << s;
  }
  EXPECT_TRUE(d.addNode("stamp"));
  d.nodes.back().id = "st";
  d.output = PortRef{"st", {}};
  for (const std::string& s : stampSettings) {
    auto st = d.applySetting("st." + s);
    EXPECT_TRUE(st) << s << ": " << st.error().describe();
  }
  return d;
}

// A loader for image stamps: a 5 x 3 ramp, f = (x + 5 y) / 14 after the stamp's stretch.
struct PatternLoader {
  ImageLoader previous = imageLoader();
  PatternLoader() {
    setImageLoader([](const ImageLoadRequest& r) -> Result<Heightmap> {
      if (r.path != "ramp.png") return Error("cannot open '" + r.path + "': no such file");
      Heightmap m(5, 3);
      for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) m.at(x, y) = 0.25f + 0.5f * float(x + 5 * y) / 14.0f;
      return m;
    });
  }
  ~PatternLoader() { setImageLoader(previous); }
};

// 101 x 101 samples over 1000 m (10 m apart), a stamp of 400 m at (500, 500): u = (x - 500) / 200 m.
TEST(Stamp, EachShapeMatchesItsFormulaAtTheCentreInsideAndAtTheEdge) {
  struct Case {
    const char* shape;
    double centre, atHalf, atNineTenths;  // f at u = 0, 0.5 and 0.9 (v = 0)
  };
  const double dune = S(1.0 / 1.5);
  const Case cases[] = {
      {"peak", 1.0, 0.25, 0.01},
      {"crater", -0.4, -0.4 + 1.4 * (0.5 / 0.6) * (0.5 / 0.6), 0.0625},
      {"mesa", 1.0, 1.0, 0.0},
      {"dune", dune, 1.0 - S(0.0), 1.0 - S(0.4 / 0.5)},
      {"ridge", 1.0, 1.0, 1.0 - S(0.3 / 0.4)},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.shape);
    const Heightmap m = eval(stampDoc(101, 101, 1000.0,
                                      {std::string("shape=") + c.shape, "x=500", "y=500", "size=400", "height=400",
                                       "falloff=0"}));
    const double k = 400.0 / 2000.0;  // height over the terrain's max height
    EXPECT_NEAR(m.at(50, 50), k * c.centre, 1e-6);
    EXPECT_NEAR(m.at(60, 50), k * c.atHalf, 1e-6);
    EXPECT_NEAR(m.at(68, 50), k * c.atNineTenths, 1e-6);
    EXPECT_EQ(m.at(70, 50), 0.0f);  // on the edge: the input
    EXPECT_EQ(m.at(30, 30), 0.0f);  // the square's corner: outside a disc, on the square's edge
  }
  // Across (v, 10 m a sample = 0.05): the ridge's (1 - |v| / 0.4)², 0 from |v| = 0.4; the dune's (1 - v²)².
  const Heightmap ridge = eval(stampDoc(101, 101, 1000.0, {"shape=ridge", "x=500", "y=500", "size=400", "height=400", "falloff=0"}));
  EXPECT_NEAR(ridge.at(50, 54), 0.2 * 0.25, 1e-6);
  EXPECT_NEAR(ridge.at(50, 46), 0.2 * 0.25, 1e-6);
  EXPECT_EQ(ridge.at(50, 58), 0.0f);
  const Heightmap duneMap = eval(stampDoc(101, 101, 1000.0, {"shape=dune", "x=500", "y=500", "size=400", "height=400", "falloff=0"}));
  EXPECT_NEAR(duneMap.at(50, 60), 0.2 * S(1.0 / 1.5) * 0.75 * 0.75, 1e-6);
  EXPECT_NEAR(duneMap.at(40, 50), 0.2 * S(0.5 / 1.5), 1e-6);  // the windward side, u = -0.5
}

TEST(Stamp, FalloffAndBaseFollowTheirFormulas) {
  // peak, falloff 0.5: w = S(e / 0.5), e = 1 - r; base 100 m: s = 100 + 400 f.
  const Heightmap m = eval(stampDoc(101, 101, 1000.0, {"x=500", "y=500", "size=400", "height=400", "base=100", "falloff=0.5"}));
  for (int i : {0, 4, 10, 14, 18}) {
    const double r = i / 20.0, e = 1.0 - r, w = S(e / 0.5);
    EXPECT_NEAR(m.at(50 + i, 50), w * (100.0 + 400.0 * (1.0 - r) * (1.0 - r)) / 2000.0, 1e-6) << "r " << r;
  }
}

TEST(Stamp, BlendModes) {
  // On a constant 0.1 (200 m): a mesa whose top is at 300 m (base -100 + height 400), falloff 0.5.
  const float in = 0.1f;
  const char* modes[] = {"add", "max", "min", "replace"};
  std::vector<Heightmap> out;
  for (const char* mode : modes)
    out.push_back(eval(stampDoc(101, 101, 1000.0, {std::string("blend=") + mode, "shape=mesa", "x=500", "y=500", "size=400",
                                                   "height=400", "base=-100", "falloff=0.5"},
                                "constant", {"height=0.1"})));
  for (int i : {0, 5, 10, 14, 16, 19}) {
    const double r = i / 20.0, w = S((1.0 - r) / 0.5), f = 1.0 - S((r - 0.6) / 0.3), s = (-100.0 + 400.0 * f) / 2000.0;
    SCOPED_TRACE("r " + std::to_string(r));
    EXPECT_NEAR(out[0].at(50 + i, 50), in + w * s, 1e-6);
    EXPECT_NEAR(out[1].at(50 + i, 50), in + w * (std::max(double(in), s) - in), 1e-6);
    EXPECT_NEAR(out[2].at(50 + i, 50), in + w * (std::min(double(in), s) - in), 1e-6);
    EXPECT_NEAR(out[3].at(50 + i, 50), in + w * (s - in), 1e-6);
  }
  EXPECT_GT(out[1].at(50, 50), in);  // max raises where the mesa is above the input
  EXPECT_EQ(out[1].at(68, 50), in);  // and never lowers (s < in there)
  EXPECT_LT(out[2].at(68, 50), in);  // min carves there
  EXPECT_EQ(out[2].at(50, 50), in);
  // Outside the footprint every mode leaves the input bit for bit.
  for (const Heightmap& m : out)
    for (int y = 0; y < 101; y += 3)
      for (int x = 0; x < 101; x += 3)
        if ((x - 50) * (x - 50) + (y - 50) * (y - 50) >= 400) {
          EXPECT_EQ(m.at(x, y), in) << x << "," << y;
        }
}

// A stamp at (a, b) rotated by 90° is the transpose of the stamp at (b, a) unrotated, for shapes symmetric
// across their length (v -> -v) on a symmetric input.
TEST(Stamp, RotationByNinetyDegreesIsTheTransposedStamp) {
  for (const char* shape : {"dune", "ridge", "crater"}) {
    SCOPED_TRACE(shape);
    const std::vector<std::string> common = {std::string("shape=") + shape, "size=500", "aspect=0.6", "height=300"};
    auto with = [&](std::vector<std::string> more) {
      more.insert(more.end(), common.begin(), common.end());
      return eval(stampDoc(129, 129, 1280.0, more, "radial", {"center_x=0.5", "center_y=0.5", "radius=700"}));
    };
    const Heightmap a = with({"x=400", "y=700", "rotation=0"});
    const Heightmap b = with({"x=700", "y=400", "rotation=90"});
    double worst = 0.0, moved = 0.0;
    const Heightmap flat = eval(stampDoc(129, 129, 1280.0, {"x=-1e6"}, "radial", {"center_x=0.5", "center_y=0.5", "radius=700"}));
    for (int y = 0; y < 129; ++y)
      for (int x = 0; x < 129; ++x) {
        worst = std::max(worst, double(std::abs(b.at(x, y) - a.at(y, x))));
        moved = std::max(moved, double(std::abs(a.at(y, x) - flat.at(y, x))));
      }
    EXPECT_LT(worst, 1e-6);
    EXPECT_GT(moved, 0.05);  // the stamp is there
  }
}

// Sample (4i, 4j) of a 2049² map stands where sample (i, j) of a 513² one does: the same heights.
TEST(Stamp, AResolutionOf513AgreesWith2049) {
  PatternLoader loader;
  for (const char* shape : {"peak", "crater", "mesa", "dune", "ridge", "image"}) {
    SCOPED_TRACE(shape);
    const std::vector<std::string> s = {std::string("shape=") + shape, "image=ramp.png", "x=4300", "y=5600", "size=3100",
                                        "rotation=33", "aspect=0.7", "height=-700", "falloff=0.3", "blend=replace"};
    const Heightmap lo = eval(stampDoc(513, 513, 10000.0, s, "linear-gradient", {"direction=20"}));
    const Heightmap hi = eval(stampDoc(2049, 2049, 10000.0, s, "linear-gradient", {"direction=20"}));
    double worst = 0.0, sum = 0.0;
    for (int y = 0; y < 513; ++y)
      for (int x = 0; x < 513; ++x) {
        const double d = double(hi.at(4 * x, 4 * y)) - double(lo.at(x, y));
        worst = std::max(worst, std::abs(d));
        sum += d * d;
      }
    EXPECT_LT(worst, 1e-6) << "rmse " << std::sqrt(sum / (513.0 * 513.0));
  }
}

// Every tile (with its window's origin) is the whole world's window bit for bit; the footprint crosses tiles.
TEST(Stamp, TilesEqualTheWholeWorld) {
  PatternLoader loader;
  for (const char* shape : {"peak", "crater", "mesa", "dune", "ridge", "image"}) {
    SCOPED_TRACE(shape);
    const Document d = stampDoc(201, 151, 4000.0, {std::string("shape=") + shape, "image=ramp.png", "x=2100", "y=1300", "size=2300",
                                                   "rotation=-61", "aspect=0.8", "falloff=0.25", "blend=replace", "height=800"},
                                "fbm");
    EvalOptions opt;
    opt.threads = 2;
    auto whole = evaluate(d, opt);
    ASSERT_TRUE(whole) << whole.error().describe();
    Document without = d;
    without.nodes.back().enabled = false;
    const Heightmap input = eval(without);
    int changed = 0;
    for (std::size_t k = 0; k < input.sampleCount(); ++k) changed += input.data()[k] != whole->heightmap->data()[k];
    EXPECT_GT(changed, 2000);  // the stamp is there, across tiles
    auto grid = makeTileGrid(d.terrain, 3, 2);
    ASSERT_TRUE(grid);
    auto plan = planTiling(d, *grid);
    ASSERT_TRUE(plan);
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) {
        auto rect = tileRect(*grid, i, j);
        auto tile = evaluateTileWindow(d, *grid, *plan, *rect, {}, opt);
        ASSERT_TRUE(tile) << tile.error().describe();
        const Heightmap t = cropTo(*tile->heightmap, *rect);
        int differ = 0;
        for (int y = 0; y < rect->height; ++y)
          differ += std::memcmp(t.row(y), whole->heightmap->row(rect->y0 + y) + rect->x0, std::size_t(rect->width) * 4) != 0;
        EXPECT_EQ(differ, 0) << "tile " << i << "," << j;
      }
  }
}

// The image is stretched to 0..1 and sampled bilinearly corner to corner; its rows/columns ratio (2/4) sets the
// footprint's width with `aspect`.
TEST(Stamp, ImageStampsSampleTheImageBilinearly) {
  PatternLoader loader;
  // 401 x 401 over 400 m (1 m apart); size 200 m: u = (x - 200) / 100, halfV = 100 * 0.5 = 50 m.
  const Heightmap m = eval(stampDoc(401, 401, 400.0, {"shape=image", "image=ramp.png", "x=200", "y=200", "size=200",
                                                      "height=2000", "falloff=0"}));
  const auto f = [](double u, double v) {  // the ramp (x + 5 y) / 14 at pixel (2 (u + 1), (v + 1)): linear in both
    return (2.0 * (u + 1.0) + 5.0 * (v + 1.0)) / 14.0;
  };
  EXPECT_NEAR(m.at(200, 200), f(0.0, 0.0), 1e-6);
  EXPECT_NEAR(m.at(237, 200), f(0.37, 0.0), 1e-6);
  EXPECT_NEAR(m.at(170, 180), f(-0.3, -0.4), 1e-6);
  EXPECT_NEAR(m.at(299, 249), f(0.99, 0.98), 1e-6);
  EXPECT_EQ(m.at(200, 251), 0.0f);  // beyond halfV = 50 m: outside
  EXPECT_GT(m.at(200, 249), 0.5f);
}

TEST(Stamp, BadValuesAndMissingImagesAreOneLineNamingTheNode) {
  PatternLoader loader;
  Document d = stampDoc(33, 33, 1000.0, {"shape=image", "image=missing.png"});
  auto r = evaluate(d, {});
  ASSERT_FALSE(r);
  const std::string e = r.error().describe();
  EXPECT_NE(e.find("node 'st'"), std::string::npos) << e;
  EXPECT_NE(e.find("missing.png"), std::string::npos) << e;
  EXPECT_NE(e.find("'image'"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  d = stampDoc(33, 33, 1000.0, {"shape=image"});
  r = evaluate(d, {});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().describe().find("needs a file"), std::string::npos) << r.error().describe();
  auto bad = d.applySetting("st.size=0");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().describe().find("size"), std::string::npos) << bad.error().describe();
  EXPECT_NE(bad.error().describe().find("1"), std::string::npos) << bad.error().describe();
}

// The handle's geometry (src/ui/stamp_editor.cpp): the knob lies on the u axis, and pointing at it gives the
// rotation back; local and world coordinates are inverse.
TEST(Stamp, HandleGeometry) {
  stamp::Placement p{1000.0, 2000.0, 30.0, 400.0, 0.5};
  const stamp::Frame f = stamp::frameOf(p);
  const auto k = stamp::knobPosition(f);
  EXPECT_NEAR(k[0], 1000.0 + 250.0 * std::cos(M_PI / 6.0), 1e-9);
  EXPECT_NEAR(k[1], 2000.0 + 250.0 * std::sin(M_PI / 6.0), 1e-9);  // 30° towards the south
  EXPECT_NEAR(stamp::rotationTowards(p, k[0], k[1]), 30.0, 1e-9);
  EXPECT_NEAR(stamp::rotationTowards(p, 1000.0, 1500.0), -90.0, 1e-9);  // due north
  const stamp::Local l = stamp::toLocal(f, 1234.0, 1876.0);
  const auto w = stamp::toWorld(f, l.u, l.v);
  EXPECT_NEAR(w[0], 1234.0, 1e-9);
  EXPECT_NEAR(w[1], 1876.0, 1e-9);
  for (stamp::Shape s : {stamp::Shape::Peak, stamp::Shape::Ridge})
    for (const stamp::Local& o : stamp::outline(s, 64)) EXPECT_NEAR(stamp::edgeDistance(s, o), 0.0, 1e-12);
  const stamp::Box b = stamp::footprintBox(f);
  for (const stamp::Local& o : stamp::outline(stamp::Shape::Ridge, 64)) {
    const auto q = stamp::toWorld(f, o.u, o.v);
    EXPECT_TRUE(q[0] >= b.x0 - 1e-9 && q[0] <= b.x1 + 1e-9 && q[1] >= b.y0 - 1e-9 && q[1] <= b.y1 + 1e-9);
  }
}

}  // namespace
}  // namespace orogen
