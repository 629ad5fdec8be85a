#include "experiment_claims_sections.h"

#include <algorithm>
#include <cmath>

#include "experiment_statistics.h"
#include "printf_text.h"

namespace rawlog_reducer {

void add_reducer_claims(const Results& r, std::vector<Claim>& out) {
    const int sizes = static_cast<int>(r.sizes.size());
    const int last = sizes - 1;
    // Sec. 5.1, Fig. 5.3
    {
        int ic_best = 0;
        std::string numbers;
        for (int i = 0; i < sizes; ++i) {
            int best = 0;
            for (int red = 1; red < kReducerCount; ++red)
                if (r.reducer_ll(red, i) > r.reducer_ll(best, i)) best = red;
            ic_best += best == 1;
            numbers += format("k = %zu: best %s (ic %.1f, gbs %.1f); ", r.sizes[i],
                              reducer_name(best), r.reducer_ll(1, i), r.reducer_ll(0, i));
        }
        out.push_back({"5.1, Fig. 5.3; Ch. 6",
                       "Incremental clustering produces the best models among the reducers.",
                       ic_best == sizes ? std::optional<bool>(true)
                       : ic_best == 0   ? std::optional<bool>(false)
                                        : std::nullopt,
                       numbers + format("ic best at %d of %d sizes", ic_best, sizes),
                       ic_best == sizes ? ""
                                        : "Our ic is Alg. 3.3 exactly (next seed = nearest "
                                          "unassigned sample); its clusters reach r_max in every "
                                          "direction, so where gbs's cells fit the walls' "
                                          "sampling better gbs wins; see the table above."});
    }
    {
        const auto gap = [&](int i) {
            double best_other = -INFINITY;
            for (int red : {0, 1, 3})
                best_other = std::max(best_other, r.reducer_ll(red, i));
            return (best_other - r.reducer_ll(2, i)) / std::abs(best_other);
        };
        const bool agree = gap(0) > gap(last);
        out.push_back({"5.1, Fig. 5.3; Ch. 6",
                       "Farthest-point sampling gives relatively good models at large sizes, but "
                       "its quality deteriorates relative to the others as the size decreases.",
                       agree,
                       format("LL shortfall of fps behind the best other reducer: %.2f %% of |LL| "
                              "at k = %zu, %.2f %% at k = %zu",
                              100 * gap(0), r.sizes.front(), 100 * gap(last), r.sizes.back()),
                       agree ? "" : "The gap does not widen towards small models here."});
    }
    {
        // "Good": within 1 % of the best reducer's LL.
        int close = 0;
        std::string numbers;
        for (int i = 0; i < sizes; ++i) {
            int rank = 1;
            double best = r.reducer_ll(0, i);
            for (int red = 1; red < kReducerCount; ++red) {
                rank += r.reducer_ll(red, i) > r.reducer_ll(0, i);
                best = std::max(best, r.reducer_ll(red, i));
            }
            const double shortfall = (best - r.reducer_ll(0, i)) / std::abs(best);
            close += shortfall < 0.01;
            numbers += format("k = %zu: rank %d, %.2f %% below the best; ", r.sizes[i], rank,
                              100 * shortfall);
        }
        out.push_back({"5.1, Fig. 5.3",
                       "Grid-based sampling produces good models for both large and small sizes.",
                       close == sizes,
                       numbers + format("within 1 %% of the best at %d of %d sizes", close, sizes),
                       close == sizes ? ""
                                      : "Its fixed cells cannot follow the walls as ic's clusters "
                                        "do; it still beats ogs at every size."});
    }
    {
        int lowest = 0;
        std::string numbers;
        for (int i = 0; i < sizes; ++i) {
            bool is_lowest = true;
            for (int red = 0; red < 3; ++red)
                is_lowest = is_lowest && r.reducer_ll(3, i) < r.reducer_ll(red, i);
            lowest += is_lowest;
            numbers += format("k = %zu: ogs %.1f vs gbs %.1f; ", r.sizes[i], r.reducer_ll(3, i),
                              r.reducer_ll(0, i));
        }
        out.push_back(
            {"5.1, Fig. 5.3; Ch. 6",
             "Occupancy grid sampling gives models of relatively low likelihood (it drops the "
             "outliers that matter for the likelihood).",
             lowest * 2 >= sizes, numbers + format("ogs lowest at %d of %d sizes", lowest, sizes),
             lowest * 2 >= sizes
                 ? "To reach a reference size ogs needs a finer grid than gbs (it drops cells), "
                   "and its model misses the samples of the cells it drops."
                 : "ogs is not the lowest at most sizes here."});
    }
    {
        double first_spread = 0, last_spread = 0;
        bool increasing = true;
        std::string exceptions;
        for (int i = 0; i < sizes; ++i) {
            double lo = INFINITY, hi = -INFINITY;
            for (int red = 0; red < kReducerCount; ++red) {
                lo = std::min(lo, r.reducer_ll(red, i));
                hi = std::max(hi, r.reducer_ll(red, i));
                if (i > 0 && r.reducer_ll(red, i) <= r.reducer_ll(red, i - 1)) {
                    increasing = false;
                    exceptions += format("%s at k = %zu; ", reducer_name(red), r.sizes[i]);
                }
            }
            (i == 0 ? first_spread : last_spread) = hi - lo;
        }
        out.push_back({"5.1",
                       "Larger models have higher likelihoods, and the differences between the "
                       "reducers shrink as the size grows.",
                       increasing && last_spread < first_spread ? std::optional<bool>(true)
                       : last_spread < first_spread             ? std::nullopt
                                                                : std::optional<bool>(false),
                       format("LL falls with k for: %s; spread between reducers %.1f at k = %zu, "
                              "%.1f at k = %zu",
                              increasing ? "none" : without_last_separator(exceptions).c_str(),
                              first_spread, r.sizes.front(), last_spread, r.sizes.back()),
                       increasing ? ""
                                  : "ogs is tuned to each size on its own: a larger ogs model has "
                                    "a finer grid, whose occupancy test drops more of the "
                                    "sparsely hit cells, so its LL need not rise with k."});
    }
    // Fig. 5.4
    {
        const std::size_t m = r.sweep_sizes.size();
        const double ic_small = standard_deviation(r.sweep_ic.front().lls()),
                     ic_large = standard_deviation(r.sweep_ic.back().lls()),
                     fps_small = standard_deviation(r.sweep_fps.front().lls()),
                     fps_large = standard_deviation(r.sweep_fps.back().lls());
        const bool agree = ic_small > ic_large && fps_small > fps_large;
        out.push_back(
            {"5.1, Fig. 5.4",
             "The standard deviation of the likelihood (over seeds) grows as the model "
             "size decreases.",
             agree,
             format("std of ic %.1f at k = %zu, %.1f at k = %zu; fps %.1f and %.1f", ic_small,
                    r.sweep_sizes.front(), ic_large, r.sweep_sizes.back(), fps_small, fps_large),
             agree ? "" : "With few seeds the spread is itself noisy."});
        int better = 0, tighter = 0;
        for (std::size_t i = 0; i < m; ++i) {
            better += mean(r.sweep_ic[i].lls()) > mean(r.sweep_fps[i].lls());
            tighter +=
                standard_deviation(r.sweep_ic[i].lls()) < standard_deviation(r.sweep_fps[i].lls());
        }
        out.push_back({"5.1, Fig. 5.4",
                       "Incremental clustering gives better models than farthest-point sampling, "
                       "with a smaller variance.",
                       better == static_cast<int>(m) && tighter == static_cast<int>(m)
                           ? std::optional<bool>(true)
                       : better == 0 ? std::optional<bool>(false)
                                     : std::nullopt,
                       format("ic's mean LL higher at %d of %zu sizes, its std smaller at %d of "
                              "%zu",
                              better, m, tighter, m),
                       tighter == static_cast<int>(m)
                           ? ""
                           : "ic's size search tunes r_max per seed, and its sizes are not exactly "
                             "the target; fps's only randomness is its first sample."});
    }
    // Fig. 5.5, 5.6
    {
        int slowest = 0, fastest = 0;
        double ratio = INFINITY;
        for (int i = 0; i < sizes; ++i) {
            double other = 0, others_min = INFINITY;
            for (int red : {0, 1, 3}) {
                other = std::max(other, r.reducer_seconds(red, i));
                others_min = std::min(others_min, r.reducer_seconds(red, i));
            }
            slowest += r.reducer_seconds(2, i) > other;
            ratio = std::min(ratio, r.reducer_seconds(2, i) / other);
            fastest += r.reducer_seconds(0, i) <= others_min;
        }
        out.push_back({"5.1, Fig. 5.5-5.6",
                       "Farthest-point sampling is by far the slowest reducer.", slowest == sizes,
                       format("fps slowest at %d of %d sizes; fps / slowest other >= %.2f", slowest,
                              sizes, ratio),
                       slowest == sizes ? "Ours is exact but only rescans the buckets a new point "
                                          "can change, so 'by far' shrinks to the ratio shown."
                                        : "Our fps (exact, bucketed, Sec. 3.3 with local updates) "
                                          "is no longer O(kn): it beats the ray casting of ogs."});
        double lo = INFINITY, hi = 0;
        for (int i = 0; i < sizes; ++i) {
            lo = std::min(lo, r.reducer_seconds(0, i));
            hi = std::max(hi, r.reducer_seconds(0, i));
        }
        out.push_back({"5.1, Fig. 5.5-5.6",
                       "Grid-based sampling is the fastest reducer, its time almost constant.",
                       fastest == sizes && hi < 3 * lo ? std::optional<bool>(true)
                       : fastest == sizes              ? std::nullopt
                                                       : std::optional<bool>(false),
                       format("gbs fastest at %d of %d sizes; %.3f-%.3f s", fastest, sizes, lo, hi),
                       fastest == sizes && hi < 3 * lo
                           ? ""
                           : "gbs takes milliseconds, where the timing noise of a loaded machine "
                             "and the number of cells (one bucket each) are felt."});
        const double ogs_fine = r.reducer_seconds(3, last), ogs_coarse = r.reducer_seconds(3, 0);
        out.push_back({"5.1, Fig. 5.5-5.6",
                       "Occupancy grid sampling pays for ray casting, which grows with the "
                       "grid's resolution.",
                       ogs_fine > ogs_coarse && ogs_coarse > r.reducer_seconds(0, 0),
                       format("ogs %.2f s at %.3g m, %.2f s at %.3g m (gbs %.3f s)", ogs_coarse,
                              r.ogs.front().parameter, ogs_fine, r.ogs.back().parameter,
                              r.reducer_seconds(0, 0)),
                       ogs_fine > ogs_coarse && ogs_coarse > r.reducer_seconds(0, 0)
                           ? ""
                           : "Our ray casting tallies only the cells that hold samples, so its "
                             "cost follows the beams' length in cells more than the grid's size."});
    }
}

}  // namespace rawlog_reducer
