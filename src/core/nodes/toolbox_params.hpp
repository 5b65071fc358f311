// Parameter specs shared by the toolbox noise nodes (simplex, value-noise, worley).
#pragma once

#include "core/params.hpp"

namespace orogen::nodes::toolbox {

inline ParamSpec fractalParam() {
  return enumParam("fractal", "Fractal", {"fbm", "billow", "ridged"}, 0,
                   "fbm: plain octave sum; billow: rounded puffs (|n|); ridged: sharp crests (1 - |n|)²");
}
inline ParamSpec warpParam() {
  return floatParam("warp", "Warp strength", 0.0, 100000.0, 0.0, "m",
                    "Domain warp: displaces sample positions by up to this many metres (0 = off)");
}
inline ParamSpec warpFrequencyParam() {
  return floatParam("warp_frequency", "Warp frequency", 0.01, 200.0, 0.5, "per km",
                    "Frequency of the warping noise (cells per km)");
}

}  // namespace orogen::nodes::toolbox
