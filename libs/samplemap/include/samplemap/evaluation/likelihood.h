// The log-likelihood of the data under a sample-based map (thesis Sec. 2.1.1, Eq. 2.7).
//
// The map is read as a mixture of k isotropic Gaussians with equal weights, one per model
// point μ_j, and
//
//     LL(D|Θ) = Σ_i ln[ 1/(2πσ² k) · Σ_j exp(−|x_i − μ_j|² / (2σ²)) ].
//
// The points are 2-D, so the normaliser is 1/(2πσ²), the density of N(μ, σ²I) in the plane.
// Eq. 2.7 writes the 1-D one, 1/(√(2π)σ). Per sample the logs of the two normalisers are
// −ln(2πσ²) and −ln(√(2π)σ), which differ by the constant ln(√(2π)σ); so the values here are
// those of Eq. 2.7 minus n·ln(√(2π)σ), and at equal σ and n both rank models alike.
//
// Each sample's inner sum is taken as log-sum-exp anchored at its largest term (the nearest
// model point, at distance d*): ln Σ_j e^(−d_j²/2σ²) = −d*²/2σ² + ln Σ_j e^(−(d_j² − d*²)/2σ²),
// where the last sum is >= 1. So the result is finite for data any distance from the model.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "samplemap/defaults.h"

namespace samplemap {

/// Eq. 2.7 (with the 2-D normaliser), summing all n·k terms: the reference for
/// log_likelihood(), O(nk). Throws std::invalid_argument for sigma <= 0 (or not finite), an
/// empty model and a non-finite point. An empty data set has LL = 0.
double log_likelihood_exact(const std::vector<Eigen::Vector2d>& data,
                            const std::vector<Eigen::Vector2d>& model, double sigma);

struct LikelihoodOptions {
    /// Standard deviation of the Gaussians, metres.
    double sigma = defaults::sigma;
    /// c, in units of σ: each sample sums the model points within √(d*² + (cσ)²) of it, d* the
    /// distance to the nearest one (and maybe a few more), so every term left out is below
    /// e^(−c²/2) of the largest. 0 chooses c automatically: the smallest c with
    /// ln(1 + k·e^(−c²/2)) <= 1e-12 nats per sample (c ≈ 8.5 for k ≈ 7000).
    double cutoff = 0.0;
    /// Threads; 0 = all OpenMP offers. The value is the same, bit for bit, for any number.
    int threads = 1;
};

struct LogLikelihood {
    double value = 0.0;  ///< LL(D|Θ), nats
    /// n·ln(1 + k·e^(−c²/2)), nats: |value − exact| is at most this (each sample's sum is >= 1
    /// and misses fewer than k terms below e^(−c²/2)), plus floating-point rounding.
    double error_bound = 0.0;
    double cutoff = 0.0;  ///< the c used
};

/// Eq. 2.7 (with the 2-D normaliser) from the model points near each sample only, found with
/// a PointGrid over the model: O(n·m) for m model points near a sample instead of O(nk), and
/// within error_bound of log_likelihood_exact(). Runs on options.threads threads, summing fixed
/// chunks of samples in chunk order: the result depends on the inputs only, bit for bit, whatever
/// the thread count. Throws std::invalid_argument for sigma <= 0 (or not finite), a negative or
/// non-finite cutoff, an empty model and a non-finite point.
LogLikelihood log_likelihood(const std::vector<Eigen::Vector2d>& data,
                             const std::vector<Eigen::Vector2d>& model,
                             const LikelihoodOptions& options = {});

}  // namespace samplemap
