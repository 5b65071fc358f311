#include "core/node_builder.hpp"

#include <algorithm>
#include <stdexcept>

namespace orogen {

double NodeValues::upper(FieldHandle h) const {
  const double v = value(h.index);
  const ParamDriver* d = params_.driver(std::size_t(h.index));
  return d ? std::max({v, d->min, d->max}) : v;
}

NodeRun::NodeRun(const NodeRunContext& ctx, std::span<Heightmap* const> out)
    : NodeValues(ctx.params), ctx_(ctx), out_(out),
      window_(ctx.window.worldWidth > 0 || out[0]->extent().worldWidth == 0 ? ctx.window : out[0]->extent()) {}

const Heightmap* NodeRun::input(InputHandle h) const {
  return std::size_t(h.index) < ctx_.inputs.size() ? ctx_.inputs[std::size_t(h.index)] : nullptr;
}

const float* RowField::drivenRow(int y) const {
  // One buffer per parameter per thread: rows of one field on one thread are asked for one after another.
  thread_local std::vector<std::vector<float>> buffers;
  if (buffers.size() <= std::size_t(index_)) buffers.resize(std::size_t(index_) + 1);
  std::vector<float>& buf = buffers[std::size_t(index_)];
  const int w = map_->width();
  if (buf.size() < std::size_t(w)) buf.resize(std::size_t(w));
  const float* m = map_->row(y);
  float* o = buf.data();
  for (int x = 0; x < w; ++x) {
    // The map clamped to 0..1, so the value stays between the driver's min and max (what a reach covers).
    const float t = std::min(std::max(m[x], 0.0f), 1.0f);
    o[x] = std::min(std::max(lo_ + span_ * t, floor_), ceil_);  // minps/maxps
  }
  return o;
}

RowField NodeRun::field(FieldHandle h) const {
  RowField f;
  const std::size_t i = std::size_t(h.index);
  f.value_ = ctx_.params.values()[i];
  f.index_ = h.index;
  const ParamDriver* d = ctx_.params.driver(i);
  if (d && i < ctx_.drivers.size() && ctx_.drivers[i]) {
    const ParamSpec& spec = ctx_.params.schema()[i];
    f.map_ = ctx_.drivers[i];
    f.lo_ = float(d->min);
    f.span_ = float(d->max) - float(d->min);
    f.floor_ = float(spec.min);
    f.ceil_ = float(spec.max);
    return f;
  }
  // Undriven: one row holding the value, read by every row (kept by this NodeRun, which lives through run()).
  if (constants_.size() <= i) constants_.resize(i + 1);
  std::vector<float>& row = constants_[i];
  row.assign(std::size_t(width()), float(f.value_));
  f.constant_ = row.data();
  return f;
}

Result<std::pair<float, float>> NodeRun::inputRange() const {
  if (ctx_.worldRange) return *ctx_.worldRange;
  const Heightmap& in = *ctx_.input;
  std::vector<float> lo(std::size_t(in.height())), hi(std::size_t(in.height()));
  const int w = in.width();
  if (!ctx_.rows.forRows(in.height(), [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const float* r = in.row(y);
          constexpr int kLanes = 8;  // independent lanes, so the compiler can vectorise the reduction
          float a[kLanes], b[kLanes];
          for (int j = 0; j < kLanes; ++j) a[j] = b[j] = r[0];
          int x = 0;
          for (; x + kLanes <= w; x += kLanes)
            for (int j = 0; j < kLanes; ++j) {
              a[j] = r[x + j] < a[j] ? r[x + j] : a[j];
              b[j] = r[x + j] > b[j] ? r[x + j] : b[j];
            }
          for (; x < w; ++x) {
            a[0] = std::min(a[0], r[x]);
            b[0] = std::max(b[0], r[x]);
          }
          lo[std::size_t(y)] = *std::min_element(a, a + kLanes);
          hi[std::size_t(y)] = *std::max_element(b, b + kLanes);
        }
      }))
    return Error::cancelled();
  return std::pair{*std::min_element(lo.begin(), lo.end()), *std::max_element(hi.begin(), hi.end())};
}

namespace {

// The type a builder makes: every answer is what the builder was told.
class BuiltNodeType final : public NodeType {
 public:
  std::string_view type_, label_, help_, notes_, untileable_;
  NodeCategory category_ = NodeCategory::Generator;
  std::vector<ParamSpec> params_;
  std::vector<InputSpec> inputs_;
  std::vector<PortSpec> ports_;
  Reach reach_ = Reach::Global;
  NodeTypeBuilder::ReachFn reachFn_;
  NodeTypeBuilder::RunFn run_;
  double scratch_ = 0.0;
  NodeTypeBuilder::ScratchFn scratchFn_;
  NodeTypeBuilder::FixedScratchFn fixedScratchFn_;
  bool seaLevel_ = false, zeroed_ = false;

  std::string_view type() const override { return type_; }
  std::string_view label() const override { return label_; }
  std::string_view help() const override { return help_; }
  NodeCategory category() const override { return category_; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::string_view notes() const override { return notes_; }
  std::span<const PortSpec> ownOutputs() const override { return ports_; }
  std::span<const InputSpec> ownInputs() const override { return inputs_; }
  bool usesSeaLevel() const override { return seaLevel_; }
  bool needsZeroedOutputs() const override { return zeroed_; }
  double scratchBytesPerSample() const override { return scratch_; }
  double scratchBytesPerSample(const ParamSet& params) const override {
    return scratchFn_ ? scratchFn_(NodeValues(params)) : scratch_;
  }
  std::uint64_t fixedScratchBytes(const ParamSet& params, std::string_view baseDir) const override {
    return fixedScratchFn_ ? fixedScratchFn_(NodeValues(params), baseDir) : 0;
  }
  Reach reach() const override { return reach_; }
  int reachSamples(const ParamSet& params, double spacingMetres) const override {
    return reachFn_ ? reachFn_(NodeValues(params), spacingMetres) : 0;
  }
  std::string_view untileable() const override { return untileable_; }
  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> out) const override {
    const NodeRun r(ctx, out);
    return run_(r);
  }
};

}  // namespace

struct NodeTypeBuilder::Decl {
  std::unique_ptr<BuiltNodeType> type = std::make_unique<BuiltNodeType>();
  bool reachSet = false;
  std::string error;  // the first declaration error, thrown by build()
  void fail(const std::string& what) {
    if (error.empty()) error = "node type " + std::string(type->type_) + ": " + what;
  }
};

NodeTypeBuilder::NodeTypeBuilder(std::string_view type, std::string_view label, NodeCategory category,
                                 std::string_view help)
    : d_(std::make_unique<Decl>()) {
  d_->type->type_ = type;
  d_->type->label_ = label;
  d_->type->category_ = category;
  d_->type->help_ = help;
}

NodeTypeBuilder::~NodeTypeBuilder() = default;

int NodeTypeBuilder::add(ParamSpec spec) {
  auto& params = d_->type->params_;
  for (const ParamSpec& p : params)
    if (p.key == spec.key) d_->fail("parameter '" + std::string(spec.key) + "' declared twice");
  if (spec.perSample && spec.type != ParamType::Float)
    d_->fail("parameter '" + std::string(spec.key) + "': only float parameters can vary per sample");
  params.push_back(std::move(spec));
  return int(params.size() - 1);
}

ParamHandle<double> NodeTypeBuilder::param(std::string_view key, std::string_view label, double min, double max,
                                           double def, std::string_view unit, std::string_view help) {
  return {add(floatParam(key, label, min, max, def, unit, help))};
}

FieldHandle NodeTypeBuilder::field(std::string_view key, std::string_view label, double min, double max, double def,
                                   std::string_view unit, std::string_view help) {
  return fieldSpec(floatParam(key, label, min, max, def, unit, help));
}

FieldHandle NodeTypeBuilder::fieldSpec(ParamSpec s) {
  s.perSample = true;
  return {add(std::move(s))};
}

ParamHandle<int> NodeTypeBuilder::intParam(std::string_view key, std::string_view label, int min, int max, int def,
                                           std::string_view help) {
  return {add(orogen::intParam(key, label, min, max, def, help))};
}

ParamHandle<bool> NodeTypeBuilder::boolParam(std::string_view key, std::string_view label, bool def,
                                             std::string_view help) {
  return {add(orogen::boolParam(key, label, def, help))};
}

ParamHandle<std::string> NodeTypeBuilder::textParam(std::string_view key, std::string_view label,
                                                    std::string_view help) {
  return {add(orogen::textParam(key, label, help))};
}

ParamHandle<std::string> NodeTypeBuilder::fileParam(std::string_view key, std::string_view label,
                                                    std::string_view help) {
  return {add(orogen::fileParam(key, label, help))};
}

void NodeTypeBuilder::seed() { add(seedParam()); }

InputHandle NodeTypeBuilder::input(InputSpec spec) {
  auto& inputs = d_->type->inputs_;
  inputs.push_back(spec);
  // Inputs are ordered input (, input2), own..., mask (NodeType::inputs()).
  const int first = d_->type->category_ == NodeCategory::Combiner ? 2 : 1;
  return {first + int(inputs.size()) - 1};
}

InputHandle NodeTypeBuilder::primaryInput() const { return {0}; }

PortHandle NodeTypeBuilder::port(std::string_view name, std::string_view label, std::string_view help) {
  auto& ports = d_->type->ports_;
  for (const PortSpec& p : ports)
    if (p.name == name) d_->fail("port '" + std::string(name) + "' declared twice");
  if (name == kHeightPort) d_->fail("port 'height' is every type's port 0");
  ports.push_back({name, label, help});
  return {int(ports.size())};  // port 0 is height
}

void NodeTypeBuilder::notes(std::string_view markdown) { d_->type->notes_ = markdown; }

void NodeTypeBuilder::reach(Reach r, ReachFn samples) {
  d_->type->reach_ = r;
  d_->type->reachFn_ = std::move(samples);
  d_->reachSet = true;
}

void NodeTypeBuilder::scratch(double bytesPerSample) { d_->type->scratch_ = bytesPerSample; }
void NodeTypeBuilder::fixedScratch(FixedScratchFn fn) { d_->type->fixedScratchFn_ = std::move(fn); }
void NodeTypeBuilder::scratch(double bytesPerSample, ScratchFn fn) {
  d_->type->scratch_ = bytesPerSample;
  d_->type->scratchFn_ = std::move(fn);
}
void NodeTypeBuilder::usesSeaLevel() { d_->type->seaLevel_ = true; }
void NodeTypeBuilder::needsZeroedOutputs() { d_->type->zeroed_ = true; }
void NodeTypeBuilder::untileable(std::string_view why) { d_->type->untileable_ = why; }
void NodeTypeBuilder::run(RunFn fn) { d_->type->run_ = std::move(fn); }

std::unique_ptr<const NodeType> NodeTypeBuilder::build() {
  BuiltNodeType& t = *d_->type;
  if (!t.run_) d_->fail("no run function (NodeTypeBuilder::run)");
  if (!d_->reachSet) d_->fail("no reach declared (NodeTypeBuilder::reach: local, radius, range or global)");
  if (t.reach_ == Reach::Radius && !t.reachFn_) d_->fail("a radius reach needs its samples function");
  if (!d_->error.empty()) throw std::logic_error(d_->error);
  NodeRegistry::prepare(t);
  return std::move(d_->type);
}

}  // namespace orogen
