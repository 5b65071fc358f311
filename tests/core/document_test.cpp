#include "core/document.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/terrain_size.hpp"

namespace orogen {
namespace {

TEST(Error, DescribeOrdersFileLineNodeParameter) {
  Error e = Error::usage("must be between 1 and 16");
  e.forParameter("octaves").inNode("fbm").inFile("alps.xml", 12);
  EXPECT_EQ(e.describe(), "alps.xml:12: node 'fbm': parameter 'octaves': must be between 1 and 16");
  e.inNode("other");  // innermost context wins
  EXPECT_EQ(e.context().node, "fbm");
}

TEST(Document, AddNodeGivesUniqueIdsAndDefaults) {
  Document d;
  auto a = d.addNode("constant");
  ASSERT_TRUE(a);
  auto b = d.addNode("constant");
  ASSERT_TRUE(b);
  EXPECT_EQ(d.nodes[0].id, "constant");
  EXPECT_EQ(d.nodes[1].id, "constant-2");
  EXPECT_FLOAT_EQ(d.nodes[0].params.getFloat("height"), 0.5f);
  EXPECT_TRUE(d.validate());
}

TEST(Document, UnknownTypeListsKnownTypes) {
  Document d;
  auto r = d.addNode("fractal");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message().find("unknown node type 'fractal' (known: "), std::string::npos);
  EXPECT_NE(r.error().message().find("constant"), std::string::npos);
}

TEST(Document, ApplySettingByIdAndName) {
  Document d;
  ASSERT_TRUE(d.addNode("constant"));
  d.nodes[0].name = "Base";
  ASSERT_TRUE(d.applySetting("constant.height=0.25"));
  EXPECT_FLOAT_EQ(d.nodes[0].params.getFloat("height"), 0.25f);
  ASSERT_TRUE(d.applySetting("Base.height=0.75"));
  EXPECT_FLOAT_EQ(d.nodes[0].params.getFloat("height"), 0.75f);

  auto bad = d.applySetting("constant.height=7");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().describe(),
            "node 'constant': parameter 'height': value 7 is out of range: must be between -1 and 2");
  EXPECT_FALSE(d.applySetting("nosuch.height=1"));
  EXPECT_FALSE(d.applySetting("constant.height"));
  EXPECT_FALSE(d.applySetting("height=1"));
}

TEST(Document, ValidateRejectsBadLinks) {
  Document d;
  ASSERT_TRUE(d.addNode("constant"));
  ASSERT_TRUE(d.addNode("constant"));
  d.nodes[0].link(kMaskKey) = PortRef::parse("constant-2");  // below, not above
  auto st = d.validate();
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().context().node, "constant");
  d.nodes[0].link(kMaskKey) = PortRef::parse("missing");
  EXPECT_FALSE(d.validate());
  d.nodes[0].link(kMaskKey) = {};
  d.nodes[1].id = "constant";
  EXPECT_FALSE(d.validate()) << "duplicate ids";
  d.nodes[1].id = "bad id";
  EXPECT_FALSE(d.validate()) << "invalid characters";
}

// Issue 27: the terrain is Document::output, not the last node.
TEST(DocumentOutput, AddNodeMakesTheNewNodeTheOutputAndReadsTheOldOne) {
  Document d;
  EXPECT_EQ(d.outputNode(), nullptr);
  ASSERT_TRUE(d.addNode("fbm"));
  EXPECT_EQ(d.output, PortRef::parse("fbm"));
  d.output = {};  // a flat terrain: the next node reads nothing
  ASSERT_TRUE(d.addNode("terrace"));
  EXPECT_TRUE(d.nodes[1].link(kInputKey).empty());
  EXPECT_EQ(d.output, PortRef::parse("terrace"));
  d.output = PortRef::parse("fbm");
  ASSERT_TRUE(d.addNode("blur"));
  EXPECT_EQ(d.nodes[2].link(kInputKey), PortRef::parse("fbm")) << "the current output, not the last node";
  EXPECT_EQ(d.outputNode(), &d.nodes[2]);
}

TEST(DocumentOutput, ValidateRefusesAnOutputNamingAMissingNodeOrPort) {
  Document d;
  ASSERT_TRUE(d.addNode("fbm"));
  ASSERT_TRUE(d.addNode("thermal"));
  ASSERT_TRUE(d.validate());
  d.output = PortRef::parse("gone");
  auto st = d.validate();
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().message(), "output 'gone' names no node (nodes: fbm, thermal)");
  d.output = PortRef::parse("fbm:flow");
  st = d.validate();
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().message(), "output 'fbm:flow': a fbm node has no port 'flow' (ports: height)");
  d.output = PortRef::parse("thermal:talus");
  EXPECT_TRUE(d.validate());
  d.namedOutputs = {{"rock-mask", PortRef::parse("thermal:nope")}};
  st = d.validate();
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().message().substr(0, 42), "output 'outputs.rock-mask' 'thermal:nope':");
  d.namedOutputs = {{"Rock", PortRef::parse("thermal")}};
  EXPECT_FALSE(d.validate());
  d.namedOutputs = {{"a", PortRef::parse("thermal")}, {"a", PortRef::parse("fbm")}};
  st = d.validate();
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().message(), "duplicate output name 'outputs.a'");
}

TEST(DocumentOutput, NamedOutputsResolveAndRemovingTheOutputsNodeRelinks) {
  Document d;
  ASSERT_TRUE(d.addNode("fbm"));
  ASSERT_TRUE(d.addNode("thermal"));
  d.namedOutputs = {{"rock-mask", PortRef::parse("thermal:talus")}, {"base", PortRef::parse("thermal")}};
  EXPECT_EQ(*d.findOutput("outputs.rock-mask"), PortRef::parse("thermal:talus"));
  auto none = d.findOutput("outputs.nope");
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().message(), "no output 'outputs.nope' (named outputs: outputs.rock-mask, outputs.base)");
  EXPECT_EQ(*d.findOutput("thermal:talus"), PortRef::parse("thermal:talus")) << "node ports as before";
  // The thermal node goes: what read its height reads its input, what read another port reads nothing.
  d.unlinkOutputs("thermal", d.nodes[1].link(kInputKey));
  EXPECT_EQ(d.output, PortRef::parse("fbm"));
  EXPECT_EQ(d.namedOutputs[1].link, PortRef::parse("fbm"));
  EXPECT_TRUE(d.namedOutputs[0].link.empty());
}

TEST(Document, TerrainSettingsValidated) {
  TerrainSettings t;
  EXPECT_TRUE(t.validate());
  t.width = 1;
  EXPECT_FALSE(t.validate());
  t.width = 16386;
  EXPECT_FALSE(t.validate());
  t.width = 16385;
  EXPECT_TRUE(t.validate());
  t.sizeMetres = 0;
  EXPECT_FALSE(t.validate());
}

TEST(TerrainSize, ParsesNumbersPairsAndPresets) {
  auto a = parseTerrainSize("1025");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->width, 1025);
  EXPECT_EQ(a->height, 1025);
  auto b = parseTerrainSize("2049x513");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->width, 2049);
  EXPECT_EQ(b->height, 513);
  auto c = parseTerrainSize("unreal-2017");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->width, 2017);
  auto d = parseTerrainSize("unity-4097");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->width, 4097);
}

TEST(TerrainSize, RejectsWithAllowedRange) {
  auto r = parseTerrainSize("-3");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message(), "-3: must be between 2 and 16385");
  EXPECT_EQ(r.error().exitCode(), 2);
  EXPECT_FALSE(parseTerrainSize("16386"));
  EXPECT_FALSE(parseTerrainSize("10x"));
  EXPECT_FALSE(parseTerrainSize("unreal-2000"));
}

TEST(TerrainSize, WarnsAboutEngineSizes) {
  EXPECT_EQ(engineSizeWarning({2017, 2017}), "");
  EXPECT_EQ(engineSizeWarning({1025, 1025}), "");
  const auto w = engineSizeWarning({2000, 2000});
  EXPECT_NE(w.find("1009 or 2017"), std::string::npos) << w;
  EXPECT_NE(w.find("1025 or 2049"), std::string::npos) << w;
  EXPECT_NE(engineSizeWarning({1025, 513}).find("not square"), std::string::npos);
}

}  // namespace
}  // namespace orogen
