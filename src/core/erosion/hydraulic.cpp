// Droplet hydraulic erosion (see hydraulic.hpp for the model, determinism and memory).
//
// Performance notes: float math in map units (normalised height, volumes in height x samples^2), every
// world-unit conversion folded into a few per-run constants; the brush is a precomputed stamp of
// padded 4-lane rows (clipped and renormalised only near the edge), unrolled for radii up to 3 samples;
// no allocation per step; four droplets of a tile are stepped together (reads first, then writes in lane
// order) so that their long dependency chains overlap (~1.6x); floor() is an int conversion of
// non-negative positions.
#include "core/erosion/hydraulic.hpp"
#include "core/erosion/port_scale.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace orogen::erosion {
namespace {

constexpr std::uint64_t kBatch = 1u << 16;  // droplets per batch (fixed: never from the thread count)
constexpr int kGroup = 4;                   // droplets in flight per tile
constexpr int kLanes = 4;                   // of which stepped together (interleaved chains)

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Brush: rows dy in [-R, R], row k spans dx in [-hw[k], hw[k]], weights contiguous per row.
struct Brush {
  int R = 0;
  std::vector<int> hw;           // 2R+1
  std::vector<int> rowStart;     // 2R+1, into w
  std::vector<float> w;          // normalised to sum 1
  std::vector<float> raw;        // un-normalised (for the clipped path)
  // The same weights as a (2R+1) x 4*vecs square with zeros outside the disc and in the padding (the
  // padding reaches `pad` columns right of the disc), for the interior path: 4 lanes at a time.
  int vecs = 1, pad = 0;
  std::vector<float> sq;
};

// GCC vector of 4 floats at any float alignment (it aliases float, unlike a memcpy, which aliases all).
typedef float V4 __attribute__((vector_size(16), aligned(4)));
inline V4 loadV4(const float* p) { return *reinterpret_cast<const V4*>(p); }
inline void storeV4(float* p, V4 v) { *reinterpret_cast<V4*>(p) = v; }

void finishSquare(Brush& b) {
  const int side = 2 * b.R + 1;
  b.vecs = (side + 3) / 4;
  b.pad = 4 * b.vecs - side;
  b.sq.assign(std::size_t(side) * std::size_t(4 * b.vecs), 0.0f);
  for (int k = 0; k < side; ++k) {
    const int hw = b.hw[std::size_t(k)];
    for (int j = 0; j <= 2 * hw; ++j)
      b.sq[std::size_t(k) * std::size_t(4 * b.vecs) + std::size_t(b.R - hw + j)] = b.w[std::size_t(b.rowStart[std::size_t(k)] + j)];
  }
}

Brush makeBrush(double radiusPx) {
  Brush b;
  if (!(radiusPx >= 1.0)) {  // below one sample: the nearest node only
    b.hw = {0};
    b.rowStart = {0};
    b.w = {1.0f};
    b.raw = {1.0f};
    finishSquare(b);
    return b;
  }
  b.R = std::max(0, int(std::ceil(radiusPx)) - 1);
  while (b.R + 1 < radiusPx) ++b.R;  // largest |d| < radiusPx
  double sum = 0.0;
  std::vector<double> wd;
  for (int dy = -b.R; dy <= b.R; ++dy) {
    int hw = 0;
    while (hw + 1 <= b.R && double((hw + 1) * (hw + 1) + dy * dy) < radiusPx * radiusPx) ++hw;
    if (double(dy * dy) >= radiusPx * radiusPx) hw = -1;  // empty row (cannot happen with R chosen above)
    b.hw.push_back(hw);
    b.rowStart.push_back(int(wd.size()));
    for (int dx = -hw; dx <= hw; ++dx) {
      const double v = 1.0 - std::sqrt(double(dx * dx + dy * dy)) / radiusPx;
      wd.push_back(v);
      sum += v;
    }
  }
  for (double v : wd) {
    b.w.push_back(float(v / sum));
    b.raw.push_back(float(v));
  }
  finishSquare(b);
  return b;
}

struct Totals {
  double eroded = 0, deposited = 0, off = 0, suspended = 0;
};

struct Droplet {
  float x, y, dx, dy, v, w, s;
  int life;
};

struct Sim {
  int W = 0, H = 0;
  float* map = nullptr;
  float* flow = nullptr;
  float inertia = 0, gradMul = 0, capSlope = 0, minCap = 0, cVol = 0, erode = 0, deposit = 0, evapKeep = 1,
        gScale = 0, water0 = 1, speed0 = 1;
  // The erode / uphill-fill limit per unit of drop: volume <= drop * nodeClamp moves no node by more than
  // the drop (the largest weight a node gets times nodeClamp is <= 1), and never more than the world-unit
  // drop * L^2. clampIn for a brush inside the map, clampEdge for a clipped (renormalised) one.
  float clampIn = 0, clampEdge = 0;
  int nSteps = 0;
  int cancelEvery = 64;  // droplets between cancel checks: ~1e6 brush-cell updates (~1 ms) at most
  // The brush (by pointer and copied fields, so that a Sim is a small trivially copyable value).
  const Brush* brush = nullptr;
  int R = 0, vecs = 1;
  const float* sq = nullptr;

  enum StepResult { kAlive, kDied, kOff };

  // kR >= 0: the brush radius R known at compile time (loops unrolled); -1: any R.
  template <int kR>
  void erodeAt(int cx, int cy, float e) const {
    const int R = kR >= 0 ? kR : this->R;
    const int nv = kR >= 0 ? (2 * kR + 4) / 4 : vecs;
    if (cx >= R && cy >= R && cx - R + 4 * nv <= W && cy + R < H) {
      // x - e * 0 == x for every x (NaN and inf included): the zero weights leave their cells alone.
      const V4 ev = {e, e, e, e};
      const float* wt = sq;
      float* row = map + std::size_t(cy - R) * std::size_t(W) + std::size_t(cx - R);
      for (int k = 0; k <= 2 * R; ++k, row += W)
        for (int v = 0; v < nv; ++v, wt += 4) storeV4(row + 4 * v, loadV4(row + 4 * v) - ev * loadV4(wt));
      return;
    }
    const Brush& b = *brush;
    float sum = 0.0f;  // clipped at the edge: renormalise over the cells inside
    for (int k = 0; k <= 2 * R; ++k) {
      const int y = cy + k - R, hw = b.hw[std::size_t(k)];
      if (y < 0 || y >= H) continue;
      for (int j = 0; j <= 2 * hw; ++j) {
        const int x = cx - hw + j;
        if (x >= 0 && x < W) sum += b.raw[std::size_t(b.rowStart[std::size_t(k)] + j)];
      }
    }
    const float scale = e / sum;
    for (int k = 0; k <= 2 * R; ++k) {
      const int y = cy + k - R, hw = b.hw[std::size_t(k)];
      if (y < 0 || y >= H) continue;
      float* row = map + std::size_t(y) * std::size_t(W);
      for (int j = 0; j <= 2 * hw; ++j) {
        const int x = cx - hw + j;
        if (x >= 0 && x < W) row[x] -= scale * b.raw[std::size_t(b.rowStart[std::size_t(k)] + j)];
      }
    }
  }

  // One step of kLanes droplets at once (their dependency chains interleave). All lanes first read the
  // map and compute, then lane 0, 1, ... write in order; lanes that are not live compute on a valid old
  // state and write nothing. res[q]: kAlive, kDied or kOff for live lanes.
  template <bool kFlow, int kR, int kLanes>
  inline void stepLanes(Droplet* d, const bool* live, StepResult* res, Totals& t) const {
    const int R = kR >= 0 ? kR : this->R;
    float fx[kLanes], fy[kLanes], nx[kLanes], ny[kLanes], dxs[kLanes], dys[kLanes], dh[kLanes], cap[kLanes];
    int cx[kLanes], cy[kLanes];
    std::size_t i0[kLanes];
    bool okH[kLanes], back[kLanes];
    StepResult st[kLanes];
    for (int q = 0; q < kLanes; ++q) {
      const int ix = int(d[q].x), iy = int(d[q].y);  // positions in [0, W-1) x [0, H-1): int() is floor
      fx[q] = d[q].x - float(ix);
      fy[q] = d[q].y - float(iy);
      i0[q] = std::size_t(iy) * std::size_t(W) + std::size_t(ix);
      const float* m = map + i0[q];
      const float nw = m[0], ne = m[1], sw = m[W], se = m[W + 1];
      const float gx = (ne - nw) * (1.0f - fy[q]) + (se - sw) * fy[q];
      const float gy = (sw - nw) * (1.0f - fx[q]) + (se - ne) * fx[q];
      const float h = nw * (1.0f - fx[q]) * (1.0f - fy[q]) + ne * fx[q] * (1.0f - fy[q]) + sw * (1.0f - fx[q]) * fy[q] +
                      se * fx[q] * fy[q];
      okH[q] = std::fabs(h) <= FLT_MAX;  // else a NaN/inf corner
      cx[q] = ix + (fx[q] >= 0.5f ? 1 : 0);
      cy[q] = iy + (fy[q] >= 0.5f ? 1 : 0);
      float dx = d[q].dx * inertia - gx * gradMul;
      float dy = d[q].dy * inertia - gy * gradMul;
      const float len2 = dx * dx + dy * dy;
      const bool moving = len2 > 0.0f;  // else flat, no momentum
      const float len = std::sqrt(moving ? len2 : 1.0f);
      dx /= len;
      dy /= len;
      dxs[q] = dx;
      dys[q] = dy;
      back[q] = dx * d[q].dx + dy * d[q].dy < 0.0f;  // turned back (see below)
      nx[q] = d[q].x + dx;
      ny[q] = d[q].y + dy;
      const bool inside = nx[q] >= 0.0f && nx[q] < float(W - 1) && ny[q] >= 0.0f && ny[q] < float(H - 1);
      const int jx = inside ? int(nx[q]) : ix, jy = inside ? int(ny[q]) : iy;  // outside: read a valid cell
      const float gx2 = nx[q] - float(jx), gy2 = ny[q] - float(jy);
      const float* n = map + std::size_t(jy) * std::size_t(W) + std::size_t(jx);
      const float newH = n[0] * (1.0f - gx2) * (1.0f - gy2) + n[1] * gx2 * (1.0f - gy2) + n[W] * (1.0f - gx2) * gy2 +
                         n[W + 1] * gx2 * gy2;
      dh[q] = newH - h;
      const bool okDh = std::fabs(dh[q]) <= FLT_MAX;
      st[q] = !okH[q] || !moving ? kDied : !inside ? kOff : !okDh ? kDied : kAlive;
      const float cterm = capSlope * (-dh[q]) * d[q].v * d[q].w;
      cap[q] = (cterm > minCap ? cterm : minCap) * cVol;
    }
    for (int q = 0; q < kLanes; ++q) {
      if (!live[q]) continue;
      if constexpr (kFlow)
        if (okH[q]) flow[std::size_t(cy[q]) * std::size_t(W) + std::size_t(cx[q])] += d[q].w;
      if (st[q] != kAlive) {
        res[q] = st[q];
        continue;
      }
      Droplet& dq = d[q];
      // Deposit (sediment over capacity, or climbing) or erode; both go through the same brush with a
      // signed amount, so the common case has no unpredictable branch.
      const float dhq = dh[q], capq = cap[q];
      const bool depositing = dq.s > capq || dhq > 0.0f;
      const bool whole = kR == 0 || (cx[q] >= R && cy[q] >= R && cx[q] + R < W && cy[q] + R < H);
      const float nodeClamp = whole ? clampIn : clampEdge;
      const float fill = dhq * nodeClamp;
      const float a = dhq > 0.0f ? (fill < dq.s ? fill : dq.s) : (dq.s - capq) * deposit;
      const float want = (capq - dq.s) * erode, limit = -dhq * nodeClamp;
      const float e0 = want < limit ? want : limit;
      // A droplet that turns back (new direction against the old: it overshot the bottom of a pit or trough
      // and gravity pulls it back) does not erode on that step: it is swinging in a hollow with no outlet,
      // where water pools, and eroding would only deepen the hollow it rocks in (without bound: the speed
      // update has no friction). It still deposits as usual.
      const float e = depositing || back[q] ? 0.0f : (e0 > 0.0f ? e0 : 0.0f);
      const float dep = depositing ? a : 0.0f;
      const float change = e - dep;  // exactly e or -dep
      dq.s += change;
      t.eroded += double(e);
      t.deposited += double(dep);
      if (R == 0) {  // brush below a sample: bilinear in the cell's four nodes, eroding and depositing alike
        float* m = map + i0[q];
        const float ax = fx[q], ay = fy[q], add = -change;  // exactly -e or dep
        m[0] += add * (1.0f - ax) * (1.0f - ay);
        m[1] += add * ax * (1.0f - ay);
        m[W] += add * (1.0f - ax) * ay;
        m[W + 1] += add * ax * ay;
      } else {  // the erosion brush: deposits keep a world-size footprint at any resolution
        erodeAt<kR>(cx[q], cy[q], change);
      }
      dq.v = dropletSpeedAfter(dq.v, -dhq * gScale);
      dq.w *= evapKeep;
      dq.x = nx[q];
      dq.y = ny[q];
      dq.dx = dxs[q];
      dq.dy = dys[q];
      res[q] = ++dq.life >= nSteps ? kDied : kAlive;
    }
  }

  // Runs the droplets starting at pos[2i], pos[2i+1] (i in [0, n)) in order; false if cancelled.
  // Works on a local copy of the constants: the map's float stores cannot alias them.
  template <bool kFlow>
  bool runTile(const float* pos, int n, Totals& out, const RowRunner& rows) const {
    const Sim k = *this;
    Totals t;
    bool ok;
    switch (R) {  // the common small brushes unrolled
      case 0: ok = k.runTileLocal<kFlow, 0>(pos, n, t, rows); break;
      case 1: ok = k.runTileLocal<kFlow, 1>(pos, n, t, rows); break;
      case 2: ok = k.runTileLocal<kFlow, 2>(pos, n, t, rows); break;
      case 3: ok = k.runTileLocal<kFlow, 3>(pos, n, t, rows); break;
      default: ok = k.runTileLocal<kFlow, -1>(pos, n, t, rows); break;
    }
    out = t;
    return ok;
  }

  template <bool kFlow, int kR>
  bool runTileLocal(const float* pos, int n, Totals& t, const RowRunner& rows) const {
    Droplet slot[kGroup];
    bool live[kGroup] = {};
    int next = 0, active = 0, started = 0;
    for (Droplet& d : slot) d = Droplet{0.0f, 0.0f, 0.0f, 0.0f, speed0, water0, 0.0f, 0};  // a valid state
    auto start = [&](int g) {
      if (next >= n || nSteps <= 0) {
        live[g] = false;
        return;
      }
      slot[g] = Droplet{pos[2 * next], pos[2 * next + 1], 0.0f, 0.0f, speed0, water0, 0.0f, 0};
      ++next;
      live[g] = true;
      ++active;
    };
    for (int g = 0; g < kGroup; ++g) start(g);
    while (active > 0) {
      StepResult res[kGroup];
      for (int g = 0; g < kGroup; g += kLanes) stepLanes<kFlow, kR, kLanes>(slot + g, live + g, res + g, t);
      for (int g = 0; g < kGroup; ++g) {
        if (!live[g] || res[g] == kAlive) continue;
        (res[g] == kOff ? t.off : t.suspended) += double(slot[g].s);
        --active;
        if (++started % cancelEvery == 0 && rows.cancelled()) return false;
        start(g);
      }
    }
    return true;
  }
};

Status checkParams(const HydraulicParams& p) {
  const double v[] = {p.dropletsPerKm2, p.radiusMetres, p.inertia,      p.capacity,     p.minCapacity,
                      p.erodeSpeed,     p.depositSpeed, p.evaporation,  p.gravity,      p.maxLifetime,
                      p.initialWater,   p.initialSpeed, double(p.seed)};
  static_assert(std::size(kHydraulicParamInfo) == std::size(v));
  for (std::size_t i = 0; i < std::size(v); ++i) {
    const ErosionParamInfo& info = kHydraulicParamInfo[i];
    if (!(v[i] >= info.min && v[i] <= info.max))
      return Error::usage("value " + std::to_string(v[i]) + " outside [" + std::to_string(info.min) + ", " +
                          std::to_string(info.max) + "]")
          .forParameter(info.key);
  }
  return {};
}

}  // namespace

std::uint64_t dropletCount(const HydraulicParams& p, const Heightmap& height) {
  const double km2 = height.widthMetres() * height.depthMetres() * 1e-6;  // a tile's window: its own area
  const double n = std::round(p.dropletsPerKm2 * km2);
  return n > 0.0 ? std::uint64_t(n) : 0;
}

double dropletsPerKm2FromPerPixel(double dropletsPerPixel, const Heightmap& height) {
  const double s = height.spacingMetres();
  return dropletsPerPixel / (s * s * 1e-6);
}

Result<HydraulicReport> hydraulic(const HydraulicParams& p, Heightmap& height, const HydraulicMaps& maps,
                                  RowRunner& rows) {
  OROGEN_TRY(checkParams(p));
  const int W = height.width(), H = height.height();
  for (Heightmap* m : {maps.flow, maps.erosion, maps.deposition})
    if (m && (m->width() != W || m->height() != H)) return Error("hydraulic: output map size differs from the height's");
  if (rows.cancelled()) return Error::cancelled();

  const double s = height.spacingMetres(), Hm = height.extent().maxHeightMetres, L = kReferenceStepMetres;
  const double k = s / L;  // steps of 10 m per step
  Sim sim;
  sim.W = W;
  sim.H = H;
  sim.map = height.data().data();
  sim.flow = maps.flow ? maps.flow->data().data() : nullptr;
  const double inertia = std::pow(p.inertia, k);
  sim.inertia = float(inertia);
  sim.gradMul = float((1.0 - inertia) * Hm / s);
  sim.capSlope = float(p.capacity * Hm / s);
  sim.minCap = float(p.minCapacity);
  sim.cVol = float(L * L * L / (Hm * s * s));
  sim.erode = float(1.0 - std::pow(1.0 - p.erodeSpeed, k));
  sim.deposit = float(1.0 - std::pow(1.0 - p.depositSpeed, k));
  sim.evapKeep = float(std::pow(1.0 - p.evaporation, k));
  sim.gScale = float(p.gravity * Hm / L);
  const Brush brush = makeBrush(p.radiusMetres / s);
  {
    // drop * L^2 in map units is drop * (L / s)^2: a footprint of (L / s)^2 samples. A smaller footprint
    // (a brush below ~L in radius, at fine spacings) would move its largest-weight node by more than the
    // drop (pits and spikes that feed each other without bound), so the limit is also drop / (largest
    // weight): that node moves by at most the drop, as in Lague's clamp. R = 0: one node (erosion) or
    // bilinear weights <= 1 (deposits). A clipped brush's largest weight is 1 / (sum of the raw weights
    // inside), smallest when only the quadrant dx, dy >= 0 is inside (weights fall off with |dx|, |dy|).
    const double clampScale = (L / s) * (L / s);
    double edgeSum = 0.0;
    for (int k = 0; k <= 2 * brush.R; ++k)
      for (int j = 0; j <= 2 * brush.hw[std::size_t(k)]; ++j) {
        const double v = double(brush.raw[std::size_t(brush.rowStart[std::size_t(k)] + j)]);
        const int ddx = j - brush.hw[std::size_t(k)], ddy = k - brush.R;
        if (ddx >= 0 && ddy >= 0 && ddx < W && ddy < H) edgeSum += v;
      }
    // The interior stamp holds the normalised float weights: its largest (the centre) is exact.
    const double wIn = brush.R == 0 ? 1.0 : double(brush.w[std::size_t(brush.rowStart[std::size_t(brush.R)] + brush.hw[std::size_t(brush.R)])]);
    sim.clampIn = float(std::min(clampScale, 1.0 / wIn));
    sim.clampEdge = float(std::min(clampScale, brush.R == 0 ? 1.0 : edgeSum));
  }
  sim.water0 = float(p.initialWater);
  sim.speed0 = float(p.initialSpeed);
  const double steps = std::round(p.maxLifetime / s);
  sim.nSteps = int(std::min(steps, 1.0e8));
  sim.brush = &brush;
  sim.R = brush.R;
  sim.vecs = brush.vecs;
  sim.sq = brush.sq.data();
  {
    const double work = std::max(1.0, double(sim.nSteps)) * double(brush.sq.size() + 16);
    sim.cancelEvery = int(std::clamp(1e6 / work, 1.0, 64.0));
  }

  // Keep the input for the net erosion / deposition masks (in the first mask asked for).
  Heightmap* orig = maps.erosion ? maps.erosion : maps.deposition;
  const std::size_t count = height.sampleCount();
  if (orig) std::memcpy(orig->data().data(), height.data().data(), count * sizeof(float));
  if (maps.flow) std::fill(maps.flow->data().begin(), maps.flow->data().end(), 0.0f);

  // Tiles: a droplet reaches at most `reach` samples from its start, so tiles of the same colour
  // (2 tiles apart) never touch the same cell when T >= 2 * reach.
  const long long reach = (long long)(sim.nSteps) + brush.R + brush.pad + 2;
  const int T = int(std::min<long long>(std::max<long long>(2 * reach, 16), std::max(W, H)));
  const int ntx = (W + T - 1) / T, nty = (H + T - 1) / T, ntiles = ntx * nty;
  std::vector<int> colourTiles[4];
  for (int ty = 0; ty < nty; ++ty)
    for (int tx = 0; tx < ntx; ++tx) colourTiles[(tx & 1) + 2 * (ty & 1)].push_back(ty * ntx + tx);

  const std::uint64_t total = dropletCount(p, height);
  const std::uint64_t batches = (total + kBatch - 1) / kBatch;
  std::vector<float> pos(2 * std::size_t(std::min<std::uint64_t>(total, kBatch)));
  std::vector<float> sorted(pos.size());
  std::vector<int> tileOf(pos.size() / 2), tileBegin(std::size_t(ntiles) + 1);
  std::vector<Totals> tileTotals(static_cast<std::size_t>(ntiles));
  Totals sum;
  const std::uint64_t seedHash = splitmix64(p.seed ^ 0x6a09e667f3bcc909ull);
  const float spanX = float(W - 1), spanY = float(H - 1);
  const float maxX = std::nextafter(spanX, 0.0f), maxY = std::nextafter(spanY, 0.0f);

  for (std::uint64_t b = 0; b < batches; ++b) {
    const std::uint64_t first = b * kBatch;
    const int n = int(std::min<std::uint64_t>(kBatch, total - first));
    std::fill(tileBegin.begin(), tileBegin.end(), 0);
    for (int i = 0; i < n; ++i) {
      const std::uint64_t r = splitmix64(seedHash + first + std::uint64_t(i));
      // 24-bit uniforms in [0, 1), scaled into [0, W-1) x [0, H-1).
      const float x = std::min(float(r >> 40) * (1.0f / 16777216.0f) * spanX, maxX);
      const float y = std::min(float((r >> 16) & 0xffffffu) * (1.0f / 16777216.0f) * spanY, maxY);
      pos[2 * std::size_t(i)] = x;
      pos[2 * std::size_t(i) + 1] = y;
      const int t = std::min(int(y) / T, nty - 1) * ntx + std::min(int(x) / T, ntx - 1);
      tileOf[std::size_t(i)] = t;
      ++tileBegin[std::size_t(t) + 1];
    }
    for (int t = 0; t < ntiles; ++t) tileBegin[std::size_t(t) + 1] += tileBegin[std::size_t(t)];
    {
      std::vector<int> fillPos(tileBegin.begin(), tileBegin.end() - 1);
      for (int i = 0; i < n; ++i) {
        const int d = fillPos[std::size_t(tileOf[std::size_t(i)])]++;
        sorted[2 * std::size_t(d)] = pos[2 * std::size_t(i)];
        sorted[2 * std::size_t(d) + 1] = pos[2 * std::size_t(i) + 1];
      }
    }
    for (int c = 0; c < 4; ++c) {
      const std::vector<int>& list = colourTiles[c];
      const double phase = double(b * 4 + std::uint64_t(c)), phases = double(batches * 4);
      rows.setStage(float(0.95 * phase / phases), float(0.95 * (phase + 1.0) / phases));
      const bool ok = rows.forRows(int(list.size()), [&](int i0, int i1) {
        for (int i = i0; i < i1; ++i) {
          const int t = list[std::size_t(i)];
          const int a = tileBegin[std::size_t(t)], e = tileBegin[std::size_t(t) + 1];
          Totals& tt = tileTotals[std::size_t(t)];
          tt = Totals{};
          if (a == e) continue;
          const float* tp = sorted.data() + 2 * std::size_t(a);
          const bool done = sim.flow ? sim.runTile<true>(tp, e - a, tt, rows) : sim.runTile<false>(tp, e - a, tt, rows);
          if (!done) return;
        }
      });
      if (!ok || rows.cancelled()) {
        rows.setStage(0.0f, 1.0f);
        return Error::cancelled();
      }
      for (int t : list) {  // fixed order
        const Totals& tt = tileTotals[std::size_t(t)];
        sum.eroded += tt.eroded;
        sum.deposited += tt.deposited;
        sum.off += tt.off;
        sum.suspended += tt.suspended;
      }
    }
  }

  // Masks, in world units (port_scale.hpp): nothing here depends on the map's maximum or size.
  rows.setStage(0.95f, 1.0f);
  float* h = height.data().data();
  if (maps.flow) {
    // F / (droplets per m² x initial water): the area whose droplets' water passed the sample, in m².
    const double perM2 = p.dropletsPerKm2 * 1e-6 * p.initialWater;
    const double toArea = perM2 > 0.0 ? 1.0 / perM2 : 0.0;
    float* f = maps.flow->data().data();
    rows.forRows(H, [&](int y0, int y1) {
      for (std::size_t i = std::size_t(y0) * W; i < std::size_t(y1) * W; ++i) f[i] = flowPort(double(f[i]) * toArea, kHydraulicFlowLowM2, kHydraulicFlowHighM2);
    });
  }
  if (orig) {
    float* o = orig->data().data();
    float* er = maps.erosion ? maps.erosion->data().data() : nullptr;
    float* de = maps.deposition ? maps.deposition->data().data() : nullptr;
    rows.forRows(H, [&](int y0, int y1) {
      for (std::size_t i = std::size_t(y0) * W; i < std::size_t(y1) * W; ++i) {
        float net = h[i] - o[i];
        if (!(std::fabs(net) <= FLT_MAX)) net = 0.0f;
        const double metres = double(net) * Hm;
        if (de) de[i] = depthPort(metres, kHydraulicDepositionScaleMetres);
        if (er) er[i] = depthPort(-metres, kHydraulicErosionScaleMetres);
      }
    });
  }
  rows.setStage(0.0f, 1.0f);
  if (rows.cancelled()) return Error::cancelled();
  rows.report(1.0f);

  const double vol = Hm * s * s;
  HydraulicReport rep;
  rep.eroded = sum.eroded * vol;
  rep.deposited = sum.deposited * vol;
  rep.carriedOff = sum.off * vol;
  rep.suspended = sum.suspended * vol;
  rep.droplets = total;
  return rep;
}

}  // namespace orogen::erosion
