#include "io/project.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include "core/evaluator.hpp"
#include "io/atomic_file.hpp"
#include "io/io_test_util.hpp"
#include "io/presets.hpp"

namespace orogen::io {
namespace {
namespace fs = std::filesystem;
using test::slurp;
using test::spit;

#define ASSERT_TRUE_NOEXIT(x) EXPECT_TRUE(bool(x))

Document sampleDocument() {
  Document d;
  d.terrain.width = 65;
  d.terrain.height = 33;
  d.terrain.sizeMetres = 1234.5;
  d.terrain.maxHeightMetres = 987.25;
  d.terrain.seed = 4000000000u;
  ASSERT_TRUE_NOEXIT(d.addNode("constant"));
  ASSERT_TRUE_NOEXIT(d.addNode("constant"));
  Node* a = &d.nodes[0];  // (pointers from addNode() are invalidated by the next addNode())
  Node* b = &d.nodes[1];
  a->name = "Base \"quoted\" <&> tab\tnewline\nend";
  EXPECT_TRUE(a->params.set("height", 0.1));
  b->enabled = false;
  EXPECT_TRUE(b->params.setFromText("blend", "add"));
  EXPECT_TRUE(b->params.set("weight", 0.3333333333333333));
  b->link(kInputKey) = PortRef::parse(a->id);
  b->link(kMaskKey) = PortRef::parse(a->id);
  return d;
}

TEST(Project, RoundTripIsByteIdenticalAndEqual) {
  const Document d = sampleDocument();
  ViewSettings view;
  view.camera.yawDegrees = 12.345678f;
  view.palette.rock = {0.1f, 0.2f, 0.3f};
  view.shading = ShadingMode::Height;
  view.wireframe = true;
  const std::string xml = projectToXml(d, &view);
  auto p = parseProject(xml, "a.xml");
  ASSERT_TRUE(p) << p.error().describe();
  EXPECT_EQ(p->document, d);
  ASSERT_TRUE(p->view.has_value());
  EXPECT_EQ(*p->view, view);
  EXPECT_EQ(projectToXml(p->document, &*p->view), xml);
  // Without a view, no <view> element, and none comes back.
  auto q = parseProject(projectToXml(d), "b.xml");
  ASSERT_TRUE(q);
  EXPECT_FALSE(q->view.has_value());
}

TEST(Project, OneParameterChangeIsOneLineDiff) {
  Document d = sampleDocument();
  const std::string before = projectToXml(d);
  ASSERT_TRUE(d.nodes[0].params.set("height", 0.7));
  const std::string after = projectToXml(d);
  std::istringstream a(before), b(after);
  std::string la, lb;
  int diffs = 0, lines = 0;
  while (std::getline(a, la) && std::getline(b, lb)) {
    ++lines;
    diffs += la != lb;
  }
  EXPECT_EQ(diffs, 1);
  EXPECT_GT(lines, 5);
}

TEST(Project, LoadThenEvaluateGivesIdenticalHeights) {
  const Document d = sampleDocument();
  auto p = parseProject(projectToXml(d), "a.xml");
  ASSERT_TRUE(p);
  auto r1 = evaluate(d);
  auto r2 = evaluate(p->document);
  ASSERT_TRUE(r1 && r2);
  EXPECT_EQ(*r1->heightmap, *r2->heightmap);
}

std::string errorOf(const std::string& xml) {
  auto p = parseProject(xml, "t.xml");
  EXPECT_FALSE(p) << "expected an error for:\n" << xml;
  return p ? std::string() : p.error().describe();
}

const char* kHead = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<orogen-project version=\"1\">\n";

TEST(Project, SeaLevelRoundTripsAndIsAbsentWithoutASea) {
  Document d = sampleDocument();
  const std::string dry = projectToXml(d);
  EXPECT_EQ(dry.find("sea-level-m"), std::string::npos) << "no sea, no attribute: old readers still load it";
  d.terrain.hasSea = true;
  d.terrain.seaLevelMetres = -12.375;
  const std::string xml = projectToXml(d);
  EXPECT_NE(xml.find("sea-level-m=\"-12.375\""), std::string::npos) << xml;
  auto p = parseProject(xml, "s.xml");
  ASSERT_TRUE(p) << p.error().describe();
  EXPECT_TRUE(p->document.terrain.hasSea);
  EXPECT_EQ(p->document.terrain.seaLevelMetres, -12.375);
  auto q = parseProject(dry, "s.xml");
  ASSERT_TRUE(q);
  EXPECT_FALSE(q->document.terrain.hasSea);
  const std::string e = errorOf(std::string(kHead) + "  <terrain sea-level-m=\"1e6\"/>\n</orogen-project>\n");
  EXPECT_NE(e.find("sea-level-m=\"1e6\": must be a number between -100000 and 100000"), std::string::npos) << e;
}

TEST(ProjectErrors, MalformedXmlNamesTheLine) {
  const std::string e = errorOf(std::string(kHead) + "  <terrain width=\"65\"/>\n  <node id=\"a\" type=\"constant\">\n</orogen-project>\n");
  EXPECT_EQ(e.rfind("t.xml:", 0), 0u) << e;
  EXPECT_NE(e.find("malformed XML"), std::string::npos) << e;
  EXPECT_NE(e.find("t.xml:4:"), std::string::npos) << e;
  EXPECT_EQ(errorOf(""), "t.xml: malformed XML: the file is empty");
}

TEST(ProjectErrors, UnknownNodeType) {
  const std::string e =
      errorOf(std::string(kHead) + "  <terrain/>\n\n  <node id=\"x\" type=\"fractal\" name=\"X\"/>\n</orogen-project>\n");
  EXPECT_EQ(e.rfind("t.xml:5: node 'x': unknown node type 'fractal' (known: constant", 0), 0u) << e;
}

TEST(ProjectErrors, UnknownAndOutOfRangeParameters) {
  const std::string unknown = errorOf(std::string(kHead) +
                                      "  <node id=\"a\" type=\"constant\">\n    <param key=\"hieght\" value=\"1\"/>\n"
                                      "  </node>\n</orogen-project>\n");
  EXPECT_EQ(unknown.rfind("t.xml:4: node 'a': parameter 'hieght': unknown parameter (known: height", 0), 0u)
      << unknown;
  const std::string range = errorOf(std::string(kHead) +
                                    "  <node id=\"a\" type=\"constant\">\n    <param key=\"height\" value=\"5\"/>\n"
                                    "  </node>\n</orogen-project>\n");
  EXPECT_EQ(range, "t.xml:4: node 'a': parameter 'height': value 5 is out of range: must be between -1 and 2");
  const std::string nan = errorOf(std::string(kHead) +
                                  "  <node id=\"a\" type=\"constant\">\n    <param key=\"height\" value=\"nan\"/>\n"
                                  "  </node>\n</orogen-project>\n");
  EXPECT_EQ(nan.rfind("t.xml:4: node 'a': parameter 'height': ", 0), 0u) << nan;
}

TEST(ProjectErrors, MissingInputId) {
  const std::string e = errorOf(std::string(kHead) + "  <node id=\"a\" type=\"constant\"/>\n" +
                                "  <node id=\"b\" type=\"constant\" input=\"zzz\"/>\n</orogen-project>\n");
  EXPECT_EQ(e, "t.xml:4: node 'b': input 'zzz' names no node (nodes: a)") << e;
}

const char* kHead3 = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<orogen-project version=\"3\">\n";

TEST(Project, LinksMayNameANodeFurtherDownButNotFormACycle) {
  // A link to a node below is fine (evaluation runs inputs first, whatever the order).
  auto below = parseProject(std::string(kHead3) + "  <node id=\"a\" type=\"blur\" input=\"b\"/>\n" +
                                "  <node id=\"b\" type=\"constant\"/>\n</orogen-project>\n", "t.xml");
  ASSERT_TRUE(below.ok()) << below.error().describe();
  EXPECT_EQ(below->document.nodes[0].link(kInputKey).node, "b");
  const std::string cycle = errorOf(std::string(kHead3) + "  <node id=\"a\" type=\"blur\" input=\"b\"/>\n" +
                                    "  <node id=\"b\" type=\"blur\" input=\"a\"/>\n</orogen-project>\n");
  EXPECT_EQ(cycle, "t.xml:3: node 'a': input 'b' would form a cycle: 'b' already depends on this node's output") << cycle;
  const std::string self = errorOf(std::string(kHead3) + "  <node id=\"a\" type=\"blur\" input=\"a\"/>\n</orogen-project>\n");
  EXPECT_EQ(self, "t.xml:3: node 'a': input 'a': a node cannot take its own output") << self;
}

TEST(Project, OldFilesLinkEachEmptyInputToTheNodeAboveAndVersion3KeepsItEmpty) {
  const std::string body = "  <node id=\"a\" type=\"constant\"/>\n  <node id=\"b\" type=\"blur\"/>\n"
                           "  <node id=\"c\" type=\"ridged\"/>\n</orogen-project>\n";
  auto old = parseProject(std::string(kHead) + body, "t.xml");
  ASSERT_TRUE(old.ok()) << old.error().describe();
  EXPECT_TRUE(old->document.nodes[0].link(kInputKey).empty());  // nothing above the first
  EXPECT_EQ(old->document.nodes[1].link(kInputKey).node, "a");
  EXPECT_EQ(old->document.nodes[2].link(kInputKey).node, "b");  // a generator blends with its input
  auto v3 = parseProject(std::string(kHead3) + body, "t.xml");
  ASSERT_TRUE(v3.ok()) << v3.error().describe();
  for (const Node& n : v3->document.nodes) EXPECT_TRUE(n.link(kInputKey).empty()) << n.id;
  // Saved, the old file's links are written out, so it reads the same as version 3.
  auto again = parseProject(projectToXml(old->document, nullptr), "t.xml");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->document, old->document);
}

// A canonical version 3 file as this build writes it: version 4, the terrain output on the last node.
std::string upgradedToV4(std::string xml) {
  const auto v = xml.find("version=\"3\"", xml.find("<orogen-project"));
  if (v == std::string::npos) return xml;
  xml.replace(v, 11, "version=\"4\"");
  std::string last;
  for (auto at = xml.find("<node id=\""); at != std::string::npos; at = xml.find("<node id=\"", at + 1))
    last = xml.substr(at + 10, xml.find('"', at + 10) - at - 10);
  auto at = xml.find("  <materials>");
  if (at == std::string::npos) at = xml.find("  <view>");
  if (at == std::string::npos) at = xml.find("</orogen-project>");
  xml.insert(at, last.empty() ? std::string("  <output/>\n") : "  <output input=\"" + last + "\"/>\n");
  return xml;
}

// Issue 27: an old (version 3) file's terrain is its last node; read into the explicit output, it evaluates
// to the same heights with the same content key as the node itself, and a save writes version 4.
TEST(ProjectOutput, AVersion3FileGetsAnOutputOnItsLastNode) {
  const std::string v3 = std::string(kHead3) +
                         "  <terrain width=\"33\" height=\"33\" size-m=\"1000\" max-height-m=\"100\" seed=\"3\"/>\n"
                         "  <node id=\"base\" type=\"fbm\" name=\"Base\" enabled=\"true\"/>\n"
                         "  <node id=\"side\" type=\"ridged\" name=\"Side\" enabled=\"true\"/>\n"
                         "  <node id=\"top\" type=\"terrace\" name=\"Top\" enabled=\"true\" input=\"base\"/>\n"
                         "</orogen-project>\n";
  auto p = parseProject(v3, "old.xml");
  ASSERT_TRUE(p) << p.error().describe();
  const Document& d = p->document;
  EXPECT_EQ(d.output, PortRef::parse("top"));
  ASSERT_NE(d.outputNode(), nullptr);
  EXPECT_EQ(d.outputNode()->id, "top");
  EXPECT_TRUE(d.namedOutputs.empty());
  // The same heights and key as the last node itself (as before version 4: EvalOptions::outputs of "top").
  EvalOptions opt;
  opt.outputs = {PortRef::parse("top")};
  auto r = evaluate(d, opt);
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_EQ(*r->heightmap, *r->outputs[0]);
  Document asStack;  // the same nodes built as a stack: Document::addNode keeps the last node the output
  asStack.terrain = d.terrain;
  ASSERT_TRUE(asStack.addNode("fbm"));
  ASSERT_TRUE(asStack.addNode("ridged"));
  ASSERT_TRUE(asStack.addNode("terrace"));
  asStack.nodes[0].id = "base";
  asStack.nodes[1].id = "side";
  asStack.nodes[2].id = "top";
  asStack.nodes[1].link(kInputKey) = {};
  asStack.nodes[2].link(kInputKey) = PortRef::parse("base");
  asStack.output = PortRef::parse("top");
  EXPECT_EQ(*contentKey(d), *contentKey(asStack));
  EXPECT_EQ(*contentKey(d), r->contentKey);
  // The output adds nothing to the key: a key computed before version 4 (the last node's) is unchanged.
  Document lastOnly = d;
  lastOnly.output = PortRef::parse("side");
  EXPECT_NE(*contentKey(lastOnly), *contentKey(d)) << "the output decides the terrain, not the order";
  const std::string saved = projectToXml(d);
  EXPECT_NE(saved.find("<orogen-project version=\"4\">"), std::string::npos);
  EXPECT_NE(saved.find("  <output input=\"top\"/>\n"), std::string::npos) << saved;
  // An empty version 3 document: a flat terrain, no output.
  auto empty = parseProject(std::string(kHead3) + "</orogen-project>\n", "e.xml");
  ASSERT_TRUE(empty);
  EXPECT_TRUE(empty->document.output.empty());
}

// Version 4: the terrain output and named outputs round-trip (not the last node; a port; a canvas position).
TEST(ProjectOutput, OutputAndNamedOutputsRoundTrip) {
  Document d;
  ASSERT_TRUE(d.addNode("fbm"));
  ASSERT_TRUE(d.addNode("thermal"));
  ASSERT_TRUE(d.addNode("ridged"));  // last, but not the terrain
  d.output = PortRef::parse("thermal");
  d.outputX = 420.0f;
  d.outputY = -40.0f;
  d.outputPlaced = true;
  d.namedOutputs = {{"rock-mask", PortRef::parse("thermal:talus")}, {"ridges", PortRef::parse("ridged")}};
  ASSERT_TRUE(d.validate()) << d.validate().error().describe();
  const std::string xml = projectToXml(d);
  EXPECT_NE(xml.find("  <output input=\"thermal\" x=\"420\" y=\"-40\"/>\n"
                     "  <output name=\"rock-mask\" input=\"thermal:talus\"/>\n"
                     "  <output name=\"ridges\" input=\"ridged\"/>\n"),
            std::string::npos)
      << xml;
  auto p = parseProject(xml, "a.xml");
  ASSERT_TRUE(p) << p.error().describe();
  EXPECT_EQ(p->document, d);
  EXPECT_EQ(projectToXml(p->document), xml);
  EXPECT_EQ(*p->document.findOutput("outputs.rock-mask"), PortRef::parse("thermal:talus"));
  Document flat;
  ASSERT_TRUE(flat.addNode("fbm"));
  flat.output = {};
  auto q = parseProject(projectToXml(flat), "b.xml");
  ASSERT_TRUE(q) << q.error().describe();
  EXPECT_TRUE(q->document.output.empty()) << "<output/>: a flat terrain";
}

TEST(ProjectOutput, ABadOutputElementIsAFileLineError) {
  const std::string head = std::string("<?xml version=\"1.0\"?>\n<orogen-project version=\"4\">\n") +
                           "  <node id=\"a\" type=\"thermal\"/>\n";
  EXPECT_EQ(errorOf(head + "  <output input=\"b\"/>\n</orogen-project>\n"),
            "t.xml:4: <output> input 'b': no node with id or name 'b' (ids: a)");
  EXPECT_EQ(errorOf(head + "  <output input=\"a:flow\"/>\n</orogen-project>\n").substr(0, 48),
            "t.xml:4: <output> input 'a:flow': a thermal node");
  EXPECT_EQ(errorOf(head + "</orogen-project>\n").substr(0, 25), "t.xml:2: no <output> elem");
  EXPECT_EQ(errorOf(head + "  <output input=\"a\"/>\n  <output input=\"a\"/>\n</orogen-project>\n"),
            "t.xml:5: a second <output> without a name: the document has one terrain output");
  EXPECT_EQ(errorOf(head + "  <output input=\"a\"/>\n  <output name=\"Rock\" input=\"a\"/>\n</orogen-project>\n"),
            "t.xml:5: output name 'Rock' is not valid: use 1-64 of a-z, 0-9 and '-'");
  EXPECT_EQ(errorOf(head + "  <output input=\"a\"/>\n  <output name=\"m\" input=\"a\"/>\n"
                           "  <output name=\"m\" input=\"a\"/>\n</orogen-project>\n"),
            "t.xml:6: duplicate output name 'outputs.m'");
  EXPECT_EQ(errorOf(head + "  <output input=\"a\" z=\"1\"/>\n</orogen-project>\n"),
            "t.xml:4: <output>: unknown attribute 'z' (known: name, input, x, y)");
  EXPECT_EQ(errorOf(head + "  <output input=\"a\"/>\n  <node id=\"b\" type=\"fbm\"/>\n</orogen-project>\n"),
            "t.xml:5: <node> after an <output>: the outputs follow the nodes");
  // Version 3 has no <output> element.
  EXPECT_EQ(errorOf(std::string(kHead3) + "  <output input=\"a\"/>\n</orogen-project>\n").substr(0, 40),
            "t.xml:3: unknown element <output> inside");
}

TEST(ProjectErrors, NewerFormatVersion) {
  const std::string e = errorOf("<?xml version=\"1.0\"?>\n\n<orogen-project version=\"5\">\n</orogen-project>\n");
  EXPECT_EQ(e, "t.xml:3: format version 5 is newer than this Orogen reads (4): update Orogen to open this file");
}

TEST(ProjectErrors, CanvasPositionsNeedBothCoordinatesAndAreRefusedInOldFiles) {
  EXPECT_EQ(errorOf(std::string(kHead3) + "  <node id=\"a\" type=\"constant\" x=\"4\"/>\n</orogen-project>\n"),
            "t.xml:3: node 'a': give both x and y (its position on the graph canvas) or neither");
  EXPECT_EQ(errorOf(std::string(kHead3) + "  <node id=\"a\" type=\"constant\" x=\"4\" y=\"2e7\"/>\n</orogen-project>\n")
                .rfind("t.xml:3: <node> y=\"2e7\": must be a number between -1000000", 0),
            0u);
  EXPECT_EQ(errorOf(std::string(kHead) + "  <node id=\"a\" type=\"constant\" x=\"4\" y=\"2\"/>\n</orogen-project>\n")
                .rfind("t.xml:3: <node>: unknown attribute 'x'", 0),
            0u);
  auto ok = parseProject(std::string(kHead3) + "  <node id=\"a\" type=\"constant\" x=\"-40\" y=\"120\"/>\n</orogen-project>\n", "t.xml");
  ASSERT_TRUE(ok.ok()) << ok.error().describe();
  EXPECT_TRUE(ok->document.nodes[0].placed);
  EXPECT_EQ(ok->document.nodes[0].x, -40.0f);
  EXPECT_EQ(ok->document.nodes[0].y, 120.0f);
  const std::string text = projectToXml(ok->document, nullptr);
  EXPECT_NE(text.find("<node id=\"a\" type=\"constant\" name=\"Constant\" enabled=\"true\" x=\"-40\" y=\"120\">"), std::string::npos) << text;
}

TEST(ProjectErrors, LinkToAPortTheNodeLacks) {
  const std::string e = errorOf(std::string(kHead) + "  <node id=\"a\" type=\"constant\"/>\n" +
                                "  <node id=\"b\" type=\"constant\" mask=\"a:flow\"/>\n</orogen-project>\n");
  EXPECT_EQ(e, "t.xml:4: node 'b': mask 'a:flow': a constant node has no port 'flow' (ports: height)") << e;
  const std::string slot = errorOf(std::string(kHead) + "  <node id=\"a\" type=\"constant\"/>\n" +
                                   "  <node id=\"b\" type=\"constant\" input2=\"a\"/>\n</orogen-project>\n");
  EXPECT_EQ(slot, "t.xml:4: node 'b': a constant node has no input 'input2' (inputs: input, mask)") << slot;
}

TEST(ProjectErrors, OtherMistakes) {
  EXPECT_NE(errorOf("<svg/>").find("not an Orogen project"), std::string::npos);
  EXPECT_NE(errorOf(std::string(kHead) + "  <terrain widht=\"3\"/>\n</orogen-project>").find(
                "t.xml:3: <terrain>: unknown attribute 'widht'"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kHead) + "  <terrain width=\"1\"/>\n</orogen-project>").find(
                "t.xml:3: <terrain> width=\"1\": must be a number between 2 and 16385"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kHead) + "  <node id=\"a\" type=\"constant\"/>\n  <node id=\"a\" type=\"constant\"/>\n</orogen-project>")
                .find("t.xml:4: duplicate node id 'a'"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kHead) + "  <nodes/>\n</orogen-project>").find("t.xml:3: unknown element <nodes>"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kHead) + "  <node id=\"a b\" type=\"constant\"/>\n</orogen-project>").find("not valid"),
            std::string::npos);
}

struct ProjectFiles : test::TempDirTest {};

TEST_F(ProjectFiles, SaveKeepsBackupAndLoadsBack) {
  const fs::path file = dir / "t.xml";
  Document d = sampleDocument();
  ASSERT_TRUE(saveProject(file, d));
  EXPECT_FALSE(fs::exists(dir / "t.xml.bak"));
  const std::string first = slurp(file);
  ASSERT_TRUE(d.nodes[0].params.set("height", 0.9));
  ASSERT_TRUE(saveProject(file, d));
  EXPECT_EQ(slurp(dir / "t.xml.bak"), first);
  auto p = loadProject(file);
  ASSERT_TRUE(p) << p.error().describe();
  EXPECT_EQ(p->document, d);
  // load -> save -> same bytes
  ASSERT_TRUE(saveProject(dir / "u.xml", p->document));
  EXPECT_EQ(slurp(dir / "u.xml"), slurp(file));
}

TEST_F(ProjectFiles, FailedSaveLeavesTheOldFileUntouched) {
  const fs::path file = dir / "t.xml";
  Document d = sampleDocument();
  ASSERT_TRUE(saveProject(file, d));
  const std::string before = slurp(file);
  ASSERT_TRUE(d.nodes[0].params.set("height", 0.9));
  setAtomicWriteFailureForTesting(true);
  const Status st = saveProject(file, d);
  setAtomicWriteFailureForTesting(false);
  EXPECT_FALSE(st);
  EXPECT_EQ(slurp(file), before);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  // Into a folder that does not exist: an error naming the file.
  const Status missing = saveProject(dir / "nope" / "t.xml", d);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().describe().find("does not exist"), std::string::npos);
}

TEST_F(ProjectFiles, LoadErrorsNameTheFile) {
  auto missing = loadProject(dir / "absent.xml");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().describe().find("absent.xml"), std::string::npos);
  spit(dir / "bad.xml", "<orogen-project version=\"1\">\n<node id=\"a\" type=\"x\"/>\n</orogen-project>\n");
  auto bad = loadProject(dir / "bad.xml");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().describe().rfind((dir / "bad.xml").string() + ":2: node 'a': unknown node type 'x'", 0), 0u)
      << bad.error().describe();
  EXPECT_EQ(bad.error().exitCode(), 1);
}

TEST(Presets, EveryPresetLoadsRoundTripsAndEvaluates) {
  const auto names = presetNames();
  for (const char* required : {"perlin", "fbm", "ridged", "inverse-ridged", "diamond-square", "midpoint", "terrace",
                               "alpine", "rolling-hills", "rice-terraces"})
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
  EXPECT_NE(std::find(names.begin(), names.end(), std::string(kDefaultPreset)), names.end());
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const std::string_view xml = embeddedPresetXml(name);
    ASSERT_FALSE(xml.empty());
    auto p = parseProject(xml, name + ".xml");
    ASSERT_TRUE(p) << p.error().describe();
    // Presets are stored in canonical form (version 3), so a save reproduces them byte for byte, upgraded:
    // version 4 and an <output> on the last node after the nodes.
    EXPECT_EQ(projectToXml(p->document, p->view ? &*p->view : nullptr), upgradedToV4(std::string(xml)));
    auto loaded = loadPreset(name);
    ASSERT_TRUE(loaded) << loaded.error().describe();
    EvalOptions opt;
    opt.width = 33;
    opt.height = 33;
    auto r = evaluate(loaded->document, opt);
    ASSERT_TRUE(r) << r.error().describe();
    EXPECT_GT(r->stats.max, r->stats.min) << "a flat preset";
  }
}

TEST(Presets, SeedAlgorithmPresetsUseTheAlgorithmAsNodeId) {
  for (const char* name : {"perlin", "fbm", "ridged", "inverse-ridged", "diamond-square", "midpoint", "terrace"}) {
    auto p = loadPreset(name);
    ASSERT_TRUE(p) << p.error().describe();
    const Node* n = p->document.findNode(name);
    ASSERT_NE(n, nullptr) << name;
    EXPECT_EQ(n->typeName(), name);
  }
}

TEST(Presets, UnknownPresetListsTheKnownOnes) {
  auto p = loadPreset("atlantis");
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().exitCode(), 2);
  EXPECT_NE(p.error().message().find("unknown preset 'atlantis' (known: "), std::string::npos);
  EXPECT_NE(p.error().message().find("fbm"), std::string::npos);
  EXPECT_FALSE(loadPreset("../etc/passwd"));
}

// <view> values are checked against the view field table, the ranges the View panel and `orogen render` use.
TEST(Project, ViewValuesOutsideTheTablesRangeNameTheFileLineAndRange) {
  const std::string head = "<orogen-project version=\"1\">\n  <terrain width=\"33\" height=\"33\"/>\n  <view>\n";
  auto p = parseProject(head + "    <shading exaggeration=\"160\"/>\n  </view>\n</orogen-project>\n", "v.xml");
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().describe(), "v.xml:4: <shading> exaggeration=\"160\": must be a number between 0 and 100");
  auto q = parseProject(head + "    <thresholds sand-height=\"11\"/>\n  </view>\n</orogen-project>\n", "v.xml");
  ASSERT_FALSE(q);
  EXPECT_NE(q.error().describe().find("must be a number between -10 and 10"), std::string::npos) << q.error().describe();
  auto r = parseProject(head + "    <shading mode=\"shiny\"/>\n  </view>\n</orogen-project>\n", "v.xml");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().describe(), "v.xml:4: <shading> mode=\"shiny\": must be one of: slope, height, normals, flat");
  auto s = parseProject(head + "    <sun glow=\"1\"/>\n  </view>\n</orogen-project>\n", "v.xml");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().describe().find("unknown attribute 'glow' (known: azimuth, elevation, shadows, ambient-occlusion, ao-radius, sky)"), std::string::npos)
      << s.error().describe();
  // What project files have always accepted still loads (an old editor could save these by typing a value).
  auto ok = parseProject(head + "    <shading exaggeration=\"100\"/>\n    <sun azimuth=\"-30\" elevation=\"-5\"/>\n"
                         "    <thresholds snow-height=\"5\" height-blend=\"10\" slope-blend=\"90\"/>\n"
                         "  </view>\n</orogen-project>\n", "v.xml");
  ASSERT_TRUE(ok) << ok.error().describe();
  EXPECT_FLOAT_EQ(ok->view->exaggeration, 100.0f);
  EXPECT_FLOAT_EQ(ok->view->thresholds.snowHeight, 5.0f);
}

}  // namespace
}  // namespace orogen::io
