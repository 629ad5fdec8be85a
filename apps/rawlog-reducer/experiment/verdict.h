// The four verdicts of the experiment report and the rules that give them, one place for every
// claim: counts over sizes or starts, trends over every size, timings over repetitions.
#pragma once

#include <string>
#include <vector>

namespace rawlog_reducer {

/// What our measurements say of a claim. Inconclusive: they cannot tell (the numbers compared
/// are all equal, timing spreads overlap, or nothing was measured that the claim is about).
enum class Verdict { Agree, Partly, Disagree, Inconclusive };

/// "agree", "partly", "disagree" or "inconclusive".
const char* verdict_name(Verdict v);

/// Agree when the claim held in all `total` cases, disagree in none, partly in between;
/// inconclusive when there is no case.
Verdict by_count(int held, int total);

/// One verdict of several: the common one when they all agree on it, partly when they differ
/// (inconclusive ones aside: only inconclusive gives inconclusive).
Verdict combined(const std::vector<Verdict>& verdicts);

/// The verdict on "all of these hold": disagree when one does not, agree when every one does,
/// else (some undecided, none against) inconclusive.
Verdict every(const std::vector<Verdict>& verdicts);

/// Whether every value equals the first (a comparison of these can decide nothing).
bool all_equal(const std::vector<double>& values);

/// Whether `values` (over ascending sizes) rises at every step: agree when it does, disagree
/// when it falls at every step, partly otherwise; inconclusive when all are equal or fewer than
/// two. The trend is tested over every size, not two end points.
Verdict rises_at_every_step(const std::vector<double>& values);
/// The same for a fall at every step.
Verdict falls_at_every_step(const std::vector<double>& values);

/// The least and greatest of a timing's repetitions.
struct TimeSpread {
    double low = 0.0, high = 0.0;
};
TimeSpread spread_of(const std::vector<double>& seconds);

/// Repetitions a timing needs before a claim may compare it.
constexpr int kTimingRepetitions = 5;

/// Whether the timing `a` is shorter than `b`: agree when every repetition of `a` beats every
/// one of `b` (the min-max spreads are apart), disagree when the reverse holds, inconclusive
/// when the spreads overlap or either has fewer than kTimingRepetitions repetitions.
Verdict faster(const std::vector<double>& a, const std::vector<double>& b);

/// "min-max s" of a timing's repetitions.
std::string spread_text(const std::vector<double>& seconds);

}  // namespace rawlog_reducer
