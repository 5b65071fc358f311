#include "core/error.hpp"

namespace orogen {

std::string Error::describe() const {
  std::string out;
  if (!context_.file.empty()) {
    out += context_.file;
    if (context_.line > 0) out += ":" + std::to_string(context_.line);
    out += ": ";
  }
  if (!context_.node.empty()) out += "node '" + context_.node + "': ";
  if (!context_.parameter.empty()) out += "parameter '" + context_.parameter + "': ";
  out += message_;
  return out;
}

}  // namespace orogen
