#include "core/analysis/realism.hpp"

#include <fftw3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>

#include "core/erosion/flow_routing.hpp"

namespace orogen::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Least-squares slope and r2 of y on x (NaN without spread in x).
void line(const std::vector<double>& x, const std::vector<double>& y, double& slope, double& r2) {
  slope = r2 = kNaN;
  const double n = double(x.size());
  if (x.size() < 2) return;
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (!(sxx > 0.0)) return;
  slope = sxy / sxx;
  r2 = syy > 0.0 ? sxy * sxy / (sxx * syy) : 1.0;
}

// Solves the n x n system a x = b in place (Gaussian elimination, partial pivoting); false if singular.
template <std::size_t N>
bool solve(std::array<std::array<double, N>, N> a, std::array<double, N>& b) {
  for (std::size_t c = 0; c < N; ++c) {
    std::size_t p = c;
    for (std::size_t r = c + 1; r < N; ++r)
      if (std::abs(a[r][c]) > std::abs(a[p][c])) p = r;
    if (!(std::abs(a[p][c]) > 1e-300)) return false;
    std::swap(a[p], a[c]);
    std::swap(b[p], b[c]);
    for (std::size_t r = c + 1; r < N; ++r) {
      const double f = a[r][c] / a[c][c];
      for (std::size_t k = c; k < N; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  for (std::size_t c = N; c-- > 0;) {
    for (std::size_t k = c + 1; k < N; ++k) b[c] -= a[c][k] * b[k];
    b[c] /= a[c][c];
  }
  return true;
}

struct Tap {
  int dx, dy;
  double weight;
};

// The weights whose sum over the window's heights is the fitted quadratic's Laplacian 2a + 2b: row (a) +
// row (b) of (A^T A)^-1 A^T, times 2, for the window of cells within `r` cells of the centre.
std::vector<Tap> laplacianKernel(double r, double dx) {
  const int ri = int(std::floor(r));
  std::vector<std::array<double, 6>> rowsA;
  std::vector<Tap> taps;
  for (int j = -ri; j <= ri; ++j)
    for (int i = -ri; i <= ri; ++i) {
      if (double(i * i + j * j) > r * r + 1e-9) continue;
      const double x = i * dx, y = j * dx;
      rowsA.push_back({x * x, y * y, x * y, x, y, 1.0});
      taps.push_back({i, j, 0.0});
    }
  std::array<std::array<double, 6>, 6> ata{};
  for (const auto& a : rowsA)
    for (std::size_t p = 0; p < 6; ++p)
      for (std::size_t q = 0; q < 6; ++q) ata[p][q] += a[p] * a[q];
  // c = 2 e_a + 2 e_b solved against A^T A; the weight of cell t is c . A_t.
  std::array<double, 6> c{2.0, 2.0, 0.0, 0.0, 0.0, 0.0};
  if (!solve(ata, c)) return {};
  for (std::size_t t = 0; t < taps.size(); ++t) {
    double s = 0.0;
    for (std::size_t p = 0; p < 6; ++p) s += c[p] * rowsA[t][p];
    taps[t].weight = s;
  }
  return taps;
}

std::mutex& fftwPlanMutex() {  // FFTW's planner is not thread-safe
  static std::mutex m;
  return m;
}

// The map's cell (x, y) in metres.
std::vector<double> toMetres(const Heightmap& m) {
  std::vector<double> v(m.sampleCount());
  const double z = m.extent().maxHeightMetres;
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = double(m.data()[i]) * z;
  return v;
}

// A separable Gaussian blur of sigma `s` cells, cut at 3 sigma, renormalised at the edges.
bool gaussianBlur(std::vector<double>& v, int w, int h, double s, RowRunner& rows) {
  const int r = std::max(1, int(std::ceil(3.0 * s)));
  std::vector<double> k(std::size_t(2 * r + 1));
  for (int i = -r; i <= r; ++i) k[std::size_t(i + r)] = std::exp(-0.5 * double(i * i) / (s * s));
  std::vector<double> tmp(v.size());
  const auto pass = [&](const std::vector<double>& in, std::vector<double>& out, bool alongX) {
    return rows.forRows(h, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < w; ++x) {
          double sum = 0.0, wsum = 0.0;
          for (int i = -r; i <= r; ++i) {
            const int xx = alongX ? x + i : x, yy = alongX ? y : y + i;
            if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
            const double kw = k[std::size_t(i + r)];
            sum += kw * in[std::size_t(yy) * std::size_t(w) + std::size_t(xx)];
            wsum += kw;
          }
          out[std::size_t(y) * std::size_t(w) + std::size_t(x)] = sum / wsum;
        }
    });
  };
  return pass(v, tmp, true) && pass(tmp, v, false);
}

}  // namespace

std::vector<float> slopeDegrees(const std::vector<double>& z, int w, int h, double dx, RowRunner& rows) {
  std::vector<float> s(z.size());
  rows.forRows(h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const int ya = std::max(0, y - 1), yb = std::min(h - 1, y + 1);
      for (int x = 0; x < w; ++x) {
        const int xa = std::max(0, x - 1), xb = std::min(w - 1, x + 1);
        const auto at = [&](int xx, int yy) { return z[std::size_t(yy) * std::size_t(w) + std::size_t(xx)]; };
        const double gx = (at(xb, y) - at(xa, y)) / (double(xb - xa) * dx);
        const double gy = (at(x, yb) - at(x, ya)) / (double(yb - ya) * dx);
        s[std::size_t(y) * std::size_t(w) + std::size_t(x)] = float(std::atan(std::hypot(gx, gy)) * 180.0 / kPi);
      }
    }
  });
  return s;
}

SlopeSpread slopeSpread(const std::vector<float>& slopes) {
  SlopeSpread r;
  std::vector<float> s;  // non-finite slopes (from non-finite heights) are left out
  s.reserve(slopes.size());
  for (float v : slopes)
    if (std::isfinite(v)) s.push_back(v);
  if (s.empty()) return r;
  std::sort(s.begin(), s.end());
  const auto quantile = [&](double q) {
    const double pos = q * double(s.size() - 1);
    const std::size_t i = std::size_t(pos);
    const double f = pos - double(i);
    return i + 1 < s.size() ? double(s[i]) * (1.0 - f) + double(s[i + 1]) * f : double(s[i]);
  };
  r.p25 = quantile(0.25);
  r.p75 = quantile(0.75);
  r.iqr = r.p75 - r.p25;
  std::array<std::uint64_t, 91> bins{};
  std::uint64_t flats = 0, steep = 0;
  for (float v : s) {
    ++bins[std::size_t(std::clamp(int(v), 0, 90))];
    if (double(v) < kFlatSlopeDegrees) ++flats;
    if (double(v) > kSteepSlopeDegrees) ++steep;
  }
  const std::size_t best = std::size_t(std::max_element(bins.begin(), bins.end()) - bins.begin());
  r.mode = double(best) + 0.5;
  std::uint64_t near = 0;
  for (float v : s)
    if (std::abs(double(v) - r.mode) <= kModeHalfWidthDegrees) ++near;
  r.modeShare = double(near) / double(s.size());
  r.flatShare = double(flats) / double(s.size());
  r.steepShare = double(steep) / double(s.size());
  return r;
}

double meanHilltopLaplacian(const std::vector<double>& z, int w, int h, double dx, double radius,
                            const std::vector<std::uint8_t>& hilltop, std::uint64_t& used) {
  used = 0;
  const double rc = radius / dx;
  const int ri = int(std::floor(rc));
  const std::vector<Tap> taps = laplacianKernel(rc, dx);
  if (taps.empty()) return kNaN;
  double sum = 0.0;
  for (int y = ri; y < h - ri; ++y)
    for (int x = ri; x < w - ri; ++x) {
      if (!hilltop[std::size_t(y) * std::size_t(w) + std::size_t(x)]) continue;
      double lap = 0.0;
      for (const Tap& t : taps) lap += t.weight * z[std::size_t(y + t.dy) * std::size_t(w) + std::size_t(x + t.dx)];
      sum += lap;
      ++used;
    }
  return used ? sum / double(used) : kNaN;
}

std::vector<std::uint8_t> hilltopCells(const std::vector<double>& z, const erosion::FlowGraph& g,
                                       const std::vector<std::uint8_t>& channel, double dx, double radius) {
  const int w = g.width, h = g.height;
  const std::size_t n = g.size();
  // Channel donors per cell (junctions have two or more), donors of any kind.
  std::vector<std::uint8_t> channelDonors(n, 0), hasDonor(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto rc = std::size_t(g.receiver[i]);
    if (rc == i) continue;
    hasDonor[rc] = 1;
    if (channel[i] && channelDonors[rc] < 2) ++channelDonors[rc];
  }
  // The basin of each cell: the last cell of the first channel link it reaches (a link ends where its
  // receiver is a junction or the map edge); cells that reach no channel: their outlet, offset by n.
  std::vector<std::int64_t> basin(n, 0);
  for (std::size_t k = 0; k < n; ++k) {  // receivers first
    const auto i = std::size_t(g.stack[k]);
    const auto rc = std::size_t(g.receiver[i]);
    if (channel[i])
      basin[i] = rc == i || channelDonors[rc] >= 2 ? std::int64_t(i) : basin[rc];
    else
      basin[i] = rc == i ? std::int64_t(n + i) : basin[rc];
  }
  std::vector<std::uint8_t> top(n, 0);
  const int m = std::max(1, int(std::floor(radius / dx)));
  for (int y = m; y < h - m; ++y)
    for (int x = m; x < w - m; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      if (hasDonor[i] || channel[i] || std::size_t(g.receiver[i]) == i) continue;
      bool crest = false;
      static constexpr int kLines[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
      for (const auto& d : kLines) {
        const double a = z[std::size_t(y + d[1]) * std::size_t(w) + std::size_t(x + d[0])];
        const double b = z[std::size_t(y - d[1]) * std::size_t(w) + std::size_t(x - d[0])];
        crest = crest || (z[i] >= a && z[i] >= b && (z[i] > a || z[i] > b));
      }
      if (!crest) continue;
      for (int dy = -1; dy <= 1 && !top[i]; ++dy)
        for (int ddx = -1; ddx <= 1; ++ddx) {
          const std::size_t j = std::size_t(y + dy) * std::size_t(w) + std::size_t(x + ddx);
          if (basin[j] != basin[i]) {
            top[i] = 1;
            break;
          }
        }
    }
  return top;
}

std::vector<std::uint64_t> strahlerStreams(const erosion::FlowGraph& g, const std::vector<std::uint8_t>& channel) {
  const std::size_t n = g.size();
  std::vector<std::uint16_t> order(n, 0), maxIn(n, 0), atMax(n, 0);
  for (std::size_t k = n; k-- > 0;) {  // donors before their receivers
    const auto i = std::size_t(g.stack[k]);
    if (!channel[i]) continue;
    order[i] = maxIn[i] == 0 ? 1 : std::uint16_t(maxIn[i] + (atMax[i] >= 2 ? 1 : 0));
    const auto rc = std::size_t(g.receiver[i]);
    if (rc == i) continue;
    if (order[i] > maxIn[rc]) {
      maxIn[rc] = order[i];
      atMax[rc] = 1;
    } else if (order[i] == maxIn[rc]) {
      ++atMax[rc];
    }
  }
  std::vector<std::uint64_t> streams;
  for (std::size_t i = 0; i < n; ++i) {
    if (!channel[i]) continue;
    const auto rc = std::size_t(g.receiver[i]);
    if (rc != i && order[rc] == order[i]) continue;
    if (streams.size() < order[i]) streams.resize(order[i], 0);
    ++streams[order[i] - 1u];
  }
  return streams;
}

double bifurcationRatio(const std::vector<std::uint64_t>& streams) {
  std::vector<double> k, logN;
  for (std::size_t i = 0; i < streams.size(); ++i)
    if (streams[i] > 0) {
      k.push_back(double(i + 1));
      logN.push_back(std::log10(double(streams[i])));
    }
  if (k.size() < 2) return kNaN;
  double s, r2;
  line(k, logN, s, r2);
  return std::isfinite(s) ? std::pow(10.0, -s) : kNaN;
}

Spectrum spectralSlope(const std::vector<double>& z, int w, int h, double dx) {
  Spectrum sp;
  sp.beta = sp.r2 = kNaN;
  const double fMin = 1.0 / kSpectrumMaxWavelengthMetres, fMax = 1.0 / (2.0 * dx);
  sp.maxWavelengthMetres = kSpectrumMaxWavelengthMetres;
  sp.minWavelengthMetres = 2.0 * dx;
  if (double(std::min(w, h) - 1) * dx < 2.0 * kSpectrumMaxWavelengthMetres || !(fMax >= 2.0 * fMin)) return sp;
  // The least-squares plane (x and y centred, so the three sums decouple).
  const std::size_t n = z.size();
  const double cx = 0.5 * double(w - 1), cy = 0.5 * double(h - 1);
  double s0 = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double v = z[std::size_t(y) * std::size_t(w) + std::size_t(x)];
      s0 += v;
      sx += v * (x - cx);
      sy += v * (y - cy);
      sxx += (x - cx) * (x - cx);
      syy += (y - cy) * (y - cy);
    }
  const double mean = s0 / double(n), px = sx / sxx, py = sy / syy;
  const auto hann = [](int i, int len) { return 0.5 * (1.0 - std::cos(2.0 * kPi * double(i) / double(len - 1))); };
  const int wc = w / 2 + 1;
  double* in = fftw_alloc_real(n);
  fftw_complex* out = fftw_alloc_complex(std::size_t(wc) * std::size_t(h));
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(fftwPlanMutex());
    plan = fftw_plan_dft_r2c_2d(h, w, in, out, FFTW_ESTIMATE);
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      in[i] = (z[i] - mean - px * (x - cx) - py * (y - cy)) * hann(x, w) * hann(y, h);
    }
  fftw_execute(plan);
  // Log-spaced bins from fMin up to fMax.
  const int nb = std::max(1, int(std::ceil(std::log10(fMax / fMin) * kSpectrumBinsPerDecade - 1e-9)));
  std::vector<double> sumP(std::size_t(nb), 0.0), sumLogF(std::size_t(nb), 0.0);
  std::vector<std::uint64_t> cnt(std::size_t(nb), 0);
  for (int v = 0; v < h; ++v) {
    const double fy = double(v <= h / 2 ? v : v - h) / (double(h) * dx);
    for (int u = 0; u < wc; ++u) {
      const double fx = double(u) / (double(w) * dx);
      const double f = std::hypot(fx, fy);
      if (f < fMin || f > fMax) continue;
      const int b = std::min(nb - 1, int(std::log10(f / fMin) * kSpectrumBinsPerDecade));
      const fftw_complex& c = out[std::size_t(v) * std::size_t(wc) + std::size_t(u)];
      sumP[std::size_t(b)] += c[0] * c[0] + c[1] * c[1];
      sumLogF[std::size_t(b)] += std::log10(f);
      ++cnt[std::size_t(b)];
    }
  }
  {
    std::lock_guard<std::mutex> lock(fftwPlanMutex());
    fftw_destroy_plan(plan);
  }
  fftw_free(in);
  fftw_free(out);
  std::vector<double> lf, lp;
  for (int b = 0; b < nb; ++b)
    if (cnt[std::size_t(b)] > 0 && sumP[std::size_t(b)] > 0.0) {
      lf.push_back(sumLogF[std::size_t(b)] / double(cnt[std::size_t(b)]));
      lp.push_back(std::log10(sumP[std::size_t(b)] / double(cnt[std::size_t(b)])));
    }
  sp.bins = int(lf.size());
  if (lf.size() < 3) return sp;
  double s, r2;
  line(lf, lp, s, r2);
  sp.beta = -s;
  sp.r2 = r2;
  return sp;
}

Alignment gridAlignment(const erosion::FlowGraph& g, const std::vector<std::uint8_t>& channel, double dx) {
  Alignment a;
  a.reachMetres = alignmentReachMetres(dx);
  const std::size_t w = std::size_t(g.width);
  double total = 0.0, aligned = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (!channel[i] || std::size_t(g.receiver[i]) == i) continue;
    std::size_t j = i;
    double dist = 0.0;
    bool edge = false;
    while (dist < a.reachMetres) {
      const auto rc = std::size_t(g.receiver[j]);
      if (rc == j) {
        edge = true;
        break;
      }
      dist += g.receiverDistance(std::int32_t(j)) * dx;
      j = rc;
    }
    if (edge) continue;
    const double ex = std::abs(double(j % w) - double(i % w)), ey = std::abs(double(j / w) - double(i / w));
    const double deg = std::atan2(ey, ex) * 180.0 / kPi;  // 0..90
    const double off = std::min({deg, std::abs(deg - 45.0), 90.0 - deg});
    const double len = g.receiverDistance(std::int32_t(i)) * dx;
    total += len;
    if (off <= kAlignmentToleranceDegrees) aligned += len;
    ++a.cells;
  }
  a.share = total > 0.0 ? aligned / total : kNaN;
  return a;
}

Result<RealismReport> measureRealism(const Heightmap& map, const erosion::FlowGraph& g,
                                     const std::vector<std::uint8_t>& channel, RowRunner& rows) {
  RealismReport r;
  const int w = map.width(), h = map.height();
  const double dx = map.spacingMetres();
  const std::vector<double> z = toMetres(map);
  r.slope = slopeSpread(slopeDegrees(z, w, h, dx, rows));
  if (rows.cancelled()) return Error::cancelled();
  r.hilltopRadiusMetres = hilltopRadiusMetres(dx);
  r.hilltopCurvaturePerKm =
      1000.0 * meanHilltopLaplacian(z, w, h, dx, r.hilltopRadiusMetres, hilltopCells(z, g, channel, dx, r.hilltopRadiusMetres),
                                    r.hilltopCells);
  if (rows.cancelled()) return Error::cancelled();
  r.streamsPerOrder = strahlerStreams(g, channel);
  r.bifurcationRatio = bifurcationRatio(r.streamsPerOrder);
  r.alignment = gridAlignment(g, channel, dx);
  if (rows.cancelled()) return Error::cancelled();
  r.spectrum = spectralSlope(z, w, h, dx);
  return r;
}

Result<double> lowpassCorrelation(const Heightmap& map, const Heightmap& ref, RowRunner& rows) {
  const int w = map.width(), h = map.height();
  std::vector<double> a = toMetres(map), b(a.size());
  const double zr = ref.extent().maxHeightMetres;
  const int rw = ref.width(), rh = ref.height();
  const auto refAt = [&](int x, int y) { return double(ref.at(x, y)) * zr; };
  for (int y = 0; y < h; ++y) {
    const double v = h > 1 ? double(y) * double(rh - 1) / double(h - 1) : 0.0;
    const int y0 = std::min(int(v), rh - 1), y1 = std::min(y0 + 1, rh - 1);
    const double fy = v - double(y0);
    for (int x = 0; x < w; ++x) {
      const double u = w > 1 ? double(x) * double(rw - 1) / double(w - 1) : 0.0;
      const int x0 = std::min(int(u), rw - 1), x1 = std::min(x0 + 1, rw - 1);
      const double fx = u - double(x0);
      b[std::size_t(y) * std::size_t(w) + std::size_t(x)] =
          (refAt(x0, y0) * (1.0 - fx) + refAt(x1, y0) * fx) * (1.0 - fy) + (refAt(x0, y1) * (1.0 - fx) + refAt(x1, y1) * fx) * fy;
    }
  }
  double sigmaCells = kLowpassWavelengthMetres / (2.0 * kPi) / map.spacingMetres();
  // A wide blur runs on block means of f x f cells (f = sigma / 4, so the blur still spans 12+ blocks each way):
  // the low-passed field has no detail at that scale, and a 3-sigma kernel of 130 cells (4097² on 10 km) would
  // cost 10^11 multiply-adds.
  if (const int f = int(sigmaCells / 4.0); f >= 2) {
    const int bw = (w + f - 1) / f, bh = (h + f - 1) / f;
    const auto blocks = [&](const std::vector<double>& v) {
      std::vector<double> out(std::size_t(bw) * std::size_t(bh), 0.0), n(out.size(), 0.0);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const std::size_t k = std::size_t(y / f) * std::size_t(bw) + std::size_t(x / f);
          out[k] += v[std::size_t(y) * std::size_t(w) + std::size_t(x)];
          n[k] += 1.0;
        }
      for (std::size_t k = 0; k < out.size(); ++k) out[k] /= n[k];
      return out;
    };
    a = blocks(a);
    b = blocks(b);
    sigmaCells /= double(f);
    if (!gaussianBlur(a, bw, bh, sigmaCells, rows) || !gaussianBlur(b, bw, bh, sigmaCells, rows)) return Error::cancelled();
  } else if (!gaussianBlur(a, w, h, sigmaCells, rows) || !gaussianBlur(b, w, h, sigmaCells, rows)) {
    return Error::cancelled();
  }
  double ma = 0.0, mb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= double(a.size());
  mb /= double(a.size());
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0.0 && sbb > 0.0 ? sab / std::sqrt(saa * sbb) : kNaN;
}

}  // namespace orogen::analysis
