// NodeTypeBuilder: every node type is declared with it, once per parameter, input, port, reach and memory, and
// run() reads them through typed handles (a misspelt key is a compile error, a duplicate one a registration
// error). A type is one file:
//
//   const NodeType& hillNode() {
//     static const auto type = [] {
//       NodeTypeBuilder b("hill", "Hill", NodeCategory::Generator, "A round hill");
//       const auto height = b.field("height", "Height", 0.0, 1.0, 0.5, "× max height", "Peak height");
//       const auto radius = b.param("radius", "Radius", 1.0, 1.0e5, 2000.0, "m", "Where it meets the plain");
//       b.reach(Reach::Local);
//       b.run([=](const NodeRun& r) {
//         const RowField h = r.field(height);
//         return r.forRows([&](int y) { ... h.row(y)[x] ... r[radius] ... });
//       });
//       return b.build();
//     }();
//     return *type;
//   }
//
// docs/architecture.md shows a complete example; tests/core/node_builder_test.cpp builds that very example.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/node.hpp"
#include "core/parallel.hpp"

namespace orogen {

// Typed handles to what a type declared: an index into its schema, inputs or ports, valid only for the type
// that made it.
template <class T>
struct ParamHandle {
  int index = -1;
};
struct FieldHandle {  // a float parameter read per sample (ParamSpec::perSample): a map may drive it
  int index = -1;
};
struct InputHandle {
  int index = -1;
};
struct PortHandle {
  int index = -1;
};

// A per-sample parameter's values, row by row: driven, min + (max - min) * clamp(map, 0, 1), clamped to the
// parameter's range (in float), computed for the row asked for; undriven, the parameter's value in every column
// of a shared row. Node code reads row(y)[x] either way: one code path for a constant and a map. Take the row
// pointer once per row: the buffer is per thread and per schema index (shared by every field of that index on
// the thread), so it stays valid until the next row() of such a field on this thread.
class RowField {
 public:
  const float* row(int y) const { return map_ ? drivenRow(y) : constant_; }
  bool varies() const { return map_ != nullptr; }
  double value() const { return value_; }  // the parameter's own value (the slider), exact

 private:
  friend class NodeRun;
  const float* drivenRow(int y) const;
  const float* constant_ = nullptr;  // undriven: width copies of float(value)
  const Heightmap* map_ = nullptr;   // driven: the driving map as it is
  float lo_ = 0.0f, span_ = 0.0f, floor_ = 0.0f, ceil_ = 0.0f;
  int index_ = 0;                    // the parameter's schema index (which thread buffer)
  double value_ = 0.0;
};

// Typed reads of a node's values: for reach and memory functions (NodeRun adds the run's maps).
class NodeValues {
 public:
  explicit NodeValues(const ParamSet& params) : params_(params) {}
  double operator[](ParamHandle<double> h) const { return value(h.index); }
  float operator[](ParamHandle<float> h) const { return float(value(h.index)); }
  int operator[](ParamHandle<int> h) const { return int(value(h.index)); }
  bool operator[](ParamHandle<bool> h) const { return value(h.index) != 0.0; }
  const std::string& operator[](ParamHandle<std::string> h) const { return params_.texts()[std::size_t(h.index)]; }
  template <class E>
    requires std::is_enum_v<E>
  E operator[](ParamHandle<E> h) const {
    return E(int(value(h.index)));
  }
  // A per-sample parameter's own value, and the largest value it takes anywhere (its driver's min or max when
  // a map drives it): what a reach must cover.
  double operator[](FieldHandle h) const { return value(h.index); }
  double upper(FieldHandle h) const;
  const ParamSet& params() const { return params_; }

 private:
  double value(int index) const { return params_.values()[std::size_t(index)]; }
  const ParamSet& params_;
};

// What run() gets: the values, the inputs, the outputs, the window and the rows.
class NodeRun : public NodeValues {
 public:
  NodeRun(const NodeRunContext& ctx, std::span<Heightmap* const> out);
  const NodeRunContext& context() const { return ctx_; }

  Heightmap& height() const { return *out_[0]; }
  // A port's map: null when nothing asked for it in this evaluation (skip its work).
  Heightmap* port(PortHandle h) const { return out_[std::size_t(h.index)]; }
  // An input's map: null when unlinked (for `input`, filters and combiners get a flat map instead).
  const Heightmap* input(InputHandle h) const;
  const Heightmap& input() const { return *ctx_.input; }  // the primary input (filters, combiners)
  // A per-sample parameter's rows. Call it on run()'s thread, before the row loop (not from the rows).
  RowField field(FieldHandle h) const;
  std::uint64_t seed() const { return ctx_.seed; }
  RowRunner& rows() const { return ctx_.rows; }
  const TerrainSettings& terrain() const { return ctx_.terrain; }

  // Where the maps lie in the world (NodeRunContext::window): sample (x, y) of a map is world sample
  // (worldX(x), worldY(y)); spacing() metres apart.
  int width() const { return out_[0]->width(); }
  int rowCount() const { return out_[0]->height(); }
  int worldX(int x) const { return window_.originX + x; }
  int worldY(int y) const { return window_.originY + y; }
  const WorldExtent& window() const { return window_; }
  double spacing() const { return out_[0]->spacingMetres(); }
  // The primary input's minimum and maximum over the whole world (a Reach::Range type: on a tile, the world's
  // from the coarse pass; else the input's own).
  Result<std::pair<float, float>> inputRange() const;

  // fn(y) for every row, rows in parallel blocks; Error::cancelled() when cancelled.
  template <class F>
  Status forEachRow(F&& fn) const {
    if (!ctx_.rows.forRows(rowCount(), [&](int y0, int y1) {
          for (int y = y0; y < y1; ++y) fn(y);
        }))
      return Error::cancelled();
    return {};
  }

 private:
  const NodeRunContext& ctx_;
  std::span<Heightmap* const> out_;
  WorldExtent window_;  // ctx.window; a run outside the evaluator (a test's): the height map's own
  mutable std::vector<std::vector<float>> constants_;  // the shared rows of undriven fields, by schema index
};

class NodeTypeBuilder {
 public:
  using RunFn = std::function<Status(const NodeRun&)>;
  using ReachFn = std::function<int(const NodeValues&, double spacingMetres)>;

  NodeTypeBuilder(std::string_view type, std::string_view label, NodeCategory category, std::string_view help);
  ~NodeTypeBuilder();

  // Parameters, in the order they appear in the editor and in files. Strings must outlive the type (literals).
  ParamHandle<double> param(std::string_view key, std::string_view label, double min, double max, double def,
                            std::string_view unit, std::string_view help);
  FieldHandle field(std::string_view key, std::string_view label, double min, double max, double def,
                    std::string_view unit, std::string_view help);
  ParamHandle<int> intParam(std::string_view key, std::string_view label, int min, int max, int def,
                            std::string_view help);
  ParamHandle<bool> boolParam(std::string_view key, std::string_view label, bool def, std::string_view help);
  template <class E = int>
  ParamHandle<E> enumParam(std::string_view key, std::string_view label, std::vector<std::string_view> choices,
                           int def, std::string_view help) {
    return ParamHandle<E>{add(orogen::enumParam(key, label, std::move(choices), def, help))};
  }
  ParamHandle<std::string> textParam(std::string_view key, std::string_view label, std::string_view help);
  ParamHandle<std::string> fileParam(std::string_view key, std::string_view label, std::string_view help);
  void seed();  // the `seed` parameter: NodeRun::seed() mixes it with the document's seed
  // Any ParamSpec (a shared one such as fractal_node.hpp's): a typed handle of the caller's choosing.
  template <class T>
  ParamHandle<T> spec(ParamSpec s) {
    return ParamHandle<T>{add(std::move(s))};
  }
  FieldHandle fieldSpec(ParamSpec s);  // a shared float spec, read per sample

  // Inputs beyond the category's (input / input2 / mask), and output ports beyond `height`.
  InputHandle input(InputSpec spec);
  InputHandle primaryInput() const;  // the category's `input` (every type has one)
  PortHandle port(std::string_view name, std::string_view label, std::string_view help);

  void notes(std::string_view markdown);
  // Reach (see Reach). Radius and Global types give how many samples away an output depends on its inputs.
  void reach(Reach r, ReachFn samples = {});
  void scratch(double bytesPerSample);  // memory run() needs besides its outputs (NodeType::scratchBytesPerSample)
  // Where the values change it: `bytesPerSample` at the defaults, `fn` for a node's own values.
  using ScratchFn = std::function<double(const NodeValues&)>;
  void scratch(double bytesPerSample, ScratchFn fn);
  // Memory of a fixed size run() holds at its peak (NodeType::fixedScratchBytes): an image it loads.
  using FixedScratchFn = std::function<std::uint64_t(const NodeValues&, std::string_view baseDir)>;
  void fixedScratch(FixedScratchFn fn);
  void usesSeaLevel();
  void needsZeroedOutputs();
  void untileable(std::string_view why);
  void run(RunFn fn);

  // The type. Throws std::logic_error for a declaration error (duplicate key, no run function, a field that
  // is not a float, a Radius reach without its function), naming the type: NodeRegistry builds every type at
  // start-up, so such a mistake fails every test.
  std::unique_ptr<const NodeType> build();

 private:
  int add(ParamSpec spec);
  struct Decl;
  std::unique_ptr<Decl> d_;
};

}  // namespace orogen
