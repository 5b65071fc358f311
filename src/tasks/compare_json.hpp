// The statistics line of `orogen compare --stats` (cmd_compare.cpp) and the Python module's orogen.compare()
// (src/python): one JSON object, the same keys and figures.
#pragma once

#include <nlohmann/json.hpp>

#include "core/compare/compare.hpp"

namespace orogen::tasks {

// mean_m, mean_abs_m, min_m, max_m, max_abs_m, rmse_m (non-finite: null), width, height, range_m (the legend's
// range), b_resampled (B was resampled onto A's grid).
nlohmann::ordered_json compareStatsJson(const compare::DifferenceStats& stats, double rangeMetres, bool resampled);

}  // namespace orogen::tasks
