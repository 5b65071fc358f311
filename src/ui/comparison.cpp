#include "ui/comparison.hpp"

#include <cmath>

#include "core/evaluator.hpp"

namespace orogen::ui {

Result<ComparisonSide> evaluateSide(const Document& document, std::string label, int threads, const CancelToken* cancel) {
  EvalOptions eo;
  eo.threads = threads;
  eo.cancel = cancel;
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

struct Comparison::Prepared {
  ComparisonSide a, b;
  compare::DifferenceStats stats;
  std::shared_ptr<const Heightmap> difference;
  bool bResampled = false;
};

struct Comparison::Request {
  BackgroundTask task;
  std::shared_ptr<std::optional<Result<Prepared>>> out = std::make_shared<std::optional<Result<Prepared>>>();
};

Comparison::SideJob Comparison::ready(ComparisonSide side) {
  return [side = std::move(side)](const CancelToken&) -> Result<ComparisonSide> { return side; };
}

Comparison::Comparison() = default;

Comparison::~Comparison() {
  if (pending_) pending_->task.cancel();
  for (auto& r : retiring_) r->task.cancel();
  // The BackgroundTasks join their threads as they are destroyed.
}

Result<Comparison::Prepared> Comparison::prepare(ComparisonSide a, ComparisonSide b) {
  if (!a.heights || !b.heights) return Error::usage("both A and B need a terrain");
  if (auto st = compare::checkComparable(a.terrain, b.terrain); !st) return std::move(st).error();
  auto onto = compare::resampleOnto(*a.heights, *b.heights);
  if (!onto) return std::move(onto).error();
  auto stats = compare::differenceStats(*a.heights, *onto, a.terrain.maxHeightMetres);
  if (!stats) return std::move(stats).error();
  auto diff = compare::differenceMetres(*a.heights, *onto, a.terrain.maxHeightMetres);
  if (!diff) return std::move(diff).error();
  Prepared p;
  p.bResampled = onto->width() != b.heights->width() || onto->height() != b.heights->height();
  p.a = std::move(a);
  p.b = std::move(b);
  p.stats = *stats;
  p.difference = std::make_shared<const Heightmap>(std::move(*diff));
  return p;
}

void Comparison::apply(Prepared p) {
  a_ = std::move(p.a);
  b_ = std::move(p.b);
  stats_ = p.stats;
  difference_ = std::move(p.difference);
  bResampled_ = p.bResampled;
  active_ = true;
  ++serial_;
}

Status Comparison::start(ComparisonSide a, ComparisonSide b) {
  auto p = prepare(std::move(a), std::move(b));
  if (!p) return std::move(p).error();
  apply(std::move(*p));
  return {};
}

void Comparison::request(SideJob a, SideJob b) {
  cancel();
  auto r = std::make_unique<Request>();
  const CancelToken& cancelled = r->task.cancelToken();
  (void)r->task.start(
      "Comparing",  // a new task: never busy
      [a = std::move(a), b = std::move(b), out = r->out, &cancelled](RowRunner&) -> Status {
        const auto side = [&](const SideJob& job, const char* name) -> Result<ComparisonSide> {
          auto s = job(cancelled);
          if (!s && !s.error().isCancelled()) return Error(std::string(name) + ": " + s.error().describe(), s.error().kind());
          return s;
        };
        auto sa = side(a, "A");
        if (!sa) return std::move(sa).error();
        if (cancelled.cancelled()) return Error::cancelled();
        auto sb = side(b, "B");
        if (!sb) return std::move(sb).error();
        if (cancelled.cancelled()) return Error::cancelled();
        *out = prepare(std::move(*sa), std::move(*sb));  // B - A here, not on the UI thread
        return {};
      },
      1);
  pending_ = std::move(r);
}

void Comparison::cancel() {
  if (!pending_) return;
  pending_->task.cancel();
  retiring_.push_back(std::move(pending_));
}

std::optional<Status> Comparison::poll() {
  std::erase_if(retiring_, [](const std::unique_ptr<Request>& r) { return !r->task.state().busy; });
  if (!pending_) return std::nullopt;
  std::optional<Status> st = pending_->task.takeFinished();
  if (!st) return std::nullopt;
  std::unique_ptr<Request> r = std::move(pending_);
  r->task.wait();  // it has finished: this only reaps its thread
  if (!*st) return st;
  if (!*r->out) return Status(Error("the comparison ended without a result"));
  Result<Prepared> p = std::move(**r->out);
  if (!p) return Status(std::move(p).error());
  apply(std::move(*p));
  return Status{};
}

void Comparison::waitForRequest() {
  if (pending_) pending_->task.wait();
}

void Comparison::exit() {
  cancel();  // a request still loading would come back on screen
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
