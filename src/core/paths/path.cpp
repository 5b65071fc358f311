#include "core/paths/path.hpp"

#include <algorithm>
#include <array>
#include <utility>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <system_error>

#include "core/parallel.hpp"
#include "core/params.hpp"

namespace orogen::paths {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string quoteToken(std::string_view text, std::size_t pos) {
  std::size_t end = pos;
  while (end < text.size() && !isBlank(text[end]) && text[end] != ',' && end - pos < 20) ++end;
  if (end == pos) return pos < text.size() ? "'" + std::string(1, text[pos]) + "'" : "the end of the text";
  return "'" + std::string(text.substr(pos, end - pos)) + "'";
}

Error pointError(std::size_t point, std::size_t pos, const std::string& what) {
  return Error::usage("point " + std::to_string(point) + " (character " + std::to_string(pos + 1) + "): " + what);
}

// Coordinates are within ±1e8 m (parsePathPoints): no overflow, so no need for the slower std::hypot.
double dist(PathPoint a, PathPoint b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return std::sqrt(dx * dx + dy * dy);
}

std::vector<PathPoint> distinct(std::span<const PathPoint> points) {
  std::vector<PathPoint> out;
  for (const PathPoint& p : points)
    if (out.empty() || !(out.back() == p)) out.push_back(p);
  return out;
}

// Parses `text` and checks index < size + extra (extra 1: an insertion may append).
Result<std::vector<PathPoint>> parseOrIndex(std::string_view text, std::size_t index, std::size_t extra) {
  auto pts = parsePathPoints(text);
  if (!pts) return pts;
  if (index >= pts->size() + extra)
    return Error::usage("point index " + std::to_string(index) + " out of range (the path has " +
                        std::to_string(pts->size()) + " points)");
  return pts;
}

// Centripetal Catmull-Rom (Barry-Goldman) between p1 and p2; the knots depend on the segment only.
struct CatmullRomSegment {
  PathPoint p0, p1, p2, p3;
  double t0 = 0.0, t1, t2, t3;
  CatmullRomSegment(PathPoint a, PathPoint b, PathPoint c, PathPoint d) : p0(a), p1(b), p2(c), p3(d) {
    t1 = t0 + std::sqrt(dist(p0, p1));
    t2 = t1 + std::sqrt(dist(p1, p2));
    t3 = t2 + std::sqrt(dist(p2, p3));
  }
  PathPoint at(double u) const {  // u in [0, 1]
    const double t = t1 + (t2 - t1) * u;
    const auto mix = [t](PathPoint a, PathPoint b, double ta, double tb) {
      const double wa = (tb - t) / (tb - ta), wb = (t - ta) / (tb - ta);
      return PathPoint{a.x * wa + b.x * wb, a.y * wa + b.y * wb};
    };
    const PathPoint a1 = mix(p0, p1, t0, t1), a2 = mix(p1, p2, t1, t2), a3 = mix(p2, p3, t2, t3);
    const PathPoint b1 = mix(a1, a2, t0, t2), b2 = mix(a2, a3, t1, t3);
    return mix(b1, b2, t1, t2);
  }
};

}  // namespace

// ---- text

Result<std::vector<PathPoint>> parsePathPoints(std::string_view text) {
  std::vector<PathPoint> out;
  std::size_t pos = 0;
  const auto skip = [&] {
    while (pos < text.size() && isBlank(text[pos])) ++pos;
  };
  skip();
  if (pos == text.size()) return out;
  while (true) {
    const std::size_t point = out.size() + 1;
    if (out.size() >= kMaxPathPoints)
      return pointError(point, pos, "too many points (at most " + std::to_string(kMaxPathPoints) + ")");
    double v[2] = {0.0, 0.0};
    for (int k = 0; k < 2; ++k) {
      skip();
      const char* name = k == 0 ? "x" : "y";
      const char* b = text.data() + pos;
      const char* e = text.data() + text.size();
      if (pos < text.size() && text[pos] == '+') ++b;  // from_chars takes no '+'
      auto [ptr, ec] = std::from_chars(b, e, v[k]);
      const bool endsWell = ptr == e || isBlank(*ptr) || *ptr == ',';
      if (ec == std::errc::result_out_of_range || (ec == std::errc() && endsWell &&
                                                   (!std::isfinite(v[k]) || std::abs(v[k]) > kMaxCoordinateMetres)))
        return pointError(point, pos, std::string(name) + " " + quoteToken(text, pos) + " is out of range (at most ±1e8 m)");
      if (ec != std::errc() || !endsWell)
        return pointError(point, pos, std::string("expected a number for ") + name + " (metres), found " +
                                          quoteToken(text, pos) + (k == 0 ? "" : "; points are 'X Y' pairs separated by commas"));
      pos = std::size_t(ptr - text.data());
    }
    out.push_back({v[0], v[1]});
    skip();
    if (pos == text.size()) return out;
    if (text[pos] != ',')
      return pointError(point, pos, "expected ',' after 'X Y', found " + quoteToken(text, pos));
    ++pos;
    skip();
    if (pos == text.size()) return pointError(point + 1, pos, "expected 'X Y' after ','");
  }
}

std::string formatPathPoints(std::span<const PathPoint> points) {
  std::string out;
  char buf[64];
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i) out += ", ";
    auto r = std::to_chars(buf, buf + sizeof buf, points[i].x);
    out.append(buf, r.ptr);
    out += ' ';
    r = std::to_chars(buf, buf + sizeof buf, points[i].y);
    out.append(buf, r.ptr);
  }
  return out;
}

Result<std::string> insertPathPoint(std::string_view text, std::size_t index, PathPoint p) {
  auto pts = parseOrIndex(text, index, 1);
  if (!pts) return std::move(pts).error();
  pts->insert(pts->begin() + std::ptrdiff_t(index), p);
  return formatPathPoints(*pts);
}

Result<std::string> movePathPoint(std::string_view text, std::size_t index, PathPoint p) {
  auto pts = parseOrIndex(text, index, 0);
  if (!pts) return std::move(pts).error();
  (*pts)[index] = p;
  return formatPathPoints(*pts);
}

Result<std::string> removePathPoint(std::string_view text, std::size_t index) {
  auto pts = parseOrIndex(text, index, 0);
  if (!pts) return std::move(pts).error();
  pts->erase(pts->begin() + std::ptrdiff_t(index));
  return formatPathPoints(*pts);
}

std::size_t insertionIndexFor(std::span<const PathPoint> points, PathPoint p) {
  if (points.empty()) return 0;
  std::size_t best = 0;
  double bestCost = dist(p, points.front());
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double cost = dist(points[i - 1], p) + dist(p, points[i]) - dist(points[i - 1], points[i]);
    if (cost < bestCost) {
      bestCost = cost;
      best = i;
    }
  }
  if (dist(points.back(), p) <= bestCost) best = points.size();  // a tie extends the path at its end
  return best;
}

// ---- curve

double curveStepMetres(double sizeMetres, double lengthMetres) {
  double step = std::min(1.0, sizeMetres / 4096.0);
  if (lengthMetres / step > double(1 << 18)) step = lengthMetres / double(1 << 18);
  return step;
}

std::vector<PathPoint> sampleCurve(std::span<const PathPoint> points, Interpolation interpolation, double stepMetres) {
  const std::vector<PathPoint> p = distinct(points);
  if (p.size() < 2) return p;
  // A dense polyline along the curve, then resampled at uniform arc length.
  std::vector<PathPoint> dense;
  if (interpolation == Interpolation::Polyline) {
    dense = p;
  } else {
    const std::size_t n = p.size();
    dense.push_back(p[0]);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const PathPoint p1 = p[i], p2 = p[i + 1];
      const PathPoint p0 = i > 0 ? p[i - 1] : PathPoint{2.0 * p1.x - p2.x, 2.0 * p1.y - p2.y};
      const PathPoint p3 = i + 2 < n ? p[i + 2] : PathPoint{2.0 * p2.x - p1.x, 2.0 * p2.y - p1.y};
      const int k = int(std::clamp(std::ceil(dist(p1, p2) / stepMetres * 2.0), 8.0, 65536.0));
      const CatmullRomSegment seg(p0, p1, p2, p3);
      for (int j = 1; j < k; ++j) dense.push_back(seg.at(double(j) / double(k)));
      dense.push_back(p2);
    }
  }
  std::vector<double> cum(dense.size(), 0.0);
  for (std::size_t i = 1; i < dense.size(); ++i) cum[i] = cum[i - 1] + dist(dense[i - 1], dense[i]);
  const double length = cum.back();
  const double samples = std::clamp(std::ceil(length / stepMetres), 1.0, double(1 << 19));
  const std::size_t n = std::size_t(samples) + 1;
  std::vector<PathPoint> out;
  out.reserve(n);
  out.push_back(dense.front());
  std::size_t seg = 1;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double s = length * double(k) / double(n - 1);
    while (seg + 1 < dense.size() && cum[seg] < s) ++seg;
    const double len = cum[seg] - cum[seg - 1];
    const double u = len > 0.0 ? std::clamp((s - cum[seg - 1]) / len, 0.0, 1.0) : 0.0;
    const PathPoint a = dense[seg - 1], b = dense[seg];
    out.push_back({a.x + (b.x - a.x) * u, a.y + (b.y - a.y) * u});
  }
  out.push_back(dense.back());
  return distinct(out);
}

// ---- grade

std::vector<double> gradeProfile(std::span<const double> t, std::span<const double> limit, bool descendOnly) {
  const std::size_t n = t.size();
  std::vector<double> z(t.begin(), t.end());
  if (n < 2) return z;
  std::vector<double> lo(t.begin(), t.end()), hi(t.begin(), t.end());  // L (filled) and U (cut)
  if (descendOnly) {
    for (std::size_t i = 1; i < n; ++i) hi[i] = std::min(hi[i], hi[i - 1]);
    for (std::size_t i = n - 1; i > 0; --i) hi[i - 1] = std::min(hi[i - 1], hi[i] + limit[i]);
    for (std::size_t i = n - 1; i > 0; --i) lo[i - 1] = std::max(lo[i - 1], lo[i]);
    for (std::size_t i = 1; i < n; ++i) lo[i] = std::max(lo[i], lo[i - 1] - limit[i]);
  } else {
    for (std::size_t i = 1; i < n; ++i) hi[i] = std::min(hi[i], hi[i - 1] + limit[i]);
    for (std::size_t i = n - 1; i > 0; --i) hi[i - 1] = std::min(hi[i - 1], hi[i] + limit[i]);
    for (std::size_t i = 1; i < n; ++i) lo[i] = std::max(lo[i], lo[i - 1] - limit[i]);
    for (std::size_t i = n - 1; i > 0; --i) lo[i - 1] = std::max(lo[i - 1], lo[i] - limit[i]);
  }
  z[0] = 0.5 * (lo[0] + hi[0]);
  for (std::size_t i = 1; i < n; ++i) {
    const double m = 0.5 * (lo[i] + hi[i]);
    // Exact in real numbers already; this removes the rounding so the guarantee holds in double.
    z[i] = std::clamp(m, z[i - 1] - limit[i], descendOnly ? z[i - 1] : z[i - 1] + limit[i]);
  }
  return z;
}

// ---- bed

Result<PathBedParams> pathBedParamsFrom(const ParamSet& params) {
  PathBedParams p;
  auto pts = parsePathPoints(params.getText("points"));
  if (!pts) return std::move(pts).error().forParameter("points");
  p.points = std::move(pts).value();
  p.interpolation = Interpolation(params.getInt("interpolation"));
  p.maxGradePercent = params.get("max_grade");
  p.descendOnly = params.getBool("descend_only");
  p.smoothingMetres = params.get("smoothing");
  return p;
}

PathBed computePathBed(const PathBedParams& params, const Heightmap& input) {
  PathBed bed;
  double polygon = 0.0;
  for (std::size_t i = 1; i < params.points.size(); ++i) polygon += dist(params.points[i - 1], params.points[i]);
  const double step = curveStepMetres(input.extent().sizeMetres, polygon);
  bed.points = sampleCurve(params.points, params.interpolation, step);
  if (bed.points.size() < 2) {
    bed.points.clear();
    return bed;
  }
  const std::size_t n = bed.points.size();
  const double spacing = input.spacingMetres();
  const double mh = input.extent().maxHeightMetres;
  const double grade = params.maxGradePercent / 100.0;
  bed.s.assign(n, 0.0);
  bed.limit.assign(n, 0.0);
  std::vector<double> raw(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i) {
      const double d = dist(bed.points[i - 1], bed.points[i]);
      bed.s[i] = bed.s[i - 1] + d;
      bed.limit[i] = grade * d;
    }
    raw[i] = double(input.sampleBilinear(bed.points[i].x / spacing, bed.points[i].y / spacing)) * mh;
  }
  // Moving average over `smoothing` metres, twice (a tent), the window shrunk symmetrically at the ends so a
  // linear profile is kept as it is.
  const double meanStep = bed.s.back() / double(n - 1);
  const std::size_t r = std::size_t(std::min(double(n), std::round(0.5 * params.smoothingMetres / meanStep)));
  bed.terrain = raw;
  if (r > 0) {
    std::vector<double> prefix(n + 1);
    for (int pass = 0; pass < 2; ++pass) {
      prefix[0] = 0.0;
      for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + bed.terrain[i];
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = std::min({r, i, n - 1 - i});
        raw[i] = (prefix[i + k + 1] - prefix[i - k]) / double(2 * k + 1);
      }
      bed.terrain = raw;
    }
  }
  bed.z = gradeProfile(bed.terrain, bed.limit, params.descendOnly);
  return bed;
}

// ---- carving

double crossSection(const CarveParams& c, double bedZ, double d) {
  const double hw = 0.5 * c.widthMetres;
  if (d >= hw || hw <= 0.0) return bedZ;
  const double u = d / hw;
  switch (c.profile) {
    case Profile::U: return bedZ - c.profileDepthMetres * (1.0 - u * u);
    case Profile::V: return bedZ - c.profileDepthMetres * (1.0 - u);
    case Profile::Flat: break;
  }
  return bedZ;
}

namespace {

// The sampled curve's segments in a uniform grid of cells at least `radius` wide: every segment within
// `radius` of a point lies in the 3 x 3 cells around it.
struct SegmentGrid {
  double x0 = 0, y0 = 0, cell = 1;
  int gw = 0, gh = 0;
  std::vector<std::uint32_t> start;  // gw * gh + 1 offsets into `segs`
  std::vector<std::uint32_t> segs;

  SegmentGrid(std::span<const PathPoint> p, double radius) {
    double minx = p[0].x, maxx = p[0].x, miny = p[0].y, maxy = p[0].y;
    for (const PathPoint& q : p) {
      minx = std::min(minx, q.x), maxx = std::max(maxx, q.x);
      miny = std::min(miny, q.y), maxy = std::max(maxy, q.y);
    }
    x0 = minx - radius;
    y0 = miny - radius;
    const double w = maxx - minx + 2.0 * radius, h = maxy - miny + 2.0 * radius;
    // About 4M cells at most (and at most 8192 along either side, for a long thin box).
    cell = std::max({radius, 1e-6, std::sqrt(w * h / double(1 << 22)), std::max(w, h) / 8192.0});
    gw = int(std::floor(w / cell)) + 1;
    gh = int(std::floor(h / cell)) + 1;
    std::vector<std::uint32_t> count(std::size_t(gw) * std::size_t(gh) + 1, 0);
    const auto forCells = [&](std::size_t i, auto&& fn) {
      const PathPoint a = p[i], b = p[i + 1];
      const int cx0 = cellX(std::min(a.x, b.x)), cx1 = cellX(std::max(a.x, b.x));
      const int cy0 = cellY(std::min(a.y, b.y)), cy1 = cellY(std::max(a.y, b.y));
      for (int cy = cy0; cy <= cy1; ++cy)
        for (int cx = cx0; cx <= cx1; ++cx) fn(std::size_t(cy) * std::size_t(gw) + std::size_t(cx));
    };
    for (std::size_t i = 0; i + 1 < p.size(); ++i) forCells(i, [&](std::size_t c) { ++count[c + 1]; });
    for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
    start = count;
    segs.resize(count.back());
    for (std::size_t i = 0; i + 1 < p.size(); ++i) forCells(i, [&](std::size_t c) { segs[count[c]++] = std::uint32_t(i); });
    near.assign(std::size_t(gw) * std::size_t(gh), 0);
    for (int cy = 0; cy < gh; ++cy)
      for (int cx = 0; cx < gw; ++cx) {
        const std::size_t c = std::size_t(cy) * std::size_t(gw) + std::size_t(cx);
        if (start[c] == start[c + 1]) continue;
        for (int qy = std::max(cy - 1, 0); qy <= std::min(cy + 1, gh - 1); ++qy)
          for (int qx = std::max(cx - 1, 0); qx <= std::min(cx + 1, gw - 1); ++qx)
            near[std::size_t(qy) * std::size_t(gw) + std::size_t(qx)] = 1;
      }
  }
  // 1 where the cell or a neighbour holds a segment: elsewhere no sample is within `radius` of the curve.
  std::vector<std::uint8_t> near;
  int cellX(double x) const { return std::clamp(int(std::floor((x - x0) / cell)), 0, gw - 1); }
  int cellY(double y) const { return std::clamp(int(std::floor((y - y0) / cell)), 0, gh - 1); }
};

constexpr std::array<std::pair<int, int>, 9> kNeighbours{
    {{0, 0}, {-1, 0}, {1, 0}, {0, -1}, {0, 1}, {-1, -1}, {1, -1}, {-1, 1}, {1, 1}}};

}  // namespace

bool carvePath(const PathBed& bed, const CarveParams& c, const Heightmap& input, Heightmap& height,
               Heightmap* pathMask, Heightmap* banks, RowRunner& rows) {
  const int W = input.width(), H = input.height();
  if (bed.empty()) {
    return rows.forRows(H, [&](int y0, int y1) {
      std::copy(input.row(y0), input.row(y0) + std::size_t(y1 - y0) * std::size_t(W), height.row(y0));
    });
  }
  const double spacing = input.spacingMetres();
  const double mh = input.extent().maxHeightMetres;
  const double hw = 0.5 * c.widthMetres;
  const double outer = hw + c.bankMetres;                // beyond: the input, untouched
  const double radius = hw + std::max(c.bankMetres, 0.5 * spacing);  // the mask's soft edge may reach further
  const std::span<const PathPoint> p = bed.points;
  const SegmentGrid grid(p, radius);
  const double gx1 = grid.x0 + grid.cell * grid.gw, gy1 = grid.y0 + grid.cell * grid.gh;
  return rows.forRows(H, [&](int y0, int y1) {
    for (int j = y0; j < y1; ++j) {
      const float* in = input.row(j);
      float* out = height.row(j);
      float* pm = pathMask ? pathMask->row(j) : nullptr;
      float* bm = banks ? banks->row(j) : nullptr;
      std::copy(in, in + W, out);
      const double y = double(j) * spacing;
      if (y < grid.y0 || y > gy1) continue;
      const int cy = grid.cellY(y);
      for (int i = 0; i < W; ++i) {
        const double x = double(i) * spacing;
        if (x < grid.x0 || x > gx1) continue;
        const int cx = grid.cellX(x);
        if (!grid.near[std::size_t(cy) * std::size_t(grid.gw) + std::size_t(cx)]) continue;
        double best = radius * radius;
        std::size_t bestSeg = SIZE_MAX;
        double bestU = 0.0;
        // The sample's own cell first, then the neighbours that can still hold a nearer segment (the result does
        // not depend on the order: ties go to the lowest segment index).
        for (const auto& [ox, oy] : kNeighbours) {
            const int qx = cx + ox, qy = cy + oy;
            if (qx < 0 || qy < 0 || qx >= grid.gw || qy >= grid.gh) continue;
            const double bx0 = grid.x0 + grid.cell * qx, by0 = grid.y0 + grid.cell * qy;
            const double bdx = std::max({0.0, bx0 - x, x - (bx0 + grid.cell)});
            const double bdy = std::max({0.0, by0 - y, y - (by0 + grid.cell)});
            if (bdx * bdx + bdy * bdy > best) continue;
            const std::size_t cell = std::size_t(qy) * std::size_t(grid.gw) + std::size_t(qx);
            for (std::uint32_t k = grid.start[cell]; k < grid.start[cell + 1]; ++k) {
              const std::size_t s = grid.segs[k];
              const PathPoint a = p[s], b = p[s + 1];
              const double dx = b.x - a.x, dy = b.y - a.y;
              const double len2 = dx * dx + dy * dy;
              const double u = len2 > 0.0 ? std::clamp(((x - a.x) * dx + (y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
              const double ex = a.x + dx * u - x, ey = a.y + dy * u - y;
              const double d2 = ex * ex + ey * ey;
              if (d2 < best || (d2 == best && s < bestSeg)) {
                best = d2;
                bestSeg = s;
                bestU = u;
              }
            }
          }
        if (bestSeg == SIZE_MAX) continue;
        const double d = std::sqrt(best);
        const double bz = bed.z[bestSeg] + (bed.z[bestSeg + 1] - bed.z[bestSeg]) * bestU;
        if (d <= hw) {
          out[i] = float(crossSection(c, bz, d) / mh);
          if (pm) pm[i] = float(std::min(1.0, 0.5 + (hw - d) / spacing));
          continue;
        }
        if (pm) pm[i] = float(std::max(0.0, 0.5 - (d - hw) / spacing));
        if (d < outer) {
          const double x01 = 1.0 - (d - hw) / c.bankMetres;
          const double k = x01 * x01 * (3.0 - 2.0 * x01);
          const double v = double(in[i]);
          out[i] = float(v + (bz / mh - v) * k);
          if (bm) bm[i] = float(k);
        }
      }
    }
  });
}

}  // namespace orogen::paths
