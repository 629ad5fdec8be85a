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

const std::vector<double>& times(const Results& r, ReduceMethod reducer, std::size_t size) {
    return r.reducer(reducer).repeated_seconds(size);
}

/// The reducer of the highest LL at `size` (the first of the thesis's order on ties).
ReduceMethod best_at(const Results& r, std::size_t size) {
    ReduceMethod best = r.reducers.front().reducer;
    for (const ReducerResults& other : r.reducers)
        if (other.log_likelihood(size) > ll(r, best, size)) best = other.reducer;
    return best;
}

/// The reducers' LLs at `size`.
std::vector<double> lls_at(const Results& r, std::size_t size) {
    std::vector<double> v;
    for (const ReducerResults& red : r.reducers)
        v.push_back(red.log_likelihood(size));
    return v;
}

const char* const kTimingTest =
    "Each time is the reducer's run at the parameter found, repeated 5 times; a comparison "
    "holds where the min-max spreads are apart and is inconclusive where they overlap.";

std::optional<Claim> ic_is_best(const Results& r, const ThesisDataset*) {
    const int sizes = static_cast<int>(r.sizes.size());
    int ic_best = 0, undecided = 0;
    std::string numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        const ReduceMethod best = best_at(r, i);
        undecided += all_equal(lls_at(r, i));
        ic_best += best == kIc;
        numbers += format("k = %zu: best %s (ic %.1f, gbs %.1f); ", r.sizes[i], name(best),
                          ll(r, kIc, i), ll(r, kGbs, i));
    }
    return Claim{"5.1, Fig. 5.3; Ch. 6",
                 "Incremental clustering produces the best models among the reducers.",
                 "ic's mean LL over the seeds against every other reducer's, at every reference "
                 "size; no threshold: best is highest.",
                 undecided == sizes ? Verdict::Inconclusive : by_count(ic_best, sizes),
                 numbers + format("ic best at %d of %d sizes", ic_best, sizes),
                 ic_best == sizes ? ""
                                  : "Our ic is Alg. 3.3 exactly (next seed = nearest unassigned "
                                    "sample); its clusters reach r_max in every direction, so "
                                    "where gbs's cells fit the walls' sampling better gbs wins; "
                                    "see the table above."};
}

std::optional<Claim> fps_deteriorates_when_small(const Results& r, const ThesisDataset*) {
    std::vector<double> gaps;  // by ascending size
    std::string numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        double best_other = -INFINITY;
        for (const ReducerResults& other : r.reducers)
            if (other.reducer != kFps) best_other = std::max(best_other, other.log_likelihood(i));
        gaps.push_back((best_other - ll(r, kFps, i)) / std::abs(best_other));
        numbers += format("%.2f %% at k = %zu; ", 100 * gaps.back(), r.sizes[i]);
    }
    const Verdict v = falls_at_every_step(gaps);
    return Claim{"5.1, Fig. 5.3; Ch. 6",
                 "Farthest-point sampling gives relatively good models at large sizes, but its "
                 "quality deteriorates relative to the others as the size decreases.",
                 "fps's LL shortfall behind the best other reducer, relative to |LL|, at every "
                 "reference size: it must shrink at every step up in size.",
                 v,
                 "shortfall of fps: " + without_last_separator(numbers),
                 v == Verdict::Agree ? "" : "The gap does not widen at every step down in size."};
}

std::optional<Claim> gbs_is_good_at_every_size(const Results& r, const ThesisDataset*) {
    const int sizes = static_cast<int>(r.sizes.size());
    const int half = static_cast<int>(r.reducers.size()) / 2;
    int good = 0;
    std::string numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        int rank = 1;
        double best = -INFINITY;
        for (const ReducerResults& other : r.reducers) {
            rank += other.log_likelihood(i) > ll(r, kGbs, i);
            best = std::max(best, other.log_likelihood(i));
        }
        good += rank <= half;
        numbers += format("k = %zu: rank %d, %.2f %% below the best; ", r.sizes[i], rank,
                          100 * (best - ll(r, kGbs, i)) / std::abs(best));
    }
    return Claim{
        "5.1, Fig. 5.3",
        "Grid-based sampling produces good models for both large and small sizes.",
        format("gbs's rank among the %zu reducers at every reference size; good: in the better "
               "half (rank %d or better). The thesis ranks the reducers and gives no margin, so "
               "the test is a rank, not a percentage.",
               r.reducers.size(), half),
        by_count(good, sizes),
        numbers + format("in the better half at %d of %d sizes", good, sizes),
        good == sizes ? ""
                      : "Its fixed cells cannot follow the walls as ic's clusters do, and fps "
                        "overtakes it at large sizes."};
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
        numbers += format("k = %zu: ogs %.1f (ψ = %g) vs gbs %.1f; ", r.sizes[i], ll(r, kOgs, i),
                          r.reducer(kOgs).first(i).options.threshold, ll(r, kGbs, i));
    }
    const Verdict v = by_count(lowest, sizes);
    return Claim{"5.1, Fig. 5.3; Ch. 6",
                 "Occupancy grid sampling gives models of relatively low likelihood (it drops "
                 "the outliers that matter for the likelihood).",
                 "ogs's LL against every other reducer's at every reference size, ogs tuned in "
                 "threshold and resolution (Table R); lowest is below all others.",
                 v,
                 numbers + format("ogs lowest at %d of %d sizes", lowest, sizes),
                 v == Verdict::Disagree ? "ogs is not the lowest at any size here."
                                        : "Its model misses the samples of the cells its "
                                          "occupancy test drops."};
}

std::optional<Claim> larger_models_are_better_and_closer(const Results& r, const ThesisDataset*) {
    std::vector<Verdict> rising;
    std::string exceptions;
    for (const ReducerResults& red : r.reducers) {
        std::vector<double> v;
        for (std::size_t i = 0; i < r.sizes.size(); ++i)
            v.push_back(red.log_likelihood(i));
        rising.push_back(rises_at_every_step(v));
        if (rising.back() != Verdict::Agree) exceptions += format("%s; ", name(red.reducer));
    }
    std::vector<double> spreads;
    std::string spread_numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        const std::vector<double> v = lls_at(r, i);
        const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
        spreads.push_back(*hi - *lo);
        spread_numbers += format("%.1f at k = %zu; ", spreads.back(), r.sizes[i]);
    }
    const Verdict closer = falls_at_every_step(spreads);
    const Verdict better = combined(rising);
    return Claim{"5.1",
                 "Larger models have higher likelihoods, and the differences between the "
                 "reducers shrink as the size grows.",
                 "Each reducer's LL must rise at every step up in size, and the spread between "
                 "the best and the worst reducer must shrink at every step.",
                 combined({better, closer}),
                 format("LL does not rise at every step for: %s; spread between reducers: ",
                        exceptions.empty() ? "none" : without_last_separator(exceptions).c_str()) +
                     without_last_separator(spread_numbers),
                 better == Verdict::Agree
                     ? ""
                     : "ogs is tuned to each size on its own: a larger ogs model has a "
                       "finer grid, whose occupancy test drops more of the sparsely hit "
                       "cells, so its LL need not rise with k."};
}

double seed_spread(const Results& r, ReduceMethod reducer, std::size_t sweep_size) {
    return standard_deviation(r.swept(reducer).at_size[sweep_size].lls());
}

std::optional<Claim> spread_grows_when_small(const Results& r, const ThesisDataset*) {
    std::vector<Verdict> falling;
    std::string numbers;
    for (const ReduceMethod reducer : {kIc, kFps}) {
        std::vector<double> v;
        for (std::size_t i = 0; i < r.sweep_sizes.size(); ++i)
            v.push_back(seed_spread(r, reducer, i));
        falling.push_back(falls_at_every_step(v));
        numbers += format("%s std: ", name(reducer));
        for (std::size_t i = 0; i < v.size(); ++i)
            numbers += format("%.1f%s", v[i], i + 1 < v.size() ? ", " : "; ");
    }
    const Verdict v = combined(falling);
    return Claim{
        "5.1, Fig. 5.4",
        "The standard deviation of the likelihood (over seeds) grows as the model size "
        "decreases.",
        format("The standard deviation over the seeds of ic and of fps at every size of Table S "
               "(%zu sizes): it must fall at every step up in size.",
               r.sweep_sizes.size()),
        v,
        without_last_separator(numbers),
        v == Verdict::Agree ? "" : "With few seeds the spread is itself noisy."};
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
                 "ic's mean LL and standard deviation over the seeds against fps's, at every "
                 "size of Table S.",
                 combined({by_count(better, all), by_count(tighter, all)}),
                 format("ic's mean LL higher at %d of %zu sizes, its std smaller at %d of %zu",
                        better, m, tighter, m),
                 tighter == all ? ""
                                : "ic's size search tunes r_max per seed, and its sizes are not "
                                  "exactly the target; fps's only randomness is its first "
                                  "sample."};
}

std::optional<Claim> fps_is_slowest(const Results& r, const ThesisDataset*) {
    std::vector<Verdict> per_size;
    std::string numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        std::vector<Verdict> against;
        for (const ReducerResults& red : r.reducers)
            if (red.reducer != kFps)
                against.push_back(faster(red.repeated_seconds(i), times(r, kFps, i)));
        per_size.push_back(every(against));
        numbers +=
            format("k = %zu: fps %s, ogs %s; ", r.sizes[i], spread_text(times(r, kFps, i)).c_str(),
                   spread_text(times(r, kOgs, i)).c_str());
    }
    const Verdict v = combined(per_size);
    return Claim{"5.1, Fig. 5.5-5.6",
                 "Farthest-point sampling is by far the slowest reducer.",
                 std::string("fps's time against every other reducer's at every reference "
                             "size. ") +
                     kTimingTest,
                 v,
                 without_last_separator(numbers),
                 v == Verdict::Agree ? "Ours is exact but only rescans the buckets a new point "
                                       "can change, so 'by far' shrinks to the ratio shown."
                                     : "Our fps (exact, bucketed, Sec. 3.3 with local updates) "
                                       "is no longer O(kn): it beats the ray casting of ogs."};
}

std::optional<Claim> gbs_is_fastest_and_flat(const Results& r, const ThesisDataset*) {
    // Against the reducers fps aside, whose claim is the one above.
    std::vector<Verdict> fastest;
    std::vector<double> least;
    std::string numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        std::vector<Verdict> against;
        for (const ReducerResults& red : r.reducers)
            if (red.reducer != kFps && red.reducer != kGbs)
                against.push_back(faster(times(r, kGbs, i), red.repeated_seconds(i)));
        fastest.push_back(every(against));
        least.push_back(r.reducer(kGbs).seconds(i));
        numbers += format("k = %zu: gbs %s (%s); ", r.sizes[i],
                          spread_text(times(r, kGbs, i)).c_str(), verdict_name(fastest.back()));
    }
    const auto [lo, hi] = std::minmax_element(least.begin(), least.end());
    const Verdict flat = *hi < 3 * *lo ? Verdict::Agree : Verdict::Disagree;
    return Claim{"5.1, Fig. 5.5-5.6",
                 "Grid-based sampling is the fastest reducer, its time almost constant.",
                 std::string("gbs's time against ic's and ogs's at every reference size; "
                             "almost constant: its least time at the slowest size under 3 "
                             "times that at the fastest, where the sizes span ") +
                     format("%.1f", static_cast<double>(r.sizes.back()) /
                                        static_cast<double>(r.sizes.front())) +
                     "x. " + kTimingTest,
                 combined({combined(fastest), flat}),
                 without_last_separator(numbers),
                 "gbs takes milliseconds, where the timing noise of a loaded machine and the "
                 "number of cells (one bucket each) are felt."};
}

std::optional<Claim> ogs_pays_for_ray_casting(const Results& r, const ThesisDataset*) {
    // Finer grids come with larger sizes: its time must rise at every step, each step's
    // spreads apart, and stay above gbs's at the same size.
    std::vector<Verdict> steps;
    std::string numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        if (i > 0) steps.push_back(faster(times(r, kOgs, i - 1), times(r, kOgs, i)));
        steps.push_back(faster(times(r, kGbs, i), times(r, kOgs, i)));
        numbers += format("%.3g m: ogs %s; ", r.reducer(kOgs).first(i).parameter,
                          spread_text(times(r, kOgs, i)).c_str());
    }
    const Verdict v = combined(steps);
    return Claim{"5.1, Fig. 5.5-5.6",
                 "Occupancy grid sampling pays for ray casting, which grows with the grid's "
                 "resolution.",
                 std::string("ogs's time at every reference size (finer grids at larger "
                             "sizes) must rise at every step and lie above gbs's. ") +
                     kTimingTest,
                 v,
                 without_last_separator(numbers),
                 v == Verdict::Agree
                     ? ""
                     : "Our ray casting tallies only the cells that hold samples, so its cost "
                       "follows the beams' length in cells more than the grid's size; ogs's ψ is "
                       "tuned per size too (Table R)."};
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
