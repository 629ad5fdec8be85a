// Sec. 5.2-5.3 and Ch. 6: k-means and fuzzy k-means from every start.
#include <algorithm>
#include <cmath>
#include <functional>

#include "experiment/claim_units.h"
#include "printf_text.h"

namespace rawlog_reducer {
namespace {

/// The reducer whose start at `size` scores highest by `score` (the first of the thesis's order
/// on ties).
ReduceMethod argmax_at(const Results& r, std::size_t size,
                       const std::function<double(const Start&)>& score) {
    ReduceMethod best = r.reducers.front().reducer;
    for (const ReducerResults& red : r.reducers)
        if (score(r.start(red.reducer, size)) > score(r.start(best, size))) best = red.reducer;
    return best;
}

std::optional<Claim> kmeans_improves_every_start(const Results& r, const ThesisDataset*) {
    int improved = 0;
    std::string worse;
    for (const Start& s : r.starts) {
        improved += s.kmeans.gain() > 0;
        if (s.kmeans.gain() <= 0)
            worse += format("; %s k = %zu: %.1f", samplemap::reduce_method_name(s.reducer),
                            s.model.size(), s.kmeans.gain());
    }
    const bool all = improved == static_cast<int>(r.starts.size());
    return Claim{"5.2, Fig. 5.7", "k-means improves the likelihood of every starting model.", all,
                 format("improved %d of %zu starts", improved, r.starts.size()) + worse,
                 all ? ""
                     : "k-means lowers the squared error (Eq. 2.8), not the likelihood: where "
                       "the start is already close to the samples (large ic models), moving each "
                       "mean to its cell's centroid and snapping it back to a sample can cost "
                       "likelihood."};
}

std::optional<Claim> low_starts_gain_most(const Results& r, const ThesisDataset*) {
    const int sizes = static_cast<int>(r.sizes.size());
    int matches = 0;
    for (std::size_t i = 0; i < r.sizes.size(); ++i)
        matches += argmax_at(r, i, [](const Start& s) { return -s.ll; }) ==
                   argmax_at(r, i, [](const Start& s) { return s.kmeans.gain(); });
    return Claim{"5.2", "The improvement is in general larger for lower-likelihood starts.",
                 matches * 2 >= sizes,
                 format("at %d of %d sizes the lowest-LL start gained most", matches, sizes), ""};
}

std::optional<Claim> kmeans_gain_falls_with_size(const Results& r, const ThesisDataset*) {
    bool shrinking = true;
    std::string numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        numbers += format("%.1f at k = %zu; ", r.start(kIc, i).kmeans.gain(), r.sizes[i]);
        if (i > 0)
            shrinking =
                shrinking && r.start(kIc, i).kmeans.gain() < r.start(kIc, i - 1).kmeans.gain();
    }
    return Claim{"5.2, Fig. 5.8",
                 "The gain of k-means (from ic starts) falls as the model size grows.", shrinking,
                 "k-means gain from ic: " + without_last_separator(numbers), ""};
}

std::optional<Claim> iterations_do_not_characterise_gain(const Results& r,
                                                         const ThesisDataset* thesis) {
    const Start& g = r.start(kGbs, 0);
    const Start& f = r.start(kFps, 0);
    const double ratio = f.kmeans.gain() / g.kmeans.gain();
    return Claim{
        "5.2",
        "At the smallest size (intel 6970), k-means from gbs and from fps takes as many "
        "iterations (54, 54), yet from fps gains more than twice as much (49487 vs 23450): "
        "iterations do not characterise the improvement.",
        ratio > 2.0,
        format("k = %zu: gbs %llu iterations, gain %.1f; fps %llu iterations, gain %.1f; ratio "
               "%.2f",
               r.sizes.front(), static_cast<unsigned long long>(g.kmeans.iterations),
               g.kmeans.gain(), static_cast<unsigned long long>(f.kmeans.iterations),
               f.kmeans.gain(), ratio),
        std::string(thesis && std::string(thesis->key) == "intel"
                        ? ""
                        : "The thesis gives these numbers for intel; here the same comparison "
                          "at this dataset's smallest size. ") +
            "The gains scale with σ (Fig. 2.3 below); ours are at the σ of the header."};
}

std::optional<Claim> more_gain_more_iterations(const Results& r, const ThesisDataset*) {
    std::vector<double> its, gains;
    for (const Start& s : r.starts) {
        its.push_back(static_cast<double>(s.kmeans.iterations));
        gains.push_back(s.kmeans.gain());
    }
    const double rho = rank_correlation(its, gains);
    return Claim{"5.2", "Larger improvements go in general with more iterations.", rho > 0,
                 format("Spearman correlation of iterations and gain over the %zu starts: %.2f",
                        r.starts.size(), rho),
                 ""};
}

std::optional<Claim> kmeans_fewer_iterations_when_large(const Results& r, const ThesisDataset*) {
    const std::size_t last = r.sizes.size() - 1;
    int falling = 0;
    for (const ReducerResults& red : r.reducers)
        falling += r.start(red.reducer, 0).kmeans.iterations >
                   r.start(red.reducer, last).kmeans.iterations;
    return Claim{"5.2, Tables 5.1-5.2", "k-means needs fewer iterations for larger models.",
                 falling == static_cast<int>(r.reducers.size()),
                 format("fewer at the largest than at the smallest size for %d of %zu reducers",
                        falling, r.reducers.size()),
                 ""};
}

std::optional<Claim> longest_runs_most_iterations(const Results& r, const ThesisDataset*) {
    const int sizes = static_cast<int>(r.sizes.size());
    int same = 0;
    for (std::size_t i = 0; i < r.sizes.size(); ++i)
        same += argmax_at(r, i, [](const Start& s) {
                    return static_cast<double>(s.kmeans.iterations);
                }) == argmax_at(r, i, [](const Start& s) { return s.kmeans.seconds; });
    return Claim{
        "5.2, Fig. 5.9", "For a size, the longest k-means runs are those with the most iterations.",
        same * 2 >= sizes,
        format("at %d of %d sizes the run with the most iterations took longest", same, sizes),
        same == sizes ? ""
                      : "Our k-means skips samples whose nearest mean cannot change "
                        "(Hamerly's bounds), so late iterations are cheap and times "
                        "follow iterations loosely; timings are noisy on a shared "
                        "machine."};
}

std::optional<Claim> fuzzy_improves_every_start(const Results& r, const ThesisDataset*) {
    int improved = 0;
    for (const Start& s : r.starts)
        improved += s.fuzzy.gain() > 0;
    return Claim{"5.3, Fig. 5.10", "Fuzzy k-means improves the likelihood of every starting model.",
                 improved == static_cast<int>(r.starts.size()),
                 format("improved %d of %zu starts", improved, r.starts.size()), ""};
}

std::optional<Claim> fuzzy_beats_kmeans_mostly(const Results& r, const ThesisDataset*) {
    int better = 0;
    for (const Start& s : r.starts)
        better += s.fuzzy.after > s.kmeans.after;
    return Claim{"5.3, Fig. 5.11; Ch. 6",
                 "Fuzzy k-means gives better models than k-means in most cases.",
                 better * 2 > static_cast<int>(r.starts.size()),
                 format("fuzzy above k-means for %d of %zu starts", better, r.starts.size()), ""};
}

std::optional<Claim> kmeans_can_beat_fuzzy_from_ogs(const Results& r, const ThesisDataset*) {
    int kmeans_better = 0;
    for (std::size_t i = 0; i < r.sizes.size(); ++i)
        kmeans_better += r.start(kOgs, i).kmeans.after > r.start(kOgs, i).fuzzy.after;
    return Claim{
        "5.3, Fig. 5.11", "k-means can beat fuzzy k-means when starting from ogs models.",
        kmeans_better > 0,
        format("k-means above fuzzy for %d of %zu ogs starts", kmeans_better, r.sizes.size()),
        kmeans_better > 0
            ? ""
            : "Our ogs models are far below the others (Table R): to reach a size the "
              "search takes very fine grids, whose occupancy test drops many cells. "
              "Both optimisers gain mostly by pulling points into the dropped areas, "
              "and fuzzy k-means, whose every mean feels all nearby samples, does that "
              "at least as well."};
}

std::optional<Claim> fuzzy_advantage_grows_with_size(const Results& r, const ThesisDataset*) {
    // Over the reducers but ogs, whose starts the claim above treats apart.
    const auto advantage = [&](std::size_t size) {
        std::vector<double> v;
        for (const ReducerResults& red : r.reducers)
            if (red.reducer != kOgs)
                v.push_back(r.start(red.reducer, size).fuzzy.after -
                            r.start(red.reducer, size).kmeans.after);
        return mean(v);
    };
    const double adv_small = advantage(0), adv_large = advantage(r.sizes.size() - 1);
    return Claim{"Ch. 6", "Fuzzy k-means's advantage over k-means is largest for larger models.",
                 adv_large > adv_small,
                 format("mean LL(fuzzy) - LL(k-means) over gbs, ic, fps: %.1f at k = %zu, %.1f "
                        "at k = %zu",
                        adv_small, r.sizes.front(), adv_large, r.sizes.back()),
                 adv_large > adv_small
                     ? ""
                     : "In absolute LL the advantage follows the likelihood's own scale, which "
                       "flattens for large models (Fig. 5.8)."};
}

std::optional<Claim> fuzzy_is_far_slower(const Results& r, const ThesisDataset*) {
    double ratio_min = INFINITY, ratio_max = 0, fuzzy_max = 0;
    for (const Start& s : r.starts) {
        const double ratio = s.fuzzy.seconds / std::max(s.kmeans.seconds, 1e-6);
        ratio_min = std::min(ratio_min, ratio);
        ratio_max = std::max(ratio_max, ratio);
        fuzzy_max = std::max(fuzzy_max, s.fuzzy.seconds);
    }
    return Claim{"5.3; Ch. 6",
                 "Fuzzy k-means is far slower than k-means: from a minute to over an hour, where "
                 "k-means takes a little more than 10 s.",
                 ratio_min > 1 ? std::nullopt : std::optional<bool>(false),
                 format("fuzzy / k-means time %.1f-%.1fx; slowest fuzzy run %.1f s", ratio_min,
                        ratio_max, fuzzy_max),
                 std::string(ratio_min > 1 ? "Slower than k-means, yes, but not by hours"
                                           : "Not always slower here") +
                     ": our E-step sums only the components within the truncation radius "
                     "(O(n·m), not O(nk)), and the ε of the header stops it after few "
                     "iterations."};
}

std::optional<Claim> optimisers_end_at_local_optima(const Results& r, const ThesisDataset*) {
    return Claim{
        "Ch. 6",
        "k-means and fuzzy k-means results are local maxima: applying them again gives no "
        "further improvement.",
        std::abs(r.kmeans_again.gain()) < 1e-6 * std::abs(r.kmeans_again.before) &&
            std::abs(r.fuzzy_again.gain()) < 1e-3 * std::abs(r.fuzzy_again.before),
        format("again from gbs k = %zu: k-means %llu iterations, gain %.1f; fuzzy %llu "
               "iterations, gain %.1f",
               r.sizes.front(), static_cast<unsigned long long>(r.kmeans_again.iterations),
               r.kmeans_again.gain(), static_cast<unsigned long long>(r.fuzzy_again.iterations),
               r.fuzzy_again.gain()),
        "Snapping the means to distinct samples at the end moves them off the optimum, so a "
        "second run finds a little more; it stays small next to the first run's gain."};
}

}  // namespace

const std::vector<ClaimUnit> kOptimiserClaims = {
    kmeans_improves_every_start,     low_starts_gain_most,
    kmeans_gain_falls_with_size,     iterations_do_not_characterise_gain,
    more_gain_more_iterations,       kmeans_fewer_iterations_when_large,
    longest_runs_most_iterations,    fuzzy_improves_every_start,
    fuzzy_beats_kmeans_mostly,       kmeans_can_beat_fuzzy_from_ogs,
    fuzzy_advantage_grows_with_size, fuzzy_is_far_slower,
    optimisers_end_at_local_optima};

}  // namespace rawlog_reducer
