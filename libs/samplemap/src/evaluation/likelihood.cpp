#include "samplemap/evaluation/likelihood.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "evaluation/mixture_neighbourhood.h"
#include "thread_count.h"

namespace samplemap {
namespace {

constexpr const char* kWho = "likelihood";
constexpr std::size_t kChunkSize = 4096;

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
    // Fixed chunks, summed in chunk order: the value does not depend on the thread count.
    const std::size_t chunks = (data.size() + kChunkSize - 1) / kChunkSize;
    std::vector<double> partial(chunks, 0.0);
#pragma omp parallel num_threads(thread_count(options.threads))
    {
        detail::MixtureTerms terms(k);
#pragma omp for schedule(dynamic)
        for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
            const std::size_t end = std::min(data.size(), (chunk + 1) * kChunkSize);
            for (std::size_t i = chunk * kChunkSize; i < end; ++i)
                partial[chunk] += mixture.log_sum<false>(data[i], terms);
        }
    }
    double total = 0.0;
    for (double p : partial)
        total += p;

    const double n = static_cast<double>(data.size());
    LogLikelihood result;
    result.value = total + n * detail::log_normaliser(options.sigma, k);
    result.error_bound = n * std::log1p(static_cast<double>(k) * std::exp(-0.5 * c * c));
    result.cutoff = c;
    return result;
}

}  // namespace samplemap
