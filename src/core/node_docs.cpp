#include "core/node_docs.hpp"

#include <string_view>

#include "core/node.hpp"
#include "core/params.hpp"

namespace orogen {
namespace {

std::string cell(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out.empty() ? "" : out;
}

}  // namespace

std::string nodesReferenceMarkdown() {
  std::string md;
  md += "# Node reference\n\n";
  md += "Generated from each node type's parameter schema by `nodesReferenceMarkdown()` "
        "(`src/core/node_docs.cpp`); do not edit by hand. Regenerate with\n"
        "`OROGEN_UPDATE_DOCS=1 OROGEN_SOURCE_DIR=$PWD <build>/tests/core/core_tests "
        "--gtest_filter='NodeDocs.*'` (the core test `NodeDocs.UpToDate` fails while this file is stale).\n\n";
  md += "Heights are normalised: 1 = the document's maximum height. Noise nodes sample world coordinates "
        "(metres), so a document keeps its landforms at any resolution. Every parameter can be set from "
        "the command line as `--set NODE.KEY=VALUE`.\n\n"
        "**Ports.** Every node has the output port `height`; some have more (the erosion nodes' masks). An "
        "input, second input or mask may name `NODE` (its height) or `NODE:PORT`, in the project file, in the "
        "editor's pickers and in `orogen generate --export NODE[:PORT]=FILE`. Masks are 0..1 fields; a mask "
        "input limits a node: out = input + (node - input) × clamp(mask, 0, 1).\n";
  const auto& reg = NodeRegistry::instance();
  for (NodeCategory cat : {NodeCategory::Generator, NodeCategory::Filter, NodeCategory::Combiner}) {
    bool any = false;
    for (const NodeType* t : reg.all()) any = any || t->category() == cat;
    if (!any) continue;
    switch (cat) {
      case NodeCategory::Generator:
        md += "\n## Generators\n\nA generator writes a fresh field and combines it with its input (in a stack, the "
              "node above it) through `blend` and `weight`.\n";
        break;
      case NodeCategory::Filter: md += "\n## Filters\n\nA filter transforms the output of its input node.\n"; break;
      case NodeCategory::Combiner: md += "\n## Combiners\n\nA combiner merges its input with `input2`.\n"; break;
    }
    for (const NodeType* t : reg.all()) {
      if (t->category() != cat) continue;
      md += "\n### `";
      md += t->type();
      md += "`: ";
      md += t->label();
      md += "\n\n";
      md += t->help();
      md += ".\n";
      if (!t->notes().empty()) {
        md += "\n";
        md += t->notes();
        md += "\n";
      }
      md += "\nInputs: ";
      for (const InputSpec& slot : t->inputs())
        md += std::string(&slot == t->inputs().data() ? "" : ", ") + "`" + std::string(slot.key) + "`";
      // A type's own inputs say what they are (the category's are the same everywhere).
      for (const InputSpec& in : t->ownInputs())
        md += " (`" + std::string(in.key) + "`: " + cell(in.help) + (in.required ? "; required" : "") +
              (in.whenEmpty.empty() ? std::string() : "; empty: " + std::string(in.whenEmpty)) + ")";
      md += ". Output ports: ";
      for (const PortSpec& port : t->outputs())
        md += std::string(&port == t->outputs().data() ? "" : "; ") + "`" + std::string(port.name) + "` (" +
              cell(port.help) + ")";
      md += ".\n";
      std::string driven;
      for (const ParamSpec& p : t->schema())
        if (p.perSample) driven += (driven.empty() ? "`" : ", `") + std::string(p.key) + "`";
      if (!driven.empty())
        md += "\nA map may drive " + driven + " (`--link NODE.KEY=OTHER[:PORT][,MIN,MAX]`, docs/file-format.md).\n";
      // On tiles (docs/tiles.md): what a sample depends on.
      md += "\nReach on tiles: ";
      md += reachName(t->reach());
      if (!t->untileable().empty()) {
        md += " (cannot be tiled: " + std::string(t->untileable()) + ")";
      } else if (t->reach() == Reach::Global) {
        // The seam pass's default overlap is the reach; without a bound there is none (core/tiling.hpp).
        md += t->reachSamples(ParamSet(t->schema()), 10.0) > 0
                  ? " (bounded: the seam pass's default overlap is its reach)"
                  : " (no bounded reach: tiles need an explicit `--overlap` and are approximate, "
                    "docs/tiles.md)";
      }
      md += ".\n";
      md += "\n| key | label | type | allowed | default | unit | help |\n";
      md += "| --- | --- | --- | --- | --- | --- | --- |\n";
      for (const ParamSpec& p : t->schema()) {
        md += "| `" + std::string(p.key) + "` | " + cell(p.label) + " | " + std::string(paramTypeName(p.type)) +
              " | " + cell(p.allowedRange()) + " | " +
              (p.type == ParamType::Text ? std::string() : "`" + formatParamValue(p, p.defaultValue) + "`") +
              " | " + cell(p.unit) + " | " + cell(p.help) + " |\n";
      }
    }
  }
  return md;
}

}  // namespace orogen
