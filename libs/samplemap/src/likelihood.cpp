#include "samplemap/likelihood.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mixture_neighbourhood.h"

namespace samplemap {
namespace {

constexpr const char* kWho = "likelihood";

}  // namespace

double log_likelihood_exact(const std::vector<Eigen::Vector2d>& data,
                            const std::vector<Eigen::Vector2d>& model, double sigma) {
    const double inv = detail::inverse_two_variance(sigma, kWho);
    detail::check_points(data, model, kWho);
    double total = 0.0;
    for (const Eigen::Vector2d& x : data) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector2d& mu : model)
            nearest = std::min(nearest, (x - mu).squaredNorm());
        double sum = 0.0;
        for (const Eigen::Vector2d& mu : model)
            sum += std::exp(-((x - mu).squaredNorm() - nearest) * inv);
        total += std::log(sum) - nearest * inv;
    }
    return total + static_cast<double>(data.size()) * detail::log_normaliser(sigma, model.size());
}

LogLikelihood log_likelihood(const std::vector<Eigen::Vector2d>& data,
                             const std::vector<Eigen::Vector2d>& model,
                             const LikelihoodOptions& options) {
    detail::inverse_two_variance(options.sigma, kWho);
    detail::check_points(data, model, kWho);
    const std::size_t k = model.size();
    const double c = detail::resolve_cutoff(options.cutoff, k, kWho);
    const detail::MixtureNeighbourhood mixture(model, options.sigma, c);
    detail::MixtureTerms terms(k);
    double total = 0.0;
    for (const Eigen::Vector2d& x : data)
        total += mixture.log_sum<false>(x, terms);

    const double n = static_cast<double>(data.size());
    LogLikelihood result;
    result.value = total + n * detail::log_normaliser(options.sigma, k);
    result.error_bound = n * std::log1p(static_cast<double>(k) * std::exp(-0.5 * c * c));
    result.cutoff = c;
    return result;
}

}  // namespace samplemap
