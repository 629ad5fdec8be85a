// The statistics the experiment report applies to its measurements.
#pragma once

#include <optional>
#include <vector>

namespace rawlog_reducer {

double mean(const std::vector<double>& v);

/// Sample standard deviation (0 for fewer than two values).
double standard_deviation(const std::vector<double>& v);

/// Spearman's rank correlation (no ties expected; ties get the order of appearance).
double rank_correlation(const std::vector<double>& a, const std::vector<double>& b);

/// The σ at which `values` (over `sigmas`) reaches `target`, log-linear between the two
/// sweep points around it; nullopt when it is not bracketed.
std::optional<double> sigma_where(const std::vector<double>& sigmas,
                                  const std::vector<double>& values, double target);

}  // namespace rawlog_reducer
