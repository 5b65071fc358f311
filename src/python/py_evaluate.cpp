// Document.evaluate() and Result. The core evaluates on a thread of its own while the calling thread, the GIL
// released, waits in steps of 10 ms: between steps it takes the GIL to call PyErr_CheckSignals() (Ctrl+C
// cancels through the core's CancelToken) and the progress callback. The heights in metres are one map of the
// core's, filled from the normalised result by a row-parallel pass, and handed to NumPy without a copy.
#include <pybind11/stl.h>

#include <chrono>
#include <future>
#include <mutex>
#include <thread>

#include "core/materials/materials.hpp"
#include "core/parallel.hpp"
#include "core/terrain_size.hpp"
#include "py_common.hpp"
#include "tasks/memory_check.hpp"

namespace orogen::python {
namespace {

// The map in metres: float(double(v) * maxHeight), the exports' own conversion (io/export.cpp), so the array
// equals a float TIFF's or EXR's samples.
std::shared_ptr<const Heightmap> inMetres(const Heightmap& map, RowRunner& rows) {
  auto out = std::make_shared<Heightmap>(map.width(), map.height(), map.extent(), Heightmap::Uninitialised{});
  const double mh = map.extent().maxHeightMetres;
  rows.forRows(map.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* src = map.row(y);
      float* dst = out->row(y);
      for (int x = 0; x < map.width(); ++x) dst[x] = float(double(src[x]) * mh);
    }
  });
  return out;
}

}  // namespace

void applySize(Document& doc, const py::object& size) {
  if (size.is_none()) return;
  static const std::string kTakes = "N, (width, height), \"WxH\" or an engine preset";
  std::string text;
  if (py::isinstance<py::str>(size)) text = size.cast<std::string>();
  else if (py::isinstance<py::tuple>(size) || py::isinstance<py::list>(size)) {
    const py::sequence wh = py::reinterpret_borrow<py::sequence>(size);
    if (wh.size() != 2) throw py::value_error("size: expected " + kTakes);
    text = std::to_string(intArg(wh[0], "size", "whole numbers (width, height)")) + "x" +
           std::to_string(intArg(wh[1], "size", "whole numbers (width, height)"));
  } else {
    text = std::to_string(intArg(size, "size", kTakes));
  }
  auto s = parseTerrainSize(text);
  if (!s) throw py::value_error("--size " + s.error().message());
  doc.terrain.width = s->width;
  doc.terrain.height = s->height;
}

void applySeed(Document& doc, const py::object& seed) {
  if (seed.is_none()) return;
  const std::string text = py::str(seed).cast<std::string>();
  long long v = -1;
  if (PyBool_Check(seed.ptr()) || !PyIndex_Check(seed.ptr()) || (v = intArg(seed, "seed", "")) < 0 || v > 4294967295LL)
    throw py::value_error("--seed " + text + ": must be a whole number between 0 and 4294967295");
  doc.terrain.seed = std::uint32_t(v);
}

namespace {

// outputs=: one text or a list (tuple) of texts.
std::vector<std::string> outputTexts(const py::object& outputs) {
  static const std::string kTakes = "\"NODE:PORT\" or a list of them";
  if (py::isinstance<py::str>(outputs)) return {outputs.cast<std::string>()};
  if (!py::isinstance<py::tuple>(outputs) && !py::isinstance<py::list>(outputs)) typeError(outputs, "outputs", kTakes);
  std::vector<std::string> texts;
  for (const py::handle& v : outputs) {
    if (!py::isinstance<py::str>(v)) typeError(v, "outputs", kTakes);
    texts.push_back(v.cast<std::string>());
  }
  return texts;
}

TileRect windowOf(const Document& doc, const py::object& window) {
  if (window.is_none()) return {};
  static const std::string kTakes = "(x0, y0, width, height) in samples";
  if (!py::isinstance<py::tuple>(window) && !py::isinstance<py::list>(window)) typeError(window, "window", kTakes);
  std::vector<long long> w;
  for (const py::handle& v : window) w.push_back(intArg(v, "window", kTakes));
  const long long W = doc.terrain.width, H = doc.terrain.height;
  if (w.size() != 4 || w[0] < 0 || w[1] < 0 || w[2] < kMinSize || w[3] < kMinSize || w[0] > W - w[2] || w[1] > H - w[3])
    throw py::value_error("window: expected (x0, y0, width, height) in samples, at least 2 x 2, inside the " +
                          std::to_string(W) + "x" + std::to_string(H) + " world");
  return {int(w[0]), int(w[1]), int(w[2]), int(w[3])};
}

PyResult evaluateDocument(const PyDocument& d, const py::object& size, const py::object& seed, int threads,
                          const py::object& outputs, const py::object& window, const py::object& progress) {
  PyResult out;
  out.document = d;
  Document& doc = out.document.doc;
  applySize(doc, size);
  applySeed(doc, seed);
  if (threads < 0 || threads > kMaxThreads)
    throw py::value_error("--threads " + std::to_string(threads) + ": must be between 0 (all cores) and " +
                          std::to_string(kMaxThreads));
  EvalOptions eo;
  eo.threads = threads;
  out.threads = threads;
  eo.window = windowOf(doc, window);
  if (eo.window.width > 0) out.window = eo.window;
  if (!outputs.is_none())
    for (const std::string& text : outputTexts(outputs)) {
      auto ref = doc.findOutput(text);
      if (!ref) throw py::value_error("outputs: " + text + ": " + ref.error().message());
      if (!doc.findNode(ref->node)->enabled) throw py::value_error("outputs: " + text + ": node '" + ref->node + "' is disabled");
      out.outputNames.push_back(text);
      eo.outputs.push_back(*ref);
    }
  const std::size_t firstMask = eo.outputs.size();
  for (PortRef& m : materialMaskOutputs(doc)) eo.outputs.push_back(std::move(m));

  // As the CLI: refuse work that does not fit (RuntimeError with its text) rather than fail midway or wake the
  // OOM killer. 4 bytes a sample on top: the heights in metres, a map of their own.
  check(tasks::checkMemory(doc, eo, 4.0));
  CancelToken cancel;
  Progress state;
  eo.cancel = &cancel;
  if (!progress.is_none()) {
    eo.progress = [&state](float f) {
      std::lock_guard lock(state.mutex);
      state.fraction = f;
      state.changed = true;
    };
    eo.nodeStarted = [&state](const Node& n) {
      std::lock_guard lock(state.mutex);
      state.node = n.id;
      state.changed = true;
    };
  }
  auto work = [&]() -> Status {
    const auto t0 = std::chrono::steady_clock::now();
    auto r = evaluate(doc, eo);
    out.evaluateMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!r) return std::move(r).error();
    out.result = std::move(*r);
    RowRunner rows(threads, &cancel);
    out.metres = inMetres(*out.result.heightmap, rows);
    for (std::size_t i = 0; i < firstMask; ++i) {
      const std::shared_ptr<const Heightmap>& map = out.result.outputs[i];
      const PortRef& ref = eo.outputs[i];
      if (map == out.result.heightmap) out.outputMaps.push_back(out.metres);
      else if (ref.port.empty() || ref.port == kHeightPort) out.outputMaps.push_back(inMetres(*map, rows));
      else out.outputMaps.push_back(map);
    }
    out.firstMask = firstMask;  // the colour is computed on first use (Result.colour)
    if (rows.cancelled()) return Error::cancelled();
    return {};
  };
  check(runCancellable(work, cancel, state, progress));
  if (!progress.is_none()) progress(1.0f, std::string());
  return out;
}

// The material layers' albedo, computed on first use (not part of evaluate()'s time, as the CLI's
// evaluate_ms does not count it) with the GIL released, then kept.
py::object colourArray(PyResult& r) {
  const Document& doc = r.document.doc;
  if (doc.materials.empty()) return py::none();
  if (!r.colour) {  // checked and assigned under the GIL: two threads may compute it, one result is kept
    std::shared_ptr<const std::vector<float>> colour;
    {
      py::gil_scoped_release release;
      const std::vector<const Heightmap*> masks = layerMasks(doc, r.result.outputs, r.firstMask);
      colour = std::make_shared<const std::vector<float>>(
          materialAlbedo(doc.materials, doc.terrain, *r.result.heightmap, masks, r.threads));
    }
    if (!r.colour) r.colour = std::move(colour);
  }
  auto* holder = new std::shared_ptr<const std::vector<float>>(r.colour);
  py::capsule base(holder, [](void* p) { delete static_cast<std::shared_ptr<const std::vector<float>>*>(p); });
  const py::ssize_t h = r.metres->height(), w = r.metres->width(), f = sizeof(float);
  py::array a(py::dtype::of<float>(), {h, w, py::ssize_t(3)}, {f * 3 * w, f * 3, f}, r.colour->data(), base);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

}  // namespace

void defineEvaluate(py::module_& m) {
  py::class_<PyResult, std::shared_ptr<PyResult>>(m, "Result",
                                                  "An evaluated terrain; its arrays share memory with the core's maps.")
      .def_property_readonly("heights", [](const PyResult& r) { return heightArray(r.metres); },
                             "H x W float32 heights in metres (read-only, no copy).")
      .def_property_readonly("metres_per_pixel", [](const PyResult& r) { return r.metres->spacingMetres(); })
      .def_property_readonly("world_size", [](const PyResult& r) {
        return std::pair(r.metres->widthMetres(), r.metres->depthMetres());
      }, "(x, y) extent in metres of the map (a window's own).")
      .def_property_readonly("max_height", [](const PyResult& r) { return r.metres->extent().maxHeightMetres; })
      .def_property_readonly("width", [](const PyResult& r) { return r.metres->width(); })
      .def_property_readonly("height", [](const PyResult& r) { return r.metres->height(); })
      .def_property_readonly("outputs", [](const PyResult& r) {
        py::dict d;
        for (std::size_t i = 0; i < r.outputNames.size(); ++i) d[py::str(r.outputNames[i])] = heightArray(r.outputMaps[i]);
        return d;
      }, "The outputs asked of evaluate(), by the text given: masks as the port defines them, height ports in metres.")
      .def_property_readonly("colour", &colourArray, "H x W x 3 float32 linear RGB of the material layers, or None.")
      .def_property_readonly("content_key", [](const PyResult& r) { return r.result.contentKey; })
      .def_property_readonly("evaluate_ms", [](const PyResult& r) { return r.evaluateMs; })
      .def_property_readonly("window", [](const PyResult& r) -> py::object {
        if (!r.window) return py::none();
        return py::make_tuple(r.window->x0, r.window->y0, r.window->width, r.window->height);
      })
      .def_property_readonly("document", [](const PyResult& r) { return r.document; })
      .def("__repr__", [](const PyResult& r) {
        return "<orogen.Result " + std::to_string(r.metres->width()) + "x" + std::to_string(r.metres->height()) + ">";
      });

  py::object cls = m.attr("Document");
  cls.attr("evaluate") = py::cpp_function(
      [](const PyDocument& d, const py::object& size, const py::object& seed, int threads, const py::object& outputs,
         const py::object& window, const py::object& progress) {
        return std::make_shared<PyResult>(evaluateDocument(d, size, seed, threads, outputs, window, progress));
      },
      py::name("evaluate"), py::is_method(cls), py::arg("size") = py::none(), py::arg("seed") = py::none(),
      py::arg("threads") = 0, py::arg("outputs") = py::none(), py::arg("window") = py::none(),
      py::arg("progress") = py::none(),
      R"doc(Evaluates the terrain and returns a Result (heights in metres as a NumPy float32 array, no copy).

size: samples on a side (1025), (width, height), "WxH" or an engine preset ("unreal-2017"); None: the
document's. seed: the global seed (0..4294967295); None: the document's. threads: worker threads (0: all
cores). outputs: further ports for Result.outputs ("NODE:PORT", "NODE", "outputs.NAME"). window:
(x0, y0, width, height) in samples of the world, to evaluate a part of it. progress: progress(fraction,
node) called on this thread while the core works.

The GIL is released while the core works; Ctrl+C (KeyboardInterrupt) cancels it within 100 ms.
ValueError for a bad argument (the CLI's message), RuntimeError for an evaluation error.)doc");
}

}  // namespace orogen::python
