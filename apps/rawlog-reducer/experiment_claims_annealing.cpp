#include "experiment_claims_sections.h"

#include <algorithm>
#include <cmath>

#include "experiment_statistics.h"
#include "printf_text.h"

namespace rawlog_reducer {

namespace {

/// Why a dip of the annealing curve may not show.
const char* const kCurveResolution =
    "We see the current model's LL at the end of each temperature step (every m = k "
    "iterations); a dip within a step does not show at that resolution.";

}  // namespace

void add_annealing_claims(const Results& r, std::vector<Claim>& out) {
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
}

}  // namespace rawlog_reducer
