// orogen.Document and its snapshots: Node, Param, Link; get/set with the CLI's validation; set_image().
#include <pybind11/stl.h>

#include <charconv>
#include <cmath>

#include "core/terrain_size.hpp"
#include "io/presets.hpp"
#include "io/project.hpp"
#include "py_common.hpp"

namespace orogen::python {
namespace {

struct PyParam {
  std::string key, label, kind, unit, help, allowed;
  py::object value, defaultValue;
  double min = 0.0, max = 0.0;
  std::vector<std::string> choices;
  bool perSample = false, isFile = false;
};

struct PyNode {
  std::string id, name, type;
  bool enabled = true;
  py::dict params, inputs;
  std::vector<std::string> ports;
};

struct PyLink {
  std::string source, target, input;
  bool driver = false;
  double min = 0.0, max = 0.0;
};

py::object typedValue(const ParamSpec& spec, double value, const std::string& text) {
  switch (spec.type) {
    case ParamType::Int: return py::int_(static_cast<long long>(value));
    case ParamType::Float: return py::float_(value);
    case ParamType::Bool: return py::bool_(value != 0.0);
    case ParamType::Enum: return py::str(formatParamValue(spec, value));
    case ParamType::Text: return py::str(text);
  }
  return py::none();
}

PyParam paramOf(const ParamSet& set, std::size_t i) {
  const ParamSpec& s = set.schema()[i];
  PyParam p;
  p.key = s.key;
  p.label = s.label;
  p.kind = paramTypeName(s.type);
  p.unit = s.unit;
  p.help = s.help;
  p.allowed = s.allowedRange();
  p.value = typedValue(s, set.values()[i], s.type == ParamType::Text ? set.texts()[i] : std::string());
  p.defaultValue = typedValue(s, s.defaultValue, std::string());
  p.min = s.min;
  p.max = s.max;
  for (std::string_view c : s.choices) p.choices.emplace_back(c);
  p.perSample = s.perSample;
  p.isFile = s.isFile;
  return p;
}

PyNode nodeOf(const Node& n) {
  PyNode out;
  out.id = n.id;
  out.name = n.name;
  out.type = std::string(n.typeName());
  out.enabled = n.enabled;
  for (std::size_t i = 0; i < n.params.schema().size(); ++i)
    out.params[py::str(std::string(n.params.schema()[i].key))] = py::cast(paramOf(n.params, i));
  for (const InputSpec& in : n.type->inputs())
    out.inputs[py::str(std::string(in.key))] = py::str(n.link(in.key).text());
  for (const PortSpec& port : n.type->outputs()) out.ports.emplace_back(port.name);
  return out;
}

std::vector<PyLink> linksOf(const Document& doc) {
  std::vector<PyLink> out;
  for (const Node& n : doc.nodes) {
    for (const InputSpec& in : n.type->inputs())
      if (const PortRef& l = n.link(in.key); !l.empty()) out.push_back({l.text(), n.id, std::string(in.key), false, 0.0, 0.0});
    for (std::size_t i = 0; i < n.params.schema().size(); ++i)
      if (const ParamDriver* d = n.params.driver(i))
        out.push_back({d->link.text(), n.id, std::string(n.params.schema()[i].key), true, d->min, d->max});
  }
  return out;
}

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A Python value as --set's VALUE text.
std::string valueText(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::float_>(v)) return shortest(v.cast<double>());
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  // NumPy scalars and the like: their number.
  if (PyNumber_Check(v.ptr())) return shortest(py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>());
  throw py::type_error("value must be a number, True/False or text, not " +
                       py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>());
}

// The terrain keys of get() and set(): "terrain.KEY".
constexpr const char* kTerrainKeys = "seed, width, height, size_m, max_height_m, sea_level_m";

py::object terrainGet(const TerrainSettings& t, std::string_view key) {
  if (key == "seed") return py::int_(t.seed);
  if (key == "width") return py::int_(t.width);
  if (key == "height") return py::int_(t.height);
  if (key == "size_m") return py::float_(t.sizeMetres);
  if (key == "max_height_m") return py::float_(t.maxHeightMetres);
  if (key == "sea_level_m") return t.hasSea ? py::object(py::float_(t.seaLevelMetres)) : py::object(py::none());
  throw py::value_error("terrain." + std::string(key) + ": unknown terrain key (known: " + kTerrainKeys + ")");
}

// The terrain keys, with the messages of the CLI's --seed, --size and --sea-level (and the project file's
// ranges for the world size and the maximum height).
void terrainSet(TerrainSettings& t, std::string_view key, const py::handle& value) {
  const std::string text = value.is_none() ? "none" : valueText(value);
  double v = 0.0;
  const auto number = [&](const std::string& flag, const std::string& range) {
    const char* b = text.data();
    const auto [p, ec] = std::from_chars(b, b + text.size(), v);
    if (ec != std::errc() || p != b + text.size() || !std::isfinite(v))
      throw py::value_error(flag + " " + text + ": " + range);
  };
  if (key == "seed") {
    number("--seed", "must be a whole number between 0 and 4294967295");
    if (v < 0 || v > 4294967295.0 || v != std::floor(v))
      throw py::value_error("--seed " + text + ": must be a whole number between 0 and 4294967295");
    t.seed = std::uint32_t(v);
  } else if (key == "width" || key == "height") {
    number("terrain." + std::string(key), "must be a whole number between 2 and " + std::to_string(kMaxSize));
    if (v < kMinSize || v > kMaxSize || v != std::floor(v))
      throw py::value_error("terrain." + std::string(key) + " " + text + ": must be a whole number between 2 and " +
                            std::to_string(kMaxSize));
    (key == "width" ? t.width : t.height) = int(v);
  } else if (key == "size_m" || key == "max_height_m") {
    const bool size = key == "size_m";
    const double lo = size ? kMinWorldMetres : kMinMaxHeightMetres, hi = size ? kMaxWorldMetres : kMaxMaxHeightMetres;
    const std::string range = "must be between " + shortest(lo) + " and " + shortest(hi) + " metres";
    number("terrain." + std::string(key), range);
    if (v < lo || v > hi) throw py::value_error("terrain." + std::string(key) + " " + text + ": " + range);
    (size ? t.sizeMetres : t.maxHeightMetres) = v;
  } else if (key == "sea_level_m") {
    if (text == "none") {
      t.hasSea = false;
      return;
    }
    const std::string range = "must be a number of metres between -100000 and 100000, or none";
    number("--sea-level", range);
    if (!(v >= kMinSeaLevelMetres && v <= kMaxSeaLevelMetres)) throw py::value_error("--sea-level " + text + ": " + range);
    t.hasSea = true;
    t.seaLevelMetres = v;
  } else {
    throw py::value_error("terrain." + std::string(key) + ": unknown terrain key (known: " + kTerrainKeys + ")");
  }
}

std::pair<std::string, std::string> splitKey(const std::string& key) {
  const auto dot = key.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size())
    throw py::value_error(key + ": expected NODE.KEY (e.g. \"ridges.octaves\") or terrain.KEY");
  return {key.substr(0, dot), key.substr(dot + 1)};
}

py::object getValue(const PyDocument& d, const std::string& key) {
  const auto [node, param] = splitKey(key);
  if (node == "terrain" && !d.doc.findNode("terrain")) return terrainGet(d.doc.terrain, param);
  const Node* n = take(d.doc.findByIdOrName(node));
  const int i = n->params.indexOf(param);
  if (i < 0) {
    std::string known;
    for (const ParamSpec& s : n->params.schema()) known += (known.empty() ? "" : ", ") + std::string(s.key);
    throw py::value_error("node '" + n->id + "' (" + std::string(n->typeName()) + ") has no parameter '" + param +
                          "' (known: " + known + ")");
  }
  return typedValue(n->params.schema()[std::size_t(i)], n->params.values()[std::size_t(i)],
                    n->params.schema()[std::size_t(i)].type == ParamType::Text ? n->params.texts()[std::size_t(i)] : "");
}

void setValue(PyDocument& d, const std::string& key, const py::handle& value) {
  const auto [node, param] = splitKey(key);
  if (node == "terrain" && !d.doc.findNode("terrain")) return terrainSet(d.doc.terrain, param, value);
  const std::string assignment = key + "=" + valueText(value);
  if (Status st = d.doc.applySetting(assignment); !st) throw py::value_error(st.error().describe());
}

void setImage(PyDocument& d, const std::string& nodeName, const py::handle& array, const py::object& metresPerPixel) {
  const Node* n = take(d.doc.findByIdOrName(nodeName));
  if (n->typeName() != "image")
    throw py::value_error("node '" + n->id + "' is a " + std::string(n->typeName()) +
                          " node: set_image() feeds image nodes only");
  if (metresPerPixel.is(py::ellipsis()))  // not given: the old default (30 m) set a world size silently
    throw py::value_error("set_image(): give metres_per_pixel: the array's metres per pixel (None keeps the world size)");
  const bool keepSize = metresPerPixel.is_none();
  const double mpp = keepSize ? 1.0 : realArg(metresPerPixel, "metres_per_pixel", "a number of metres or None");
  Heightmap map = mapFromArray(array, mpp, 0.0, "set_image()");
  const double worldMetres = mpp * double(map.width() - 1);
  if (!keepSize && !(worldMetres >= kMinWorldMetres && worldMetres <= kMaxWorldMetres))
    throw py::value_error("set_image(): " + std::to_string(map.width()) + " columns at " + shortest(mpp) +
                          " m per pixel make a world " + shortest(worldMetres) + " m wide: must be between " +
                          shortest(kMinWorldMetres) + " and " + shortest(kMaxWorldMetres));
  Node* target = d.doc.findNode(n->id);
  // One array per image node: drop this document's hold on the node's previous one first, so the registry
  // frees it (unless a Result's document still holds it) when the new one is stored.
  const std::string& old = target->params.getText("path");
  std::erase_if(d.arrays, [&](const std::shared_ptr<const std::string>& k) { return *k == old; });
  std::shared_ptr<const std::string> key = storeArrayImage(std::move(map));
  check(target->params.setText("path", *key));
  check(target->params.set("fit", 0.0));  // auto: metres
  if (!keepSize) d.doc.terrain.sizeMetres = worldMetres;
  d.arrays.push_back(std::move(key));
}

PyDocument fromProject(Result<io::Project> p, std::string baseDir, std::string source) {
  io::Project project = take(std::move(p));
  PyDocument d;
  d.doc = std::move(project.document);
  d.doc.baseDir = std::move(baseDir);
  d.view = project.view;
  d.source = std::move(source);
  return d;
}

}  // namespace

void defineDocument(py::module_& m) {
  py::class_<PyParam>(m, "Param", "One parameter of a node: its value and its schema (a snapshot).")
      .def_readonly("key", &PyParam::key)
      .def_readonly("label", &PyParam::label)
      .def_readonly("kind", &PyParam::kind, "\"int\", \"float\", \"bool\", \"enum\" or \"text\"")
      .def_readonly("value", &PyParam::value)
      .def_readonly("default", &PyParam::defaultValue)
      .def_readonly("min", &PyParam::min)
      .def_readonly("max", &PyParam::max)
      .def_readonly("unit", &PyParam::unit)
      .def_readonly("choices", &PyParam::choices)
      .def_readonly("help", &PyParam::help)
      .def_readonly("per_sample", &PyParam::perSample)
      .def_readonly("is_file", &PyParam::isFile)
      .def_readonly("allowed", &PyParam::allowed)
      .def("__repr__", [](const PyParam& p) {
        return "<Param " + p.key + "=" + py::repr(p.value).cast<std::string>() + " (" + p.kind + ", " + p.allowed + ")>";
      });
  py::class_<PyNode>(m, "Node", "One node of a document (a snapshot: re-read Document.nodes after a change).")
      .def_readonly("id", &PyNode::id)
      .def_readonly("name", &PyNode::name)
      .def_readonly("type", &PyNode::type)
      .def_readonly("enabled", &PyNode::enabled)
      .def_readonly("params", &PyNode::params, "dict key -> Param, in schema order")
      .def_readonly("inputs", &PyNode::inputs, "dict input key -> \"NODE\" or \"NODE:PORT\" (\"\": unlinked)")
      .def_readonly("ports", &PyNode::ports, "the type's output ports, \"height\" first")
      .def("__repr__", [](const PyNode& n) { return "<Node " + n.id + " (" + n.type + ")>"; });
  py::class_<PyLink>(m, "Link", "One edge of the graph: target's input (or driven parameter) reads source.")
      .def_readonly("source", &PyLink::source)
      .def_readonly("target", &PyLink::target)
      .def_readonly("input", &PyLink::input)
      .def_readonly("driver", &PyLink::driver)
      .def_readonly("min", &PyLink::min)
      .def_readonly("max", &PyLink::max)
      .def("__repr__", [](const PyLink& l) { return "<Link " + l.source + " -> " + l.target + "." + l.input + ">"; });

  py::class_<PyDocument>(m, "Document", "One terrain: terrain settings, nodes and their links, material layers.")
      .def(py::init([] { return fromProject(io::loadPreset(io::kDefaultPreset), "", "preset " + std::string(io::kDefaultPreset)); }),
           "The default preset (as `orogen generate` without a project).")
      .def_static(
          "preset",
          [](const std::string& name) {
            auto p = io::loadPreset(name);
            if (!p && p.error().kind() == Error::Kind::Usage) throw py::value_error(p.error().message());
            return fromProject(std::move(p), "", "preset " + name);
          },
          py::arg("name"), "A built-in preset by name (Document.presets() lists them).")
      .def_static("presets", &io::presetNames, "The names of the built-in presets.")
      .def_static(
          "load",
          [](const std::string& path) {
            auto p = io::loadProject(path);
            if (!p) throw py::value_error(p.error().describe());
            return fromProject(std::move(p), std::filesystem::path(path).parent_path().string(), path);
          },
          py::arg("path"), "A project file (.xml); relative image paths resolve against its folder.")
      .def_static(
          "from_xml",
          [](const std::string& text, const std::string& baseDir) {
            auto p = io::parseProject(text, "<xml text>");
            if (!p) throw py::value_error(p.error().describe());
            return fromProject(std::move(p), baseDir, "xml text");
          },
          py::arg("text"), py::arg("base_dir") = "",
          "A document from a project file's text (to_xml()); relative image paths resolve against base_dir.")
      .def(
          "save", [](const PyDocument& d, const std::string& path) { check(io::saveProject(path, d.doc, d.view ? &*d.view : nullptr)); },
          py::arg("path"), "Writes the project file (atomically).")
      .def("to_xml", [](const PyDocument& d) { return io::projectToXml(d.doc, d.view ? &*d.view : nullptr); })
      .def("copy", [](const PyDocument& d) { return d; })
      .def("__copy__", [](const PyDocument& d) { return d; })
      .def("__deepcopy__", [](const PyDocument& d, py::dict) { return d; }, py::arg("memo"))
      .def_property_readonly("nodes", [](const PyDocument& d) {
        std::vector<PyNode> out;
        for (const Node& n : d.doc.nodes) out.push_back(nodeOf(n));
        return out;
      }, "Every node in document (stack) order.")
      .def_property_readonly("links", [](const PyDocument& d) { return linksOf(d.doc); },
                             "Every link and parameter driver, in node order then input order.")
      .def("node", [](const PyDocument& d, const std::string& id) {
        auto n = d.doc.findByIdOrName(id);
        if (!n) throw py::key_error(n.error().describe());
        return nodeOf(**n);
      }, py::arg("id_or_name"), "One node by id or unique name (KeyError naming the known ids).")
      .def_property_readonly("output", [](const PyDocument& d) { return d.doc.output.text(); })
      .def_property_readonly("size", [](const PyDocument& d) { return std::pair(d.doc.terrain.width, d.doc.terrain.height); })
      .def_property_readonly("seed", [](const PyDocument& d) { return d.doc.terrain.seed; })
      .def_property_readonly("world_size", [](const PyDocument& d) { return d.doc.terrain.sizeMetres; })
      .def_property_readonly("max_height", [](const PyDocument& d) { return d.doc.terrain.maxHeightMetres; })
      .def_property_readonly("sea_level", [](const PyDocument& d) -> std::optional<double> {
        return d.doc.terrain.hasSea ? std::optional(d.doc.terrain.seaLevelMetres) : std::nullopt;
      })
      .def_property_readonly("has_materials", [](const PyDocument& d) { return !d.doc.materials.empty(); })
      .def("get", &getValue, py::arg("key"), "The value of \"NODE.KEY\" (or \"terrain.KEY\"), typed as Param.value.")
      .def("set", &setValue, py::arg("key"), py::arg("value"),
           "Sets \"NODE.KEY\" as `orogen generate --set NODE.KEY=VALUE` does; ValueError with the CLI's message.")
      .def("set_image", &setImage, py::arg("node"), py::arg("array"), py::arg("metres_per_pixel") = py::ellipsis(),
           "Feeds an H x W array of heights in metres to image node `node` instead of a file.")
      .def("__repr__", [](const PyDocument& d) {
        return "<orogen.Document " + std::to_string(d.doc.terrain.width) + "x" + std::to_string(d.doc.terrain.height) +
               ", " + std::to_string(d.doc.nodes.size()) + " nodes, output " + d.doc.output.text() + ">";
      });
}

}  // namespace orogen::python
