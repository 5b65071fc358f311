#include "tasks/compare_json.hpp"

#include <cmath>

namespace orogen::tasks {
namespace {
nlohmann::ordered_json num(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); }
}  // namespace

nlohmann::ordered_json compareStatsJson(const compare::DifferenceStats& stats, double rangeMetres, bool resampled) {
  nlohmann::ordered_json j;
  j["mean_m"] = num(stats.meanMetres);
  j["mean_abs_m"] = num(stats.meanAbsMetres);
  j["min_m"] = num(stats.minMetres);
  j["max_m"] = num(stats.maxMetres);
  j["max_abs_m"] = num(stats.maxAbsMetres);
  j["rmse_m"] = num(stats.rmseMetres);
  j["width"] = stats.width;
  j["height"] = stats.height;
  j["range_m"] = rangeMetres;
  j["b_resampled"] = resampled;
  return j;
}

}  // namespace orogen::tasks
