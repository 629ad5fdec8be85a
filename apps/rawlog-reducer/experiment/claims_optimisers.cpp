// Sec. 5.2-5.3 and Ch. 6: k-means and fuzzy k-means from every start.
#include <algorithm>
#include <cmath>
#include <functional>

#include "experiment/claim_units.h"
#include "experiment/measurements.h"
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

const char* name(ReduceMethod reducer) {
    return samplemap::reduce_method_name(reducer);
}

std::optional<Claim> kmeans_improves_every_start(const Results& r, const ThesisDataset*) {
    int improved = 0;
    std::string worse;
    for (const Start& s : r.starts) {
        improved += s.kmeans.gain() > 0;
        if (s.kmeans.gain() <= 0)
            worse += format("; %s k = %zu: %.1f", name(s.reducer), s.model.size(), s.kmeans.gain());
    }
    const int all = static_cast<int>(r.starts.size());
    return Claim{"5.2, Fig. 5.7",
                 "k-means improves the likelihood of every starting model.",
                 format("The LL gain of k-means from each of the %d starts (every reducer at "
                        "every size); improved: gain above 0.",
                        all),
                 by_count(improved, all),
                 format("improved %d of %zu starts", improved, r.starts.size()) + worse,
                 improved == all
                     ? ""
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
    return Claim{"5.2",
                 "The improvement is in general larger for lower-likelihood starts.",
                 "At every reference size, whether the start of the lowest LL is the one "
                 "k-means gains most from.",
                 by_count(matches, sizes),
                 format("at %d of %d sizes the lowest-LL start gained most", matches, sizes),
                 ""};
}

std::optional<Claim> kmeans_gain_falls_with_size(const Results& r, const ThesisDataset*) {
    std::vector<double> gains;
    std::string numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        gains.push_back(r.start(kIc, i).kmeans.gain());
        numbers += format("%.1f at k = %zu; ", gains.back(), r.sizes[i]);
    }
    return Claim{"5.2, Fig. 5.8",
                 "The gain of k-means (from ic starts) falls as the model size grows.",
                 "k-means's gain from the ic start at every reference size must fall at every "
                 "step up in size.",
                 falls_at_every_step(gains),
                 "k-means gain from ic: " + without_last_separator(numbers),
                 ""};
}

std::optional<Claim> iterations_do_not_characterise_gain(const Results& r,
                                                         const ThesisDataset* thesis) {
    const Start& g = r.start(kGbs, 0);
    const Start& f = r.start(kFps, 0);
    const double ratio = f.kmeans.gain() / g.kmeans.gain();
    const auto gi = static_cast<double>(g.kmeans.iterations),
               fi = static_cast<double>(f.kmeans.iterations);
    // The substance: fps's start gains far more (the thesis: 2.1x; here at least 1.5x) without
    // taking more iterations (at most 20 % more, the spread of Tables 5.1/5.2 at one size).
    const bool gains_differ = ratio >= 1.5;
    const bool iterations_alike = fi <= 1.2 * gi;
    const Verdict v = all_equal({g.kmeans.gain(), f.kmeans.gain()}) ? Verdict::Inconclusive
                      : gains_differ && iterations_alike            ? Verdict::Agree
                      : !gains_differ && !iterations_alike          ? Verdict::Disagree
                                                                    : Verdict::Partly;
    const bool intel = thesis && std::string(thesis->key) == "intel";
    return Claim{
        "5.2",
        "At the smallest size (intel 6970), k-means from gbs and from fps takes as many "
        "iterations (54, 54), yet from fps gains more than twice as much (49487 vs 23450): "
        "iterations do not characterise the improvement.",
        std::string(intel ? ""
                          : "The thesis's numbers are intel's; on this dataset its "
                            "substance is tested. ") +
            "At the smallest reference size: the gain from fps at least 1.5 times that from gbs "
            "(the thesis: 2.1), with at most 20 % more iterations.",
        v,
        format("k = %zu: gbs %llu iterations, gain %.1f; fps %llu iterations, gain %.1f; ratio "
               "%.2f",
               r.sizes.front(), static_cast<unsigned long long>(g.kmeans.iterations),
               g.kmeans.gain(), static_cast<unsigned long long>(f.kmeans.iterations),
               f.kmeans.gain(), ratio),
        "The gains scale with σ (Fig. 2.3 below); ours are at the σ of the header."};
}

std::optional<Claim> more_gain_more_iterations(const Results& r, const ThesisDataset*) {
    std::vector<double> its, gains;
    for (const Start& s : r.starts) {
        its.push_back(static_cast<double>(s.kmeans.iterations));
        gains.push_back(s.kmeans.gain());
    }
    const double rho = rank_correlation(its, gains);
    // One-sided 5 % level of Spearman's ρ for n pairs (normal approximation).
    const double critical = 1.645 / std::sqrt(std::max<double>(1, r.starts.size() - 1.0));
    return Claim{"5.2",
                 "Larger improvements go in general with more iterations.",
                 format("Spearman's rank correlation of k-means's iterations and gain over the "
                        "%zu starts, against the one-sided 5 %% level for %zu pairs, %.2f: above "
                        "it agree, below its negative disagree, between inconclusive.",
                        r.starts.size(), r.starts.size(), critical),
                 rho >= critical    ? Verdict::Agree
                 : rho <= -critical ? Verdict::Disagree
                                    : Verdict::Inconclusive,
                 format("ρ = %.2f", rho),
                 ""};
}

std::optional<Claim> kmeans_fewer_iterations_when_large(const Results& r, const ThesisDataset*) {
    std::vector<Verdict> per_reducer;
    std::string numbers;
    for (const ReducerResults& red : r.reducers) {
        std::vector<double> its;
        for (std::size_t i = 0; i < r.sizes.size(); ++i)
            its.push_back(static_cast<double>(r.start(red.reducer, i).kmeans.iterations));
        per_reducer.push_back(falls_at_every_step(its));
        numbers += format("%s %s; ", name(red.reducer), verdict_name(per_reducer.back()));
    }
    return Claim{"5.2, Tables 5.1-5.2",
                 "k-means needs fewer iterations for larger models.",
                 "For each reducer's starts, k-means's iterations must fall at every step up in "
                 "size (Tables 5.1/5.2 below).",
                 combined(per_reducer),
                 "falling at every step: " + without_last_separator(numbers),
                 ""};
}

std::optional<Claim> longest_runs_most_iterations(const Results& r, const ThesisDataset*) {
    std::vector<Verdict> per_size;
    std::string numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        const ReduceMethod most = argmax_at(
            r, i, [](const Start& s) { return static_cast<double>(s.kmeans.iterations); });
        const Start& m = r.start(most, i);
        std::vector<Verdict> against;
        for (const ReducerResults& red : r.reducers)
            if (red.reducer != most)
                against.push_back(faster(r.start(red.reducer, i).kmeans.repeated_seconds,
                                         m.kmeans.repeated_seconds));
        per_size.push_back(every(against));
        numbers +=
            format("k = %zu: most iterations %s, %s (%s); ", r.sizes[i], name(most),
                   spread_text(m.kmeans.repeated_seconds).c_str(), verdict_name(per_size.back()));
    }
    const Verdict v = combined(per_size);
    return Claim{
        "5.2, Fig. 5.9",
        "For a size, the longest k-means runs are those with the most iterations.",
        "At every reference size, the start of the most k-means iterations must take longer "
        "than every other start; each run repeated 5 times, a comparison inconclusive where "
        "the min-max spreads overlap.",
        v,
        without_last_separator(numbers),
        v == Verdict::Agree ? ""
                            : "Our k-means skips samples whose nearest mean cannot change "
                              "(Hamerly's bounds), so late iterations are cheap and times "
                              "follow iterations loosely."};
}

std::optional<Claim> fuzzy_improves_every_start(const Results& r, const ThesisDataset*) {
    int improved = 0;
    for (const Start& s : r.starts)
        improved += s.fuzzy.gain() > 0;
    const int all = static_cast<int>(r.starts.size());
    return Claim{"5.3, Fig. 5.10",
                 "Fuzzy k-means improves the likelihood of every starting model.",
                 format("The LL gain of fuzzy k-means from each of the %d starts; improved: gain "
                        "above 0.",
                        all),
                 by_count(improved, all),
                 format("improved %d of %zu starts", improved, r.starts.size()),
                 ""};
}

std::optional<Claim> fuzzy_beats_kmeans_mostly(const Results& r, const ThesisDataset*) {
    int better = 0, better_part = 0;
    for (const Start& s : r.starts) {
        better += s.fuzzy.after > s.kmeans.after;
        better_part += s.fuzzy_part.after > s.kmeans.after;
    }
    const int all = static_cast<int>(r.starts.size());
    return Claim{"5.3, Fig. 5.11; Ch. 6",
                 "Fuzzy k-means gives better models than k-means in most cases.",
                 format("LL after fuzzy k-means against after k-means from each of the %d "
                        "starts: agree above half of them, disagree below, inconclusive at half.",
                        all),
                 2 * better > all   ? Verdict::Agree
                 : 2 * better < all ? Verdict::Disagree
                                    : Verdict::Inconclusive,
                 format("fuzzy above k-means for %d of %zu starts (with the part rule: %d)", better,
                        r.starts.size(), better_part),
                 ""};
}

std::optional<Claim> kmeans_can_beat_fuzzy_from_ogs(const Results& r, const ThesisDataset*) {
    int kmeans_better = 0, compared = 0;
    std::string numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        const Start& s = r.start(kOgs, i);
        kmeans_better += s.kmeans.after > s.fuzzy.after;
        ++compared;
        for (std::size_t c = 0; c < s.fuzzy_compare.size(); ++c, ++compared)
            kmeans_better += s.kmeans_compare[c] > s.fuzzy_compare[c].after;
    }
    numbers = format("k-means above fuzzy for %d of %d ogs starts and σ", kmeans_better, compared);
    return Claim{
        "5.3, Fig. 5.11",
        "k-means can beat fuzzy k-means when starting from ogs models.",
        "From the ogs start at every reference size, at the header's σ and at every comparison "
        "σ (fuzzy k-means's ε scaled with σ): \"can\" holds when k-means ends above fuzzy "
        "k-means once.",
        kmeans_better > 0 ? Verdict::Agree : Verdict::Disagree,
        numbers,
        kmeans_better > 0
            ? ""
            : "Both optimisers gain mostly by pulling points into the cells ogs dropped, and "
              "fuzzy k-means, whose every mean feels all nearby samples, does that at least as "
              "well."};
}

std::optional<Claim> fuzzy_advantage_grows_with_size(const Results& r, const ThesisDataset*) {
    // Over the reducers but ogs, whose starts the claim above treats apart.
    std::vector<double> advantage;
    std::string numbers;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        std::vector<double> v;
        for (const ReducerResults& red : r.reducers)
            if (red.reducer != kOgs)
                v.push_back(r.start(red.reducer, i).fuzzy.after -
                            r.start(red.reducer, i).kmeans.after);
        advantage.push_back(mean(v));
        numbers += format("%.1f at k = %zu; ", advantage.back(), r.sizes[i]);
    }
    const Verdict v = rises_at_every_step(advantage);
    const std::size_t peak = static_cast<std::size_t>(
        std::max_element(advantage.begin(), advantage.end()) - advantage.begin());
    return Claim{"Ch. 6",
                 "Fuzzy k-means's advantage over k-means is largest for larger models.",
                 "The mean of LL(fuzzy) - LL(k-means) over the gbs, ic and fps starts at every "
                 "reference size must rise at every step up in size.",
                 v,
                 "mean advantage: " + without_last_separator(numbers),
                 v == Verdict::Agree
                     ? ""
                     : format("The advantage peaks at k = %zu; in absolute LL it follows the "
                              "likelihood's own scale, which flattens for large models "
                              "(Fig. 5.8).",
                              r.sizes[peak])};
}

std::optional<Claim> fuzzy_is_far_slower(const Results& r, const ThesisDataset*) {
    // "Far": the thesis's least ratio, a minute against a little more than 10 s, about 6.
    constexpr double kFar = 6.0;
    std::vector<Verdict> per_start;
    double ratio_min = INFINITY, ratio_max = 0, fuzzy_max = 0;
    for (const Start& s : r.starts) {
        const double ratio = s.fuzzy.seconds / std::max(s.kmeans.seconds, 1e-6);
        ratio_min = std::min(ratio_min, ratio);
        ratio_max = std::max(ratio_max, ratio);
        fuzzy_max = std::max(fuzzy_max, s.fuzzy.seconds);
        if (s.reducer != kFuzzyTimedReducer) continue;
        const Verdict slower = faster(s.kmeans.repeated_seconds, s.fuzzy.repeated_seconds);
        per_start.push_back(slower == Verdict::Agree && ratio < kFar ? Verdict::Partly : slower);
    }
    return Claim{"5.3; Ch. 6",
                 "Fuzzy k-means is far slower than k-means: from a minute to over an hour, where "
                 "k-means takes a little more than 10 s.",
                 format("From the %s start at every size, both timed 5 times: slower where the "
                        "min-max spreads are apart (inconclusive where they overlap), far slower "
                        "where the least times' ratio reaches %.0f, the thesis's least. The "
                        "ratios over all starts are shown for scale.",
                        name(kFuzzyTimedReducer), kFar),
                 combined(per_start),
                 format("fuzzy / k-means time %.1f-%.1fx over all starts; slowest fuzzy run %.1f "
                        "s",
                        ratio_min, ratio_max, fuzzy_max),
                 "Our E-step sums only the components within the truncation radius (O(n·m), not "
                 "O(nk)); fuzzy k-means's iterations and time follow its ε and stopping rule "
                 "(header)."};
}

std::optional<Claim> optimisers_end_at_local_optima(const Results& r, const ThesisDataset*) {
    // A second run can regain what snapping the first run's means to samples cost; it finds
    // no better optimum when its result stays at or below the first run's means before
    // snapping (Fig. 4.2's last point but one).
    const auto pre_snap = [](const std::vector<double>& trace) { return trace[trace.size() - 2]; };
    const double km_optimum = pre_snap(r.traces.kmeans), fz_optimum = pre_snap(r.traces.fuzzy);
    const Verdict km = r.kmeans_again.after <= km_optimum ? Verdict::Agree : Verdict::Disagree;
    const Verdict fz = r.fuzzy_again.after <= fz_optimum ? Verdict::Agree : Verdict::Disagree;
    return Claim{
        "Ch. 6",
        "k-means and fuzzy k-means results are local maxima: applying them again gives no "
        "further improvement.",
        format("Each optimiser applied again to its own result from the gbs start of k = %zu: "
               "no further improvement when the second run ends at or below the LL of the first "
               "run's means before they were snapped to samples.",
               r.sizes.front()),
        combined({km, fz}),
        format("k-means: %llu iterations again, %.1f after vs %.1f before snapping; fuzzy: %llu "
               "iterations, %.1f vs %.1f",
               static_cast<unsigned long long>(r.kmeans_again.iterations), r.kmeans_again.after,
               km_optimum, static_cast<unsigned long long>(r.fuzzy_again.iterations),
               r.fuzzy_again.after, fz_optimum),
        "Snapping the means to distinct samples moves them off the optimum, so a second run "
        "finds a little more; the test asks whether it finds more than snapping cost."};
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
