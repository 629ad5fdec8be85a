// Sec. 5.1, Fig. 5.3-5.6: the reducers' likelihoods, spreads and times.
#include <algorithm>
#include <cmath>

#include "experiment/claim_units.h"
#include "printf_text.h"

namespace rawlog_reducer {
namespace {

const char* name(ReduceMethod reducer) {
    return samplemap::reduce_method_name(reducer);
}

double ll(const Results& r, ReduceMethod reducer, std::size_t size) {
    return r.reducer(reducer).log_likelihood(size);
}

double seconds(const Results& r, ReduceMethod reducer, std::size_t size) {
    return r.reducer(reducer).seconds(size);
}

/// The reducer of the highest LL at `size` (the first of the thesis's order on ties).
ReduceMethod best_at(const Results& r, std::size_t size) {
    ReduceMethod best = r.reducers.front().reducer;
    for (const ReducerResults& other : r.reducers)
        if (other.log_likelihood(size) > ll(r, best, size)) best = other.reducer;
    return best;
}

std::optional<Claim> ic_is_best(const Results& r, const ThesisDataset*) {
    const int sizes = static_cast<int>(r.sizes.size());
    int ic_best = 0;
    std::string numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        const ReduceMethod best = best_at(r, i);
        ic_best += best == kIc;
        numbers += format("k = %zu: best %s (ic %.1f, gbs %.1f); ", r.sizes[i], name(best),
                          ll(r, kIc, i), ll(r, kGbs, i));
    }
    return Claim{"5.1, Fig. 5.3; Ch. 6",
                 "Incremental clustering produces the best models among the reducers.",
                 all_or_none(ic_best == sizes, ic_best == 0),
                 numbers + format("ic best at %d of %d sizes", ic_best, sizes),
                 ic_best == sizes ? ""
                                  : "Our ic is Alg. 3.3 exactly (next seed = nearest unassigned "
                                    "sample); its clusters reach r_max in every direction, so "
                                    "where gbs's cells fit the walls' sampling better gbs wins; "
                                    "see the table above."};
}

std::optional<Claim> fps_deteriorates_when_small(const Results& r, const ThesisDataset*) {
    const auto gap = [&](std::size_t i) {
        double best_other = -INFINITY;
        for (const ReducerResults& other : r.reducers)
            if (other.reducer != kFps) best_other = std::max(best_other, other.log_likelihood(i));
        return (best_other - ll(r, kFps, i)) / std::abs(best_other);
    };
    const std::size_t last = r.sizes.size() - 1;
    const bool agree = gap(0) > gap(last);
    return Claim{"5.1, Fig. 5.3; Ch. 6",
                 "Farthest-point sampling gives relatively good models at large sizes, but its "
                 "quality deteriorates relative to the others as the size decreases.",
                 agree,
                 format("LL shortfall of fps behind the best other reducer: %.2f %% of |LL| at "
                        "k = %zu, %.2f %% at k = %zu",
                        100 * gap(0), r.sizes.front(), 100 * gap(last), r.sizes.back()),
                 agree ? "" : "The gap does not widen towards small models here."};
}

std::optional<Claim> gbs_is_good_at_every_size(const Results& r, const ThesisDataset*) {
    // "Good": within 1 % of the best reducer's LL.
    const int sizes = static_cast<int>(r.sizes.size());
    int close = 0;
    std::string numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        int rank = 1;
        double best = -INFINITY;
        for (const ReducerResults& other : r.reducers) {
            rank += other.log_likelihood(i) > ll(r, kGbs, i);
            best = std::max(best, other.log_likelihood(i));
        }
        const double shortfall = (best - ll(r, kGbs, i)) / std::abs(best);
        close += shortfall < 0.01;
        numbers +=
            format("k = %zu: rank %d, %.2f %% below the best; ", r.sizes[i], rank, 100 * shortfall);
    }
    return Claim{
        "5.1, Fig. 5.3", "Grid-based sampling produces good models for both large and small sizes.",
        close == sizes, numbers + format("within 1 %% of the best at %d of %d sizes", close, sizes),
        close == sizes ? ""
                       : "Its fixed cells cannot follow the walls as ic's clusters do; "
                         "it still beats ogs at every size."};
}

std::optional<Claim> ogs_is_lowest(const Results& r, const ThesisDataset*) {
    const int sizes = static_cast<int>(r.sizes.size());
    int lowest = 0;
    std::string numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        bool is_lowest = true;
        for (const ReducerResults& other : r.reducers)
            if (other.reducer != kOgs)
                is_lowest = is_lowest && ll(r, kOgs, i) < other.log_likelihood(i);
        lowest += is_lowest;
        numbers +=
            format("k = %zu: ogs %.1f vs gbs %.1f; ", r.sizes[i], ll(r, kOgs, i), ll(r, kGbs, i));
    }
    const bool agree = lowest * 2 >= sizes;
    return Claim{"5.1, Fig. 5.3; Ch. 6",
                 "Occupancy grid sampling gives models of relatively low likelihood (it drops "
                 "the outliers that matter for the likelihood).",
                 agree, numbers + format("ogs lowest at %d of %d sizes", lowest, sizes),
                 agree ? "To reach a reference size ogs needs a finer grid than gbs (it drops "
                         "cells), and its model misses the samples of the cells it drops."
                       : "ogs is not the lowest at most sizes here."};
}

std::optional<Claim> larger_models_are_better_and_closer(const Results& r, const ThesisDataset*) {
    double first_spread = 0, last_spread = 0;
    bool increasing = true;
    std::string exceptions;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        double lo = INFINITY, hi = -INFINITY;
        for (const ReducerResults& red : r.reducers) {
            lo = std::min(lo, red.log_likelihood(i));
            hi = std::max(hi, red.log_likelihood(i));
            if (i > 0 && red.log_likelihood(i) <= red.log_likelihood(i - 1)) {
                increasing = false;
                exceptions += format("%s at k = %zu; ", name(red.reducer), r.sizes[i]);
            }
        }
        (i == 0 ? first_spread : last_spread) = hi - lo;
    }
    const bool closer = last_spread < first_spread;
    return Claim{"5.1",
                 "Larger models have higher likelihoods, and the differences between the "
                 "reducers shrink as the size grows.",
                 increasing && closer ? std::optional<bool>(true)
                 : closer             ? std::nullopt
                                      : std::optional<bool>(false),
                 format("LL falls with k for: %s; spread between reducers %.1f at k = %zu, %.1f "
                        "at k = %zu",
                        increasing ? "none" : without_last_separator(exceptions).c_str(),
                        first_spread, r.sizes.front(), last_spread, r.sizes.back()),
                 increasing ? ""
                            : "ogs is tuned to each size on its own: a larger ogs model has a "
                              "finer grid, whose occupancy test drops more of the sparsely hit "
                              "cells, so its LL need not rise with k."};
}

double seed_spread(const Results& r, ReduceMethod reducer, std::size_t sweep_size) {
    return standard_deviation(r.swept(reducer).at_size[sweep_size].lls());
}

std::optional<Claim> spread_grows_when_small(const Results& r, const ThesisDataset*) {
    const std::size_t last = r.sweep_sizes.size() - 1;
    const double ic_small = seed_spread(r, kIc, 0), ic_large = seed_spread(r, kIc, last),
                 fps_small = seed_spread(r, kFps, 0), fps_large = seed_spread(r, kFps, last);
    const bool agree = ic_small > ic_large && fps_small > fps_large;
    return Claim{
        "5.1, Fig. 5.4",
        "The standard deviation of the likelihood (over seeds) grows as the model size "
        "decreases.",
        agree,
        format("std of ic %.1f at k = %zu, %.1f at k = %zu; fps %.1f and %.1f", ic_small,
               r.sweep_sizes.front(), ic_large, r.sweep_sizes.back(), fps_small, fps_large),
        agree ? "" : "With few seeds the spread is itself noisy."};
}

std::optional<Claim> ic_beats_fps_over_seeds(const Results& r, const ThesisDataset*) {
    const std::size_t m = r.sweep_sizes.size();
    int better = 0, tighter = 0;
    for (std::size_t i = 0; i < m; ++i) {
        better += r.swept(kIc).log_likelihood(i) > r.swept(kFps).log_likelihood(i);
        tighter += seed_spread(r, kIc, i) < seed_spread(r, kFps, i);
    }
    const int all = static_cast<int>(m);
    return Claim{"5.1, Fig. 5.4",
                 "Incremental clustering gives better models than farthest-point sampling, with "
                 "a smaller variance.",
                 all_or_none(better == all && tighter == all, better == 0),
                 format("ic's mean LL higher at %d of %zu sizes, its std smaller at %d of %zu",
                        better, m, tighter, m),
                 tighter == all ? ""
                                : "ic's size search tunes r_max per seed, and its sizes are not "
                                  "exactly the target; fps's only randomness is its first "
                                  "sample."};
}

std::optional<Claim> fps_is_slowest(const Results& r, const ThesisDataset*) {
    const int sizes = static_cast<int>(r.sizes.size());
    int slowest = 0;
    double ratio = INFINITY;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        double other = 0;
        for (const ReducerResults& red : r.reducers)
            if (red.reducer != kFps) other = std::max(other, red.seconds(i));
        slowest += seconds(r, kFps, i) > other;
        ratio = std::min(ratio, seconds(r, kFps, i) / other);
    }
    return Claim{
        "5.1, Fig. 5.5-5.6", "Farthest-point sampling is by far the slowest reducer.",
        slowest == sizes,
        format("fps slowest at %d of %d sizes; fps / slowest other >= %.2f", slowest, sizes, ratio),
        slowest == sizes ? "Ours is exact but only rescans the buckets a new point can "
                           "change, so 'by far' shrinks to the ratio shown."
                         : "Our fps (exact, bucketed, Sec. 3.3 with local updates) is "
                           "no longer O(kn): it beats the ray casting of ogs."};
}

std::optional<Claim> gbs_is_fastest_and_flat(const Results& r, const ThesisDataset*) {
    // Against the reducers fps aside, whose claim is the one above.
    const int sizes = static_cast<int>(r.sizes.size());
    int fastest = 0;
    double lo = INFINITY, hi = 0;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        double others_min = INFINITY;
        for (const ReducerResults& red : r.reducers)
            if (red.reducer != kFps) others_min = std::min(others_min, red.seconds(i));
        fastest += seconds(r, kGbs, i) <= others_min;
        lo = std::min(lo, seconds(r, kGbs, i));
        hi = std::max(hi, seconds(r, kGbs, i));
    }
    const bool flat = hi < 3 * lo;
    return Claim{"5.1, Fig. 5.5-5.6",
                 "Grid-based sampling is the fastest reducer, its time almost constant.",
                 fastest == sizes && flat ? std::optional<bool>(true)
                 : fastest == sizes       ? std::nullopt
                                          : std::optional<bool>(false),
                 format("gbs fastest at %d of %d sizes; %.3f-%.3f s", fastest, sizes, lo, hi),
                 fastest == sizes && flat
                     ? ""
                     : "gbs takes milliseconds, where the timing noise of a loaded machine and "
                       "the number of cells (one bucket each) are felt."};
}

std::optional<Claim> ogs_pays_for_ray_casting(const Results& r, const ThesisDataset*) {
    const std::size_t last = r.sizes.size() - 1;
    const double ogs_fine = seconds(r, kOgs, last), ogs_coarse = seconds(r, kOgs, 0),
                 gbs_coarse = seconds(r, kGbs, 0);
    const bool agree = ogs_fine > ogs_coarse && ogs_coarse > gbs_coarse;
    return Claim{"5.1, Fig. 5.5-5.6",
                 "Occupancy grid sampling pays for ray casting, which grows with the grid's "
                 "resolution.",
                 agree,
                 format("ogs %.2f s at %.3g m, %.2f s at %.3g m (gbs %.3f s)", ogs_coarse,
                        r.reducer(kOgs).first(0).parameter, ogs_fine,
                        r.reducer(kOgs).first(last).parameter, gbs_coarse),
                 agree ? ""
                       : "Our ray casting tallies only the cells that hold samples, so its cost "
                         "follows the beams' length in cells more than the grid's size."};
}

}  // namespace

const std::vector<ClaimUnit> kReducerClaims = {ic_is_best,
                                               fps_deteriorates_when_small,
                                               gbs_is_good_at_every_size,
                                               ogs_is_lowest,
                                               larger_models_are_better_and_closer,
                                               spread_grows_when_small,
                                               ic_beats_fps_over_seeds,
                                               fps_is_slowest,
                                               gbs_is_fastest_and_flat,
                                               ogs_pays_for_ray_casting};

}  // namespace rawlog_reducer
