// The path node (issue 13): the points text, the curve, the graded bed and the carving (core/paths/path.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/evaluator.hpp"
#include "core/parallel.hpp"
#include "core/paths/path.hpp"
#include "terrain_fixtures.hpp"

namespace orogen {
namespace {

using paths::PathPoint;

// ---- text

TEST(PathPoints, FormatParseRoundTripsExactly) {
  const std::vector<PathPoint> pts = {{1200, 3400}, {2500.5, 3900}, {0.1, 1e-7}, {-0.0, 12345.678901234567},
                                      {-250.25, 1e8}, {1.0 / 3.0, 2.0 / 3.0}};
  const std::string text = paths::formatPathPoints(pts);
  EXPECT_EQ(text.substr(0, 22), "1200 3400, 2500.5 3900");
  auto back = paths::parsePathPoints(text);
  ASSERT_TRUE(back) << back.error().describe();
  ASSERT_EQ(back->size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(back->at(i), pts[i]) << i;
    EXPECT_EQ(std::signbit(back->at(i).x), std::signbit(pts[i].x)) << i;
  }
  EXPECT_EQ(paths::formatPathPoints(*back), text);
  // Loose spacing and '+' are accepted; an empty text has no points.
  auto loose = paths::parsePathPoints("  1  2 ,\n+3\t4  ");
  ASSERT_TRUE(loose);
  EXPECT_EQ(*loose, (std::vector<PathPoint>{{1, 2}, {3, 4}}));
  EXPECT_TRUE(paths::parsePathPoints("")->empty());
  EXPECT_TRUE(paths::parsePathPoints("   ")->empty());
}

TEST(PathPoints, ParseErrorsNameThePointAndCharacter) {
  const auto msg = [](std::string_view text) {
    auto r = paths::parsePathPoints(text);
    EXPECT_FALSE(r) << text;
    if (r) return std::string();
    EXPECT_EQ(r.error().kind(), Error::Kind::Usage);
    return r.error().message();
  };
  EXPECT_EQ(msg("1 2, 3 x"),
            "point 2 (character 8): expected a number for y (metres), found 'x'; points are 'X Y' pairs separated by commas");
  EXPECT_EQ(msg("1 2 3"), "point 1 (character 5): expected ',' after 'X Y', found '3'");
  EXPECT_EQ(msg("1 2,"), "point 2 (character 5): expected 'X Y' after ','");
  EXPECT_EQ(msg("abc 2"), "point 1 (character 1): expected a number for x (metres), found 'abc'");
  EXPECT_EQ(msg("1 2, 5"), "point 2 (character 7): expected a number for y (metres), found the end of the text; "
                           "points are 'X Y' pairs separated by commas");
  EXPECT_EQ(msg("1 2, 3 4, 1e999 0"), "point 3 (character 11): x '1e999' is out of range (at most ±1e8 m)");
  EXPECT_EQ(msg("nan 0"), "point 1 (character 1): x 'nan' is out of range (at most ±1e8 m)");
  EXPECT_EQ(msg("0 2e8"), "point 1 (character 3): y '2e8' is out of range (at most ±1e8 m)");
  EXPECT_EQ(msg("1 2x, 3 4"), "point 1 (character 3): expected a number for y (metres), found '2x'; points are 'X Y' "
                              "pairs separated by commas");
}

TEST(PathPoints, EditHelpers) {
  auto t = paths::insertPathPoint("0 0, 10 0", 1, {5, 1.5});
  ASSERT_TRUE(t);
  EXPECT_EQ(*t, "0 0, 5 1.5, 10 0");
  EXPECT_EQ(*paths::insertPathPoint(*t, 3, {20, 0}), "0 0, 5 1.5, 10 0, 20 0");
  EXPECT_EQ(*paths::insertPathPoint("", 0, {1, 2}), "1 2");
  EXPECT_EQ(*paths::movePathPoint(*t, 0, {-1, -2}), "-1 -2, 5 1.5, 10 0");
  EXPECT_EQ(*paths::removePathPoint(*t, 1), "0 0, 10 0");
  auto bad = paths::removePathPoint(*t, 3);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message(), "point index 3 out of range (the path has 3 points)");
  EXPECT_FALSE(paths::insertPathPoint(*t, 4, {0, 0}));
  EXPECT_FALSE(paths::movePathPoint("1 2, x", 0, {0, 0}));
  const std::vector<PathPoint> pts = {{0, 0}, {100, 0}, {200, 0}};
  EXPECT_EQ(paths::insertionIndexFor(pts, {150, 5}), 2u);
  EXPECT_EQ(paths::insertionIndexFor(pts, {40, -3}), 1u);
  EXPECT_EQ(paths::insertionIndexFor(pts, {300, 0}), 3u);
  EXPECT_EQ(paths::insertionIndexFor(pts, {-50, 0}), 0u);
  EXPECT_EQ(paths::insertionIndexFor({}, {1, 1}), 0u);
  const std::vector<paths::PathPoint> one{{10, 10}};
  EXPECT_EQ(paths::insertionIndexFor(one, {50, 10}), 1u) << "a second point extends the path from the first";
}

// ---- curve

TEST(PathCurve, SamplesUniformlyThroughThePoints) {
  const std::vector<PathPoint> pts = {{100, 100}, {400, 150}, {450, 500}, {450, 500}, {900, 600}};
  for (auto interp : {paths::Interpolation::Polyline, paths::Interpolation::CatmullRom}) {
    const auto c = paths::sampleCurve(pts, interp, 0.5);
    ASSERT_GT(c.size(), 1000u);
    EXPECT_EQ(c.front(), pts.front());
    EXPECT_EQ(c.back(), pts.back());
    for (std::size_t i = 1; i < c.size(); ++i) {
      const double d = std::hypot(c[i].x - c[i - 1].x, c[i].y - c[i - 1].y);
      ASSERT_LE(d, 0.5 + 1e-9) << i;
      ASSERT_GT(d, 0.0) << i;
    }
    // Passes through every control point (within half a step).
    for (const PathPoint& p : pts) {
      double best = 1e9;
      for (const PathPoint& q : c) best = std::min(best, std::hypot(q.x - p.x, q.y - p.y));
      EXPECT_LT(best, 0.26) << int(interp);
    }
  }
  EXPECT_EQ(paths::sampleCurve(std::vector<PathPoint>{{1, 1}, {1, 1}}, paths::Interpolation::CatmullRom, 1).size(), 1u);
  EXPECT_TRUE(paths::sampleCurve({}, paths::Interpolation::Polyline, 1).empty());
  EXPECT_EQ(paths::curveStepMetres(10000, 5000), 1.0);
  EXPECT_EQ(paths::curveStepMetres(2048, 100), 0.5);
  EXPECT_EQ(paths::curveStepMetres(1e7, 1e7), 1e7 / double(1 << 18));
}

// ---- grade

std::vector<double> noiseProfile(std::size_t n, std::uint64_t seed, double amplitude) {
  std::vector<double> t(n);
  double v = 500.0;
  for (std::size_t i = 0; i < n; ++i) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    v += amplitude * (double(seed >> 11) / double(1ull << 53) - 0.5);
    t[i] = v;
  }
  return t;
}

TEST(PathGrade, NeverExceedsTheGradeAndNeverClimbsWhenDescending) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const std::vector<double> t = noiseProfile(3000, seed, 3.0);
    std::vector<double> limit(t.size());
    for (std::size_t i = 1; i < t.size(); ++i) limit[i] = 0.12 * (0.3 + 0.2 * double(i % 5) / 4.0);
    for (bool descend : {false, true}) {
      const std::vector<double> z = paths::gradeProfile(t, limit, descend);
      ASSERT_EQ(z.size(), t.size());
      double worst = 0.0, worstNaive = 0.0, naive = t[0];
      for (std::size_t i = 1; i < z.size(); ++i) {
        ASSERT_GE(z[i], z[i - 1] - limit[i]) << seed << " " << i;
        if (descend) {
          ASSERT_LE(z[i], z[i - 1]) << seed << " " << i;
        } else {
          ASSERT_LE(z[i], z[i - 1] + limit[i]) << seed << " " << i;
        }
        // The least largest cut or fill: never worse than clamping forward from the first sample.
        naive = std::clamp(t[i], naive - limit[i], descend ? naive : naive + limit[i]);
        worst = std::max(worst, std::abs(z[i] - t[i]));
        worstNaive = std::max(worstNaive, std::abs(naive - t[i]));
      }
      EXPECT_LE(worst, worstNaive + 1e-9) << seed;
    }
  }
}

TEST(PathGrade, FollowsAnAdmissibleProfileExactly) {
  std::vector<double> t(500), limit(500, 0.5);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = 300.0 + 20.0 * std::sin(double(i) / 60.0);  // |step| <= 0.34
  EXPECT_EQ(paths::gradeProfile(t, limit, false), t);
  std::vector<double> down(500);
  for (std::size_t i = 0; i < down.size(); ++i) down[i] = 300.0 - 0.3 * double(i) + 0.1 * std::sin(double(i));
  EXPECT_EQ(paths::gradeProfile(down, limit, true), down);
  // A bump too steep for the grade is cut as much as the dip beside it is filled (balanced).
  std::vector<double> bump(401, 100.0), lim(401, 0.1);
  for (std::size_t i = 190; i <= 210; ++i) bump[i] = 100.0 + 10.0 - std::abs(double(i) - 200.0);
  const std::vector<double> z = paths::gradeProfile(bump, lim, false);
  double cut = 0.0, fill = 0.0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    cut = std::max(cut, bump[i] - z[i]);
    fill = std::max(fill, z[i] - bump[i]);
  }
  EXPECT_GT(cut, 1.0);
  EXPECT_NEAR(cut, fill, 1e-9);
}

// ---- the bed and the carving, on an analytic terrain (world 2000 m, heights to 1000 m)

constexpr double kSize = 2000.0, kMaxH = 1000.0;

double terrainMetres(double x, double y) {
  return 900.0 - 0.25 * y + 60.0 * std::sin(x / 170.0) * std::cos(y / 230.0) + 15.0 * std::sin((x + 2.0 * y) / 60.0);
}

Heightmap analyticTerrain(int n) {
  Heightmap m(n, n, {kSize, kMaxH});
  const double sp = m.spacingMetres();
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) m.at(x, y) = float(terrainMetres(x * sp, y * sp) / kMaxH);
  return m;
}

const char* kPoints = "300 200, 800 600, 700 1100, 1300 1500, 1700 1850";

paths::PathBedParams bedParams(bool descend, double grade = 12.0, double smoothing = 30.0) {
  paths::PathBedParams p;
  p.points = *paths::parsePathPoints(kPoints);
  p.maxGradePercent = grade;
  p.descendOnly = descend;
  p.smoothingMetres = smoothing;
  return p;
}

// Distance from (x, y) to the sampled curve by brute force, with the bed height at the
// nearest point (the segments around the 16th samples that can hold it); points surely further than `beyond`
// get a lower bound above `beyond` (and a NaN height).
class NearestOnBed {
 public:
  explicit NearestOnBed(const paths::PathBed& bed) : bed_(bed) {
    double chord = 0.0;
    for (std::size_t i = 1; i < bed.points.size(); ++i)
      chord = std::max(chord, std::hypot(bed.points[i].x - bed.points[i - 1].x, bed.points[i].y - bed.points[i - 1].y));
    for (std::size_t i = 0; i < bed.points.size(); i += 16) coarse_.push_back(i);
    if (coarse_.back() != bed.points.size() - 1) coarse_.push_back(bed.points.size() - 1);
    slack_ = 9.0 * chord + 1e-9;  // every point of segments [i - 8, i + 8] lies within 9 chords of sample i
  }
  std::pair<double, double> operator()(double x, double y, double beyond = 1e300) const {
    std::vector<double> dc(coarse_.size());
    double nearest = 1e300;
    for (std::size_t k = 0; k < coarse_.size(); ++k) {
      const PathPoint q = bed_.points[coarse_[k]];
      dc[k] = std::hypot(q.x - x, q.y - y);
      nearest = std::min(nearest, dc[k]);
    }
    if (nearest - slack_ > beyond) return {nearest - slack_, std::numeric_limits<double>::quiet_NaN()};
    double best = 1e300, z = 0.0;
    const std::size_t last = bed_.points.size() - 2;
    for (std::size_t k = 0; k < coarse_.size(); ++k) {
      if (dc[k] - slack_ > nearest) continue;  // the nearest segment is not around this sample
      const std::size_t i = coarse_[k];
      for (std::size_t s = i < 8 ? 0 : i - 8; s <= std::min(last, i + 8); ++s) {
        const PathPoint a = bed_.points[s], b = bed_.points[s + 1];
        const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
        const double u = std::clamp(((x - a.x) * dx + (y - a.y) * dy) / len2, 0.0, 1.0);
        const double d = std::hypot(a.x + dx * u - x, a.y + dy * u - y);
        if (d < best) best = d, z = bed_.z[s] + (bed_.z[s + 1] - bed_.z[s]) * u;
      }
    }
    return {best, z};
  }

 private:
  const paths::PathBed& bed_;
  std::vector<std::size_t> coarse_;
  double slack_ = 0.0;
};

TEST(PathBed, GradeHoldsOnTheProfileAndOnTheCarvedCentreLine) {
  const Heightmap in = analyticTerrain(513);
  const double sp = in.spacingMetres();
  for (bool descend : {true, false}) {
    const paths::PathBed bed = paths::computePathBed(bedParams(descend), in);
    ASSERT_GT(bed.points.size(), 4000u);
    ASSERT_EQ(bed.z.size(), bed.points.size());
    double climbed = -1e9, steepest = 0.0;
    for (std::size_t i = 1; i < bed.z.size(); ++i) {
      const double ds = std::hypot(bed.points[i].x - bed.points[i - 1].x, bed.points[i].y - bed.points[i - 1].y);
      ASSERT_NEAR(bed.limit[i], 0.12 * ds, 1e-12);
      ASSERT_GE(bed.z[i], bed.z[i - 1] - bed.limit[i]) << i;
      if (descend) {
        ASSERT_LE(bed.z[i], bed.z[i - 1]) << i;
      } else {
        ASSERT_LE(bed.z[i], bed.z[i - 1] + bed.limit[i]) << i;
      }
      climbed = std::max(climbed, bed.z[i] - bed.z[i - 1]);
      steepest = std::max(steepest, std::abs(bed.z[i] - bed.z[i - 1]) / ds);
    }
    if (descend) { EXPECT_LE(climbed, 0.0); }
    if (!descend) { EXPECT_GT(climbed, 0.0); }  // this terrain climbs in places: the two-way bed climbs with it
    EXPECT_GT(steepest, 0.11);               // and the grade is used up somewhere (the constraint is active)

    // On the carved map, along the centre line, every 100 m: the grade within the interpolation tolerance
    // (bilinear between samples whose bed heights come from arc lengths up to √2 spacings away, at both ends).
    paths::CarveParams c;
    c.widthMetres = 16.0;
    c.bankMetres = 10.0;
    Heightmap out(in.width(), in.height(), in.extent());
    RowRunner rows(2);
    ASSERT_TRUE(paths::carvePath(bed, c, in, out, nullptr, nullptr, rows));
    const double tol = 2.0 * std::sqrt(2.0) * 0.12 * sp + 1e-3;
    const std::size_t every = std::size_t(std::ceil(100.0 / (bed.s.back() / double(bed.s.size() - 1))));
    double prevZ = 0.0, prevS = 0.0;
    for (std::size_t i = 0; i < bed.points.size(); i += every) {
      const double z = double(out.sampleBilinear(bed.points[i].x / sp, bed.points[i].y / sp)) * kMaxH;
      if (i > 0) {
        const double run = bed.s[i] - prevS;
        EXPECT_LE(std::abs(z - prevZ), 0.12 * run + tol) << i;
        if (descend) { EXPECT_LE(z - prevZ, tol) << i; }
      }
      prevZ = z;
      prevS = bed.s[i];
    }
  }
}

TEST(PathBed, FollowsATerrainThatKeepsTheGrade) {
  // A plane falling 5 % along x; the path runs along x: the bed is the terrain (float input: 1e-3 m).
  Heightmap plane(257, 257, {kSize, kMaxH});
  for (int y = 0; y < 257; ++y)
    for (int x = 0; x < 257; ++x) plane.at(x, y) = float((800.0 - 0.05 * x * plane.spacingMetres()) / kMaxH);
  paths::PathBedParams p;
  p.points = {{100, 1000}, {600, 1010}, {1900, 990}};
  p.descendOnly = true;
  const paths::PathBed bed = paths::computePathBed(p, plane);
  for (std::size_t i = 0; i < bed.z.size(); ++i)
    ASSERT_NEAR(bed.z[i], 800.0 - 0.05 * bed.points[i].x, 1e-3) << i;
  // Gentle hills (grade under 6 %) under a winding path: the bed is the smoothed terrain exactly, and that is
  // within 5 cm of the terrain (a 30 m average barely touches 1.2 km hills).
  Heightmap hills(513, 513, {kSize, kMaxH});
  const auto hillsAt = [](double x, double y) { return 500.0 + 10.0 * std::sin(x / 200.0) + 8.0 * std::cos(y / 170.0); };
  for (int y = 0; y < 513; ++y)
    for (int x = 0; x < 513; ++x) hills.at(x, y) = float(hillsAt(x * hills.spacingMetres(), y * hills.spacingMetres()) / kMaxH);
  const paths::PathBed b = paths::computePathBed(bedParams(false), hills);
  EXPECT_EQ(b.z, b.terrain);
  double dev = 0.0;
  for (std::size_t i = 0; i < b.z.size(); ++i) dev = std::max(dev, std::abs(b.z[i] - hillsAt(b.points[i].x, b.points[i].y)));
  EXPECT_LT(dev, 0.05);
}

TEST(PathCarve, BedBanksAndUntouchedTerrain) {
  const Heightmap in = analyticTerrain(257);
  const double sp = in.spacingMetres();
  const paths::PathBed bed = paths::computePathBed(bedParams(true), in);
  paths::CarveParams c;
  c.widthMetres = 30.0;
  c.bankMetres = 25.0;
  Heightmap out(257, 257, in.extent()), mask(257, 257, in.extent()), banks(257, 257, in.extent());
  RowRunner rows(2);
  ASSERT_TRUE(paths::carvePath(bed, c, in, out, &mask, &banks, rows));
  const NearestOnBed nearestOnBed(bed);
  int onBed = 0, inBanks = 0, away = 0;
  for (int y = 0; y < 257; ++y)
    for (int x = 0; x < 257; ++x) {
      const auto [d, z] = nearestOnBed(x * sp, y * sp, 41.0);
      if (d < 15.0 - 1e-6) {
        ++onBed;
        ASSERT_NEAR(double(out.at(x, y)) * kMaxH, z, 1e-3) << x << "," << y;
        if (d < 15.0 - 0.5 * sp) { ASSERT_EQ(mask.at(x, y), 1.0f); }
        ASSERT_GE(mask.at(x, y), 0.5f);
        ASSERT_EQ(banks.at(x, y), 0.0f);
      } else if (d > 40.0 + 1e-6) {
        ++away;
        ASSERT_EQ(out.at(x, y), in.at(x, y)) << x << "," << y;  // bit-equal
        ASSERT_EQ(banks.at(x, y), 0.0f);
        ASSERT_EQ(mask.at(x, y), 0.0f);
      } else if (d > 15.0 + 1e-6 && d < 40.0 - 1e-6) {
        ++inBanks;
        ASSERT_LE(mask.at(x, y), 0.5f);
        if (d > 15.0 + 0.5 * sp) { ASSERT_EQ(mask.at(x, y), 0.0f); }
        // Between the bed and the input, the bed's weight falling with distance.
        const double h = double(out.at(x, y)) * kMaxH, i = double(in.at(x, y)) * kMaxH;
        ASSERT_LE(h, std::max(i, z) + 1e-3);
        ASSERT_GE(h, std::min(i, z) - 1e-3);
        const double t = 1.0 - (d - 15.0) / 25.0;
        ASSERT_NEAR(banks.at(x, y), t * t * (3 - 2 * t), 1e-5);
      }
      ASSERT_GE(mask.at(x, y), 0.0f);
      ASSERT_LE(mask.at(x, y), 1.0f);
    }
  EXPECT_GT(onBed, 500);
  EXPECT_GT(inBanks, 500);
  EXPECT_GT(away, 50000);

  // U and V: lower in the middle (by the depth at the centre line), equal at the edges.
  for (auto prof : {paths::Profile::U, paths::Profile::V}) {
    paths::CarveParams pc = c;
    pc.profile = prof;
    pc.profileDepthMetres = 2.0;
    Heightmap shaped(257, 257, in.extent());
    ASSERT_TRUE(paths::carvePath(bed, pc, in, shaped, nullptr, nullptr, rows));
    int middle = 0;
    for (int y = 0; y < 257; ++y)
      for (int x = 0; x < 257; ++x) {
        const auto [d, z] = nearestOnBed(x * sp, y * sp, 16.0);
        if (d >= 15.0) {
          ASSERT_EQ(shaped.at(x, y), out.at(x, y));
          continue;
        }
        ASSERT_LE(shaped.at(x, y), out.at(x, y));
        const double expect = prof == paths::Profile::U ? 2.0 * (1 - (d / 15) * (d / 15)) : 2.0 * (1 - d / 15);
        ASSERT_NEAR((double(out.at(x, y)) - double(shaped.at(x, y))) * kMaxH, expect, 1e-3);
        if (d < 2.0) ++middle;
      }
    EXPECT_GT(middle, 20);
  }
  EXPECT_EQ(paths::crossSection({30, 0, paths::Profile::U, 2}, 100, 0), 98);
  EXPECT_EQ(paths::crossSection({30, 0, paths::Profile::V, 2}, 100, 7.5), 99);
}

TEST(PathCarve, ResolutionIndependent513And2049) {
  // The same path at 513² (3.9 m) and 2049² (0.98 m, tent-downsampled by 4): the bed profiles agree within 2 cm,
  // the heights well inside the bed within 0.1 m, the bed's area within 2 %.
  const Heightmap coarseIn = analyticTerrain(513), fineIn = analyticTerrain(2049);
  const auto p = bedParams(true);
  const paths::PathBed cb = paths::computePathBed(p, coarseIn), fb = paths::computePathBed(p, fineIn);
  ASSERT_EQ(cb.points, fb.points);  // sampled in metres, not pixels
  for (std::size_t i = 0; i < cb.z.size(); ++i) ASSERT_NEAR(cb.z[i], fb.z[i], 0.02) << i;
  paths::CarveParams c;
  c.widthMetres = 24.0;
  c.bankMetres = 20.0;
  RowRunner rows(2);
  Heightmap co(513, 513, coarseIn.extent()), cm(513, 513, coarseIn.extent());
  Heightmap fo(2049, 2049, fineIn.extent()), fm(2049, 2049, fineIn.extent());
  ASSERT_TRUE(paths::carvePath(cb, c, coarseIn, co, &cm, nullptr, rows));
  ASSERT_TRUE(paths::carvePath(fb, c, fineIn, fo, &fm, nullptr, rows));
  const Heightmap fd = fixtures::tentDownsample(fo, 4), fmd = fixtures::tentDownsample(fm, 4);
  const double sp = coarseIn.spacingMetres();
  const NearestOnBed nearestOnBed(cb);
  double worst = 0.0, coarseArea = 0.0, fineArea = 0.0;
  int inside = 0;
  for (int y = 0; y < 513; ++y)
    for (int x = 0; x < 513; ++x) {
      coarseArea += cm.at(x, y);
      const double d = nearestOnBed(x * sp, y * sp, 8.0).first;
      if (d > 12.0 - 5.0) continue;  // the tent reaches 4.1 m (diagonally) into the fine map
      ++inside;
      worst = std::max(worst, std::abs(double(co.at(x, y)) - double(fd.at(x, y))) * kMaxH);
      ASSERT_EQ(cm.at(x, y), 1.0f);
      ASSERT_EQ(fmd.at(x, y), 1.0f);  // the centre line lies on the fine bed too
    }
  for (float v : fm.data()) fineArea += v;
  coarseArea *= sp * sp;
  fineArea *= fineIn.spacingMetres() * fineIn.spacingMetres();
  EXPECT_GT(inside, 1000);
  EXPECT_LT(worst, 0.1);
  EXPECT_NEAR(coarseArea / fineArea, 1.0, 0.02);
}

TEST(PathCarve, PointsOutsideTheTerrainAreClipped) {
  // A straight east-west road from 500 m west of the map to 500 m east of it, along row 128 (y = 1000 m).
  const Heightmap in = analyticTerrain(257);
  paths::PathBedParams p;
  p.points = {{-500, 1000}, {2500, 1000}};
  p.interpolation = paths::Interpolation::Polyline;
  const paths::PathBed bed = paths::computePathBed(p, in);
  ASSERT_FALSE(bed.empty());
  EXPECT_NEAR(bed.s.back(), 3000.0, 1e-6);
  paths::CarveParams c;
  Heightmap out(257, 257, in.extent()), mask(257, 257, in.extent());
  RowRunner rows(2);
  ASSERT_TRUE(paths::carvePath(bed, c, in, out, &mask, nullptr, rows));
  for (int x = 0; x < 257; ++x) {
    ASSERT_EQ(mask.at(x, 128), 1.0f) << x;
    ASSERT_EQ(mask.at(x, 120), 0.0f) << x;
    ASSERT_EQ(out.at(x, 100), in.at(x, 100)) << x;
  }
  // West of the map the terrain is read at its edge: the bed there is graded against the edge's heights.
  for (std::size_t i = 1; i < bed.z.size(); ++i) ASSERT_LE(std::abs(bed.z[i] - bed.z[i - 1]), bed.limit[i]);
}

// ---- the node, through a document

Document pathDocument(int n, std::string points) {
  Document d;
  d.terrain.width = d.terrain.height = n;
  d.terrain.sizeMetres = kSize;
  d.terrain.maxHeightMetres = kMaxH;
  EXPECT_TRUE(d.addNode("fbm"));
  auto node = d.addNode("path");
  EXPECT_TRUE(node);
  EXPECT_TRUE((*node)->params.setText("points", std::move(points)));
  EXPECT_TRUE(d.applySetting("path.descend_only=true"));
  EXPECT_TRUE(d.applySetting("path.width=20"));
  EXPECT_TRUE(d.applySetting("path.profile=u"));
  return d;
}

TEST(PathNode, EvaluatesWithPortsAndIsBitIdenticalForAnyThreadCount) {
  const Document d = pathDocument(257, kPoints);
  std::vector<std::vector<Heightmap>> runs;
  for (int threads : {1, 2, 8}) {
    EvalOptions o;
    o.threads = threads;
    o.outputs = {PortRef::parse("path:path"), PortRef::parse("path:banks"), PortRef::parse("fbm")};
    auto r = evaluate(d, o);
    ASSERT_TRUE(r) << r.error().describe();
    runs.push_back({*r->heightmap, *r->outputs[0], *r->outputs[1], *r->outputs[2]});
  }
  for (std::size_t k = 1; k < runs.size(); ++k)
    for (std::size_t m = 0; m < 4; ++m) EXPECT_TRUE(runs[k][m] == runs[0][m]) << "threads run " << k << " map " << m;
  const Heightmap &height = runs[0][0], &mask = runs[0][1], &banks = runs[0][2], &input = runs[0][3];
  const auto [mlo, mhi] = std::minmax_element(mask.data().begin(), mask.data().end());
  EXPECT_EQ(*mlo, 0.0f);
  EXPECT_EQ(*mhi, 1.0f);
  EXPECT_GT(*std::max_element(banks.data().begin(), banks.data().end()), 0.9f);
  // The node's bed against its actual input (the fbm): what --export-paths writes.
  auto bp = paths::pathBedParamsFrom(d.nodes[1].params);
  ASSERT_TRUE(bp);
  const paths::PathBed bed = paths::computePathBed(*bp, input);
  const double sp = height.spacingMetres();
  const NearestOnBed nearestOnBed(bed);
  int checked = 0, changed = 0;
  for (int y = 0; y < 257; ++y)
    for (int x = 0; x < 257; ++x) {
      if (height.at(x, y) != input.at(x, y)) ++changed;
      if (mask.at(x, y) < 0.5f) continue;
      const auto [dist, z] = nearestOnBed(x * sp, y * sp);
      ASSERT_LE(dist, 10.0 + 1e-6);
      ASSERT_NEAR(double(height.at(x, y)) * kMaxH, paths::crossSection({20, 15, paths::Profile::U, 1}, z, dist), 1e-3);
      ++checked;
    }
  EXPECT_GT(checked, 300);
  EXPECT_LT(changed, 257 * 257 / 4);
}

TEST(PathNode, FewerThanTwoPointsPassTheInputThroughAndBadTextIsAnError) {
  for (std::string pts : {"", "500 500", "500 500, 500 500"}) {
    const Document d = pathDocument(65, pts);
    EvalOptions o;
    o.outputs = {PortRef::parse("fbm"), PortRef::parse("path:path")};
    auto r = evaluate(d, o);
    ASSERT_TRUE(r) << r.error().describe();
    EXPECT_TRUE(*r->heightmap == *r->outputs[0]) << pts;
    EXPECT_EQ(*std::max_element(r->outputs[1]->data().begin(), r->outputs[1]->data().end()), 0.0f);
  }
  auto r = evaluate(pathDocument(65, "1 2, 3"));
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().describe(),
            "node 'path': parameter 'points': point 2 (character 7): expected a number for y (metres), found the end of "
            "the text; points are 'X Y' pairs separated by commas");
  EXPECT_EQ(r.error().kind(), Error::Kind::Usage);
}

// A path's mask, inverted, as the mask of an erosion node after it: the eroded terrain keeps the bed exactly
// (the erosion applies where the mask is 1, off the path) and still erodes elsewhere.
TEST(PathNode, InvertedPathMaskProtectsTheBedFromErosionAfterIt) {
  Document d = pathDocument(129, kPoints);
  ASSERT_TRUE(d.addNode("invert"));
  d.nodes.back().id = "off-path";
  d.nodes.back().link(kInputKey) = PortRef::parse("path:path");
  ASSERT_TRUE(d.addNode("thermal"));
  d.nodes.back().link(kInputKey) = PortRef::parse("path");
  d.nodes.back().link(kMaskKey) = PortRef::parse("off-path");
  ASSERT_TRUE(d.nodes.back().params.set("talus", 20.0));
  ASSERT_TRUE(d.validate()) << d.validate().error().describe();
  EvalOptions o;
  o.outputs = {PortRef::parse("path"), PortRef::parse("path:path")};
  auto r = evaluate(d, o);
  ASSERT_TRUE(r) << r.error().describe();
  const Heightmap &eroded = *r->heightmap, &carved = *r->outputs[0], &mask = *r->outputs[1];
  int bed = 0, moved = 0;
  for (int y = 0; y < 129; ++y)
    for (int x = 0; x < 129; ++x) {
      if (mask.at(x, y) == 1.0f) {
        ASSERT_EQ(eroded.at(x, y), carved.at(x, y)) << x << "," << y << ": the bed was eroded";
        ++bed;
      } else if (eroded.at(x, y) != carved.at(x, y)) {
        ++moved;
      }
    }
  EXPECT_GT(bed, 30);
  EXPECT_GT(moved, 100) << "the erosion should still act off the path";
}

}  // namespace
}  // namespace orogen
