// The module itself: errors, arrays over core maps, the in-memory image registry, and PYBIND11_MODULE.
#include <pybind11/stl.h>

#include <cmath>
#include <condition_variable>
#include <deque>
#include <limits>
#include <thread>
#include <pthread.h>
#include <map>
#include <mutex>
#include <string_view>

#include "core/image_source.hpp"
#include "core/terrain_size.hpp"
#include "io/image_import.hpp"
#include "py_common.hpp"

namespace orogen::python {

void raise(const Error& e) {
  if (e.isCancelled()) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  if (e.kind() == Error::Kind::Usage) throw py::value_error(e.describe());
  throw std::runtime_error(e.describe());
}

void typeError(const py::handle& value, const std::string& name, const std::string& takes) {
  throw py::type_error(name + ": expected " + takes + ", not " + std::string(Py_TYPE(value.ptr())->tp_name));
}

long long intArg(const py::handle& value, const std::string& name, const std::string& takes) {
  if (PyBool_Check(value.ptr()) || !PyIndex_Check(value.ptr())) typeError(value, name, takes);
  const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
  if (!index) throw py::error_already_set();
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (overflow) return overflow > 0 ? std::numeric_limits<long long>::max() : std::numeric_limits<long long>::min();
  return v;
}

double realArg(const py::handle& value, const std::string& name, const std::string& takes) {
  PyObject* o = value.ptr();
  const bool number = PyFloat_Check(o) || PyIndex_Check(o) || (Py_TYPE(o)->tp_as_number && Py_TYPE(o)->tp_as_number->nb_float);
  if (PyBool_Check(o) || PyUnicode_Check(o) || PyBytes_Check(o) || !number) typeError(value, name, takes);
  const double v = PyFloat_AsDouble(o);  // an int too large for a double: OverflowError
  if (v == -1.0 && PyErr_Occurred()) throw py::error_already_set();
  return v;
}

namespace {
struct MapHolder {
  std::shared_ptr<const Heightmap> map;
};
constexpr const char* kCapsuleName = "orogen.map";
}  // namespace

py::array heightArray(std::shared_ptr<const Heightmap> map) {
  const Heightmap* raw = map.get();
  auto* holder = new MapHolder{std::move(map)};
  py::capsule base(holder, kCapsuleName, [](PyObject* cap) {
    delete static_cast<MapHolder*>(PyCapsule_GetPointer(cap, kCapsuleName));
  });
  const py::ssize_t h = raw->height(), w = raw->width();
  py::array a(py::dtype::of<float>(), {h, w}, {py::ssize_t(sizeof(float)) * w, py::ssize_t(sizeof(float))},
              raw->data().data(), base);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

const Heightmap* mapOf(const py::handle& array) {
  if (!py::isinstance<py::array>(array)) return nullptr;
  PyObject* base = py::detail::array_proxy(array.ptr())->base;
  if (!base || !PyCapsule_CheckExact(base) || std::string_view(PyCapsule_GetName(base) ? PyCapsule_GetName(base) : "") != kCapsuleName)
    return nullptr;
  return static_cast<MapHolder*>(PyCapsule_GetPointer(base, kCapsuleName))->map.get();
}

Heightmap mapFromArray(const py::handle& obj, double metresPerPixel, double maxHeight, const char* what) {
  const auto arr = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!arr) throw py::value_error(std::string(what) + ": expected an array of numbers");
  if (arr.ndim() != 2)
    throw py::value_error(std::string(what) + ": expected a 2-D array (rows, columns), not " +
                          std::to_string(arr.ndim()) + "-D");
  const py::ssize_t h = arr.shape(0), w = arr.shape(1);
  if (h < kMinSize || w < kMinSize || h > kMaxSize || w > kMaxSize)
    throw py::value_error(std::string(what) + ": " + std::to_string(w) + "x" + std::to_string(h) +
                          ": each side must be between " + std::to_string(kMinSize) + " and " + std::to_string(kMaxSize));
  if (!(metresPerPixel > 0.0) || metresPerPixel > 1e6)
    throw py::value_error("metres_per_pixel " + py::str(py::float_(metresPerPixel)).cast<std::string>() +
                          ": must be above 0 and at most 1000000");
  const double* src = arr.data();
  const std::size_t n = std::size_t(w) * std::size_t(h);
  double top = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(src[i]))
      throw py::value_error(std::string(what) + ": sample (" + std::to_string(i % std::size_t(w)) + ", " +
                            std::to_string(i / std::size_t(w)) + ") is not finite");
    top = std::max(top, std::abs(src[i]));
  }
  const double unit = maxHeight > 0.0 ? maxHeight : std::max(top, 1e-6);
  Heightmap map(int(w), int(h), {metresPerPixel * double(w - 1), unit});
  float* dst = map.data().data();
  for (std::size_t i = 0; i < n; ++i) dst[i] = float(src[i] / unit);
  return map;
}

// ---- the worker threads ----------------------------------------------------------------------------------
namespace {
struct Workers {
  struct Job {
    std::function<void()> work, done;
  };
  std::mutex mutex;
  std::condition_variable wake;
  std::deque<Job> jobs;
  std::size_t idle = 0;

  void loop() {
    std::unique_lock lock(mutex);
    ++idle;
    for (;;) {
      wake.wait(lock, [&] { return !jobs.empty(); });
      --idle;
      Job job = std::move(jobs.front());
      jobs.pop_front();
      lock.unlock();
      job.work();
      lock.lock();
      // Idle again before the caller learns the job is done: its next job then finds this thread, instead of
      // starting one more (under load the caller often came back first, and threads piled up: +5 MiB over
      // 500 evaluations).
      ++idle;
      lock.unlock();
      job.done();
      lock.lock();
    }
  }
};
// Never destroyed: its threads wait in it until the process ends. A child made by fork() has none of those
// threads, and the mutex may have been held by one of them: the child handler below abandons the inherited
// state (its idle count would send jobs to threads that do not exist there, a hang) for a new, empty one.
Workers* gWorkers = nullptr;
std::once_flag gWorkersOnce;
Workers& workers() {
  std::call_once(gWorkersOnce, [] {
    gWorkers = new Workers;
    pthread_atfork(nullptr, nullptr, [] { gWorkers = new Workers; });  // the old one leaks: a few bytes
  });
  return *gWorkers;
}
}  // namespace

void runOnWorker(std::function<void()> work, std::function<void()> done) {
  Workers& w = workers();
  std::lock_guard lock(w.mutex);
  w.jobs.push_back({std::move(work), std::move(done)});
  if (w.jobs.size() > w.idle) std::thread([&w] { w.loop(); }).detach();
  else w.wake.notify_one();
}

// ---- set_image()'s arrays --------------------------------------------------------------------------------
namespace {
constexpr std::string_view kArrayPrefix = "python-array:";
struct ArrayImages {
  std::mutex mutex;
  std::map<std::string, std::pair<std::weak_ptr<const std::string>, std::shared_ptr<const Heightmap>>> maps;
  std::uint64_t next = 1;
};
ArrayImages& arrayImages() {
  static ArrayImages* images = new ArrayImages;  // never destroyed: loaders may run at interpreter exit
  return *images;
}
}  // namespace

std::shared_ptr<const std::string> storeArrayImage(Heightmap map) {
  ArrayImages& a = arrayImages();
  std::lock_guard lock(a.mutex);
  for (auto it = a.maps.begin(); it != a.maps.end();)  // drop the entries of documents that are gone
    it = it->second.first.expired() ? a.maps.erase(it) : std::next(it);
  auto key = std::make_shared<const std::string>(std::string(kArrayPrefix) + std::to_string(a.next++));
  a.maps[*key] = {key, std::make_shared<const Heightmap>(std::move(map))};
  return key;
}

void registerArrayImages() {
  // fork() while another thread holds the registry's lock would leave it locked in the child for good.
  pthread_atfork([] { arrayImages().mutex.lock(); }, [] { arrayImages().mutex.unlock(); },
                 [] { arrayImages().mutex.unlock(); });
  io::registerImageLoader();
  ImageLoader files = imageLoader();
  setImageLoader([files](const ImageLoadRequest& req) -> Result<Heightmap> {
    if (std::string_view(req.path).substr(0, kArrayPrefix.size()) != kArrayPrefix) return files(req);
    ArrayImages& a = arrayImages();
    std::lock_guard lock(a.mutex);
    auto it = a.maps.find(req.path);
    if (it == a.maps.end() || it->second.first.expired())
      return Error::usage(req.path + ": this array was given to another document (set_image() again)");
    return *it->second.second;
  });
}

}  // namespace orogen::python

PYBIND11_MODULE(orogen, m) {
  using namespace orogen::python;
  m.doc() = "Orogen terrains from Python: documents, evaluation to NumPy arrays (metres), exports, analysis, "
            "comparison and headless rendering. See docs/python.md.";
  m.attr("__version__") = OROGEN_VERSION;
  registerArrayImages();
  defineDocument(m);
  defineEvaluate(m);
  defineTasks(m);
  m.def(
      "_map_address",
      [](const py::handle& a) -> std::uintptr_t {
        const orogen::Heightmap* map = mapOf(a);
        return map ? reinterpret_cast<std::uintptr_t>(map->data().data()) : 0;
      },
      py::arg("array"), "Tests: the address of the core map an array from Result shares memory with (0 for other arrays).");
}
