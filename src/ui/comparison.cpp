#include "ui/comparison.hpp"

#include <chrono>
#include <cmath>

#include "core/evaluator.hpp"

namespace orogen::ui {

Result<ComparisonSide> evaluateSide(const Document& document, std::string label, int threads) {
  EvalOptions eo;
  eo.threads = threads;
  const std::vector<PortRef> water = document.waterSources();
  eo.outputs = water;
  const std::vector<PortRef> masks = materialMaskOutputs(document);
  eo.outputs.insert(eo.outputs.end(), masks.begin(), masks.end());
  auto r = evaluate(document, eo);
  if (!r) return std::move(r).error();
  ComparisonSide s;
  s.label = std::move(label);
  s.heights = r->heightmap;
  s.terrain = document.terrain;
  const std::span<const std::shared_ptr<const Heightmap>> outs(r->outputs);
  if (!water.empty()) s.water = waterSurface(outs.subspan(0, water.size()));
  s.materials = document.materials;
  s.materialMasks.assign(s.materials.size(), nullptr);
  const std::vector<const Heightmap*> m = layerMasks(document, outs, water.size());
  for (std::size_t l = 0; l < m.size() && l < s.materialMasks.size(); ++l)
    for (const auto& o : outs)
      if (o.get() == m[l]) s.materialMasks[l] = o;
  return s;
}

const char* Comparison::modeName(Mode m) {
  switch (m) {
    case Mode::SideBySide: return "Side by side";
    case Mode::Difference: return "Difference";
    case Mode::AOnly: return "A only";
    case Mode::BOnly: return "B only";
  }
  return "?";
}

Status Comparison::start(ComparisonSide a, ComparisonSide b) {
  if (!a.heights || !b.heights) return Error::usage("both A and B need a terrain");
  if (auto st = compare::checkComparable(a.terrain, b.terrain); !st) return st;
  auto onto = compare::resampleOnto(*a.heights, *b.heights);
  if (!onto) return std::move(onto).error();
  auto stats = compare::differenceStats(*a.heights, *onto, a.terrain.maxHeightMetres);
  if (!stats) return std::move(stats).error();
  auto diff = compare::differenceMetres(*a.heights, *onto, a.terrain.maxHeightMetres);
  if (!diff) return std::move(diff).error();
  bResampled_ = onto->width() != b.heights->width() || onto->height() != b.heights->height();
  a_ = std::move(a);
  b_ = std::move(b);
  stats_ = *stats;
  difference_ = std::make_shared<const Heightmap>(std::move(*diff));
  active_ = true;
  ++serial_;
  return {};
}

void Comparison::request(std::future<Result<ComparisonSide>> a, std::future<Result<ComparisonSide>> b) {
  readyA_.reset();
  readyB_.reset();
  pendingA_ = std::move(a);
  pendingB_ = std::move(b);
}

void Comparison::request(ComparisonSide a, std::future<Result<ComparisonSide>> b) {
  pendingA_.reset();
  readyA_ = std::move(a);
  readyB_.reset();
  pendingB_ = std::move(b);
}

void Comparison::request(std::future<Result<ComparisonSide>> a, ComparisonSide b) {
  readyA_.reset();
  pendingA_ = std::move(a);
  pendingB_.reset();
  readyB_ = std::move(b);
}

std::optional<Status> Comparison::poll() {
  const auto take = [](std::optional<std::future<Result<ComparisonSide>>>& p,
                       std::optional<Result<ComparisonSide>>& ready) {
    if (p && p->wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      ready = p->get();
      p.reset();
    }
  };
  take(pendingA_, readyA_);
  take(pendingB_, readyB_);
  return tryStart();
}

std::optional<Status> Comparison::tryStart() {
  if (pendingA_ || pendingB_ || !readyA_ || !readyB_) return std::nullopt;
  Result<ComparisonSide> a = std::move(*readyA_), b = std::move(*readyB_);
  readyA_.reset();
  readyB_.reset();
  if (!a) return Status(Error("A: " + a.error().describe(), a.error().kind()));
  if (!b) return Status(Error("B: " + b.error().describe(), b.error().kind()));
  return start(std::move(*a), std::move(*b));
}

void Comparison::exit() {
  if (!active_) return;
  active_ = false;
  a_ = {};
  b_ = {};
  difference_.reset();
  stats_ = {};
  ++serial_;
}

void Comparison::setMode(Mode m) {
  if (m == mode_) return;
  mode_ = m;
  ++serial_;
}

double Comparison::legendRange() const {
  return userRange_ > 0.0 ? userRange_ : compare::niceRange(stats_.maxAbsMetres);
}

void Comparison::setLegendRange(double metres) {
  const double r = std::isfinite(metres) && metres > 0.0 ? metres : 0.0;
  if (r == userRange_) return;
  userRange_ = r;
  ++serial_;
}

std::vector<float> Comparison::albedoOf(const Heightmap& d, double range, int width, int height) {
  Heightmap resampled;
  const Heightmap* src = &d;
  if (d.width() != width || d.height() != height) {
    resampled = d.resampled(width, height);
    src = &resampled;
  }
  std::vector<float> rgb(std::size_t(width) * std::size_t(height) * 3);
  const std::span<const float> v = src->data();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const compare::Rgb8 c = compare::divergingColour(v[i], range);
    for (std::size_t k = 0; k < 3; ++k) rgb[3 * i + k] = float(c[k]) / 255.0f;
  }
  return rgb;
}

std::vector<float> Comparison::differenceAlbedo(int width, int height) const {
  if (!difference_) return {};
  return albedoOf(*difference_, legendRange(), width, height);
}

}  // namespace orogen::ui
