// The Python module `orogen` (pybind11): what its files share. module.cpp declares the module,
// py_document.cpp the Document, Node, Param and Link classes, py_evaluate.cpp evaluate() and Result,
// py_tasks.cpp export(), analyze(), compare() and render(). Contracts: arrays handed to Python share memory
// with the core's maps (no copy, the array's base a capsule that holds the map); errors become ValueError
// (Error::Kind::Usage) or RuntimeError, with the message the CLI prints after "error: ".
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <chrono>
#include <future>
#include <memory>
#include <mutex>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/document.hpp"
#include "core/error.hpp"
#include "core/evaluator.hpp"
#include "core/heightmap.hpp"
#include "core/parallel.hpp"
#include "core/view_settings.hpp"

namespace orogen::python {
namespace py = pybind11;

// Throws the Python exception for `e`: ValueError for usage errors, KeyboardInterrupt for a cancel,
// RuntimeError otherwise; the text is e.describe().
[[noreturn]] void raise(const Error& e);
// The value of `r`, or raise(r.error()).
template <class T>
T take(Result<T> r) {
  if (!r) raise(r.error());
  return std::move(r).value();
}
inline void check(const Status& st) {
  if (!st) raise(st.error());
}

// Arguments of the wrong Python type: TypeError "NAME: expected TAKES, not TYPE" instead of pybind's
// "Unable to cast Python instance". intArg takes an int or NumPy integer (not bool); one beyond the range of
// long long saturates, so the caller's range check names the allowed range. realArg takes an int, float or
// NumPy number (not bool or str).
[[noreturn]] void typeError(const py::handle& value, const std::string& name, const std::string& takes);
long long intArg(const py::handle& value, const std::string& name, const std::string& takes);
double realArg(const py::handle& value, const std::string& name, const std::string& takes);

// A document as Python holds it: the core's Document, the project's view settings, and the arrays it was
// given through set_image() (their keys in the in-memory image registry, dropped with the document).
struct PyDocument {
  Document doc;
  std::optional<ViewSettings> view;
  std::vector<std::shared_ptr<const std::string>> arrays;  // keeps the registry's entries alive
  std::string source;  // "preset alpine" or the project's path (analyze()'s "source")
};

// A read-only H x W float32 array over `map`'s samples (no copy); the array keeps the map alive.
py::array heightArray(std::shared_ptr<const Heightmap> map);
// The core map behind an array made by heightArray(), or null.
const Heightmap* mapOf(const py::handle& array);

// An H x W array of metres (any real dtype, C-contiguous or not) as a Heightmap of normalised heights:
// maxHeightMetres `maxHeight` (<= 0: the array's largest |height|, at least 1e-6), spacing
// `metresPerPixel`. ValueError naming `what` for arrays that are not 2-D, too small, too large or not finite.
Heightmap mapFromArray(const py::handle& array, double metresPerPixel, double maxHeight, const char* what);

// The Result of evaluate(): the core's result (normalised, for exports and analyses that equal the CLI's)
// and the arrays handed to Python.
struct PyResult {
  EvalResult result;
  PyDocument document;                    // as evaluated (size and seed applied)
  std::shared_ptr<const Heightmap> metres;  // the heights in metres (float(double(v) * maxHeight), as exports)
  std::vector<std::string> outputNames;   // the texts given to evaluate(outputs=...)
  std::vector<std::shared_ptr<const Heightmap>> outputMaps;  // their maps (height ports in metres)
  std::shared_ptr<const std::vector<float>> colour;  // 3 floats per sample; null until Result.colour is read
  std::size_t firstMask = 0;  // where the layers' masks start in result.outputs
  int threads = 0;
  std::optional<TileRect> window;
  double evaluateMs = 0.0;
};

// --size and --seed of evaluate() and render(), with the CLI's messages: size N, (W, H), "WxH" or an
// engine preset; seed 0..4294967295. None leaves the document's.
void applySize(Document& doc, const py::object& size);
void applySeed(Document& doc, const py::object& seed);

// What the worker thread reports to the waiting one.
struct Progress {
  std::mutex mutex;
  float fraction = 0.0f;
  std::string node;
  bool changed = false;
};

// Runs `work` on one of the module's worker threads: an idle one, or a new one when every worker is busy
// (threads are kept: a new thread per evaluation costs resident memory over thousands of calls); then `done`
// on it, once the thread counts as idle again (where the caller is told the work finished).
void runOnWorker(std::function<void()> work, std::function<void()> done);

// Runs `work` on a worker thread with the GIL released, polling signals and reporting progress every
// 10 ms on this thread. A KeyboardInterrupt (or an exception from the callback) cancels the work through
// `cancel`, waits for it to stop, and is raised.
template <class Work>
auto runCancellable(Work work, CancelToken& cancel, Progress& progress, const py::object& callback) {
  using R = decltype(work());
  auto task = std::make_shared<std::packaged_task<R()>>(std::move(work));
  std::future<R> result = task->get_future();
  auto finished = std::make_shared<std::promise<void>>();
  std::future<void> done = finished->get_future();
  runOnWorker([task] { (*task)(); }, [finished] { finished->set_value(); });
  std::optional<py::error_already_set> raised;
  for (;;) {
    std::future_status status;
    {
      py::gil_scoped_release release;
      status = done.wait_for(std::chrono::milliseconds(10));
    }
    if (status == std::future_status::ready) break;
    if (raised) continue;  // cancelled: wait for the core to stop
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!callback.is_none()) {
        float f;
        std::string node;
        bool changed;
        {
          std::lock_guard lock(progress.mutex);
          f = progress.fraction;
          node = progress.node;
          changed = progress.changed;
          progress.changed = false;
        }
        if (changed) callback(f, node);
      }
    } catch (py::error_already_set& e) {
      raised.emplace(std::move(e));
      cancel.cancel();
    }
  }
  if (raised) throw std::move(*raised);
  done.get();
  return result.get();
}

void defineDocument(py::module_& m);  // py_document.cpp
void defineEvaluate(py::module_& m);  // py_evaluate.cpp
void defineTasks(py::module_& m);     // py_tasks.cpp
// Registers the image loader that serves set_image()'s arrays before files (once, at import).
void registerArrayImages();
// Stores `map` (heights in metres, extent maxHeightMetres 1) under a new key "python-array:ID"; the entry
// lives while the returned key does.
std::shared_ptr<const std::string> storeArrayImage(Heightmap map);

}  // namespace orogen::python
