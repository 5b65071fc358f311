#include "io/project.hpp"

#include <tinyxml2.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include "io/atomic_file.hpp"

namespace orogen::io {
namespace {

namespace tx = tinyxml2;
constexpr std::uintmax_t kMaxProjectBytes = 64u << 20;

// ---- writing ---------------------------------------------------------------------------------------------

void appendEscaped(std::string& out, std::string_view s) {
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        if (c < 0x20) {
          out += "&#" + std::to_string(int(c)) + ";";
        } else {
          out += ch;
        }
    }
  }
}

struct Writer {
  std::string out;
  void open(int indent, std::string_view element) {
    out.append(std::size_t(indent) * 2, ' ');
    out += '<';
    out += element;
  }
  void attr(std::string_view name, std::string_view value) {
    out += ' ';
    out += name;
    out += "=\"";
    appendEscaped(out, value);
    out += '"';
  }
  void attr(std::string_view name, float v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    attr(name, std::string_view(buf, std::size_t(r.ptr - buf)));
  }
  void attr(std::string_view name, double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    attr(name, std::string_view(buf, std::size_t(r.ptr - buf)));
  }
  void attr(std::string_view name, long long v) { attr(name, std::string_view(std::to_string(v))); }
  void attr(std::string_view name, bool v) { attr(name, std::string_view(v ? "true" : "false")); }
  void attr(std::string_view name, const Rgb& c) {
    std::string s;
    for (int i = 0; i < 3; ++i) {
      char buf[32];
      auto r = std::to_chars(buf, buf + sizeof buf, c[std::size_t(i)]);
      if (i) s += ' ';
      s.append(buf, r.ptr);
    }
    attr(name, std::string_view(s));
  }
  void closeEmpty() { out += "/>\n"; }
  void closeOpen() { out += ">\n"; }
  void end(int indent, std::string_view element) {
    out.append(std::size_t(indent) * 2, ' ');
    out += "</";
    out += element;
    out += ">\n";
  }
};

void writeView(Writer& w, const ViewSettings& v) {
  w.open(1, "view");
  w.closeOpen();
  w.open(2, "camera");
  w.attr("target-x", v.camera.targetX);
  w.attr("target-y", v.camera.targetY);
  w.attr("target-z", v.camera.targetZ);
  w.attr("yaw", v.camera.yawDegrees);
  w.attr("pitch", v.camera.pitchDegrees);
  w.attr("distance", v.camera.distance);
  w.attr("fov-y", v.camera.fovYDegrees);
  w.closeEmpty();
  w.open(2, "shading");
  w.attr("mode", kShadingModeNames[std::size_t(v.shading)]);
  w.attr("exaggeration", v.exaggeration);
  w.attr("ambient", v.ambient);
  w.attr("fog", v.fogDensity);
  w.attr("wireframe", v.wireframe);
  w.attr("smooth-normals", v.smoothNormals);
  w.closeEmpty();
  w.open(2, "sun");
  w.attr("azimuth", v.sunAzimuthDegrees);
  w.attr("elevation", v.sunElevationDegrees);
  w.closeEmpty();
  w.open(2, "palette");
  w.attr("rock", v.palette.rock);
  w.attr("grass", v.palette.grass);
  w.attr("dirt", v.palette.dirt);
  w.attr("sand", v.palette.sand);
  w.attr("snow", v.palette.snow);
  w.attr("background", v.palette.background);
  w.closeEmpty();
  w.open(2, "thresholds");
  w.attr("rock-slope", v.thresholds.rockSlopeDegrees);
  w.attr("slope-blend", v.thresholds.slopeBlendDegrees);
  w.attr("sand-height", v.thresholds.sandHeight);
  w.attr("snow-height", v.thresholds.snowHeight);
  w.attr("height-blend", v.thresholds.heightBlend);
  w.closeEmpty();
  w.end(1, "view");
}

// ---- reading ---------------------------------------------------------------------------------------------

class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  Error fail(const tx::XMLElement* e, std::string message) const {
    return Error(std::move(message)).inFile(file_, e ? e->GetLineNum() : 0);
  }

  // Every attribute of `e` must be in `known`.
  Status checkAttributes(const tx::XMLElement* e, std::initializer_list<std::string_view> known) const {
    for (const tx::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      bool ok = false;
      for (auto k : known) ok = ok || k == a->Name();
      if (!ok) {
        std::string list;
        for (auto k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        return fail(e, "<" + std::string(e->Name()) + ">: unknown attribute '" + a->Name() + "' (known: " +
                           list + ")");
      }
    }
    return {};
  }

  // Every child element of `e` must be in `known`; each may appear at most once unless `repeatable`.
  Status checkChildren(const tx::XMLElement* e, std::initializer_list<std::string_view> known,
                       std::string_view repeatable = {}) const {
    std::vector<std::string_view> seen;
    for (const tx::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string_view name = c->Name();
      bool ok = false;
      for (auto k : known) ok = ok || k == name;
      if (!ok) {
        std::string list;
        for (auto k : known) list += (list.empty() ? "<" : ", <") + std::string(k) + ">";
        return fail(c, "unknown element <" + std::string(name) + "> inside <" + e->Name() + "> (allowed: " +
                           list + ")");
      }
      if (name != repeatable) {
        for (auto s : seen)
          if (s == name) return fail(c, "duplicate element <" + std::string(name) + ">");
        seen.push_back(name);
      }
    }
    for (const tx::XMLNode* n = e->FirstChild(); n; n = n->NextSibling()) {
      if (const tx::XMLText* t = n->ToText()) {
        const char* s = t->Value();
        for (; s && *s; ++s)
          if (!std::strchr(" \t\r\n", *s))
            return Error("unexpected text inside <" + std::string(e->Name()) + ">")
                .inFile(file_, n->GetLineNum());
      }
    }
    return {};
  }

  template <class T>
  Status number(const tx::XMLElement* e, const char* name, T& out, double min, double max) const {
    const char* text = e->Attribute(name);
    if (!text) return {};
    const std::string_view s(text);
    T v{};
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    const bool parsed = ec == std::errc() && p == s.data() + s.size() && !s.empty();
    if (!parsed || !std::isfinite(double(v)) || double(v) < min || double(v) > max) {
      char lo[32], hi[32];
      auto r1 = std::to_chars(lo, lo + sizeof lo, min);
      auto r2 = std::to_chars(hi, hi + sizeof hi, max);
      return fail(e, "<" + std::string(e->Name()) + "> " + name + "=\"" + std::string(s) +
                         "\": must be a number between " + std::string(lo, r1.ptr) + " and " +
                         std::string(hi, r2.ptr));
    }
    out = v;
    return {};
  }

  Status boolean(const tx::XMLElement* e, const char* name, bool& out) const {
    const char* text = e->Attribute(name);
    if (!text) return {};
    const std::string_view s(text);
    if (s == "true") {
      out = true;
    } else if (s == "false") {
      out = false;
    } else {
      return fail(e, "<" + std::string(e->Name()) + "> " + name + "=\"" + std::string(s) +
                         "\": must be true or false");
    }
    return {};
  }

  Status colour(const tx::XMLElement* e, const char* name, Rgb& out) const {
    const char* text = e->Attribute(name);
    if (!text) return {};
    const std::string_view s(text);
    Rgb c{};
    const char* p = s.data();
    const char* end = s.data() + s.size();
    for (int i = 0; i < 3; ++i) {
      while (p < end && *p == ' ') ++p;
      auto r = std::from_chars(p, end, c[std::size_t(i)]);
      if (r.ec != std::errc() || !(c[std::size_t(i)] >= 0.0f && c[std::size_t(i)] <= 1.0f))
        return fail(e, "<palette> " + std::string(name) + "=\"" + std::string(s) +
                           "\": expected three numbers between 0 and 1 (\"R G B\")");
      p = r.ptr;
    }
    while (p < end && *p == ' ') ++p;
    if (p != end)
      return fail(e, "<palette> " + std::string(name) + "=\"" + std::string(s) + "\": expected three numbers");
    out = c;
    return {};
  }

  Status terrain(const tx::XMLElement* e, TerrainSettings& t) const {
    OROGEN_TRY(checkAttributes(e, {"width", "height", "size-m", "max-height-m", "seed"}));
    OROGEN_TRY(checkChildren(e, {}));
    OROGEN_TRY(number(e, "width", t.width, kMinSize, kMaxSize));
    OROGEN_TRY(number(e, "height", t.height, kMinSize, kMaxSize));
    OROGEN_TRY(number(e, "size-m", t.sizeMetres, 1.0, 1.0e7));
    OROGEN_TRY(number(e, "max-height-m", t.maxHeightMetres, 0.01, 1.0e5));
    OROGEN_TRY(number(e, "seed", t.seed, 0.0, 4294967295.0));
    return {};
  }

  Status node(const tx::XMLElement* e, const Document& doc, Node& n) const {
    OROGEN_TRY(checkAttributes(e, {"id", "type", "name", "enabled", "input", "input2", "mask"}));
    OROGEN_TRY(checkChildren(e, {"param"}, "param"));
    const char* id = e->Attribute("id");
    if (!id) return fail(e, "<node> needs an id attribute");
    n.id = id;
    if (!isValidNodeId(n.id))
      return fail(e, "node id '" + n.id + "' is not valid: use 1-64 letters, digits, '_' or '-'");
    if (doc.findNode(n.id)) return fail(e, "duplicate node id '" + n.id + "'");
    const char* type = e->Attribute("type");
    if (!type) return fail(e, "node '" + n.id + "': <node> needs a type attribute");
    n.type = NodeRegistry::instance().find(type);
    if (!n.type) {
      Error err = unknownNodeType(type);
      return fail(e, "node '" + n.id + "': " + err.message());
    }
    n.name = e->Attribute("name") ? e->Attribute("name") : std::string(n.type->label());
    OROGEN_TRY(boolean(e, "enabled", n.enabled));
    n.params = ParamSet(n.type->schema());
    for (const char* link : {"input", "input2", "mask"}) {
      const char* v = e->Attribute(link);
      if (!v) continue;
      std::string& slot = std::strcmp(link, "input") == 0    ? n.inputs.input
                          : std::strcmp(link, "input2") == 0 ? n.inputs.input2
                                                             : n.inputs.mask;
      slot = v;
      if (slot.empty()) continue;
      if (!doc.findNode(slot))
        return fail(e, "node '" + n.id + "': " + link + " '" + slot +
                           "' names no node above this one (inputs must refer to earlier nodes)");
    }
    std::vector<std::string_view> seen;
    for (const tx::XMLElement* p = e->FirstChildElement("param"); p; p = p->NextSiblingElement("param")) {
      OROGEN_TRY(checkAttributes(p, {"key", "value"}));
      OROGEN_TRY(checkChildren(p, {}));
      const char* key = p->Attribute("key");
      const char* value = p->Attribute("value");
      if (!key || !value) return fail(p, "node '" + n.id + "': <param> needs key and value attributes");
      for (auto s : seen)
        if (s == key) return fail(p, "node '" + n.id + "': parameter '" + key + "' is set twice");
      seen.emplace_back(key);
      Status st = n.params.setFromText(key, value);
      if (!st) {
        Error err = std::move(st.error());
        err.inNode(n.id).inFile(file_, p->GetLineNum()).withKind(Error::Kind::Runtime);
        return err;
      }
    }
    return {};
  }

  Status view(const tx::XMLElement* e, ViewSettings& v) const {
    OROGEN_TRY(checkAttributes(e, {}));
    OROGEN_TRY(checkChildren(e, {"camera", "shading", "sun", "palette", "thresholds"}));
    constexpr double big = 1.0e9;
    if (const auto* c = e->FirstChildElement("camera")) {
      OROGEN_TRY(checkAttributes(c, {"target-x", "target-y", "target-z", "yaw", "pitch", "distance", "fov-y"}));
      OROGEN_TRY(number(c, "target-x", v.camera.targetX, -big, big));
      OROGEN_TRY(number(c, "target-y", v.camera.targetY, -big, big));
      OROGEN_TRY(number(c, "target-z", v.camera.targetZ, -big, big));
      OROGEN_TRY(number(c, "yaw", v.camera.yawDegrees, -360.0, 360.0));
      OROGEN_TRY(number(c, "pitch", v.camera.pitchDegrees, -90.0, 90.0));
      OROGEN_TRY(number(c, "distance", v.camera.distance, 0.0, big));
      OROGEN_TRY(number(c, "fov-y", v.camera.fovYDegrees, 1.0, 179.0));
    }
    if (const auto* s = e->FirstChildElement("shading")) {
      OROGEN_TRY(checkAttributes(s, {"mode", "exaggeration", "ambient", "fog", "wireframe", "smooth-normals"}));
      if (const char* mode = s->Attribute("mode")) {
        bool found = false;
        for (std::size_t i = 0; i < kShadingModeNames.size(); ++i)
          if (kShadingModeNames[i] == mode) {
            v.shading = ShadingMode(i);
            found = true;
          }
        if (!found)
          return fail(s, "<shading> mode=\"" + std::string(mode) + "\": must be one of: slope, height, normals, flat");
      }
      OROGEN_TRY(number(s, "exaggeration", v.exaggeration, 0.0, 100.0));
      OROGEN_TRY(number(s, "ambient", v.ambient, 0.0, 1.0));
      OROGEN_TRY(number(s, "fog", v.fogDensity, 0.0, 1.0));
      OROGEN_TRY(boolean(s, "wireframe", v.wireframe));
      OROGEN_TRY(boolean(s, "smooth-normals", v.smoothNormals));
    }
    if (const auto* s = e->FirstChildElement("sun")) {
      OROGEN_TRY(checkAttributes(s, {"azimuth", "elevation"}));
      OROGEN_TRY(number(s, "azimuth", v.sunAzimuthDegrees, -360.0, 360.0));
      OROGEN_TRY(number(s, "elevation", v.sunElevationDegrees, -90.0, 90.0));
    }
    if (const auto* p = e->FirstChildElement("palette")) {
      OROGEN_TRY(checkAttributes(p, {"rock", "grass", "dirt", "sand", "snow", "background"}));
      OROGEN_TRY(colour(p, "rock", v.palette.rock));
      OROGEN_TRY(colour(p, "grass", v.palette.grass));
      OROGEN_TRY(colour(p, "dirt", v.palette.dirt));
      OROGEN_TRY(colour(p, "sand", v.palette.sand));
      OROGEN_TRY(colour(p, "snow", v.palette.snow));
      OROGEN_TRY(colour(p, "background", v.palette.background));
    }
    if (const auto* t = e->FirstChildElement("thresholds")) {
      OROGEN_TRY(checkAttributes(t, {"rock-slope", "slope-blend", "sand-height", "snow-height", "height-blend"}));
      OROGEN_TRY(number(t, "rock-slope", v.thresholds.rockSlopeDegrees, 0.0, 90.0));
      OROGEN_TRY(number(t, "slope-blend", v.thresholds.slopeBlendDegrees, 0.0, 90.0));
      OROGEN_TRY(number(t, "sand-height", v.thresholds.sandHeight, -10.0, 10.0));
      OROGEN_TRY(number(t, "snow-height", v.thresholds.snowHeight, -10.0, 10.0));
      OROGEN_TRY(number(t, "height-blend", v.thresholds.heightBlend, 0.0, 10.0));
    }
    return {};
  }

 private:
  const std::string& file_;
};

std::string xmlErrorText(tx::XMLError id) {
  switch (id) {
    case tx::XML_ERROR_EMPTY_DOCUMENT: return "the file is empty";
    case tx::XML_ERROR_MISMATCHED_ELEMENT: return "closing tag does not match the open element";
    case tx::XML_ERROR_PARSING_ELEMENT: return "cannot parse element (unclosed or truncated tag?)";
    case tx::XML_ERROR_PARSING_ATTRIBUTE: return "cannot parse attribute (missing quotes?)";
    case tx::XML_ERROR_PARSING_TEXT: return "cannot parse text";
    case tx::XML_ERROR_PARSING_COMMENT: return "unterminated comment";
    case tx::XML_ERROR_PARSING_DECLARATION: return "cannot parse the <?xml ...?> declaration";
    case tx::XML_ERROR_PARSING_CDATA: return "cannot parse CDATA";
    case tx::XML_ERROR_PARSING_UNKNOWN: return "cannot parse markup";
    case tx::XML_ELEMENT_DEPTH_EXCEEDED: return "elements nested too deeply";
    default: return std::string(tx::XMLDocument::ErrorIDToName(id));
  }
}

}  // namespace

Result<Project> parseProject(std::string_view xml, const std::string& fileName) {
  tx::XMLDocument xdoc(true, tx::PRESERVE_WHITESPACE);
  if (xdoc.Parse(xml.data(), xml.size()) != tx::XML_SUCCESS)
    return Error("malformed XML: " + xmlErrorText(xdoc.ErrorID())).inFile(fileName, xdoc.ErrorLineNum());
  Reader r(fileName);
  const tx::XMLElement* root = xdoc.RootElement();
  if (!root) return Error("malformed XML: no root element").inFile(fileName, 1);
  if (std::string_view(root->Name()) != "orogen-project")
    return r.fail(root, "not an Orogen project: the root element is <" + std::string(root->Name()) +
                            ">, expected <orogen-project>");
  const char* version = root->Attribute("version");
  if (!version) return r.fail(root, "<orogen-project> needs a version attribute");
  long long v = 0;
  {
    const std::string_view s(version);
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || v < 1)
      return r.fail(root, "format version '" + std::string(s) + "' is not a positive whole number");
  }
  if (v > kProjectFormatVersion)
    return r.fail(root, "format version " + std::to_string(v) + " is newer than this Orogen reads (" +
                            std::to_string(kProjectFormatVersion) + "): update Orogen to open this file");
  OROGEN_TRY(r.checkAttributes(root, {"version"}));
  OROGEN_TRY(r.checkChildren(root, {"terrain", "node", "view"}, "node"));

  Project project;
  Document& doc = project.document;
  if (const auto* t = root->FirstChildElement("terrain")) OROGEN_TRY(r.terrain(t, doc.terrain));
  for (const auto* e = root->FirstChildElement("node"); e; e = e->NextSiblingElement("node")) {
    Node n;
    OROGEN_TRY(r.node(e, doc, n));
    doc.nodes.push_back(std::move(n));
  }
  if (const auto* e = root->FirstChildElement("view")) {
    ViewSettings view;
    OROGEN_TRY(r.view(e, view));
    project.view = view;
  }
  if (auto st = doc.validate(); !st) {
    Error err = std::move(st.error());
    return std::move(err.inFile(fileName, root->GetLineNum()).withKind(Error::Kind::Runtime));
  }
  return project;
}

Result<Project> loadProject(const std::filesystem::path& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return Error("cannot open project: " + ec.message()).inFile(path.string());
  if (size > kMaxProjectBytes) return Error("project file is too large (over 64 MiB)").inFile(path.string());
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error("cannot open project").inFile(path.string());
  std::string text(std::size_t(size), '\0');
  in.read(text.data(), std::streamsize(size));
  if (in.gcount() != std::streamsize(size)) return Error("cannot read project").inFile(path.string());
  return parseProject(text, path.string());
}

std::string projectToXml(const Document& doc, const ViewSettings* view) {
  Writer w;
  w.out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  w.open(0, "orogen-project");
  w.attr("version", (long long)kProjectFormatVersion);
  w.closeOpen();
  w.open(1, "terrain");
  w.attr("width", (long long)doc.terrain.width);
  w.attr("height", (long long)doc.terrain.height);
  w.attr("size-m", doc.terrain.sizeMetres);
  w.attr("max-height-m", doc.terrain.maxHeightMetres);
  w.attr("seed", (long long)doc.terrain.seed);
  w.closeEmpty();
  for (const Node& n : doc.nodes) {
    w.open(1, "node");
    w.attr("id", std::string_view(n.id));
    w.attr("type", n.typeName());
    w.attr("name", std::string_view(n.name));
    w.attr("enabled", n.enabled);
    if (!n.inputs.input.empty()) w.attr("input", std::string_view(n.inputs.input));
    if (!n.inputs.input2.empty()) w.attr("input2", std::string_view(n.inputs.input2));
    if (!n.inputs.mask.empty()) w.attr("mask", std::string_view(n.inputs.mask));
    const auto schema = n.params.schema();
    if (schema.empty()) {
      w.closeEmpty();
      continue;
    }
    w.closeOpen();
    for (std::size_t i = 0; i < schema.size(); ++i) {
      w.open(2, "param");
      w.attr("key", schema[i].key);
      w.attr("value", std::string_view(n.params.format(i)));
      w.closeEmpty();
    }
    w.end(1, "node");
  }
  if (view) writeView(w, *view);
  w.end(0, "orogen-project");
  return std::move(w.out);
}

Status saveProject(const std::filesystem::path& path, const Document& doc, const ViewSettings* view) {
  if (auto st = doc.validate(); !st) {
    Error err = std::move(st.error());
    return std::move(err.inFile(path.string()));
  }
  const std::string xml = projectToXml(doc, view);
  AtomicWriteOptions opt;
  opt.keepBackup = true;
  return writeFileAtomically(
      path,
      [&](std::ostream& out) -> Status {
        out.write(xml.data(), std::streamsize(xml.size()));
        return {};
      },
      opt);
}

}  // namespace orogen::io
