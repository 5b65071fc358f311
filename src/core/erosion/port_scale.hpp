// The erosion nodes' ports in world units, mapped to 0..1 by fixed transfers (docs/erosion.md, "Ports").
//
// A port's value at a sample depends only on what happened there, in metres and square metres, never on
// the map's own maximum or its sample count: a material mask built on a port is the same on a tile as on
// the whole world (where the algorithm's reach lets the two agree), and a 513² preview's port agrees with
// a 2049²'s at the same world positions as far as the erosion itself does.
//
//   flow: a drainage area A in m², log-scaled between two fixed bounds (low -> 0, high -> 1):
//       flow = clamp(log10(A / low) / log10(high / low), 0, 1)
//     stream-power:flow: A = cells upstream x spacing², from 1 ha to 100 km² (0.25 a decade);
//     hydraulic:flow: A = the droplets' water passing the sample / (droplets per m² x initial water), the
//       area whose rain ran through it, from 100 m² to 1 km² (droplets live a few hundred metres).
//   erosion, deposition, talus: a depth d in metres over a fixed scale S of the port:
//       value = clamp(d / S, 0, 1)
// The scales were chosen from the erosion presets at 513² (docs/erosion.md): about the 90th percentile of
// each quantity where it is not zero.
#pragma once

#include <cmath>

namespace orogen::erosion {

inline constexpr double kStreamPowerFlowLowM2 = 1.0e4;   // stream-power:flow 0: one hectare drains here, or less
inline constexpr double kStreamPowerFlowHighM2 = 1.0e8;  // stream-power:flow 1: 100 km² or more
inline constexpr double kHydraulicFlowLowM2 = 1.0e2;     // hydraulic:flow 0: 100 m² or less
inline constexpr double kHydraulicFlowHighM2 = 1.0e6;    // hydraulic:flow 1: 1 km² or more

inline constexpr double kHydraulicErosionScaleMetres = 100.0;     // hydraulic:erosion 1: 100 m removed
inline constexpr double kHydraulicDepositionScaleMetres = 40.0;   // hydraulic:deposition 1: 40 m laid down
inline constexpr double kThermalTalusScaleMetres = 50.0;          // thermal:talus 1: 50 m come to rest
inline constexpr double kStreamPowerErosionScaleMetres = 2000.0;  // stream-power:erosion 1: 2000 m removed
// stream-power:deposition 1: 22 m laid down, the 90th percentile of the non-zero samples of river-valleys at
// 513² with deposition 1 and uplift 0 (docs/erosion.md; with its uplift nothing rises above U t).
inline constexpr double kStreamPowerDepositionScaleMetres = 22.0;

// Drainage area (m²) -> 0..1 between lowM2 (0) and highM2 (1); 0 for a non-finite or non-positive area.
inline float flowPort(double areaM2, double lowM2, double highM2) {
  if (!(areaM2 > lowM2)) return 0.0f;
  const double v = std::log10(areaM2 / lowM2) / std::log10(highM2 / lowM2);
  return v < 1.0 ? float(v) : 1.0f;
}

// A depth (m) over its port's scale (m) -> 0..1; 0 for a NaN or non-positive depth, 1 for +inf.
inline float depthPort(double metres, double scaleMetres) {
  if (!(metres > 0.0)) return 0.0f;
  const double v = metres / scaleMetres;
  return v < 1.0 ? float(v) : 1.0f;
}

}  // namespace orogen::erosion
