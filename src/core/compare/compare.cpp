#include "core/compare/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace orogen::compare {
namespace {

std::string sizeText(const Heightmap& m) { return std::to_string(m.width()) + "x" + std::to_string(m.height()); }

std::string metresText(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// The running sums of the statistics of a difference (metres), in double.
struct Moments {
  double sum = 0.0, sumAbs = 0.0, sumSq = 0.0;
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    sum += v;
    sumAbs += std::abs(v);
    sumSq += v * v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void finish(DifferenceStats& s) const {  // s.samples > 0
    const double n = double(s.samples);
    s.meanMetres = sum / n;
    s.meanAbsMetres = sumAbs / n;
    s.minMetres = lo;
    s.maxMetres = hi;
    s.maxAbsMetres = std::max(std::abs(lo), std::abs(hi));
    s.rmseMetres = std::sqrt(sumSq / n);
  }
};

// Both difference functions take two maps on one grid.
Status sameSize(const Heightmap& a, const Heightmap& b) {
  if (a.width() != b.width() || a.height() != b.height())
    return Error::usage("A is " + sizeText(a) + " samples, B is " + sizeText(b) +
                        ": the sizes must match (resample B onto A's grid first)");
  return {};
}

}  // namespace

DifferenceStats statsOf(const Heightmap& d) {
  DifferenceStats s;
  s.width = d.width();
  s.height = d.height();
  s.samples = d.sampleCount();
  if (d.empty()) return s;
  Moments m;
  for (float f : d.data()) m.add(f);
  m.finish(s);
  return s;
}

Result<Heightmap> differenceMetres(const Heightmap& a, const Heightmap& b, double maxHeightMetres) {
  OROGEN_TRY(sameSize(a, b));
  Heightmap d(a.width(), a.height(), a.extent());
  const std::span<const float> pa = a.data(), pb = b.data();
  const std::span<float> pd = d.data();
  for (std::size_t i = 0; i < pd.size(); ++i)
    pd[i] = float(double(pb[i]) * maxHeightMetres - double(pa[i]) * maxHeightMetres);
  return d;
}

Result<DifferenceStats> differenceStats(const Heightmap& a, const Heightmap& b, double maxHeightMetres) {
  OROGEN_TRY(sameSize(a, b));
  // In double straight from the normalised samples (not through the float difference field).
  DifferenceStats s;
  s.width = a.width();
  s.height = a.height();
  s.samples = a.sampleCount();
  if (a.empty()) return s;
  Moments m;
  const std::span<const float> pa = a.data(), pb = b.data();
  for (std::size_t i = 0; i < pa.size(); ++i) m.add(double(pb[i]) * maxHeightMetres - double(pa[i]) * maxHeightMetres);
  m.finish(s);
  return s;
}

Result<Heightmap> resampleOnto(const Heightmap& a, const Heightmap& b) {
  if (a.width() == b.width() && a.height() == b.height()) return b;
  // Same ground: (wa-1)/(ha-1) == (wb-1)/(hb-1), compared exactly in integers.
  if (std::int64_t(a.width() - 1) * std::int64_t(b.height() - 1) !=
      std::int64_t(b.width() - 1) * std::int64_t(a.height() - 1))
    return Error::usage("A is " + sizeText(a) + " samples, B is " + sizeText(b) +
                        ": different shapes cover different ground (the same (width-1):(height-1) is needed)");
  Heightmap r = b.resampled(a.width(), a.height());
  r.setExtent(b.extent());
  return r;
}

Status checkComparable(const TerrainSettings& a, const TerrainSettings& b) {
  if (a.sizeMetres != b.sizeMetres)
    return Error::usage("A is " + metresText(a.sizeMetres) + " m wide, B is " + metresText(b.sizeMetres) +
                        " m: terrains of different sizes in metres are not compared");
  if (a.maxHeightMetres != b.maxHeightMetres)
    return Error::usage("A's maximum height is " + metresText(a.maxHeightMetres) + " m, B's is " +
                        metresText(b.maxHeightMetres) + " m: they must be the same to compare heights");
  return {};
}

double niceRange(double maxAbs) {
  if (!std::isfinite(maxAbs) || maxAbs <= 0.0) return 1.0;
  double p = std::pow(10.0, std::floor(std::log10(maxAbs)));
  // log10 can land one decade off near powers of ten: bring p to the decade with p <= maxAbs < 10 p.
  while (p > maxAbs) p /= 10.0;
  while (p * 10.0 <= maxAbs) p *= 10.0;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (maxAbs <= m * p * (1.0 + 1e-12)) return m * p;
  return 10.0 * p;
}

Rgb8 divergingColour(double d, double range) {
  if (!std::isfinite(d) || !(range > 0.0)) return kRampZero;
  const double t = std::clamp(d / range, -1.0, 1.0);
  const Rgb8& end = t < 0.0 ? kRampLow : kRampHigh;
  const double k = std::abs(t);
  Rgb8 out{};
  for (int c = 0; c < 3; ++c)
    out[std::size_t(c)] = std::uint8_t(std::lround(double(kRampZero[std::size_t(c)]) +
                                                   (double(end[std::size_t(c)]) - double(kRampZero[std::size_t(c)])) * k));
  return out;
}

std::string tickLabel(double metres) {
  if (metres == 0.0 || !std::isfinite(metres)) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.6g", metres);
  return buf;
}

}  // namespace orogen::compare
