// orogen.export(), analyze(), compare() and render(): the CLI's work through src/tasks (the same JSON, the same
// export options and checks, the same render request) on Results or NumPy arrays.
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/analysis/geomorphometry.hpp"
#include "core/analysis/realism.hpp"
#include "core/compare/compare.hpp"
#include "core/terrain_size.hpp"
#include "io/export.hpp"
#include "py_common.hpp"
#include "tasks/analysis_json.hpp"
#include "tasks/compare_json.hpp"
#include "tasks/export_options.hpp"
#include "tasks/memory_check.hpp"

#if defined(OROGEN_HAVE_RENDER)
#include "render/context.hpp"
#include "render/vk_check.hpp"
#include "tasks/render_document.hpp"
#endif

namespace orogen::python {
namespace {

py::object toPython(const nlohmann::ordered_json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

const PyResult* resultOf(const py::handle& h) {
  return py::isinstance<PyResult>(h) ? h.cast<const PyResult*>() : nullptr;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Runs `work` (a Status) cancellably with the GIL released (Ctrl+C cancels through `cancel`).
template <class Work>
void runChecked(Work work, CancelToken& cancel) {
  Progress progress;
  check(runCancellable(std::move(work), cancel, progress, py::none()));
}

py::dict exportHeights(const py::handle& heights, const std::string& path, const py::object& bits,
                       const std::string& normalise, bool flipY, bool bigEndian, int meshResolution, double meshError,
                       int pngCompression, bool sidecar, const py::object& metresPerPixel, const py::object& maxHeight) {
  const io::ExportFormat format = take(io::exportFormatFor(path));
  const long long bitsArg = bits.is_none() ? 0 : intArg(bits, "bits", "8, 16, 32 or None (the format's default)");
  const int b = int(std::clamp<long long>(bitsArg, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
  check(tasks::checkExportFormatOptions(format, b, bigEndian, meshError));
  check(tasks::checkExportValues(pngCompression, meshError, meshResolution));
  const io::Normalisation mode = take(tasks::parseNormalisation(normalise));
  std::shared_ptr<const Heightmap> map;
  io::HeightExportOptions opt;
  if (const PyResult* r = resultOf(heights)) {
    if (!metresPerPixel.is_none() || !maxHeight.is_none())
      throw py::value_error("export(): a Result carries its metres_per_pixel and max_height: give them for arrays only");
    if (r->window)  // its sidecar would record the whole world's document and size (`orogen verify` rejects it)
      throw py::value_error("export(): a Result evaluated with window= cannot be exported with a sidecar: use "
                            "`orogen generate --tiles` for tiles, or export(np.asarray(r.heights), path, "
                            "metres_per_pixel=r.metres_per_pixel)");
    map = r->result.heightmap;
    const PyDocument& d = r->document;
    opt = tasks::documentExportOptions(d.doc, d.view ? &*d.view : nullptr, OROGEN_VERSION, sidecar);
  } else {
    if (metresPerPixel.is_none())
      throw py::value_error("export(): give metres_per_pixel with an array (a Result carries its own)");
    const double mpp = realArg(metresPerPixel, "metres_per_pixel", "a number of metres");
    const double top = maxHeight.is_none() ? 0.0 : realArg(maxHeight, "max_height", "a number of metres or None");
    if (!maxHeight.is_none() && !(top >= kMinMaxHeightMetres && top <= kMaxMaxHeightMetres))
      throw py::value_error("max_height " + number(top) + ": must be between 0.01 and 100000 metres");
    map = std::make_shared<const Heightmap>(mapFromArray(heights, mpp, top, "export()"));
    opt.sidecar = sidecar;
  }
  opt.bits = b;
  opt.normalisation = mode;
  opt.flipY = flipY;
  opt.bigEndian = bigEndian;
  opt.meshResolution = meshResolution;
  opt.meshErrorMetres = meshError;
  opt.pngCompression = pngCompression;
  io::ExportResult written;
  CancelToken cancel;
  runChecked([&]() -> Status {
    RowRunner rows(0, &cancel);
    auto r = io::exportHeightmap(*map, path, opt, &rows);
    if (!r) return std::move(r).error();
    written = std::move(*r);
    return {};
  }, cancel);
  py::dict out;
  out["path"] = path;
  out["sidecar"] = written.sidecar.empty() ? py::object(py::none()) : py::object(py::str(written.sidecar.string()));
  out["warnings"] = written.warnings;
  return out;
}

// A terrain for analyze() and compare(): a Result's normalised map with its document's extent, or an array.
struct Terrain {
  std::shared_ptr<const Heightmap> map;
  const PyResult* result = nullptr;
};

Terrain terrainOf(const py::handle& h, double metresPerPixel, const char* what) {
  Terrain t;
  if ((t.result = resultOf(h))) {
    auto copy = std::make_shared<Heightmap>(*t.result->result.heightmap);
    if (!t.result->window) copy->setExtent(t.result->document.doc.terrain.extent());  // as `orogen analyze` does
    t.map = std::move(copy);
    return t;
  }
  t.map = std::make_shared<const Heightmap>(mapFromArray(h, metresPerPixel, 0.0, what));
  return t;
}

py::object analyzeHeights(const py::handle& heights, const py::object& metresPerPixel, const py::object& reference, int threads) {
  if (threads < 0 || threads > kMaxThreads)
    throw py::value_error("--threads " + std::to_string(threads) + ": must be between 0 (all cores) and " + std::to_string(kMaxThreads));
  if (!resultOf(heights) && metresPerPixel.is_none())
    throw py::value_error("analyze(): give metres_per_pixel with an array (a Result carries its own)");
  const double mpp = metresPerPixel.is_none() ? 1.0 : realArg(metresPerPixel, "metres_per_pixel", "a number of metres");
  const Terrain t = terrainOf(heights, mpp, "analyze()");
  std::optional<Terrain> ref;
  if (!reference.is_none()) ref = terrainOf(reference, t.map->spacingMetres(), "analyze(reference=...)");
  tasks::AnalysisSource src;
  src.source = t.result ? t.result->document.source : "array";
  src.unitsFrom = t.result ? "document" : "arguments";
  if (ref) src.referenceSource = ref->result ? ref->result->document.source : "array";
  std::optional<Document> doc;
  if (t.result) doc = t.result->document.doc;
  analysis::TerrainReport report;
  double corr = std::numeric_limits<double>::quiet_NaN();
  CancelToken cancel;
  runChecked([&]() -> Status {
    RowRunner rows(threads, &cancel);
    auto r = analysis::analyzeTerrain(*t.map, rows);
    if (!r) return std::move(r).error();
    report = std::move(*r);
    if (ref) {
      auto c = analysis::lowpassCorrelation(*t.map, *ref->map, rows);
      if (!c) return std::move(c).error();
      corr = *c;
    }
    return {};
  }, cancel);
  return toPython(tasks::analysisJson(report, *t.map, tasks::thetaSource(doc), corr, src));
}

py::object compareHeights(const py::handle& a, const py::handle& b) {
  const PyResult* ra = resultOf(a);
  const PyResult* rb = resultOf(b);
  std::shared_ptr<const Heightmap> ma, mb;
  double maxHeight = 1.0;
  if (ra && rb) {  // as `orogen compare`: the normalised maps of comparable terrains
    check(compare::checkComparable(ra->document.doc.terrain, rb->document.doc.terrain));
    ma = ra->result.heightmap;
    mb = rb->result.heightmap;
    maxHeight = ra->document.doc.terrain.maxHeightMetres;
  } else {  // arrays of metres (a Result's heights): one unit for both
    const py::object ha = ra ? py::object(heightArray(ra->metres)) : py::reinterpret_borrow<py::object>(a);
    const py::object hb = rb ? py::object(heightArray(rb->metres)) : py::reinterpret_borrow<py::object>(b);
    ma = std::make_shared<const Heightmap>(mapFromArray(ha, 1.0, 0.0, "compare(a)"));
    mb = std::make_shared<const Heightmap>(mapFromArray(hb, 1.0, 0.0, "compare(b)"));
    maxHeight = std::max(ma->extent().maxHeightMetres, mb->extent().maxHeightMetres);
    auto rescale = [&](std::shared_ptr<const Heightmap>& m) {
      auto c = std::make_shared<Heightmap>(*m);
      const double f = m->extent().maxHeightMetres / maxHeight;
      for (float& v : c->data()) v = float(double(v) * f);
      c->setExtent({m->extent().sizeMetres, maxHeight});
      m = std::move(c);
    };
    rescale(ma);
    rescale(mb);
  }
  const Heightmap onto = take(compare::resampleOnto(*ma, *mb));
  const bool resampled = onto.width() != mb->width() || onto.height() != mb->height();
  const compare::DifferenceStats stats = take(compare::differenceStats(*ma, onto, maxHeight));
  return toPython(tasks::compareStatsJson(stats, compare::niceRange(stats.maxAbsMetres), resampled));
}

#if defined(OROGEN_HAVE_RENDER)
void applyCamera(ViewSettings& view, const py::object& camera) {
  if (camera.is_none()) return;
  if (py::isinstance<py::str>(camera)) {
    check(tasks::parseCamera(camera.cast<std::string>(), view.camera));
    return;
  }
  const std::vector<float> v = camera.cast<std::vector<float>>();
  std::string text;
  for (std::size_t i = 0; i < v.size(); ++i) text += (i ? "," : "") + number(v[i]);
  check(tasks::setCamera(v, text, view.camera));
}

py::array renderDocument(const PyDocument& d, int width, int height, const py::object& camera, const py::object& size,
                         const py::object& seed, const py::object& viewSets, int threads) {
  const int maxSize = int(render::kMaxRenderSize);
  if (width < 1 || width > maxSize)
    throw py::value_error("--width " + std::to_string(width) + ": must be between 1 and " + std::to_string(maxSize));
  if (height < 1 || height > maxSize)
    throw py::value_error("--height " + std::to_string(height) + ": must be between 1 and " + std::to_string(maxSize));
  if (threads < 0 || threads > kMaxThreads)
    throw py::value_error("--threads " + std::to_string(threads) + ": must be between 0 (all cores) and " + std::to_string(kMaxThreads));
  Document doc = d.doc;
  applySize(doc, size);
  applySeed(doc, seed);
  ViewSettings view = d.view ? *d.view : ViewSettings{};
  applyCamera(view, camera);
  if (!viewSets.is_none())
    for (const auto& [k, v] : viewSets.cast<py::dict>()) {
      const std::string name = py::str(k).cast<std::string>();
      const ViewField* f = findViewField(name);
      if (!f) throw py::value_error("--view " + name + ": expected GROUP.KEY with GROUP.KEY one of: " + viewFieldNames());
      std::string text = py::isinstance<py::bool_>(v) ? (v.cast<bool>() ? "true" : "false") : py::str(v).cast<std::string>();
      if (Status st = setViewField(view, *f, text); !st) throw py::value_error("--view " + name + ": " + st.error().message());
    }
  const bool cameraGiven = !camera.is_none();  // read here: the work below runs without the GIL
  EvalOptions eo;
  eo.threads = threads;
  eo.outputs = tasks::renderOutputs(doc);
  check(tasks::checkMemory(doc, eo, 0));  // as `orogen render`: the evaluation's own memory
  CancelToken cancel;
  eo.cancel = &cancel;
  render::RenderResult rendered;
  runChecked([&]() -> Status {
    auto result = evaluate(doc, eo);
    if (!result) return std::move(result).error();
    const render::RenderRequest req =
        tasks::renderRequest(doc, *result, 0, view, cameraGiven, width, height, threads);
    auto ctx = render::Context::create({});
    if (!ctx) return std::move(ctx).error();
    try {
      rendered = render::renderOffscreen(**ctx, *result->heightmap, req);
    } catch (const render::VulkanError& e) {
      return Error(e.what());
    }
    return {};
  }, cancel);
  py::array_t<std::uint8_t> out({py::ssize_t(rendered.image.height), py::ssize_t(rendered.image.width), py::ssize_t(3)});
  std::uint8_t* dst = out.mutable_data();
  const std::size_t n = std::size_t(rendered.image.width) * rendered.image.height;
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) dst[i * 3 + std::size_t(c)] = rendered.image.rgba[i * 4 + std::size_t(c)];
  return out;
}
#endif

}  // namespace

void defineTasks(py::module_& m) {
  m.def("export", &exportHeights, py::arg("heights"), py::arg("path"), py::arg("bits") = py::none(),
        py::arg("normalise") = "minmax", py::arg("flip_y") = false, py::arg("big_endian") = false,
        py::arg("mesh_resolution") = 0, py::arg("mesh_error") = 0.0, py::arg("png_compression") = 1,
        py::arg("sidecar") = true, py::arg("metres_per_pixel") = py::none(), py::arg("max_height") = py::none(),
        R"doc(Writes a heightmap file as `orogen generate -o PATH` writes it, with its PATH.json sidecar.

heights: a Result (the file and sidecar equal the CLI's for the same document, size and seed) or an
H x W array of metres (give metres_per_pixel; max_height defaults to the highest |height|). The format
follows the extension (.png .tif .exr .r16/.raw .asc .obj .glb); bits None: the format's default.
Returns {"path", "sidecar", "warnings"}.)doc");
  m.def("analyze", &analyzeHeights, py::arg("heights"), py::arg("metres_per_pixel") = py::none(),
        py::arg("reference") = py::none(), py::arg("threads") = 0,
        "The report of `orogen analyze --json` as a dict, for a Result or an H x W array of metres.");
  m.def("compare", &compareHeights, py::arg("a"), py::arg("b"),
        "The statistics of B - A in metres, as `orogen compare A B --stats`.");
#if defined(OROGEN_HAVE_RENDER)
  m.def("render", &renderDocument, py::arg("doc"), py::arg("width") = 1280, py::arg("height") = 720,
        py::arg("camera") = py::none(), py::arg("size") = 513, py::arg("seed") = py::none(),
        py::arg("view") = py::none(), py::arg("threads") = 0,
        "Renders the document headless as `orogen render` does: a height x width x 3 uint8 RGB array.");
#else
  m.def(
      "render",
      [](const py::args&, const py::kwargs&) -> py::object {
        throw std::runtime_error("this orogen module was built without the renderer (OROGEN_WITH_RENDER=OFF)");
      },
      "Not available: this module was built without the renderer (OROGEN_WITH_RENDER=OFF).");
#endif
}

}  // namespace orogen::python
