#include "experiment_claims.h"

#include <algorithm>
#include <cmath>

#include "experiment_statistics.h"
#include "printf_text.h"

namespace rawlog_reducer {
namespace {

/// A list built as "a; b; " without its last "; ".
std::string without_last_separator(std::string list) {
    if (list.size() >= 2 && list.compare(list.size() - 2, 2, "; ") == 0)
        list.resize(list.size() - 2);
    return list;
}

/// Why a dip of the annealing curve may not show.
const char* const kCurveResolution =
    "We see the current model's LL at the end of each temperature step (every m = k "
    "iterations); a dip within a step does not show at that resolution.";

}  // namespace

std::string verdict(const Claim& c) {
    if (!c.agree) return "partly";
    return *c.agree ? "agree" : "disagree";
}

std::vector<Claim> claims(const Results& r, const ThesisDataset* thesis) {
    std::vector<Claim> out;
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
    // Sec. 5.2
    {
        int improved = 0;
        std::string worse;
        for (const Start& s : r.starts) {
            improved += s.kmeans.gain() > 0;
            if (s.kmeans.gain() <= 0)
                worse += format("; %s k = %zu: %.1f", reducer_name(s.reducer), s.model.size(),
                                s.kmeans.gain());
        }
        out.push_back(
            {"5.2, Fig. 5.7", "k-means improves the likelihood of every starting model.",
             improved == static_cast<int>(r.starts.size()),
             format("improved %d of %zu starts", improved, r.starts.size()) + worse,
             improved == static_cast<int>(r.starts.size())
                 ? ""
                 : "k-means lowers the squared error (Eq. 2.8), not the likelihood: where the "
                   "start is already close to the samples (large ic models), moving each "
                   "mean to its cell's centroid and snapping it back to a sample can cost "
                   "likelihood."});
        int matches = 0;
        for (int i = 0; i < sizes; ++i) {
            int lowest = 0, largest = 0;
            for (int red = 1; red < kReducerCount; ++red) {
                if (r.start(red, i).ll < r.start(lowest, i).ll) lowest = red;
                if (r.start(red, i).kmeans.gain() > r.start(largest, i).kmeans.gain())
                    largest = red;
            }
            matches += lowest == largest;
        }
        out.push_back({"5.2", "The improvement is in general larger for lower-likelihood starts.",
                       matches * 2 >= sizes,
                       format("at %d of %d sizes the lowest-LL start gained most", matches, sizes),
                       ""});
        bool shrinking = true;
        std::string numbers;
        for (int i = 0; i < sizes; ++i) {
            numbers += format("%.1f at k = %zu; ", r.start(1, i).kmeans.gain(), r.sizes[i]);
            if (i > 0)
                shrinking =
                    shrinking && r.start(1, i).kmeans.gain() < r.start(1, i - 1).kmeans.gain();
        }
        out.push_back({"5.2, Fig. 5.8",
                       "The gain of k-means (from ic starts) falls as the model size grows.",
                       shrinking, "k-means gain from ic: " + without_last_separator(numbers), ""});
        const Start& g = r.start(0, 0);
        const Start& f = r.start(2, 0);
        const double ratio = f.kmeans.gain() / g.kmeans.gain();
        out.push_back(
            {"5.2",
             "At the smallest size (intel 6970), k-means from gbs and from fps takes as many "
             "iterations (54, 54), yet from fps gains more than twice as much (49487 vs 23450): "
             "iterations do not characterise the improvement.",
             ratio > 2.0,
             format("k = %zu: gbs %d iterations, gain %.1f; fps %d iterations, gain %.1f; ratio "
                    "%.2f",
                    r.sizes.front(), g.kmeans.iterations, g.kmeans.gain(), f.kmeans.iterations,
                    f.kmeans.gain(), ratio),
             std::string(thesis && std::string(thesis->key) == "intel"
                             ? ""
                             : "The thesis gives these numbers for intel; here the same "
                               "comparison at this dataset's smallest size. ") +
                 "The gains scale with σ (Fig. 2.3 below); ours are at the σ of the header."});
        std::vector<double> its, gains;
        for (const Start& s : r.starts) {
            its.push_back(s.kmeans.iterations);
            gains.push_back(s.kmeans.gain());
        }
        const double rho = rank_correlation(its, gains);
        out.push_back({"5.2", "Larger improvements go in general with more iterations.", rho > 0,
                       format("Spearman correlation of iterations and gain over the %zu starts: "
                              "%.2f",
                              r.starts.size(), rho),
                       ""});
        int falling = 0;
        for (int red = 0; red < kReducerCount; ++red)
            falling += r.start(red, 0).kmeans.iterations > r.start(red, last).kmeans.iterations;
        out.push_back(
            {"5.2, Tables 5.1-5.2", "k-means needs fewer iterations for larger models.",
             falling == kReducerCount,
             format("fewer at the largest than at the smallest size for %d of 4 reducers", falling),
             ""});
        int same = 0;
        for (int i = 0; i < sizes; ++i) {
            int most_its = 0, most_time = 0;
            for (int red = 1; red < kReducerCount; ++red) {
                if (r.start(red, i).kmeans.iterations > r.start(most_its, i).kmeans.iterations)
                    most_its = red;
                if (r.start(red, i).kmeans.seconds > r.start(most_time, i).kmeans.seconds)
                    most_time = red;
            }
            same += most_its == most_time;
        }
        out.push_back(
            {"5.2, Fig. 5.9",
             "For a size, the longest k-means runs are those with the most iterations.",
             same * 2 >= sizes,
             format("at %d of %d sizes the run with the most iterations took longest", same, sizes),
             same == sizes ? ""
                           : "Our k-means skips samples whose nearest mean cannot change "
                             "(Hamerly's bounds), so late iterations are cheap and times follow "
                             "iterations loosely; timings are noisy on a shared machine."});
    }
    // Sec. 5.3
    {
        int improved = 0, better = 0, ogs_kmeans_better = 0;
        for (const Start& s : r.starts) {
            improved += s.fuzzy.gain() > 0;
            better += s.fuzzy.after > s.kmeans.after;
            if (s.reducer == 3) ogs_kmeans_better += s.kmeans.after > s.fuzzy.after;
        }
        out.push_back({"5.3, Fig. 5.10",
                       "Fuzzy k-means improves the likelihood of every starting model.",
                       improved == static_cast<int>(r.starts.size()),
                       format("improved %d of %zu starts", improved, r.starts.size()), ""});
        out.push_back({"5.3, Fig. 5.11; Ch. 6",
                       "Fuzzy k-means gives better models than k-means in most cases.",
                       better * 2 > static_cast<int>(r.starts.size()),
                       format("fuzzy above k-means for %d of %zu starts", better, r.starts.size()),
                       ""});
        out.push_back(
            {"5.3, Fig. 5.11", "k-means can beat fuzzy k-means when starting from ogs models.",
             ogs_kmeans_better > 0,
             format("k-means above fuzzy for %d of %d ogs starts", ogs_kmeans_better, sizes),
             ogs_kmeans_better > 0
                 ? ""
                 : "Our ogs models are far below the others (Table R): to reach a size the "
                   "search takes very fine grids, whose occupancy test drops many cells. Both "
                   "optimisers gain mostly by pulling points into the dropped areas, and "
                   "fuzzy k-means, whose every mean feels all nearby samples, does that at "
                   "least as well."});
        const double adv_small = mean({r.start(0, 0).fuzzy.after - r.start(0, 0).kmeans.after,
                                       r.start(1, 0).fuzzy.after - r.start(1, 0).kmeans.after,
                                       r.start(2, 0).fuzzy.after - r.start(2, 0).kmeans.after});
        const double adv_large =
            mean({r.start(0, last).fuzzy.after - r.start(0, last).kmeans.after,
                  r.start(1, last).fuzzy.after - r.start(1, last).kmeans.after,
                  r.start(2, last).fuzzy.after - r.start(2, last).kmeans.after});
        out.push_back({"Ch. 6",
                       "Fuzzy k-means's advantage over k-means is largest for larger models.",
                       adv_large > adv_small,
                       format("mean LL(fuzzy) - LL(k-means) over gbs, ic, fps: %.1f at k = %zu, "
                              "%.1f at k = %zu",
                              adv_small, r.sizes.front(), adv_large, r.sizes.back()),
                       adv_large > adv_small
                           ? ""
                           : "In absolute LL the advantage follows the likelihood's own scale, "
                             "which flattens for large models (Fig. 5.8)."});
        double ratio_min = INFINITY, ratio_max = 0, fuzzy_max = 0;
        for (const Start& s : r.starts) {
            const double ratio = s.fuzzy.seconds / std::max(s.kmeans.seconds, 1e-6);
            ratio_min = std::min(ratio_min, ratio);
            ratio_max = std::max(ratio_max, ratio);
            fuzzy_max = std::max(fuzzy_max, s.fuzzy.seconds);
        }
        out.push_back({"5.3; Ch. 6",
                       "Fuzzy k-means is far slower than k-means: from a minute to over an hour, "
                       "where k-means takes a little more than 10 s.",
                       ratio_min > 1 ? std::nullopt : std::optional<bool>(false),
                       format("fuzzy / k-means time %.1f-%.1fx; slowest fuzzy run %.1f s",
                              ratio_min, ratio_max, fuzzy_max),
                       std::string(ratio_min > 1 ? "Slower than k-means, yes, but not by hours"
                                                 : "Not always slower here") +
                           ": our E-step sums only the components within the truncation radius "
                           "(O(n·m), not O(nk)), and the ε of the header stops it after few "
                           "iterations."});
    }
    // Ch. 6: local optima
    out.push_back({"Ch. 6",
                   "k-means and fuzzy k-means results are local maxima: applying them again "
                   "gives no further improvement.",
                   std::abs(r.kmeans_again.gain()) < 1e-6 * std::abs(r.kmeans_again.before) &&
                       std::abs(r.fuzzy_again.gain()) < 1e-3 * std::abs(r.fuzzy_again.before),
                   format("again from gbs k = %zu: k-means %d iterations, gain %.1f; fuzzy %d "
                          "iterations, gain %.1f",
                          r.sizes.front(), r.kmeans_again.iterations, r.kmeans_again.gain(),
                          r.fuzzy_again.iterations, r.fuzzy_again.gain()),
                   "Snapping the means to distinct samples at the end moves them off the optimum, "
                   "so a second run finds a little more; it stays small next to the first run's "
                   "gain."});
    // Sec. 5.4
    {
        const std::size_t half = r.annealing.size() / 2;
        bool escapes = true;
        std::string numbers;
        for (std::size_t i = 0; i < half; ++i) {
            const AnnealingRun& a = r.annealing[i];
            escapes = escapes && a.result.best_log_likelihood > a.result.initial_log_likelihood;
            numbers += format("%s %.1f -> %.1f; ", a.start.c_str(), a.result.initial_log_likelihood,
                              a.result.best_log_likelihood);
        }
        out.push_back({"5.4, Fig. 5.12; Ch. 6",
                       "Simulated annealing improves models, even the local optima of k-means "
                       "and fuzzy k-means.",
                       escapes, numbers + "(p0 = 37 %)",
                       escapes ? ""
                               : "Within the iteration budget (header) the best model seen was "
                                 "the start for some runs; the full schedule is longer."});
        double lo = INFINITY, hi = -INFINITY, slo = INFINITY, shi = -INFINITY;
        for (std::size_t i = 0; i < half; ++i) {
            lo = std::min(lo, r.annealing[i].result.best_log_likelihood);
            hi = std::max(hi, r.annealing[i].result.best_log_likelihood);
            slo = std::min(slo, r.annealing[i].result.initial_log_likelihood);
            shi = std::max(shi, r.annealing[i].result.initial_log_likelihood);
        }
        out.push_back(
            {"5.4, Fig. 5.12", "The starting model affects the result of simulated annealing.",
             hi - lo > 0.05 * (shi - slo),
             format("spread of the starts %.1f, of the annealed results %.1f", shi - slo, hi - lo),
             hi - lo > 0.05 * (shi - slo)
                 ? "The annealed results keep the order of their starts."
                 : "Annealing forgets its start within the iterations run."});
        const AnnealingRun& fuzzy37 = r.annealing[2];
        const double drop = fuzzy37.result.initial_log_likelihood - fuzzy37.lowest();
        out.push_back({"5.4, Fig. 5.13",
                       "From the fuzzy k-means result the LL first goes down (p0 = 37 %).",
                       drop > 0, format("lowest LL %.1f below the start", drop),
                       drop > 0 ? "" : kCurveResolution});
        int less = 0;
        std::string drops;
        for (std::size_t i = 0; i < half; ++i) {
            const double d37 =
                r.annealing[i].result.initial_log_likelihood - r.annealing[i].lowest();
            const double d1 = r.annealing[i + half].result.initial_log_likelihood -
                              r.annealing[i + half].lowest();
            less += d1 <= d37;
            drops += format("%s %.1f vs %.1f; ", r.annealing[i].start.c_str(), d1, d37);
        }
        out.push_back({"5.4, Fig. 5.14",
                       "With the greedier schedule (p0 = 1 %) the curve does not go down as much.",
                       less == static_cast<int>(half),
                       "drop below the start, 1 % vs 37 %: " + without_last_separator(drops),
                       less == static_cast<int>(half) ? "" : kCurveResolution});
        std::uint64_t shortest = UINT64_MAX;
        double us = 0;
        for (const AnnealingRun& a : r.annealing) {
            shortest = std::min(shortest, schedule_length(a.result.initial_temperature, r.sa_size));
            us = std::max(us, 1e6 * a.seconds / std::max<double>(1, a.result.iterations));
        }
        out.push_back({"5.4",
                       "The schedule needs 382,500 iterations in the best case, at about 2 s per "
                       "iteration (almost 9 days).",
                       std::nullopt,
                       format("shortest schedule here %llu iterations (Eq. 4.24); at most %.1f µs "
                              "per iteration",
                              static_cast<unsigned long long>(shortest), us),
                       "The schedule length depends on t0, which follows from this data's trial "
                       "moves; each of our iterations updates ΔLL locally (the samples near the "
                       "two swapped points) instead of re-evaluating the likelihood, so a whole "
                       "schedule takes seconds, not days."});
    }
    // Sec. 5.5
    {
        int smaller = 0;
        std::string numbers;
        for (std::size_t i = 0; i < r.grids.size(); ++i) {
            const double break_even =
                r.grids[i].counting_bytes() / static_cast<double>(samplemap::kDoublePointBytes);
            smaller += break_even < static_cast<double>(r.n);
            numbers += format("%g m: grid %.2f MB = a map of k = %.0f; ", r.resolutions[i],
                              r.grids[i].counting_bytes() / kMegabyte, break_even);
        }
        out.push_back({"5.5, Fig. 5.15",
                       "For some resolutions an occupancy grid (counting model, 8 B/cell) needs "
                       "less memory than a sample-based map (16 B/point).",
                       smaller > 0,
                       numbers + format("the grid is smaller than a map of all n = %zu samples at "
                                        "%d of %zu resolutions, than the largest reference map "
                                        "(k = %zu) at %d",
                                        r.n, smaller, r.grids.size(), r.sizes.back(),
                                        static_cast<int>(std::count_if(
                                            r.grids.begin(), r.grids.end(),
                                            [&](const GridMemory& g) {
                                                return g.counting_bytes() <
                                                       static_cast<double>(
                                                           r.sizes.back() *
                                                           samplemap::kDoublePointBytes);
                                            }))),
                       smaller > 0 ? ""
                                   : "This environment's box is large for its samples: every "
                                     "grid measured needs more than the map of all samples."});
        out.push_back(
            {"5.5",
             "A grid's memory follows the environment's area, a sample-based map's the "
             "number of samples.",
             true,
             format("counting grid at %g m: %.1f B per m² of the %.0f m² box; map: 16 B "
                    "per point",
                    r.resolutions.back(), r.grids.back().counting_bytes() / r.area, r.area),
             "By construction of both representations; the numbers give the scale."});
    }
    // Sec. 2.1.1, Fig. 2.3
    {
        const auto rel = [&](std::size_t i) {
            return std::abs(r.sigma_ll[i][0] - r.sigma_ll[i][1]) / std::abs(r.sigma_ll[i][0]);
        };
        double peak = 0;
        for (std::size_t i = 0; i < r.sweep_sigmas.size(); ++i)
            peak = std::max(peak, rel(i));
        const double small = rel(0), large = rel(r.sweep_sigmas.size() - 1);
        out.push_back({"2.1.1, Fig. 2.3",
                       "For σ near zero or too large, the likelihoods of two models become almost "
                       "identical.",
                       small < 0.2 * peak && large < 0.2 * peak ? std::optional<bool>(true)
                       : large < 0.2 * peak                     ? std::nullopt
                                                                : std::optional<bool>(false),
                       format("|LL(gbs) - LL(fps)| / |LL(gbs)|: %.3f at σ = %g m, peak %.3f, %.3f "
                              "at σ = %g m",
                              small, r.sweep_sigmas.front(), peak, large, r.sweep_sigmas.back()),
                       "For large σ, yes. As σ -> 0 both LLs fall like -E/(2σ²) (E the squared "
                       "error of Eq. 2.8), so their ratio tends to the ratio of the errors, not "
                       "to 1; the thesis's plot may show an absolute scale on which both look "
                       "alike."});
    }
    if (thesis && std::string(thesis->key) == "intel") {
        std::vector<double> g, f;
        for (const auto& v : r.sigma_ll) {
            g.push_back(v[2] - v[0]);
            f.push_back(v[3] - v[1]);
        }
        const auto sg = sigma_where(r.sweep_sigmas, g, 23450),
                   sf = sigma_where(r.sweep_sigmas, f, 49487);
        const auto text = [](const std::optional<double>& s) {
            return s ? format("%.3f m", *s) : std::string("not reached in the sweep");
        };
        out.push_back({"5.2 (σ)",
                       "The thesis's k-means gains on intel at k = 6970, 23450 from gbs and 49487 "
                       "from fps, fix the σ it used (not stated).",
                       std::nullopt,
                       "σ at which our gain equals the thesis's: from gbs " + text(sg) +
                           ", from fps " + text(sf),
                       "Our smallest reference size differs from 6970 (Sec. 1 above); the "
                       "normaliser cancels in differences."});
    }
    return out;
}

}  // namespace rawlog_reducer
