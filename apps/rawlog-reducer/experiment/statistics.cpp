#include "experiment/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rawlog_reducer {

double mean(const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double standard_deviation(const std::vector<double>& v) {
    if (v.size() < 2) return 0.0;
    const double m = mean(v);
    double s = 0.0;
    for (const double x : v)
        s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double rank_correlation(const std::vector<double>& a, const std::vector<double>& b) {
    const auto ranks = [](const std::vector<double>& v) {
        std::vector<std::size_t> order(v.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&v](std::size_t i, std::size_t j) { return v[i] < v[j]; });
        std::vector<double> rank(v.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            rank[order[i]] = static_cast<double>(i);
        return rank;
    };
    const std::vector<double> ra = ranks(a), rb = ranks(b);
    const double ma = mean(ra), mb = mean(rb);
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < ra.size(); ++i) {
        sab += (ra[i] - ma) * (rb[i] - mb);
        saa += (ra[i] - ma) * (ra[i] - ma);
        sbb += (rb[i] - mb) * (rb[i] - mb);
    }
    return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

std::optional<double> sigma_where(const std::vector<double>& sigmas,
                                  const std::vector<double>& values, double target) {
    for (std::size_t i = 0; i + 1 < sigmas.size(); ++i) {
        const double a = values[i] - target, b = values[i + 1] - target;
        if (a == 0) return sigmas[i];
        if ((a < 0) != (b < 0)) {
            const double t = a / (a - b);
            return std::exp(std::log(sigmas[i]) +
                            t * (std::log(sigmas[i + 1]) - std::log(sigmas[i])));
        }
    }
    return std::nullopt;
}

}  // namespace rawlog_reducer
