// PortRef: a link to one output port of a node (Node::links, MaterialLayer::mask, EvalOptions::outputs).
// Its parse()/to() live in document.cpp.
#pragma once

#include <string>
#include <string_view>

namespace orogen {

// A link to a node's output: `NODE` (its height) or `NODE:PORT` in files, on the command line and in the
// editor. Node ids cannot contain ':', so the text is unambiguous.
struct PortRef {
  std::string node;  // node id; empty: no link
  std::string port;  // output port name; empty: `height`

  bool empty() const { return node.empty(); }
  std::string text() const { return port.empty() ? node : node + ":" + port; }
  // Splits at the first ':'. "NODE:height" is normalised to plain NODE (so equal links compare equal).
  static PortRef parse(std::string_view text);
  // Node `node`'s output `port` (a PortSpec name; "height" becomes the plain link).
  static PortRef to(std::string node, std::string_view port);
  bool operator==(const PortRef&) const = default;
};

}  // namespace orogen
