#include "ui/brush_stroke.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "core/parallel.hpp"

namespace orogen::ui {
namespace {

using sculpt::Brush;
using sculpt::StrokeSet;

constexpr std::array<Brush, 6> kSculptBrushes = {Brush::Raise, Brush::Smooth, Brush::Flatten, Brush::Roughen,
                                                 Brush::Ramp,  Brush::Erase};
constexpr std::array<Brush, 5> kPaintBrushes = {Brush::Paint, Brush::Erase, Brush::Smooth, Brush::FillHeight,
                                                Brush::FillSlope};

// v to a multiple of 1 / perUnit, as the shortest decimal of it reads back (n / 100, not n * 100.0).
double roundTo(double v, double perUnit) { return std::round(v * perUnit) / perUnit; }

// Strength in metres (raise, roughen) or 0..1 (the others).
bool metresStrength(Brush b) { return b == Brush::Raise || b == Brush::Roughen; }

}  // namespace

std::span<const Brush> editorBrushes(StrokeSet set) {
  return set == StrokeSet::Sculpt ? std::span<const Brush>(kSculptBrushes) : std::span<const Brush>(kPaintBrushes);
}

Brush effectiveBrush(const BrushSettings& s, BrushModifiers mods, StrokeSet set) {
  if (mods.smooth) return Brush::Smooth;
  const Brush b = set == StrokeSet::Sculpt ? s.sculptBrush : s.paintBrush;
  if (set == StrokeSet::Paint && mods.invert) {
    if (b == Brush::Paint) return Brush::Erase;
    if (b == Brush::Erase) return Brush::Paint;
  }
  return b;
}

sculpt::Stroke makeStroke(const BrushSettings& s, BrushModifiers mods, StrokeSet set, double widthMetres) {
  sculpt::Stroke k;
  k.brush = effectiveBrush(s, mods, set);
  k.radius = std::clamp(roundTo(s.radiusFor(widthMetres), 100.0), kMinBrushRadius, sculpt::kMaxRadiusMetres);
  k.falloff = std::clamp(roundTo(s.falloff, 100.0), 0.0, 1.0);
  if (metresStrength(k.brush)) {
    k.strength = std::clamp(roundTo(s.heightMetres, 100.0), 0.0, sculpt::kMaxStrengthMetres);
    if (k.brush == Brush::Raise && mods.invert) k.strength = -k.strength;
  } else {
    k.strength = std::clamp(roundTo(s.amount, 1000.0), 0.0, 1.0);
  }
  if (k.brush == Brush::Smooth || k.brush == Brush::Roughen) k.scale = std::max(0.01, roundTo(k.radius / 4.0, 100.0));
  if (k.brush == Brush::Flatten && s.typedHeight) k.height = roundTo(s.flattenHeight, 100.0);
  if (k.brush == Brush::FillHeight || k.brush == Brush::FillSlope) {
    const double top = k.brush == Brush::FillSlope ? 90.0 : sculpt::kMaxHeightValueMetres;
    k.low = std::clamp(s.low, k.brush == Brush::FillSlope ? 0.0 : -top, top);
    k.high = std::clamp(std::max(s.high, s.low), k.low, top);
  }
  return k;
}

double steppedRadius(double radius, int steps) {
  return std::clamp(roundTo(radius * std::pow(kBrushRadiusStep, double(steps)), 100.0), kMinBrushRadius,
                    sculpt::kMaxRadiusMetres);
}

void stepStrength(BrushSettings& s, Brush brush, float notches) {
  if (metresStrength(brush))
    s.heightMetres = std::clamp(roundTo(s.heightMetres * std::pow(1.1, double(notches)), 100.0), 0.01,
                                sculpt::kMaxStrengthMetres);
  else
    s.amount = std::clamp(roundTo(s.amount + 0.05 * double(notches), 1000.0), 0.0, 1.0);
}

std::string describeBrush(const sculpt::Stroke& k) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.*s r=%g m f=%g s=%g%s", int(sculpt::brushName(k.brush).size()),
                sculpt::brushName(k.brush).data(), k.radius, k.falloff, k.strength, metresStrength(k.brush) ? " m" : "");
  return buf;
}

sculpt::StrokePoint roundedPoint(double x, double y) { return {roundTo(x, 100.0), roundTo(y, 100.0)}; }

BrushSettings sanitized(BrushSettings s) {
  const BrushSettings d;
  const auto offered = [](sculpt::StrokeSet set, sculpt::Brush b) {
    for (const sculpt::Brush o : editorBrushes(set))
      if (o == b) return true;
    return false;
  };
  if (!offered(sculpt::StrokeSet::Sculpt, s.sculptBrush)) s.sculptBrush = d.sculptBrush;
  if (!offered(sculpt::StrokeSet::Paint, s.paintBrush)) s.paintBrush = d.paintBrush;
  const auto clamp = [](double v, double lo, double hi, double fallback) {
    return std::isfinite(v) ? std::clamp(v, lo, hi) : fallback;
  };
  s.radiusMetres = s.radiusMetres > 0.0 ? clamp(s.radiusMetres, kMinBrushRadius, sculpt::kMaxRadiusMetres, 0.0) : 0.0;
  s.falloff = clamp(s.falloff, 0.0, 1.0, d.falloff);
  s.heightMetres = clamp(s.heightMetres, 0.0, sculpt::kMaxStrengthMetres, d.heightMetres);
  s.amount = clamp(s.amount, 0.0, 1.0, d.amount);
  const double hmax = sculpt::kMaxHeightValueMetres;
  s.flattenHeight = clamp(s.flattenHeight, -hmax, hmax, d.flattenHeight);
  s.low = clamp(s.low, -hmax, hmax, d.low);
  s.high = clamp(s.high, -hmax, hmax, d.high);
  if (s.low > s.high) std::swap(s.low, s.high);
  return s;
}

int liveStride(long long area, long long budget) {
  int s = 1;
  while (s < kMaxLiveStride && area > budget * (long long)s * s) s *= 2;
  return s;
}

void LiveStroke::begin(const BrushSettings& s, BrushModifiers mods, StrokeSet set, sculpt::StrokePoint p,
                       std::shared_ptr<const Heightmap> shown, LiveNodeMaps node) {
  active_ = true;
  set_ = set;
  stroke_ = makeStroke(s, mods, set, shown ? shown->widthMetres() : 1000.0);
  stroke_.points.assign(1, roundedPoint(p.x, p.y));
  preview_ = stroke_;
  applied_ = 0;
  samplesApplied_ = 0;
  stride_ = 1;
  original_ = std::move(shown);
  node_ = std::move(node);
  setUp();
}

void LiveStroke::setUp() {
  src_ = base_ = from_ = nullptr;
  out_.reset();
  preview_.height = stroke_.height;
  if (!original_) return;
  const auto fits = [&](const std::shared_ptr<const Heightmap>& m) {
    return m && m->width() == original_->width() && m->height() == original_->height() &&
           m->originX() == original_->originX() && m->originY() == original_->originY();
  };
  if (set_ == StrokeSet::Sculpt) {
    if (stroke_.brush == Brush::Erase) {  // shows what it restores: (input - output) * weight on the shown terrain
      if (!fits(node_.input) || !fits(node_.output)) return;
      src_ = node_.output;
      base_ = node_.input;
    } else {
      src_ = original_;
    }
    from_ = original_;
  } else {
    const bool fill = stroke_.brush == Brush::FillHeight || stroke_.brush == Brush::FillSlope;
    if (!fits(node_.output) || (fill && !fits(node_.input))) return;
    src_ = from_ = node_.output;
    if (fill) base_ = node_.input;
  }
  out_ = std::make_shared<Heightmap>(*from_);  // the one copy of the map a stroke makes
  if (stroke_.brush == Brush::Flatten && !stroke_.height) {
    // The node flattens to its own surface's height at the first point (its output before this stroke); without
    // it, the shown terrain's.
    const Heightmap& m = node_.output ? *node_.output : *original_;
    const sculpt::StrokePoint q = stroke_.points.front();
    const double h = m.spacingMetres();
    const double gx = std::clamp(q.x / h - m.originX(), 0.0, double(m.width() - 1));
    const double gy = std::clamp(q.y / h - m.originY(), 0.0, double(m.height() - 1));
    preview_.height = double(m.sampleBilinear(gx, gy)) * m.extent().maxHeightMetres;
  }
}

bool LiveStroke::moveTo(sculpt::StrokePoint p) {
  if (!active_ || stroke_.points.size() >= sculpt::kMaxStrokePoints) return false;
  const sculpt::StrokePoint q = roundedPoint(p.x, p.y), last = stroke_.points.back();
  if (std::hypot(q.x - last.x, q.y - last.y) < stroke_.radius * kPointSpacing) return false;
  stroke_.points.push_back(q);
  return true;
}

void LiveStroke::rebase(std::shared_ptr<const Heightmap> shown, LiveNodeMaps node) {
  if (!active_ || !shown) return;
  original_ = std::move(shown);
  node_ = std::move(node);
  applied_ = 0;
  stride_ = 1;
  setUp();
}

bool LiveStroke::applyTo(const Heightmap& base, Heightmap& map, RowRunner& rows) const {
  if (set_ == StrokeSet::Paint)
    return sculpt::applyPaintStroke(preview_, base, base_ ? base_->extent().maxHeightMetres : 1.0, map, rows);
  return sculpt::applySculptStroke(preview_, base, original_->extent().maxHeightMetres, map, rows);
}

sculpt::SampleRect LiveStroke::applyNew(RowRunner& rows) {
  if (!out_ || applied_ >= stroke_.points.size()) return {};
  // The new segments (from the last applied point on) and what they change.
  // A ramp's last point sets the grade of the whole ramp: it is applied whole each time (its footprint only
  // grows with its points, so that covers what the last call changed).
  sculpt::Stroke part = stroke_;
  const bool whole = stroke_.brush == Brush::Ramp;
  part.points.assign(stroke_.points.begin() + std::ptrdiff_t(whole || applied_ == 0 ? 0 : applied_ - 1),
                     stroke_.points.end());
  const Heightmap& o = *original_;
  const sculpt::SampleRect c = sculpt::strokeFootprint(part, o);
  preview_.points = stroke_.points;
  applied_ = stroke_.points.size();
  if (c.empty()) return {};
  const int reach = std::min(sculpt::strokeReachSamples(preview_, o.spacingMetres()), 1 << 14);
  stride_ = std::max(stride_, liveStride(c.area(), budget_));
  if (stride_ > 1) return applyStrided(c, reach, rows) ? c : sculpt::SampleRect{};
  // A window of the shown terrain over it, with the reach the brush reads around it (at least 2 x 2 samples).
  sculpt::SampleRect w{std::max(0, c.x0 - reach), std::max(0, c.y0 - reach), std::min(o.width(), c.x1 + reach),
                       std::min(o.height(), c.y1 + reach)};
  if (w.x1 - w.x0 < 2) (w.x0 > 0 ? w.x0 : w.x1) += w.x0 > 0 ? -1 : 1;
  if (w.y1 - w.y0 < 2) (w.y0 > 0 ? w.y0 : w.y1) += w.y0 > 0 ? -1 : 1;
  WorldExtent ext = o.extent();
  ext.worldWidth = o.worldWidth();
  ext.worldHeight = o.worldHeight();
  ext.originX = o.originX() + w.x0;
  ext.originY = o.originY() + w.y0;
  const auto window = [&](const Heightmap& m) {
    Heightmap win(w.x1 - w.x0, w.y1 - w.y0, ext, Heightmap::Uninitialised{});
    for (int y = w.y0; y < w.y1; ++y)
      std::memcpy(win.row(y - w.y0), m.row(y) + w.x0, sizeof(float) * std::size_t(w.x1 - w.x0));
    return win;
  };
  const Heightmap base = window(*src_);
  Heightmap out = base;
  if (!applyTo(base_ ? window(*base_) : base, out, rows)) return {};
  for (int y = c.y0; y < c.y1; ++y) {
    const float* r = out.row(y - w.y0) + (c.x0 - w.x0);
    if (src_ == from_) {  // the stroke's own result
      std::memcpy(out_->row(y) + c.x0, r, sizeof(float) * std::size_t(c.x1 - c.x0));
      continue;
    }
    const float *b = base.row(y - w.y0) + (c.x0 - w.x0), *f = from_->row(y) + c.x0;
    float* o2 = out_->row(y) + c.x0;
    for (int x = 0; x < c.x1 - c.x0; ++x) o2[x] = f[x] + (r[x] - b[x]);  // its change, on the shown terrain
  }
  samplesApplied_ += c.area();
  return c;
}

bool LiveStroke::applyStrided(const sculpt::SampleRect& c, int reach, RowRunner& rows) {
  const Heightmap& o = *original_;
  const int s = stride_, ox = o.originX(), oy = o.originY();
  // The world's lattice of every s-th sample (its last point may lie up to s - 1 samples past the world's edge:
  // the distances there are still right, the heights are the edge's).
  const int lw = (o.worldWidth() - 2) / s + 2, lh = (o.worldHeight() - 2) / s + 2;
  const int rc = (reach + s - 1) / s + 1;  // the brush's reach in lattice samples (and the bilinear neighbour)
  const int i0 = std::max(0, (ox + c.x0) / s - rc), i1 = std::min(lw, (ox + c.x1 - 1) / s + 2 + rc);
  const int j0 = std::max(0, (oy + c.y0) / s - rc), j1 = std::min(lh, (oy + c.y1 - 1) / s + 2 + rc);
  WorldExtent ext = o.extent();
  ext.sizeMetres = o.spacingMetres() * double(s) * double(lw - 1);
  ext.worldWidth = lw;
  ext.worldHeight = lh;
  ext.originX = i0;
  ext.originY = j0;
  const auto latticeOf = [&](const Heightmap& m) {
    Heightmap l(i1 - i0, j1 - j0, ext, Heightmap::Uninitialised{});
    for (int j = j0; j < j1; ++j) {
      const float* in = m.row(std::clamp(j * s - oy, 0, o.height() - 1));
      float* out = l.row(j - j0);
      for (int i = i0; i < i1; ++i) out[i - i0] = in[std::clamp(i * s - ox, 0, o.width() - 1)];
    }
    return l;
  };
  const Heightmap base = latticeOf(*src_);
  Heightmap lattice = base;
  if (!applyTo(base_ ? latticeOf(*base_) : base, lattice, rows)) return false;
  samplesApplied_ += lattice.width() * (long long)lattice.height();
  // The change on the lattice, bilinear between its points, added to the shown terrain's own samples.
  std::vector<float> delta(std::size_t(base.width()) * std::size_t(base.height()));
  for (int j = 0; j < base.height(); ++j)
    for (int i = 0; i < base.width(); ++i)
      delta[std::size_t(j) * std::size_t(base.width()) + std::size_t(i)] = lattice.row(j)[i] - base.row(j)[i];
  const std::size_t dw = std::size_t(base.width());
  const float inv = 1.0f / float(s);
  int shift = 0;
  while ((1 << shift) < s) ++shift;
  const bool paint = set_ == StrokeSet::Paint;
  const auto doRows = [&](int ya, int yb) {
    for (int y = c.y0 + ya; y < c.y0 + yb; ++y) {
      const int j = ((oy + y) >> shift) - j0;
      const float ty = float((oy + y) & (s - 1)) * inv;
      const float* d0 = delta.data() + std::size_t(j) * dw;
      const float* d1 = delta.data() + std::size_t(std::min(j + 1, base.height() - 1)) * dw;
      const float* in = from_->row(y);
      float* out = out_->row(y);
      for (int x = c.x0; x < c.x1; ++x) {
        const int i = ((ox + x) >> shift) - i0, i2 = std::min(i + 1, base.width() - 1);
        const float tx = float((ox + x) & (s - 1)) * inv;
        const float a = d0[i] + (d0[i2] - d0[i]) * tx, b = d1[i] + (d1[i2] - d1[i]) * tx;
        out[x] = in[x] + (a + (b - a) * ty);
        if (paint) out[x] = std::clamp(out[x], 0.0f, 1.0f);
      }
    }
  };
  return rows.forRows(c.y1 - c.y0, doRows);
}

}  // namespace orogen::ui
