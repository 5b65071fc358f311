// One row of an erosion algorithm's parameter table: what its node's ParamSpec is built from (key, unit,
// allowed range, default, one line of help), kept beside the algorithm so the two cannot drift apart.
#pragma once

namespace orogen::erosion {

struct ErosionParamInfo {
  const char* key;
  const char* unit;
  double min, max, def;
  const char* help;
};

}  // namespace orogen::erosion
