// The realism report of `orogen analyze --json` (cmd_analyze.cpp) and of the Python module's orogen.analyze()
// (src/python): one JSON object from a TerrainReport, so both give the same figures under the same keys.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/analysis/geomorphometry.hpp"
#include "core/document.hpp"
#include "core/heightmap.hpp"

namespace orogen::tasks {

// Published ranges (low, high) and where they come from.
struct Range {
  double lo, hi;
  const char* text;
};
inline constexpr Range kHypsometry{0.35, 0.6, "0.35-0.6 mature relief; >0.6 young, <0.35 old (Strahler 1952)"};
inline constexpr Range kSlope{5.0, 30.0, "5-30 deg: hills ~5-15, mountain ranges ~20-30 (Montgomery & Brandon 2002)"};
inline constexpr Range kDepressions{0.0, 0.01, "<1% of the area (a rough bound): fluvial relief drains; karst, glacial, DEM artefacts"};
inline constexpr Range kDrainage{2.0, 30.0, "~2-30 km/km^2 for this threshold; up to 100s in badlands"};
inline constexpr Range kTheta{0.4, 0.6, "0.4-0.6 (Flint 1974; Whipple 2004)"};  // chi and slope-area alike
inline constexpr Range kHack{0.5, 0.6, "0.5-0.6 (Hack 1957: 0.6; Rigon et al. 1996: 0.57)"};

// The realism figures of the real 3" DEM (the Jacksboro fault sample, resampled to 80 m cells by
// tools/dem/npz_to_heightmap.py; measured by bench/realism_table.sh), printed beside a map's own.
struct RealDem {
  const char* name;
  double iqr, modeShare, flatShare, steepShare, hilltop, rb, beta, alignment;
};
inline constexpr RealDem kRealDem{"real 3\" DEM (Cumberland Mts, 80 m)", 11.8, 0.217, 0.047, 0.0, -1.88, 4.25, 5.69, 0.225};

// Whether theta is set by a parameter: an enabled stream-power node's m / n is the concavity its steady
// state has by construction, so the measured theta echoes it (issue 28 item 7). The last such node counts.
struct ThetaSource {
  bool byParameter = false;
  std::string node;
  double m = 0.0, n = 1.0;
};
ThetaSource thetaSource(const std::optional<Document>& doc);

// What the report is of, for its "source", "units_from" and "realism"."reference" keys.
struct AnalysisSource {
  std::string source;           // "preset alpine", "x.png", "python array"
  std::string unitsFrom;        // "document", "flags" or the sidecar's path
  std::string referenceSource;  // empty: no reference (no "reference" key)
};

// The JSON `orogen analyze --json` prints: `map` is the analysed map (its extent gives size_m), `corr` the
// low-pass correlation with the reference (NaN: none, written as null).
nlohmann::ordered_json analysisJson(const analysis::TerrainReport& r, const Heightmap& map, const ThetaSource& theta,
                                    double corr, const AnalysisSource& source);

}  // namespace orogen::tasks
