// docs/nodes.md must be the output of nodesReferenceMarkdown(). Regenerate with
//   OROGEN_UPDATE_DOCS=1 OROGEN_SOURCE_DIR=$PWD <build>/tests/core/core_tests --gtest_filter='NodeDocs.*'
#include "core/node_docs.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/node.hpp"

namespace orogen {
namespace {

TEST(NodeDocs, ListsEveryNodeAndParameter) {
  const std::string md = nodesReferenceMarkdown();
  for (const NodeType* t : NodeRegistry::instance().all()) {
    EXPECT_NE(md.find("### `" + std::string(t->type()) + "`"), std::string::npos) << t->type();
    for (const ParamSpec& p : t->schema())
      EXPECT_NE(md.find("| `" + std::string(p.key) + "` |"), std::string::npos) << t->type() << "." << p.key;
  }
  EXPECT_NE(md.find("| `octaves` | Octaves | int | an integer between 1 and 16 | `8` |"), std::string::npos);
  EXPECT_NE(md.find("cropped"), std::string::npos) << "diamond-square size handling is documented";
  for (const NodeType* t : NodeRegistry::instance().all())
    for (const PortSpec& port : t->outputs())
      EXPECT_NE(md.find("`" + std::string(port.name) + "` ("), std::string::npos) << t->type() << ":" << port.name;
  EXPECT_NE(md.find("Output ports: `height` (The node's terrain (normalised height)); `flow` ("), std::string::npos);
}

TEST(NodeDocs, UpToDate) {
  const char* src = std::getenv("OROGEN_SOURCE_DIR");
  if (!src) GTEST_SKIP() << "OROGEN_SOURCE_DIR not set";
  const std::string path = std::string(src) + "/docs/nodes.md";
  const std::string md = nodesReferenceMarkdown();
  if (std::getenv("OROGEN_UPDATE_DOCS")) {
    std::ofstream out(path, std::ios::binary);
    out << md;
    ASSERT_TRUE(out.good()) << "cannot write " << path;
    return;
  }
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in.good()) << "cannot read " << path;
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_TRUE(ss.str() == md) << path << " is out of date; regenerate it with OROGEN_UPDATE_DOCS=1 "
                                 "OROGEN_SOURCE_DIR=<source> core_tests --gtest_filter='NodeDocs.*'";
}

}  // namespace
}  // namespace orogen
