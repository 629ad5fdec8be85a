#include "samplemap/optimisers/fuzzy_kmeans.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "evaluation/mixture_neighbourhood.h"
#include "thread_count.h"

namespace samplemap {
namespace {

constexpr const char* kWho = "fuzzy k-means";

/// Samples per chunk of the E-step. The chunks are the unit of parallel work and fix the order
/// in which the sums are added, so the size must not depend on the thread count. Small enough
/// for dozens of chunks per thread on intel (balance), large enough that the components a chunk
/// touches, listed once per chunk, stay few against its samples' terms.
constexpr std::size_t kChunkSize = 2048;

/// One component's statistics over some samples (Eq. 4.21): (Σ_i P(ω_j|x_i), Σ_i P(ω_j|x_i)·x_i).
struct Moment {
    std::uint32_t component = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
};

/// The E-step over one chunk of samples.
struct ChunkSums {
    double log_sum = 0.0;  ///< Σ_i ln Σ_j e^(−|x_i − μ_j|²/2σ²), without the normaliser
    std::vector<Moment> moments;  ///< the components its samples reach, in order of first reach
};

constexpr std::uint32_t kNoSlot = std::numeric_limits<std::uint32_t>::max();

/// One thread's working memory, sized for the whole model.
struct Scratch {
    explicit Scratch(std::size_t k) : terms(k), slot(k, kNoSlot) {}

    detail::MixtureTerms terms;
    std::vector<std::uint32_t> slot;  ///< per component, its entry in the chunk's moments
};

/// Posteriors (Eq. 4.20) and their sums for samples [begin, end), crediting the terms of at
/// least min_weight only. Each component's sums follow the samples' order, whichever thread
/// runs the chunk.
void expect_chunk(const std::vector<Eigen::Vector2d>& data, std::size_t begin, std::size_t end,
                  const detail::MixtureNeighbourhood& mixture, double min_weight, Scratch& scratch,
                  ChunkSums& out) {
    const detail::MixtureTerms& terms = scratch.terms;
    out.moments.clear();
    double log_sum = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
        log_sum += mixture.log_sum<true>(data[i], scratch.terms);
        // The terms share the factor that the anchoring took out, so their ratio to their sum is
        // the posterior.
        const double inverse_sum = 1.0 / terms.sum;
        const Eigen::Vector3d x(1.0, data[i].x(), data[i].y());
        for (std::size_t t = 0; t < terms.count; ++t) {
            if (!(terms.weight[t] >= min_weight)) continue;
            const std::uint32_t j = terms.index[t];
            if (scratch.slot[j] == kNoSlot) {
                scratch.slot[j] = static_cast<std::uint32_t>(out.moments.size());
                out.moments.push_back({j, Eigen::Vector3d::Zero()});
            }
            out.moments[scratch.slot[j]].sum += (terms.weight[t] * inverse_sum) * x;
        }
    }
    for (const Moment& m : out.moments)
        scratch.slot[m.component] = kNoSlot;
    out.log_sum = log_sum;
}

/// The E-step: fills one ChunkSums per chunk and returns LL(D|Θ) of `means`, the fast
/// log-likelihood (Eq. 2.7 with the 2-D normaliser) from the same terms.
double expectation(const std::vector<Eigen::Vector2d>& data,
                   const std::vector<Eigen::Vector2d>& means, double sigma, double cutoff,
                   int threads, std::vector<ChunkSums>& chunks) {
    // Rebuilt each iteration: the means moved.
    const detail::MixtureNeighbourhood mixture(means, sigma, cutoff);
    // e^(−c²/2): the terms of the components within the cutoff, not those of the extra
    // candidates beyond it. At least 1e-300, above the e^−700 at which the fast exp clamps, so
    // that no term it could not resolve is credited even for a huge c.
    const double min_weight = std::max(std::exp(-0.5 * cutoff * cutoff), 1e-300);
    const std::size_t chunk_count = chunks.size();
#pragma omp parallel num_threads(threads)
    {
        Scratch scratch(means.size());
#pragma omp for schedule(dynamic)
        for (std::size_t c = 0; c < chunk_count; ++c)
            expect_chunk(data, c * kChunkSize, std::min(data.size(), (c + 1) * kChunkSize), mixture,
                         min_weight, scratch, chunks[c]);
    }
    double log_sum = 0.0;
    for (const ChunkSums& chunk : chunks)
        log_sum += chunk.log_sum;
    return log_sum + static_cast<double>(data.size()) * detail::log_normaliser(sigma, means.size());
}

/// The M-step, Eq. 4.21, from the chunks' sums added in chunk order. Returns the largest
/// distance a mean moved.
double maximisation(const std::vector<ChunkSums>& chunks, std::vector<Eigen::Vector2d>& means) {
    std::vector<Eigen::Vector3d> total(means.size(), Eigen::Vector3d::Zero());
    for (const ChunkSums& chunk : chunks)
        for (const Moment& m : chunk.moments)
            total[m.component] += m.sum;
    double max_shift2 = 0.0;
    for (std::size_t j = 0; j < means.size(); ++j) {
        const double weight = total[j].x();
        if (weight == 0.0) continue;  // no sample credited it
        const Eigen::Vector2d updated = total[j].tail<2>() / weight;
        max_shift2 = std::max(max_shift2, (updated - means[j]).squaredNorm());
        means[j] = updated;
    }
    return std::sqrt(max_shift2);
}

}  // namespace

FuzzyKMeansResult fuzzy_kmeans(const std::vector<Eigen::Vector2d>& data,
                               std::vector<Eigen::Vector2d> initial_means,
                               const FuzzyKMeansOptions& options) {
    detail::inverse_two_variance(options.sigma, kWho);
    detail::check_points(data, initial_means, kWho);
    const double cutoff = detail::resolve_cutoff(options.cutoff, initial_means.size(), kWho);
    if (!(std::isfinite(options.epsilon) && options.epsilon >= 0.0))
        throw std::invalid_argument("fuzzy k-means: epsilon must be finite and non-negative");
    if (options.max_iterations < 0)
        throw std::invalid_argument("fuzzy k-means: max_iterations must not be negative");
    if (options.threads < 0)
        throw std::invalid_argument("fuzzy k-means: threads must not be negative");
    const int threads = thread_count(options.threads);

    FuzzyKMeansResult result;
    result.means = std::move(initial_means);
    result.cutoff = cutoff;
    std::vector<ChunkSums> chunks((data.size() + kChunkSize - 1) / kChunkSize);
    const auto expect = [&] {
        result.log_likelihood.push_back(
            expectation(data, result.means, options.sigma, cutoff, threads, chunks));
    };
    expect();
    while (result.iterations < options.max_iterations) {
        const double shift = maximisation(chunks, result.means);
        ++result.iterations;
        expect();
        if (options.progress)
            options.progress(result.iterations, result.log_likelihood.back(), shift);
        // Alg. 4.2, line 17: a mean "changes" if it moved by epsilon or more.
        if (shift < options.epsilon) {
            result.converged = true;
            break;
        }
    }
    return result;
}

}  // namespace samplemap
