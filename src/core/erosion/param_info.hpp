// One row of an erosion algorithm's parameter table: what its node's ParamSpec is built from (key, unit,
// allowed range, default, one line of help), kept beside the algorithm so the two cannot drift apart. The key
// is the node's parameter key: the node finds its row by key when it registers (a missing key throws there).
#pragma once

namespace orogen::erosion {

struct ErosionParamInfo {
  const char* key;
  const char* unit;
  double min, max, def;
  const char* help;
};

}  // namespace orogen::erosion
