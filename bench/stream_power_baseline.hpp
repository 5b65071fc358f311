// Baseline for bench/erosion_stream_bench.cpp: a serial, double-precision port of fastscapelib's
// (github.com/fastscape-lem/fastscapelib, include/fastscapelib) single-flow D8 router, donors, DFS stack
// (flow_graph_impl.hpp: compute_donors, compute_dfs_indices_bottomup), accumulate (drainage area) and
// spl_eroder::erode (eroders/spl.hpp), on a raster grid whose four edges are fixed-value base levels.
// Kept as the library does it: size_t indices, per-node neighbour lists with distances, a std::stack DFS,
// std::pow per node. Not ported: sink resolving (the baseline runs on a surface without pits after the
// first steps, like fastscapelib with no_sink_resolver) and diffusion (diffusion_adi).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <stack>
#include <vector>

namespace orogen::bench {

class FastscapeBaseline {
 public:
  FastscapeBaseline(int nx, int ny, double dx, double k, double m, double n, double uplift)
      : nx_(std::size_t(nx)), ny_(std::size_t(ny)), dx_(dx), k_(k), m_(m), n_(n), u_(uplift) {
    const std::size_t size = nx_ * ny_;
    elevation.assign(size, 0.0);
    receivers_.assign(size, 0);
    dist_.assign(size, 0.0);
    donors_.assign(size * 8, 0);
    donorsCount_.assign(size, 0);
    dfs_.assign(size, 0);
    area_.assign(size, 0.0);
    erosion_.assign(size, 0.0);
  }

  std::vector<double> elevation;

  void step(double dt) {
    for (std::size_t i = 0; i < elevation.size(); ++i)
      if (!isBase(i)) elevation[i] += u_ * dt;
    route();
    accumulate();
    erode(dt);
    for (std::size_t i = 0; i < elevation.size(); ++i) elevation[i] -= erosion_[i];
  }

 private:
  struct Neighbor {
    std::size_t idx;
    double distance;
  };
  bool isBase(std::size_t i) const {
    const std::size_t r = i / nx_, c = i % nx_;
    return r == 0 || c == 0 || r == ny_ - 1 || c == nx_ - 1;
  }
  void neighbors(std::size_t i, std::vector<Neighbor>& out) const {
    out.clear();
    const long r = long(i / nx_), c = long(i % nx_);
    for (long dr = -1; dr <= 1; ++dr)
      for (long dc = -1; dc <= 1; ++dc) {
        if (dr == 0 && dc == 0) continue;
        const long rr = r + dr, cc = c + dc;
        if (rr < 0 || cc < 0 || rr >= long(ny_) || cc >= long(nx_)) continue;
        out.push_back({std::size_t(rr) * nx_ + std::size_t(cc), (dr != 0 && dc != 0) ? dx_ * std::sqrt(2.0) : dx_});
      }
  }
  void route() {  // single_flow_router
    std::vector<Neighbor> nb;
    nb.reserve(8);
    for (std::size_t i = 0; i < elevation.size(); ++i) {
      receivers_[i] = i;
      dist_[i] = 0;
      double slopeMax = std::numeric_limits<double>::min();
      if (isBase(i)) continue;
      neighbors(i, nb);
      for (const Neighbor& n : nb) {
        const double slope = (elevation[i] - elevation[n.idx]) / n.distance;
        if (slope > slopeMax) {
          slopeMax = slope;
          receivers_[i] = n.idx;
          dist_[i] = n.distance;
        }
      }
    }
    // compute_donors
    std::fill(donorsCount_.begin(), donorsCount_.end(), 0);
    for (std::size_t i = 0; i < elevation.size(); ++i)
      if (receivers_[i] != i) {
        const std::size_t irec = receivers_[i];
        donors_[irec * 8 + donorsCount_[irec]++] = i;
      }
    // compute_dfs_indices_bottomup
    std::size_t nstack = 0;
    std::stack<std::size_t> tmp;
    for (std::size_t i = 0; i < elevation.size(); ++i) {
      if (receivers_[i] == i) {
        tmp.push(i);
        dfs_[nstack++] = i;
      }
      while (!tmp.empty()) {
        const std::size_t istack = tmp.top();
        tmp.pop();
        for (std::size_t k = 0; k < donorsCount_[istack]; ++k) {
          const std::size_t idonor = donors_[istack * 8 + k];
          if (idonor != istack) {
            dfs_[nstack++] = idonor;
            tmp.push(idonor);
          }
        }
      }
    }
  }
  void accumulate() {
    std::fill(area_.begin(), area_.end(), 0.0);
    for (std::size_t k = dfs_.size(); k-- > 0;) {
      const std::size_t inode = dfs_[k];
      area_[inode] += dx_ * dx_;
      if (receivers_[inode] != inode) area_[receivers_[inode]] += area_[inode];
    }
  }
  void erode(double dt) {  // spl_eroder::erode, single flow
    std::fill(erosion_.begin(), erosion_.end(), 0.0);
    const bool linear = n_ == 1.0;
    for (const std::size_t inode : dfs_) {
      const double ielev = elevation[inode];
      const std::size_t irec = receivers_[inode];
      if (irec == inode) continue;
      const double irecNext = elevation[irec] - erosion_[irec];
      const double flooded = irecNext;
      if (ielev <= flooded) continue;
      double num = ielev, den = 1.0;
      if (elevation[irec] <= ielev) {
        double factor = k_ * dt * std::pow(area_[inode], m_);
        if (linear) {
          factor /= dist_[inode];
          num += factor * irecNext;
          den += factor;
        } else {
          factor /= std::pow(dist_[inode], n_);
          const double d0 = ielev - irecNext;
          double dk = d0;
          while (true) {
            const double fde = factor * std::pow(dk, n_);
            const double func = dk + fde - d0;
            if (func <= 1e-3) break;
            dk -= func / (1 + n_ * fde / dk);
            if (dk <= 0) break;
          }
          num = ielev - (d0 - dk);
        }
      }
      double updated = num / den;
      if (updated < flooded) updated = flooded + std::numeric_limits<double>::min();
      erosion_[inode] = ielev - updated;
    }
  }

  std::size_t nx_, ny_;
  double dx_, k_, m_, n_, u_;
  std::vector<std::size_t> receivers_;
  std::vector<double> dist_;
  std::vector<std::size_t> donors_, donorsCount_, dfs_;
  std::vector<double> area_, erosion_;
};

}  // namespace orogen::bench
