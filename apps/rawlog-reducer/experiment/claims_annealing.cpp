// Sec. 5.4, Fig. 5.12-5.14: simulated annealing from an fps model and its optimisers' results.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "experiment/claim_units.h"
#include "printf_text.h"

namespace rawlog_reducer {
namespace {

/// Why a dip of the annealing curve may not show.
const char* const kCurveResolution =
    "We see the current model's LL at the end of each temperature step (every m = k "
    "iterations); a dip within a step does not show at that resolution.";

double drop_below_start(const AnnealingRun& a) {
    return a.result.initial_log_likelihood - a.lowest();
}

std::optional<Claim> annealing_escapes_local_optima(const Results& r, const ThesisDataset*) {
    int improved = 0, runs = 0;
    std::string numbers;
    for (const AnnealingRun* a : r.annealing_at(kThesisAcceptance)) {
        ++runs;
        improved += a->result.best_log_likelihood > a->result.initial_log_likelihood;
        numbers += format("%s %.1f -> %.1f; ", a->start.c_str(), a->result.initial_log_likelihood,
                          a->result.best_log_likelihood);
    }
    return Claim{"5.4, Fig. 5.12; Ch. 6",
                 "Simulated annealing improves models, even the local optima of k-means and "
                 "fuzzy k-means.",
                 "The best LL of each p0 = 37 % run (each to the end of the iterations of the "
                 "header) against its start's LL; improved: above it.",
                 by_count(improved, runs),
                 numbers + "(p0 = 37 %)",
                 improved == runs ? ""
                                  : "The best model seen was the start for some runs within "
                                    "the iterations run."};
}

std::optional<Claim> start_affects_annealing(const Results& r, const ThesisDataset*) {
    // The start matters when the annealed results keep their starts' order; less than for the
    // other two algorithms (Sec. 4.2) when the results' spread, relative to the starts', is
    // below that of k-means and fuzzy k-means from the reducers' starts at the smallest size.
    std::vector<double> starts, results;
    for (const AnnealingRun* a : r.annealing_at(kThesisAcceptance)) {
        starts.push_back(a->result.initial_log_likelihood);
        results.push_back(a->result.best_log_likelihood);
    }
    const auto spread = [](const std::vector<double>& v) {
        const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
        return *hi - *lo;
    };
    std::vector<double> reducer_starts, kmeans, fuzzy;
    for (const ReducerResults& red : r.reducers) {
        const Start& s = r.start(red.reducer, 0);
        reducer_starts.push_back(s.ll);
        kmeans.push_back(s.kmeans.after);
        fuzzy.push_back(s.fuzzy.after);
    }
    const double sa = spread(results) / spread(starts),
                 km = spread(kmeans) / spread(reducer_starts),
                 fz = spread(fuzzy) / spread(reducer_starts);
    const bool keeps_order = rank_correlation(starts, results) == 1.0;
    const Verdict v = all_equal(results)                     ? Verdict::Inconclusive
                      : keeps_order && sa < km && sa < fz    ? Verdict::Agree
                      : !keeps_order && sa >= km && sa >= fz ? Verdict::Disagree
                                                             : Verdict::Partly;
    return Claim{
        "5.4, Fig. 5.12; Sec. 4.2",
        "The starting model affects the result of simulated annealing, though not as much as "
        "for k-means and fuzzy k-means. (Sec. 5.4's sentence reads \"does affect much\"; Sec. "
        "4.2 says the effect is not as large as for the other two algorithms.)",
        "The p0 = 37 % runs: their best LLs must keep the order of their starts' LLs, and the "
        "results' spread over the starts' spread must be below that of k-means and of fuzzy "
        "k-means over the reducers' starts at the smallest reference size.",
        v,
        format("spread of results / spread of starts: annealing %.3f, k-means %.3f, fuzzy "
               "%.3f; order of starts kept: %s",
               sa, km, fz, keeps_order ? "yes" : "no"),
        ""};
}

std::optional<Claim> fuzzy_start_first_goes_down(const Results& r, const ThesisDataset*) {
    const double drop = drop_below_start(r.annealing_run(kAnnealFromFuzzy, kThesisAcceptance));
    return Claim{"5.4, Fig. 5.13",
                 "From the fuzzy k-means result the LL first goes down (p0 = 37 %).",
                 "The lowest LL of the current model (at the ends of the temperature steps) "
                 "below the start's: agree when it is, inconclusive when it is not (a dip "
                 "within a step is not seen).",
                 drop > 0 ? Verdict::Agree : Verdict::Inconclusive,
                 format("lowest LL %.1f below the start", drop),
                 drop > 0 ? "" : kCurveResolution};
}

std::optional<Claim> greedy_schedule_drops_less(const Results& r, const ThesisDataset*) {
    std::vector<Verdict> per_start;
    std::string drops;
    for (const AnnealingRun* a : r.annealing_at(kThesisAcceptance)) {
        const double d37 = drop_below_start(*a);
        const double d1 = drop_below_start(r.annealing_run(a->start, kGreedyAcceptance));
        per_start.push_back(d1 == d37  ? Verdict::Inconclusive
                            : d1 < d37 ? Verdict::Agree
                                       : Verdict::Disagree);
        drops += format("%s %.1f vs %.1f; ", a->start.c_str(), d1, d37);
    }
    const Verdict v = combined(per_start);
    return Claim{"5.4, Fig. 5.14",
                 "With the greedier schedule (p0 = 1 %) the curve does not go down as much.",
                 "From each start, the drop of the current model's LL below the start's, p0 = 1 "
                 "% against 37 %; equal drops (both 0 when neither dip shows) decide nothing.",
                 v,
                 "drop below the start, 1 % vs 37 %: " + without_last_separator(drops),
                 v == Verdict::Agree ? "" : kCurveResolution};
}

std::optional<Claim> schedule_takes_days(const Results& r, const ThesisDataset*) {
    std::uint64_t shortest = UINT64_MAX;
    double us = 0, t0_lo = INFINITY, t0_hi = 0;
    for (const AnnealingRun& a : r.annealing) {
        shortest = std::min(shortest, a.schedule_length);
        us = std::max(us, 1e6 * a.seconds / std::max<double>(1, a.result.iterations));
    }
    for (const AnnealingRun* a : r.annealing_at(kThesisAcceptance)) {
        t0_lo = std::min(t0_lo, a->result.initial_temperature);
        t0_hi = std::max(t0_hi, a->result.initial_temperature);
    }
    const TemperatureRange implied = implied_initial_temperature(kThesisSchedule);
    return Claim{"5.4",
                 "The schedule needs 382,500 iterations in the best case, at about 2 s per "
                 "iteration (almost 9 days).",
                 "Eq. 4.24 inverted at the thesis's α, m = 4500 and t_f: its 382,500 iterations "
                 "imply a t0, set against ours (p0 = 37 %); the count cannot agree unless the "
                 "t0 does, and the time per iteration is the implementation's.",
                 Verdict::Inconclusive,
                 format("the thesis's count implies t0 in (%.2f, %.2f]; ours %.1f-%.1f; shortest "
                        "schedule here %llu iterations (Eq. 4.24); at most %.1f µs per iteration",
                        implied.low, implied.high, t0_lo, t0_hi,
                        static_cast<unsigned long long>(shortest), us),
                 "t0 follows from this data's trial moves at our σ, which the thesis's t0 does "
                 "not match; each of our iterations updates ΔLL locally (the samples near the "
                 "two swapped points) instead of re-evaluating the likelihood, so a whole "
                 "schedule takes seconds, not days."};
}

}  // namespace

const std::vector<ClaimUnit> kAnnealingClaims = {
    annealing_escapes_local_optima, start_affects_annealing, fuzzy_start_first_goes_down,
    greedy_schedule_drops_less, schedule_takes_days};

}  // namespace rawlog_reducer
