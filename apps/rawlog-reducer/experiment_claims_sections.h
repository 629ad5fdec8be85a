// The claims of the experiment report, one function a part of the thesis, each appending its
// claims to `out` in the report's order.
#pragma once

#include <string>
#include <vector>

#include "experiment_claims.h"

namespace rawlog_reducer {

/// A list built as "a; b; " without its last "; ".
inline std::string without_last_separator(std::string list) {
    if (list.size() >= 2 && list.compare(list.size() - 2, 2, "; ") == 0)
        list.resize(list.size() - 2);
    return list;
}

/// Sec. 5.1, Fig. 5.3-5.6: the reducers.
void add_reducer_claims(const Results& r, std::vector<Claim>& out);
/// Sec. 5.2-5.3 and Ch. 6: k-means and fuzzy k-means.
void add_optimiser_claims(const Results& r, const ThesisDataset* thesis, std::vector<Claim>& out);
/// Sec. 5.4, Fig. 5.12-5.14: simulated annealing.
void add_annealing_claims(const Results& r, std::vector<Claim>& out);
/// Sec. 5.5 (memory), Sec. 2.1.1 (Fig. 2.3) and the σ of Sec. 5.2.
void add_memory_and_sigma_claims(const Results& r, const ThesisDataset* thesis,
                                 std::vector<Claim>& out);

}  // namespace rawlog_reducer
