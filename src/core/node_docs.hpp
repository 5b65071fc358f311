// The generated node reference (docs/nodes.md): every registered node type's schema as Markdown.
//
// docs/nodes.md is this function's output, committed; a core test (NodeDocs.UpToDate) fails when it is
// stale. Regenerate it after changing any node's parameters, help or notes:
//   OROGEN_UPDATE_DOCS=1 OROGEN_SOURCE_DIR=$PWD <build>/tests/core/core_tests --gtest_filter='NodeDocs.*'
#pragma once

#include <string>

namespace orogen {

// Markdown: a section per category, a heading, help and notes per node, and a table of its parameters
// (key, label, type, allowed range, default, unit, help), including the common blend/weight parameters.
std::string nodesReferenceMarkdown();

}  // namespace orogen
