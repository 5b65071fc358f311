#include "tasks/analysis_json.hpp"

#include <cmath>

namespace orogen::tasks {
namespace {

nlohmann::ordered_json num(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); }

nlohmann::ordered_json histogram(const analysis::Histogram& h) {
  nlohmann::ordered_json j;
  j["min"] = h.min;
  j["max"] = h.max;
  j["counts"] = h.counts;
  return j;
}

nlohmann::ordered_json fit(const analysis::LogFit& f, const char* key, const Range& r) {
  nlohmann::ordered_json j;
  j[key] = num(f.exponent);
  j["r2"] = num(f.r2);
  j["bins"] = f.bins;
  j["cells"] = f.cells;
  j["published"] = {r.lo, r.hi};
  return j;
}

// Figures the realism measures read on the real 3" DEM (Jacksboro fault, Cumberland Mountains, resampled to
// 80 m: bench/realism_table.sh), shown beside each figure; docs/erosion.md (A realism report).
nlohmann::ordered_json realismJson(const analysis::RealismReport& q, const ThetaSource& t, double corr) {
  nlohmann::ordered_json j;
  j["slope_p25_deg"] = num(q.slope.p25);
  j["slope_p75_deg"] = num(q.slope.p75);
  j["slope_iqr_deg"] = num(q.slope.iqr);
  j["slope_mode_deg"] = num(q.slope.mode);
  j["slope_mode_share"] = num(q.slope.modeShare);
  j["flat_share"] = num(q.slope.flatShare);
  j["steep_share"] = num(q.slope.steepShare);
  j["hilltop_curvature_per_km"] = num(q.hilltopCurvaturePerKm);
  j["hilltop_radius_m"] = q.hilltopRadiusMetres;
  j["hilltop_cells"] = q.hilltopCells;
  j["strahler_streams"] = q.streamsPerOrder;
  j["bifurcation_ratio"] = num(q.bifurcationRatio);
  j["spectral_slope"] = num(q.spectrum.beta);
  j["spectral_r2"] = num(q.spectrum.r2);
  j["spectral_wavelength_m"] = {q.spectrum.minWavelengthMetres, q.spectrum.maxWavelengthMetres};
  j["grid_alignment_share"] = num(q.alignment.share);
  j["grid_alignment_reach_m"] = q.alignment.reachMetres;
  j["lowpass_correlation"] = num(corr);
  j["theta_set_by_parameter"] = t.byParameter;
  if (t.byParameter) {
    j["theta_parameter"] = {{"node", t.node}, {"m", t.m}, {"n", t.n}, {"m_over_n", t.m / t.n}};
  }
  return j;
}

}  // namespace

ThetaSource thetaSource(const std::optional<Document>& doc) {
  ThetaSource t;
  if (!doc) return t;
  for (const Node& node : doc->nodes)
    if (node.enabled && node.typeName() == "stream-power") {
      t.byParameter = true;
      t.node = node.id;
      t.m = node.params.get("m");
      t.n = node.params.get("n");
    }
  return t;
}

nlohmann::ordered_json analysisJson(const analysis::TerrainReport& r, const Heightmap& map, const ThetaSource& theta,
                                    double corr, const AnalysisSource& src) {
  nlohmann::ordered_json j;
  j["source"] = src.source;
  j["units_from"] = src.unitsFrom;
  j["width"] = r.width;
  j["height"] = r.height;
  j["spacing_m"] = r.spacingMetres;
  j["size_m"] = map.extent().sizeMetres;
  j["max_height_m"] = r.maxHeightMetres;
  j["height_m"] = {{"min", r.minMetres}, {"mean", r.meanMetres}, {"max", r.maxMetres},
                   {"histogram", histogram(r.heightHistogram)}};
  j["slope_deg"] = {{"mean", r.meanSlopeDegrees}, {"histogram", histogram(r.slopeHistogram)},
                    {"published", {kSlope.lo, kSlope.hi}}};
  j["hypsometric_integral"] = {{"value", r.hypsometricIntegral}, {"published", {kHypsometry.lo, kHypsometry.hi}}};
  j["depressions"] = {{"count", r.depressions}, {"cells", r.depressionCells},
                      {"area_m2", double(r.depressionCells) * r.spacingMetres * r.spacingMetres},
                      {"area_fraction", r.depressionAreaFraction}, {"deepest_m", r.deepestDepressionMetres},
                      {"published", {kDepressions.lo, kDepressions.hi}}};
  j["channels"] = {{"threshold_m2", r.channelThresholdM2}, {"cells", r.channelCells}};
  j["drainage_density_km_per_km2"] = {{"value", r.drainageDensityPerKm}, {"published", {kDrainage.lo, kDrainage.hi}}};
  j["concavity"] = {{"method", "chi"}, {"theta", num(r.concavity.theta)}, {"r2", num(r.concavity.r2)},
                    {"steepness", num(r.concavity.steepness)}, {"reference_area_m2", analysis::kChiReferenceAreaM2},
                    {"cells", r.concavity.cells}, {"published", {kTheta.lo, kTheta.hi}}};
  j["concavity_slope_area"] = fit(r.slopeArea, "theta", kTheta);
  j["concavity_slope_area"]["reach_m"] = r.slopeReachMetres;
  j["hack"] = fit(r.hack, "exponent", kHack);
  j["flats_resolved"] = r.flatsResolved;
  j["realism"] = realismJson(r.realism, theta, corr);
  if (!src.referenceSource.empty()) j["realism"]["reference"] = src.referenceSource;
  return j;
}

}  // namespace orogen::tasks
