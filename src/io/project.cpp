#include "io/project.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include "core/graph_layout.hpp"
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
  void attr(std::string_view name, double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    attr(name, std::string_view(buf, std::size_t(r.ptr - buf)));
  }
  void attr(std::string_view name, long long v) { attr(name, std::string_view(std::to_string(v))); }
  void attr(std::string_view name, bool v) { attr(name, std::string_view(v ? "true" : "false")); }
  void closeEmpty() { out += "/>\n"; }
  void closeOpen() { out += ">\n"; }
  void end(int indent, std::string_view element) {
    out.append(std::size_t(indent) * 2, ' ');
    out += "</";
    out += element;
    out += ">\n";
  }
};

// The groups of the view field table, in file order.
std::vector<std::string_view> viewGroups() {
  std::vector<std::string_view> groups;
  for (const ViewField& f : viewFields())
    if (groups.empty() || groups.back() != f.group) groups.push_back(f.group);
  return groups;
}

void writeView(Writer& w, const ViewSettings& v) {
  w.open(1, "view");
  w.closeOpen();
  for (std::string_view group : viewGroups()) {
    w.open(2, group);
    for (const ViewField& f : viewFields())
      if (f.group == group) w.attr(f.key, std::string_view(formatViewField(v, f)));
    w.closeEmpty();
  }
  w.end(1, "view");
}

// ---- reading ---------------------------------------------------------------------------------------------

class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}
  void setVersion(int version) { version_ = version; }

  Error fail(const tx::XMLElement* e, std::string message) const {
    return Error(std::move(message)).inFile(file_, e ? e->GetLineNum() : 0);
  }

  // Every attribute of `e` must be in `known`.
  Status checkAttributes(const tx::XMLElement* e, std::initializer_list<std::string_view> known) const {
    return checkAttributesIn(e, known);
  }
  template <class List>
  Status checkAttributesIn(const tx::XMLElement* e, const List& known) const {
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
                       std::string_view repeatable = {}, std::string_view repeatable2 = {}) const {
    return checkChildrenIn(e, known, repeatable, repeatable2);
  }
  template <class List>
  Status checkChildrenIn(const tx::XMLElement* e, const List& known, std::string_view repeatable = {},
                         std::string_view repeatable2 = {}) const {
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
      if (name != repeatable && (repeatable2.empty() || name != repeatable2)) {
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
      auto r1 = std::to_chars(lo, lo + sizeof lo, min, std::chars_format::fixed);
      auto r2 = std::to_chars(hi, hi + sizeof hi, max, std::chars_format::fixed);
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

  Status terrain(const tx::XMLElement* e, TerrainSettings& t) const {
    OROGEN_TRY(checkAttributes(e, {"width", "height", "size-m", "max-height-m", "seed", "sea-level-m"}));
    OROGEN_TRY(checkChildren(e, {}));
    OROGEN_TRY(number(e, "width", t.width, kMinSize, kMaxSize));
    OROGEN_TRY(number(e, "height", t.height, kMinSize, kMaxSize));
    OROGEN_TRY(number(e, "size-m", t.sizeMetres, kMinWorldMetres, kMaxWorldMetres));
    OROGEN_TRY(number(e, "max-height-m", t.maxHeightMetres, kMinMaxHeightMetres, kMaxMaxHeightMetres));
    OROGEN_TRY(number(e, "seed", t.seed, 0.0, 4294967295.0));
    t.hasSea = e->Attribute("sea-level-m") != nullptr;  // absent: no sea
    if (t.hasSea) OROGEN_TRY(number(e, "sea-level-m", t.seaLevelMetres, kMinSeaLevelMetres, kMaxSeaLevelMetres));
    return {};
  }

  Status node(const tx::XMLElement* e, const Document& doc, Node& n) const {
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
    // The attributes: the node's own, then one per input of its type (by key), and the category inputs of any
    // type (a link its type lacks is then refused by name, below).
    std::vector<std::string_view> known{"id", "type", "name", "enabled"};
    if (version_ >= 3) known.insert(known.end(), {"x", "y"});
    for (std::string_view k : {kInputKey, kInput2Key, kMaskKey}) known.push_back(k);
    for (const InputSpec& in : n.type->inputs())
      if (std::find(known.begin(), known.end(), in.key) == known.end()) known.push_back(in.key);
    OROGEN_TRY(checkAttributesIn(e, known));
    n.name = e->Attribute("name") ? e->Attribute("name") : std::string(n.type->label());
    OROGEN_TRY(boolean(e, "enabled", n.enabled));
    // The canvas position: both or neither (a node without one is placed by layoutGraph()).
    if ((e->Attribute("x") != nullptr) != (e->Attribute("y") != nullptr))
      return fail(e, "node '" + n.id + "': give both x and y (its position on the graph canvas) or neither");
    n.placed = e->Attribute("x") != nullptr;
    OROGEN_TRY(number(e, "x", n.x, -kMaxCanvasCoordinate, kMaxCanvasCoordinate));
    OROGEN_TRY(number(e, "y", n.y, -kMaxCanvasCoordinate, kMaxCanvasCoordinate));
    n.params = ParamSet(n.type->schema());
    for (std::string_view key : known) {
      if (key == "id" || key == "type" || key == "name" || key == "enabled" || key == "x" || key == "y") continue;
      const char* v = e->Attribute(std::string(key).c_str());
      if (!v || !*v) continue;
      if (!n.type->hasInput(key)) return fail(e, "node '" + n.id + "': " + noSuchInput(*n.type, key).message());
      n.link(key) = PortRef::parse(v);
    }
    // Before version 3 an empty input meant "the enabled node above": the link to the node above (a disabled
    // node passes its input through, so the chain reads the same nodes).
    if (version_ < 3 && n.link(kInputKey).empty() && n.type->hasInput(kInputKey) && !doc.nodes.empty())
      n.link(kInputKey) = PortRef{doc.nodes.back().id, {}};
    std::vector<std::string_view> seen;
    for (const tx::XMLElement* p = e->FirstChildElement("param"); p; p = p->NextSiblingElement("param")) {
      OROGEN_TRY(checkAttributes(p, {"key", "value", "link", "min", "max"}));
      OROGEN_TRY(checkChildren(p, {}));
      const char* key = p->Attribute("key");
      const char* value = p->Attribute("value");
      if (!key || !value) return fail(p, "node '" + n.id + "': <param> needs key and value attributes");
      for (auto s : seen)
        if (s == key) return fail(p, "node '" + n.id + "': parameter '" + key + "' is set twice");
      seen.emplace_back(key);
      Status st = n.params.setFromText(key, value);
      // A map driving it: link="NODE[:PORT]" min=".." max=".." (both; the link is checked once every node is read).
      if (st && p->Attribute("link")) {
        const ParamSpec* spec = n.params.spec(key);
        ParamDriver d{PortRef::parse(p->Attribute("link")), 0.0, 0.0};
        if (!p->Attribute("min") || !p->Attribute("max"))
          return fail(p, "node '" + n.id + "': parameter '" + key + "' has a link: give its min and max too");
        OROGEN_TRY(number(p, "min", d.min, spec->min, spec->max));
        OROGEN_TRY(number(p, "max", d.max, spec->min, spec->max));
        st = n.params.setDriver(key, d);
      } else if (st && (p->Attribute("min") || p->Attribute("max"))) {
        return fail(p, "node '" + n.id + "': parameter '" + key + "': min and max belong to a link");
      }
      if (!st) {
        Error err = std::move(st.error());
        err.inNode(n.id).inFile(file_, p->GetLineNum()).withKind(Error::Kind::Runtime);
        return err;
      }
    }
    // A parameter the file lacks keeps the behaviour it had before the parameter existed (ParamSpec::absentInFile).
    const auto schema = n.params.schema();
    for (std::size_t i = 0; i < schema.size(); ++i)
      if (schema[i].absentInFile && std::find(seen.begin(), seen.end(), schema[i].key) == seen.end())
        if (Status st = n.params.set(schema[i].key, *schema[i].absentInFile); !st)
          return fail(e, "node '" + n.id + "': " + st.error().message());
    return {};
  }

  // <materials>: <layer> children, bottom (base) first; attributes from core/materials (the field table).
  // Masks resolve against the nodes read so far (all of them: <materials> follows the nodes).
  Status materials(const tx::XMLElement* e, const Document& doc, std::vector<MaterialLayer>& out) const {
    OROGEN_TRY(checkAttributes(e, {}));
    OROGEN_TRY(checkChildren(e, {"layer"}, "layer"));
    const std::vector<std::string_view> keys = materialAttributeKeys();
    for (const tx::XMLElement* p = e->FirstChildElement("layer"); p; p = p->NextSiblingElement("layer")) {
      OROGEN_TRY(checkAttributesIn(p, keys));
      OROGEN_TRY(checkChildren(p, {}));
      MaterialLayer m;
      const char* name = p->Attribute("name");
      if (!name) return fail(p, "<layer> needs a name attribute");
      const std::string who = "material layer '" + std::string(name) + "': ";
      for (std::string_view key : keys) {
        const char* text = p->Attribute(std::string(key).c_str());
        if (!text) continue;
        if (auto st = setMaterialAttribute(m, key, text); !st) return fail(p, who + st.error().message());
      }
      for (const MaterialLayer& o : out)
        if (o.name == m.name) return fail(p, who + "duplicate name");
      if (auto st = validateMaterials(std::span<const MaterialLayer>(&m, 1)); !st) return fail(p, st.error().message());
      if (!m.mask.empty())  // a hand-written file may name the node by its unique display name
        if (auto ref = doc.findOutput(m.mask.text())) m.mask = *ref;
      if (auto st = doc.validateMaterialMask(m); !st) return fail(p, st.error().message());
      out.push_back(std::move(m));
    }
    return {};
  }

  // <output input="NODE[:PORT]" x=".." y=".."/> (the terrain; no input: flat) or <output name="NAME"
  // input=".."/> (a named output). Links are checked against every node (the outputs follow the nodes).
  Status output(const tx::XMLElement* e, Document& doc, bool& sawTerrain) const {
    OROGEN_TRY(checkAttributes(e, {"name", "input", "x", "y"}));
    OROGEN_TRY(checkChildren(e, {}));
    const char* name = e->Attribute("name");
    const char* input = e->Attribute("input");
    PortRef link;
    if (input && *input) {
      auto ref = doc.findOutput(input);  // a hand-written file may name the node by its unique display name
      if (!ref || std::string_view(input).starts_with("outputs."))
        return fail(e, std::string(name ? "output 'outputs." + std::string(name) + "'" : "<output>") + " input '" +
                           input + "': " + (ref ? "an output cannot read another output" : ref.error().message()));
      link = *ref;
    }
    if (name) {
      if (e->Attribute("x") || e->Attribute("y"))
        return fail(e, "output '" + std::string(name) + "': a named output has no canvas position (x, y)");
      if (!isValidOutputName(name))
        return fail(e, "output name '" + std::string(name) + "' is not valid: use 1-64 of a-z, 0-9 and '-'");
      if (doc.findNamedOutput(name)) return fail(e, "duplicate output name 'outputs." + std::string(name) + "'");
      doc.namedOutputs.push_back({name, std::move(link)});
      return {};
    }
    if (sawTerrain) return fail(e, "a second <output> without a name: the document has one terrain output");
    sawTerrain = true;
    if ((e->Attribute("x") != nullptr) != (e->Attribute("y") != nullptr))
      return fail(e, "<output>: give both x and y (its position on the graph canvas) or neither");
    doc.outputPlaced = e->Attribute("x") != nullptr;
    OROGEN_TRY(number(e, "x", doc.outputX, -kMaxCanvasCoordinate, kMaxCanvasCoordinate));
    OROGEN_TRY(number(e, "y", doc.outputY, -kMaxCanvasCoordinate, kMaxCanvasCoordinate));
    doc.output = std::move(link);
    return {};
  }

  // <view>: one element per group of the view field table (core/view_settings.hpp), one attribute per field.
  Status view(const tx::XMLElement* e, ViewSettings& v) const {
    OROGEN_TRY(checkAttributes(e, {}));
    const std::vector<std::string_view> groups = viewGroups();
    OROGEN_TRY(checkChildrenIn(e, groups));
    for (std::string_view group : groups) {
      const tx::XMLElement* g = e->FirstChildElement(std::string(group).c_str());
      if (!g) continue;
      std::vector<std::string_view> keys;
      for (const ViewField& f : viewFields())
        if (f.group == group) keys.push_back(f.key);
      OROGEN_TRY(checkAttributesIn(g, keys));
      for (const ViewField& f : viewFields()) {
        if (f.group != group) continue;
        const char* text = g->Attribute(std::string(f.key).c_str());
        if (!text) continue;
        if (auto st = setViewField(v, f, text); !st)
          return fail(g, "<" + std::string(group) + "> " + std::string(f.key) + "=" + st.error().message());
      }
    }
    return {};
  }

 private:
  const std::string& file_;
  int version_ = kProjectFormatVersion;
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
  if (v >= 4) {
    OROGEN_TRY(r.checkChildren(root, {"terrain", "node", "output", "materials", "view"}, "node", "output"));
    if (const auto* o = root->FirstChildElement("output"))  // the outputs follow the nodes
      if (const auto* late = o->NextSiblingElement("node"))
        return r.fail(late, "<node> after an <output>: the outputs follow the nodes");
  } else {
    OROGEN_TRY(r.checkChildren(root, {"terrain", "node", "materials", "view"}, "node"));
  }

  Project project;
  Document& doc = project.document;
  if (const auto* t = root->FirstChildElement("terrain")) OROGEN_TRY(r.terrain(t, doc.terrain));
  r.setVersion(int(v));
  std::vector<const tx::XMLElement*> nodeElements;
  for (const auto* e = root->FirstChildElement("node"); e; e = e->NextSiblingElement("node")) {
    Node n;
    OROGEN_TRY(r.node(e, doc, n));
    doc.nodes.push_back(std::move(n));
    nodeElements.push_back(e);
  }
  // Links may name any node (also one further down): checked once all are read, at the line of their node.
  for (std::size_t i = 0; i < doc.nodes.size(); ++i)
    for (const InputSpec& slot : doc.nodes[i].type->inputs()) {
      const Node& n = doc.nodes[i];
      if (n.link(slot.key).empty()) continue;
      if (auto st = doc.validateLink(n, slot.key, n.link(slot.key)); !st)
        return r.fail(nodeElements[i], "node '" + n.id + "': " + st.error().message());
    }
  for (std::size_t i = 0; i < doc.nodes.size(); ++i) {
    const Node& n = doc.nodes[i];
    const auto drivers = n.params.drivers();
    for (std::size_t k = 0; k < drivers.size(); ++k)
      if (!drivers[k].empty())
        if (auto st = doc.validateDriver(n, n.params.schema()[k].key, drivers[k]); !st)
          return r.fail(nodeElements[i], "node '" + n.id + "': " + st.error().message());
  }
  if (v >= 4) {
    bool sawTerrain = false;
    for (const auto* e = root->FirstChildElement("output"); e; e = e->NextSiblingElement("output"))
      OROGEN_TRY(r.output(e, doc, sawTerrain));
    if (!sawTerrain)
      return r.fail(root, "no <output> element: a version 4 file names its terrain with <output input=\"NODE\"/> "
                          "(<output/> for a flat terrain)");
  } else if (!doc.nodes.empty()) {
    doc.output = PortRef{doc.nodes.back().id, {}};  // before version 4 the terrain was the last node
  }
  if (const auto* e = root->FirstChildElement("materials")) OROGEN_TRY(r.materials(e, doc, doc.materials));
  if (const auto* e = root->FirstChildElement("view")) {
    ViewSettings view;
    OROGEN_TRY(r.view(e, view));
    project.view = view;
  }
  if (auto st = doc.validate(); !st) {
    Error err = std::move(st.error());
    return std::move(err.inFile(fileName, root->GetLineNum()).withKind(Error::Kind::Runtime));
  }
  // Files before version 3 have no canvas positions: lay them out (core/graph_layout.hpp). A newer file's
  // unplaced nodes stay so (the canvas shows them where layoutGraph() would put them), so it reads back as written.
  if (v < 3) layoutGraph(doc);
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
  if (doc.terrain.hasSea) w.attr("sea-level-m", doc.terrain.seaLevelMetres);
  w.closeEmpty();
  for (const Node& n : doc.nodes) {
    w.open(1, "node");
    w.attr("id", std::string_view(n.id));
    w.attr("type", n.typeName());
    w.attr("name", std::string_view(n.name));
    w.attr("enabled", n.enabled);
    for (const InputSpec& slot : n.type->inputs())
      if (!n.link(slot.key).empty()) w.attr(slot.key, std::string_view(n.link(slot.key).text()));
    if (n.placed) {
      w.attr("x", (long long)std::lround(n.x));
      w.attr("y", (long long)std::lround(n.y));
    }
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
      if (const ParamDriver* d = n.params.driver(i)) {
        w.attr("link", std::string_view(d->link.text()));
        w.attr("min", d->min);
        w.attr("max", d->max);
      }
      w.closeEmpty();
    }
    w.end(1, "node");
  }
  w.open(1, "output");
  if (!doc.output.empty()) w.attr("input", std::string_view(doc.output.text()));
  if (doc.outputPlaced) {
    w.attr("x", (long long)std::lround(doc.outputX));
    w.attr("y", (long long)std::lround(doc.outputY));
  }
  w.closeEmpty();
  for (const NamedOutput& o : doc.namedOutputs) {
    w.open(1, "output");
    w.attr("name", std::string_view(o.name));
    if (!o.link.empty()) w.attr("input", std::string_view(o.link.text()));
    w.closeEmpty();
  }
  if (!doc.materials.empty()) {
    w.open(1, "materials");
    w.closeOpen();
    for (const MaterialLayer& m : doc.materials) {
      w.open(2, "layer");
      for (const auto& [key, text] : materialAttributes(m)) w.attr(key, std::string_view(text));
      w.closeEmpty();
    }
    w.end(1, "materials");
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
