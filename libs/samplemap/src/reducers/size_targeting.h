// Asking a reducer for a model size (the thesis's "reference sizes", Sec. 5.1): grid sampling,
// occupancy grid sampling and incremental clustering only take a resolution or radius, so the
// parameter is searched for.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace samplemap {

struct SizeSearchOptions {
    double initial = 0.05;   ///< first parameter tried, metres
    double smallest = 1e-4;  ///< the search stays within [smallest, largest]
    double largest = 1e4;
    int max_evaluations = 48;      ///< reducer runs at most
    double relative_width = 1e-6;  ///< stop when the bracket is this narrow (relative)
    /// Called after each evaluation with (evaluations so far, parameter, size).
    std::function<void(int, double, std::size_t)> progress;
};

struct SizeSearchResult {
    double parameter = 0.0;  ///< the parameter whose size is nearest the target
    std::size_t size = 0;    ///< the size it gives
    int evaluations = 0;
};

/// Bisection in log(parameter) on a size that falls as the parameter grows (cell size,
/// radius): first doubles or halves from `initial` to bracket the target, then halves the
/// bracket. Returns the nearest size seen (the larger parameter on ties, i.e. the smaller
/// map), exact when reachable. Sizes need not be strictly monotone; the search only assumes
/// the target lies between the sizes at the bracket's ends.
SizeSearchResult search_parameter_for_size(const std::function<std::size_t(double)>& size_of,
                                           std::size_t target,
                                           const SizeSearchOptions& options = {});

/// A map size written as "K" (a whole count from 1 to 2^53) or "P%" (0 < P <= 100, of the n
/// samples, rounded, at least 1); nullopt when the text is neither.
std::optional<std::size_t> parse_map_size(const std::string& text, std::size_t n);

}  // namespace samplemap
