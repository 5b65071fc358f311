// Every registered node type in a small document, at its defaults and at each mode: shared by the tests that
// check a promise of every type (EvaluatorPoison.*: every output sample written; TileEvaluation.*: tiles
// match the whole world as the type's reach says).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/document.hpp"
#include "core/node.hpp"

namespace orogen::testing {

// base (fbm) and base2 (ridged) feed one node of `type` called "subject".
inline Document docFor(const NodeType& type, int width = 65, int height = 49) {
  Document d;
  d.terrain.width = width;
  d.terrain.height = height;  // not square: row and column mix-ups show
  (void)d.addNode("fbm");
  d.nodes.back().id = "base";
  (void)d.addNode("ridged");
  d.nodes.back().id = "base2";
  d.nodes.back().link(kInputKey) = PortRef{};
  (void)d.addNode(std::string(type.type()));
  Node& n = d.nodes.back();
  n.id = "subject";
  d.output = PortRef{"subject", {}};  // the terrain (addNode named it by its old id)
  n.link(kInputKey) = PortRef{"base", {}};
  if (type.hasInput(kInput2Key)) n.link(kInput2Key) = PortRef{"base2", {}};
  return d;
}

// The variants of a type's document: defaults, then each enum and bool parameter at each of its values and
// each number that may be 0 at 0 (the others at their defaults), since a mode or a zero amount may take another
// path through run() (e.g. the fill node's breach mode).
inline std::vector<std::pair<std::string, Document>> variantsOf(const NodeType& type, int width = 65, int height = 49) {
  std::vector<std::pair<std::string, Document>> out;
  out.emplace_back("defaults", docFor(type, width, height));
  for (const ParamSpec& p : type.ownParams()) {
    std::vector<double> values;
    if (p.type == ParamType::Enum || p.type == ParamType::Bool) {
      for (double v = p.min; v <= p.max; v += 1.0) values.push_back(v);
    } else if (p.type != ParamType::Text && p.min == 0.0) {
      values.push_back(0.0);  // a zero amount (not any minimum: a minimal time step takes minutes)
    }
    for (double v : values) {
      Document d = docFor(type, width, height);
      if (!d.nodes.back().params.set(p.key, v)) continue;
      out.emplace_back(std::string(p.key) + "=" + std::to_string(v), std::move(d));
    }
  }
  return out;
}

}  // namespace orogen::testing
