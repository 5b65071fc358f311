#include "core/stamp/stamp.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace orogen::stamp {
namespace {

double smooth(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

double sq(double t) { return t * t; }

}  // namespace

bool isRound(Shape shape) { return shape == Shape::Peak || shape == Shape::Crater || shape == Shape::Mesa; }

Frame frameOf(const Placement& p, double imageAspect) {
  Frame f;
  f.cx = p.x;
  f.cy = p.y;
  const double a = p.rotationDegrees * std::numbers::pi / 180.0;
  f.cosA = std::cos(a);
  f.sinA = std::sin(a);
  f.halfU = 0.5 * p.sizeMetres;
  f.halfV = 0.5 * p.sizeMetres * p.aspect * imageAspect;
  return f;
}

Local toLocal(const Frame& f, double x, double y) {
  const double dx = x - f.cx, dy = y - f.cy;
  return {(dx * f.cosA + dy * f.sinA) / f.halfU, (dy * f.cosA - dx * f.sinA) / f.halfV};
}

std::array<double, 2> toWorld(const Frame& f, double u, double v) {
  const double a = u * f.halfU, b = v * f.halfV;
  return {f.cx + a * f.cosA - b * f.sinA, f.cy + a * f.sinA + b * f.cosA};
}

Box footprintBox(const Frame& f) {
  const double ex = std::abs(f.halfU * f.cosA) + std::abs(f.halfV * f.sinA);
  const double ey = std::abs(f.halfU * f.sinA) + std::abs(f.halfV * f.cosA);
  return {f.cx - ex, f.cy - ey, f.cx + ex, f.cy + ey};
}

double edgeDistance(Shape shape, Local l) {
  if (isRound(shape)) return 1.0 - std::sqrt(l.u * l.u + l.v * l.v);
  return 1.0 - std::max(std::abs(l.u), std::abs(l.v));
}

double falloffWeight(double e, double falloff) {
  if (!(e > 0.0)) return 0.0;
  if (falloff <= 0.0) return 1.0;
  return smooth(e / falloff);
}

double profile(Shape shape, Local l) {
  if (edgeDistance(shape, l) < 0.0) return 0.0;
  const double r = std::sqrt(l.u * l.u + l.v * l.v);
  switch (shape) {
    case Shape::Peak: return sq(1.0 - r);
    case Shape::Crater: return r <= 0.6 ? -0.4 + 1.4 * sq(r / 0.6) : sq((1.0 - r) / 0.4);
    case Shape::Mesa: return 1.0 - smooth((r - 0.6) / 0.3);
    case Shape::Dune: {
      const double g = l.u <= 0.5 ? smooth((l.u + 1.0) / 1.5) : 1.0 - smooth((l.u - 0.5) / 0.5);
      return g * sq(1.0 - l.v * l.v);
    }
    case Shape::Ridge: {
      const double across = std::abs(l.v) < 0.4 ? sq(1.0 - std::abs(l.v) / 0.4) : 0.0;
      return across * (1.0 - smooth((std::abs(l.u) - 0.6) / 0.4));
    }
    case Shape::Image: return 0.0;
  }
  return 0.0;
}

double blend(Blend mode, double in, double s, double w) {
  switch (mode) {
    case Blend::Add: return in + w * s;
    case Blend::Max: return in + w * (std::max(in, s) - in);
    case Blend::Min: return in + w * (std::min(in, s) - in);
    case Blend::Replace: return in + w * (s - in);
  }
  return in;
}

std::vector<Local> outline(Shape shape, int n) {
  std::vector<Local> out;
  n = std::max(n, 4);
  out.reserve(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    const double t = double(i) / double(n);
    if (isRound(shape)) {
      const double a = 2.0 * std::numbers::pi * t;
      out.push_back({std::cos(a), std::sin(a)});
    } else {  // the square's perimeter, counter-clockwise from (1, -1)
      const double s = 4.0 * t;
      const int side = std::min(int(s), 3);
      const double k = 2.0 * (s - double(side)) - 1.0;
      const Local corners[4] = {{1.0, k}, {-k, 1.0}, {-1.0, -k}, {k, -1.0}};
      out.push_back(corners[side]);
    }
  }
  return out;
}

std::array<double, 2> knobPosition(const Frame& f) { return toWorld(f, kKnobU, 0.0); }

double rotationTowards(const Placement& p, double x, double y) {
  const double dx = x - p.x, dy = y - p.y;
  if (dx == 0.0 && dy == 0.0) return p.rotationDegrees;
  return std::atan2(dy, dx) * 180.0 / std::numbers::pi;
}

}  // namespace orogen::stamp
