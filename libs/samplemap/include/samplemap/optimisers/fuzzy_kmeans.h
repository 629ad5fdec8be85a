// Fuzzy k-means (thesis Sec. 4.1.2, Alg. 4.2): EM for the means of the map's mixture of k
// isotropic Gaussians with a fixed σ and equal priors 1/k (Sec. 4.1), the model whose
// log-likelihood likelihood.h evaluates.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "samplemap/defaults.h"

namespace samplemap {

/// When fuzzy k-means ends (the key fuzzy_rule). A mean "changes" in an iteration if its update
/// moves it by epsilon or more (Alg. 4.2, line 17).
enum class FuzzyRule {
    /// Sec. 4.1.2's prose: every mean takes its update; stop after the first iteration in which
    /// no mean changed.
    Global,
    /// Alg. 4.2 as printed: a mean whose update moves it less than epsilon keeps its place
    /// (lines 17-18); stop after the first iteration in which no mean changed (line 22).
    Alg42,
    /// Each independent part (see fuzzy_kmeans()) stops by the global rule on its own means.
    PerPart,
};

/// Ways to reach the global rule's stop in fewer E-steps than plain EM; each still stops on an
/// EM step that moves no mean by epsilon or more, and takes that step.
enum class FuzzyAcceleration {
    None,  ///< plain EM
    /// SQUAREM (Varadhan & Roland 2008) between pairs of plain EM steps, with a monotone
    /// safeguard. The plain steps judge the stop, so the run ends near a fixed point of plain
    /// EM, though not always plain iteration's (an extrapolation can cross into another basin).
    /// It ends elsewhere than plain iteration, in fewer iterations (docs/results.md). Every
    /// E-step is an iteration, a rejected extrapolation's too.
    Squarem,
    /// L-BFGS (libLBFGS) on the log-likelihood in the variables μ_j·√N_j/σ (N_j the mean's
    /// posterior weight at the start), in which EM's step is about the gradient step, taking
    /// turns with plain EM, each while it gains more per E-step. The rule judges the EM step from
    /// each point L-BFGS accepts and each plain step. An iteration is one E-step, a line
    /// search's trials included, so the log-likelihoods need not rise; the cap on iterations is
    /// checked where L-BFGS accepts a point, so a line search may pass it by a few.
    QuasiNewton,
    /// SQUAREM as above with one step length per small tile of means (1/1024 of the map's
    /// extent, one or a few means) instead of one for the map, each fitted to its tile's steps:
    /// the parts of a building converge at different rates, which one step length cannot
    /// follow. Its cap grows while the extrapolations are kept. It ends elsewhere than plain
    /// iteration too, higher, in fewer iterations (docs/results.md).
    LocalSquarem,
};

struct FuzzyKMeansOptions {
    /// σ of the Gaussians, metres.
    double sigma = defaults::sigma;
    /// The move that counts as a change for `rule`, metres. The default, 1 cm = σ/5 at the
    /// default σ, stops where most of EM's gain has been made (docs/results.md); past it EM
    /// creeps where the Gaussians overlap. 0 runs `iterations`.
    double epsilon = defaults::epsilon;
    FuzzyRule rule = FuzzyRule::Global;  ///< the key fuzzy_rule's default as well
    /// Global rule only: how the means move between the rule's checks (FuzzyAcceleration).
    FuzzyAcceleration acceleration = FuzzyAcceleration::None;
    /// Iterations at most: on large maps the budget that ends a run (see epsilon). The
    /// pipeline's key fuzzy_iterations (learning_options.h).
    int iterations = defaults::fuzzy_iterations;
    /// c in units of σ, as LikelihoodOptions::cutoff: 0 chooses it as log_likelihood() does.
    double cutoff = 0.0;
    /// 0 = all the threads OpenMP offers. The result is the same, bit for bit, for any value.
    int threads = 0;
    /// If set, called after each iteration with (iteration, log-likelihood of the new means,
    /// largest distance a mean of a running part moved in it).
    std::function<void(int, double, double)> progress;
};

struct FuzzyKMeansResult {
    std::vector<Eigen::Vector2d> means;  ///< not snapped to samples (see snapping.h)
    int iterations = 0;                  ///< EM iterations run (mean updates of the last part)
    bool converged = false;              ///< stopped by the rule, not by `iterations`
    /// LL(D|Θ) of the initial means and after each iteration (iterations + 1 values), the fast
    /// log-likelihood with the cutoff below from the credited terms only (log_likelihood()'s
    /// adds some terms beyond the cutoff: they differ by less than its error bound).
    std::vector<double> log_likelihood;
    double cutoff = 0.0;  ///< the c used
    /// Samples whose terms the E-steps computed, summed over them: n·(iterations + 1) while one
    /// part runs, less once parts have stopped.
    std::size_t sample_evaluations = 0;
};

/// EM from the given means. The E-step computes the posteriors P(ω_j|x_i) of Eq. 4.20 from
/// the terms of the components within √(d*² + (cσ)²) of x_i only, d* the distance to the
/// nearest (the terms of at least e^(−c²/2) relative to the nearest one), its normaliser η_i
/// their sum, and credits them: every posterior left out is below e^(−c²/2). The M-step moves each
/// mean to the posterior-weighted mean of the samples, Eq. 4.21. Unless the rule is Alg42 (lines
/// 17-18 of Alg. 4.2), every mean takes its update, also one below ε: it costs nothing, and as the
/// expected complete-data log-likelihood separates over the means, it can only raise the
/// likelihood. A mean that no sample credits keeps its place: exact EM would move it by posteriors
/// below e^(−c²/2), which the truncation does not resolve (nor, far enough away, does std::exp).
///
/// Parts (rule PerPart): two means are linked when a sample credits both; the parts are the
/// classes of the links, transitively, in the last E-step. A part's posteriors and updates depend
/// on its own samples and means only, so EM on the whole is EM on each part, and each part stops by
/// the rule of `epsilon` on its own means, as it would alone: a building's map does not wait for
/// the slowest mean elsewhere in the log. Where all means form one part this is Alg. 4.2's
/// global rule, bit for bit. A stopped part's means stay; its samples are not evaluated again
/// (their log-likelihood terms are kept) while a bound on the moves of the running means shows
/// that none can have come within their cutoff radius; a stopped part that comes to share a
/// sample with a running mean or another stopped part runs again, its samples evaluated anew
/// in the same iteration.
///
/// Per iteration, the truncation moves a mean of total posterior weight W by at most about
/// e^(−c²/2)·(n/W + k) times the extent of the data (the omitted posteriors, and the error of
/// the others' normaliser): with the automatic c, about 1e-12·(n/(kW) + 1) of it.
///
/// The samples are taken tile by tile (tiles of cσ/2), and a run of them within a tile's side
/// shares one list of candidate means, gathered once; they are split into chunks of a fixed
/// size, whose sums are added in chunk order, so the thread count does not change any result,
/// nor does the instruction set the E-step's kernel runs in. O(n·m) per iteration for m components
/// near a sample, instead of the O(nk) of Alg. 4.2, over the samples of running parts only; O(n)
/// memory besides. Throws std::invalid_argument for an empty model,
/// a non-finite point, and options out of range (σ <= 0, cutoff or epsilon negative or not
/// finite, iterations or threads negative).
FuzzyKMeansResult fuzzy_kmeans(const std::vector<Eigen::Vector2d>& data,
                               std::vector<Eigen::Vector2d> initial_means,
                               const FuzzyKMeansOptions& options = {});

}  // namespace samplemap
