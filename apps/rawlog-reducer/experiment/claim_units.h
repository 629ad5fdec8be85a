// The claims of the experiment report, one function a claim: each holds the thesis's words, the
// measurement it takes of the results and the rule that gives its verdict. The lists give the
// report's order, one list a part of the thesis.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiment/claims.h"

namespace rawlog_reducer {

using samplemap::ReduceMethod;
/// The reducers as the claims name them.
constexpr ReduceMethod kGbs = ReduceMethod::GridSampling;
constexpr ReduceMethod kIc = ReduceMethod::IncrementalClustering;
constexpr ReduceMethod kFps = ReduceMethod::FarthestPoint;
constexpr ReduceMethod kOgs = ReduceMethod::OccupancyGridSampling;

/// One claim judged on the results; nullopt where it does not apply (its dataset is another).
using ClaimUnit = std::optional<Claim> (*)(const Results& r, const ThesisDataset* thesis);

/// Sec. 5.1, Fig. 5.3-5.6: the reducers.
extern const std::vector<ClaimUnit> kReducerClaims;
/// Sec. 5.2-5.3 and Ch. 6: k-means and fuzzy k-means.
extern const std::vector<ClaimUnit> kOptimiserClaims;
/// Sec. 5.4, Fig. 5.12-5.14: simulated annealing.
extern const std::vector<ClaimUnit> kAnnealingClaims;
/// Sec. 5.5 (memory), Sec. 2.1.1 (Fig. 2.3) and the σ of Sec. 5.2.
extern const std::vector<ClaimUnit> kMemoryAndSigmaClaims;

/// A list built as "a; b; " without its last "; ".
inline std::string without_last_separator(std::string list) {
    if (list.size() >= 2 && list.compare(list.size() - 2, 2, "; ") == 0)
        list.resize(list.size() - 2);
    return list;
}

}  // namespace rawlog_reducer
