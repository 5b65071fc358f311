#include "core/analysis/channels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orogen::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Line {
  double slope = kNaN, intercept = kNaN;
};

// Least squares through (x, y); NaN without spread in x.
Line leastSquares(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0.0)) return {};
  Line l;
  l.slope = sxy / sxx;
  l.intercept = my - l.slope * mx;
  return l;
}

// 1 - SS_res / SS_tot of `l` over the points (1 when y has no spread and the line hits it).
double rSquared(const std::vector<double>& x, const std::vector<double>& y, const Line& l) {
  double my = 0.0;
  for (double v : y) my += v;
  my /= double(y.size());
  double res = 0.0, tot = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = y[i] - (l.intercept + l.slope * x[i]);
    res += e * e;
    tot += (y[i] - my) * (y[i] - my);
  }
  return tot > 0.0 ? 1.0 - res / tot : (res > 0.0 ? 0.0 : 1.0);
}

// One channel cell of the chi fit, in stack order (its receiver's entry comes before it).
struct ChiCell {
  std::int32_t parent;  // index of the receiver's entry; -1: the receiver is an outlet (chi 0 there)
  double logRatio;      // log(A0 / A)
  double step;          // metres to the receiver
  double rise;          // z - z_outlet, metres
};

// Sum of squared residuals of rise = k chi (through the origin) at `theta`; k returned in `k`.
double chiMisfit(const std::vector<ChiCell>& c, double theta, std::vector<double>& chi, double& k) {
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double up = c[i].parent < 0 ? 0.0 : chi[std::size_t(c[i].parent)];
    chi[i] = up + std::exp(theta * c[i].logRatio) * c[i].step;
    sxy += chi[i] * c[i].rise;
    sxx += chi[i] * chi[i];
  }
  k = sxx > 0.0 ? sxy / sxx : 0.0;
  double res = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double e = c[i].rise - k * chi[i];
    res += e * e;
  }
  return res;
}

ChiFit fitChi(const std::vector<ChiCell>& c) {
  ChiFit f;
  f.theta = kNaN;
  f.r2 = kNaN;
  f.steepness = kNaN;
  f.cells = c.size();
  double mean = 0.0, tot = 0.0;
  for (const ChiCell& e : c) mean += e.rise;
  if (c.size() < 3) return f;
  mean /= double(c.size());
  for (const ChiCell& e : c) tot += (e.rise - mean) * (e.rise - mean);
  if (!(tot > 0.0)) return f;  // no relief along the channels
  std::vector<double> chi(c.size());
  double best = kNaN, bestMisfit = std::numeric_limits<double>::infinity(), k = 0.0;
  // A grid over 0..kThetaMax in steps of 0.05, then around the best in steps of 0.01 and 0.002 (ties: the
  // smaller theta). The misfit is smooth in theta, so the finer grids find the minimum the coarse one brackets.
  const auto search = [&](double lo, double hi, double step) {
    for (int s = 0;; ++s) {
      const double t = lo + step * double(s);
      if (t > hi + 1e-12) break;
      if (t < -1e-12 || t > kThetaMax + 1e-12) continue;
      const double m = chiMisfit(c, t, chi, k);
      if (m < bestMisfit) {
        bestMisfit = m;
        best = t;
      }
    }
  };
  search(0.0, kThetaMax, 0.05);
  const double coarse = best;
  search(coarse - 0.05, coarse + 0.05, 0.01);
  const double fine = best;
  search(fine - 0.01, fine + 0.01, 0.002);
  f.theta = std::round(best * 1000.0) / 1000.0;
  chiMisfit(c, best, chi, k);
  f.steepness = k;  // chi is in metres (A0 / A has no unit)
  f.r2 = 1.0 - bestMisfit / tot;
  return f;
}

}  // namespace

LogFit fitLine(const std::vector<double>& x, const std::vector<double>& y, bool binned) {
  LogFit f;
  f.exponent = kNaN;
  f.r2 = kNaN;
  if (x.empty()) return f;
  std::vector<double> px, py;  // the points behind the line
  Line line;
  if (binned) {
    const double x0 = *std::min_element(x.begin(), x.end());
    const double x1 = *std::max_element(x.begin(), x.end());
    const int nb = std::max(1, int(std::floor((x1 - x0) / 0.1)) + 1);
    std::vector<double> sx(std::size_t(nb), 0.0), sy(std::size_t(nb), 0.0);
    std::vector<std::uint64_t> cnt(std::size_t(nb), 0);
    std::vector<int> bin(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      bin[i] = std::min(nb - 1, int((x[i] - x0) / 0.1));
      sx[std::size_t(bin[i])] += x[i];
      sy[std::size_t(bin[i])] += y[i];
      ++cnt[std::size_t(bin[i])];
    }
    std::vector<double> bx, by;
    for (int b = 0; b < nb; ++b)
      if (cnt[std::size_t(b)] >= std::uint64_t(kMinBinCells)) {
        bx.push_back(sx[std::size_t(b)] / double(cnt[std::size_t(b)]));
        by.push_back(sy[std::size_t(b)] / double(cnt[std::size_t(b)]));
      }
    for (std::size_t i = 0; i < x.size(); ++i)
      if (cnt[std::size_t(bin[i])] >= std::uint64_t(kMinBinCells)) {
        px.push_back(x[i]);
        py.push_back(y[i]);
      }
    f.bins = int(bx.size());
    f.cells = px.size();
    if (bx.size() < 3) return f;
    line = leastSquares(bx, by);
  } else {
    px = x;
    py = y;
    f.cells = px.size();
    if (px.size() < 3) return f;
    line = leastSquares(px, py);
  }
  if (!std::isfinite(line.slope)) return f;
  f.exponent = line.slope;
  f.r2 = rSquared(px, py, line);
  return f;
}

void measureChannels(const std::vector<double>& z, const erosion::FlowGraph& g, const std::vector<std::uint32_t>& cells,
                     double dx, TerrainReport& r) {
  const std::size_t n = g.size();
  const double cellArea = dx * dx;
  r.channelThresholdM2 = std::max(1.0e5, 25.0 * cellArea);
  const auto isChannel = [&](std::size_t i) { return double(cells[i]) * cellArea >= r.channelThresholdM2; };
  const auto step = [&](std::size_t i) { return g.receiverDistance(std::int32_t(i)) * dx; };

  // Drainage density: every channel cell adds its step to its receiver (outlets: none).
  double channelLength = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!isChannel(i)) continue;
    ++r.channelCells;
    channelLength += step(i);
  }
  const double mapAreaKm2 = double(g.width - 1) * double(g.height - 1) * cellArea * 1e-6;
  r.drainageDensityPerKm = mapAreaKm2 > 0.0 ? channelLength * 1e-3 / mapAreaKm2 : 0.0;

  // Chi: channel cells in stack order (receivers first), each with its outlet's height.
  {
    std::vector<std::int32_t> entry(n, -1);
    std::vector<double> base(n, 0.0);
    std::vector<ChiCell> chiCells;
    for (std::size_t k = 0; k < n; ++k) {
      const auto i = std::size_t(g.stack[k]);
      const auto rc = std::size_t(g.receiver[i]);
      if (rc == i) {
        base[i] = z[i];
        continue;
      }
      base[i] = base[rc];
      if (!isChannel(i)) continue;
      entry[i] = std::int32_t(chiCells.size());
      chiCells.push_back({entry[rc], std::log(kChiReferenceAreaM2 / (double(cells[i]) * cellArea)), step(i), z[i] - base[i]});
    }
    r.concavity = fitChi(chiCells);
  }

  // Slope-area over a fixed downstream reach.
  r.slopeReachMetres = slopeReachMetres(dx);
  {
    std::vector<double> la, ls;
    for (std::size_t i = 0; i < n; ++i) {
      if (!isChannel(i) || std::size_t(g.receiver[i]) == i) continue;
      // The reach's slope is the distance-weighted mean of its steps' slopes; its area the same mean of the
      // steps' log A (each step belongs to its upstream cell), so S and A describe the same stretch.
      std::size_t j = i;
      double dist = 0.0, logArea = 0.0;
      bool edge = false;
      while (dist < r.slopeReachMetres) {
        const auto rc = std::size_t(g.receiver[j]);
        if (rc == j) {
          edge = true;
          break;
        }
        dist += step(j);
        logArea += step(j) * std::log10(double(cells[j]) * cellArea);
        j = rc;
      }
      if (edge) continue;
      const double s = (z[i] - z[j]) / dist;
      if (!(s > 0.0)) continue;
      la.push_back(logArea / dist);
      ls.push_back(std::log10(s));
    }
    r.slopeArea = fitLine(la, ls, false);
    r.slopeArea.exponent = -r.slopeArea.exponent;
  }

  // Hack: the longest upstream flow path to each cell (metres), in reverse stack order.
  std::vector<double> longest(n, 0.0);
  for (std::size_t k = n; k-- > 0;) {
    const auto i = std::size_t(g.stack[k]);
    const auto rc = std::size_t(g.receiver[i]);
    if (rc == i) continue;
    longest[rc] = std::max(longest[rc], longest[i] + step(i));
  }
  std::vector<double> ha, hl;
  for (std::size_t i = 0; i < n; ++i) {
    if (!isChannel(i) || std::size_t(g.receiver[i]) == i || !(longest[i] > 0.0)) continue;
    ha.push_back(std::log10(double(cells[i]) * cellArea));
    hl.push_back(std::log10(longest[i]));
  }
  r.hack = fitLine(ha, hl, true);
}

}  // namespace orogen::analysis
