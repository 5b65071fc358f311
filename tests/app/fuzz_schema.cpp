// The node schema for the CLI fuzz test (cli_fuzz.py): one small project per node type, and every parameter of
// every type as one tab-separated line on stdout, read from the registry (so a new node or parameter is fuzzed
// without touching the test).
//
//   orogen_fuzz_schema OUT_DIR [IMAGE]
//
// OUT_DIR/TYPE.xml: a 33x33 terrain (with a sea level) with an fbm node `base` and one node `n` of TYPE (its
// input, and for combiners its second input, linked to `base`); an image node reads IMAGE, an lsystem node gets
// an axiom and rules, so that every project evaluates before the test changes one parameter.
// Lines: TYPE <tab> PROJECT <tab> NODE <tab> KEY <tab> int|float|bool|enum|text <tab> MIN <tab> MAX <tab> CHOICES
// (CHOICES: enum names separated by '|').
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/document.hpp"
#include "core/node.hpp"
#include "core/params.hpp"
#include "io/project.hpp"

namespace {

std::string number(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("0");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace orogen;
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: orogen_fuzz_schema OUT_DIR [IMAGE]\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  const std::string image = argc > 2 ? argv[2] : "";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  for (const NodeType* t : NodeRegistry::instance().all()) {
    Document doc;
    doc.terrain.width = doc.terrain.height = 33;
    doc.terrain.sizeMetres = 2000.0;
    doc.terrain.hasSea = true;  // the coast mask needs one
    doc.terrain.seaLevelMetres = 500.0;
    auto base = doc.makeNode("fbm");
    auto node = doc.makeNode(t->type());
    if (!base || !node) {
      std::fprintf(stderr, "orogen_fuzz_schema: cannot make a %s node\n", std::string(t->type()).c_str());
      return 1;
    }
    base->id = "base";
    (void)base->params.set("octaves", 3.0);
    node->id = "n";
    if (t->hasInput(kInputKey)) node->link(kInputKey) = PortRef{"base", {}};
    if (t->hasInput(kInput2Key)) node->link(kInput2Key) = PortRef{"base", {}};
    // Text parameters whose default does not evaluate, set to a working start (the other runs change them).
    if (t->type() == "image" && !image.empty()) (void)node->params.setText("path", image);
    if (t->type() == "lsystem") {
      (void)node->params.setText("axiom", "X");
      (void)node->params.setText("rules", "X=F[+X]-F[-X]+X; F=FF");
      (void)node->params.set("iterations", 3.0);
    }
    doc.nodes.push_back(std::move(*base));
    doc.nodes.push_back(std::move(*node));
    doc.output = PortRef{"n", {}};  // the terrain: the fuzzed node
    const std::filesystem::path project = dir / (std::string(t->type()) + ".xml");
    if (auto st = io::saveProject(project, doc); !st) {
      std::fprintf(stderr, "orogen_fuzz_schema: %s\n", st.error().describe().c_str());
      return 1;
    }
    for (const ParamSpec& p : t->schema()) {
      std::string choices;
      for (std::string_view c : p.choices) {
        if (!choices.empty()) choices += '|';
        choices += c;
      }
      std::printf("%s\t%s\tn\t%s\t%s\t%s\t%s\t%s\n", std::string(t->type()).c_str(), project.string().c_str(),
                  std::string(p.key).c_str(), std::string(paramTypeName(p.type)).c_str(), number(p.min).c_str(),
                  number(p.max).c_str(), choices.c_str());
    }
  }
  return 0;
}
