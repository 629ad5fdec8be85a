#include "experiment/verdict.h"

#include <algorithm>
#include <cstddef>

#include "printf_text.h"

namespace rawlog_reducer {

const char* verdict_name(Verdict v) {
    switch (v) {
        case Verdict::Agree:
            return "agree";
        case Verdict::Partly:
            return "partly";
        case Verdict::Disagree:
            return "disagree";
        case Verdict::Inconclusive:
            break;
    }
    return "inconclusive";
}

Verdict by_count(int held, int total) {
    if (total <= 0) return Verdict::Inconclusive;
    if (held == total) return Verdict::Agree;
    return held == 0 ? Verdict::Disagree : Verdict::Partly;
}

Verdict combined(const std::vector<Verdict>& verdicts) {
    Verdict seen = Verdict::Inconclusive;
    for (const Verdict v : verdicts) {
        if (v == Verdict::Inconclusive) continue;
        if (seen == Verdict::Inconclusive)
            seen = v;
        else if (v != seen)
            return Verdict::Partly;
    }
    return seen;
}

Verdict every(const std::vector<Verdict>& verdicts) {
    if (verdicts.empty()) return Verdict::Inconclusive;
    bool all = true;
    for (const Verdict v : verdicts) {
        if (v == Verdict::Disagree) return Verdict::Disagree;
        all = all && v == Verdict::Agree;
    }
    return all ? Verdict::Agree : Verdict::Inconclusive;
}

bool all_equal(const std::vector<double>& values) {
    return std::all_of(values.begin(), values.end(), [&](double v) { return v == values.front(); });
}

namespace {

/// Agree when `step(a, b)` holds for every successive pair, disagree when `reverse` does.
template <class Step, class Reverse>
Verdict every_step(const std::vector<double>& values, Step step, Reverse reverse) {
    if (values.size() < 2 || all_equal(values)) return Verdict::Inconclusive;
    int held = 0, reversed = 0;
    for (std::size_t i = 1; i < values.size(); ++i) {
        held += step(values[i - 1], values[i]);
        reversed += reverse(values[i - 1], values[i]);
    }
    const int steps = static_cast<int>(values.size() - 1);
    if (held == steps) return Verdict::Agree;
    return reversed == steps ? Verdict::Disagree : Verdict::Partly;
}

}  // namespace

Verdict rises_at_every_step(const std::vector<double>& values) {
    return every_step(
        values, [](double a, double b) { return b > a; }, [](double a, double b) { return b < a; });
}

Verdict falls_at_every_step(const std::vector<double>& values) {
    return every_step(
        values, [](double a, double b) { return b < a; }, [](double a, double b) { return b > a; });
}

TimeSpread spread_of(const std::vector<double>& seconds) {
    if (seconds.empty()) return {};
    const auto [lo, hi] = std::minmax_element(seconds.begin(), seconds.end());
    return {*lo, *hi};
}

Verdict faster(const std::vector<double>& a, const std::vector<double>& b) {
    if (static_cast<int>(a.size()) < kTimingRepetitions ||
        static_cast<int>(b.size()) < kTimingRepetitions)
        return Verdict::Inconclusive;
    const TimeSpread sa = spread_of(a), sb = spread_of(b);
    if (sa.high < sb.low) return Verdict::Agree;
    if (sb.high < sa.low) return Verdict::Disagree;
    return Verdict::Inconclusive;
}

std::string spread_text(const std::vector<double>& seconds) {
    const TimeSpread s = spread_of(seconds);
    return format("%.3g-%.3g s", s.low, s.high);
}

}  // namespace rawlog_reducer
