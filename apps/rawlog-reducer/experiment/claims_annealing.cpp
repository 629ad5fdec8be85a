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
    bool escapes = true;
    std::string numbers;
    for (const AnnealingRun* a : r.annealing_at(kThesisAcceptance)) {
        escapes = escapes && a->result.best_log_likelihood > a->result.initial_log_likelihood;
        numbers += format("%s %.1f -> %.1f; ", a->start.c_str(), a->result.initial_log_likelihood,
                          a->result.best_log_likelihood);
    }
    return Claim{"5.4, Fig. 5.12; Ch. 6",
                 "Simulated annealing improves models, even the local optima of k-means and "
                 "fuzzy k-means.",
                 escapes, numbers + "(p0 = 37 %)",
                 escapes ? ""
                         : "Within the iteration budget (header) the best model seen was the "
                           "start for some runs; the full schedule is longer."};
}

std::optional<Claim> start_affects_annealing(const Results& r, const ThesisDataset*) {
    double lo = INFINITY, hi = -INFINITY, slo = INFINITY, shi = -INFINITY;
    for (const AnnealingRun* a : r.annealing_at(kThesisAcceptance)) {
        lo = std::min(lo, a->result.best_log_likelihood);
        hi = std::max(hi, a->result.best_log_likelihood);
        slo = std::min(slo, a->result.initial_log_likelihood);
        shi = std::max(shi, a->result.initial_log_likelihood);
    }
    const bool agree = hi - lo > 0.05 * (shi - slo);
    return Claim{
        "5.4, Fig. 5.12", "The starting model affects the result of simulated annealing.", agree,
        format("spread of the starts %.1f, of the annealed results %.1f", shi - slo, hi - lo),
        agree ? "The annealed results keep the order of their starts."
              : "Annealing forgets its start within the iterations run."};
}

std::optional<Claim> fuzzy_start_first_goes_down(const Results& r, const ThesisDataset*) {
    const double drop = drop_below_start(r.annealing_run(kAnnealFromFuzzy, kThesisAcceptance));
    return Claim{"5.4, Fig. 5.13",
                 "From the fuzzy k-means result the LL first goes down (p0 = 37 %).", drop > 0,
                 format("lowest LL %.1f below the start", drop), drop > 0 ? "" : kCurveResolution};
}

std::optional<Claim> greedy_schedule_drops_less(const Results& r, const ThesisDataset*) {
    const std::vector<const AnnealingRun*> thesis = r.annealing_at(kThesisAcceptance);
    int less = 0;
    std::string drops;
    for (const AnnealingRun* a : thesis) {
        const double d37 = drop_below_start(*a);
        const double d1 = drop_below_start(r.annealing_run(a->start, kGreedyAcceptance));
        less += d1 <= d37;
        drops += format("%s %.1f vs %.1f; ", a->start.c_str(), d1, d37);
    }
    const bool agree = less == static_cast<int>(thesis.size());
    return Claim{"5.4, Fig. 5.14",
                 "With the greedier schedule (p0 = 1 %) the curve does not go down as much.", agree,
                 "drop below the start, 1 % vs 37 %: " + without_last_separator(drops),
                 agree ? "" : kCurveResolution};
}

std::optional<Claim> schedule_takes_days(const Results& r, const ThesisDataset*) {
    std::uint64_t shortest = UINT64_MAX;
    double us = 0;
    for (const AnnealingRun& a : r.annealing) {
        shortest = std::min(shortest, a.schedule_length);
        us = std::max(us, 1e6 * a.seconds / std::max<double>(1, a.result.iterations));
    }
    return Claim{"5.4",
                 "The schedule needs 382,500 iterations in the best case, at about 2 s per "
                 "iteration (almost 9 days).",
                 std::nullopt,
                 format("shortest schedule here %llu iterations (Eq. 4.24); at most %.1f µs per "
                        "iteration",
                        static_cast<unsigned long long>(shortest), us),
                 "The schedule length depends on t0, which follows from this data's trial moves; "
                 "each of our iterations updates ΔLL locally (the samples near the two swapped "
                 "points) instead of re-evaluating the likelihood, so a whole schedule takes "
                 "seconds, not days."};
}

}  // namespace

const std::vector<ClaimUnit> kAnnealingClaims = {
    annealing_escapes_local_optima, start_affects_annealing, fuzzy_start_first_goes_down,
    greedy_schedule_drops_less, schedule_takes_days};

}  // namespace rawlog_reducer
