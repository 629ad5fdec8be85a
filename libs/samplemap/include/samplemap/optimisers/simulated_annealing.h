// Simulated annealing over sample-based maps (thesis Sec. 4.2, Alg. 4.3): a stochastic search
// for the k samples of highest likelihood (Eq. 2.7) that can leave the local optima where
// k-means and fuzzy k-means stop (Sec. 5.4).
//
// Each iteration proposes to replace one model sample a by one sample b outside the model and
// accepts the new model by the Metropolis rule (Eq. 4.22-4.23): always if ΔLL >= 0, else with
// probability e^(ΔLL/t). The temperature follows the schedule of Sec. 4.2.1: t0, then t <- α·t
// after every m evaluations while t >= t_f (Alg. 4.3, line 2), that is m·⌈log_α(t_f/t0)⌉
// iterations (Eq. 4.24). With the thesis's schedule for Sieg Hall (α = 0.95, m = k = 4500,
// t_f = 0.05, t0 from the mean worse trial move, Sec. 5.4) that was 382,500 iterations.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "samplemap/defaults.h"
#include "samplemap/geometry/memory_budget.h"
#include "samplemap/types.h"

namespace samplemap {

/// How a move picks the sample b that replaces a model sample a, itself drawn uniformly.
enum class AnnealingProposal {
    /// b uniform over the samples outside the model, as in the thesis (Sec. 4.2).
    Uniform,
    /// b uniform over the samples outside the model within local_radius of a: a local
    /// rearrangement, whose ΔLL is smaller and less often very negative. When there is no
    /// such sample, b is drawn as for Uniform. A model point then crosses the map only in many
    /// small steps; bench/annealing_bench.cpp compares the two in the setting of Sec. 5.4.
    Local
};

/// Options named by the pipeline's keys (learning_options.h) carry that key's name without its
/// sa_ prefix; annealing_options() (learning/stage_options.h) sets them from those keys.
struct AnnealingOptions {
    double sigma = defaults::sigma;  ///< σ of the likelihood, metres (Eq. 2.7)
    /// c in units of σ, as LikelihoodOptions::cutoff: each sample's sum spans the model points
    /// within √(d*² + (cσ)²) of it. 0 = chosen as the fast likelihood chooses it.
    double cutoff = 0.0;
    double cooling = defaults::sa_cooling;  ///< α in (0, 1): t <- α·t every m evaluations
    std::size_t steps = 0;  ///< m, moves per temperature; 0 = k, the model size (Sec. 5.4)
    double final_temperature = defaults::sa_final_temperature;  ///< t_f > 0, nats (Sec. 5.4)
    /// t0 in nats; 0 = chosen so that a trial move of mean worsening is accepted with
    /// probability `acceptance`: t0 = mean(−ΔLL over the worse trial moves) / ln(1/p0).
    /// If no trial move is worse, t0 = t_f (one greedy temperature step).
    double initial_temperature = 0.0;
    /// p0 in (0, 1). The thesis's e^-1 (Sec. 5.4: t0 = the mean ΔLL, "approximately 37%"); its
    /// greedier run (Fig. 5.14) used 0.01.
    double acceptance = defaults::sa_acceptance;
    /// Moves drawn from the initial model (and not applied) to choose t0; 0 = max(m, 100), the
    /// evaluations of one temperature step, the "first iterations" the thesis observed. Never
    /// more than `iterations` (when set), and stopped by `seconds` as the schedule is.
    std::size_t trial_moves = 0;
    std::uint64_t iterations = 0;  ///< stop after this many moves; 0 = the schedule's length
    /// Stop after this much wall time from the call (checked every 64 moves, trial moves
    /// included); 0 = no budget. The result then depends on the machine's speed, not only on
    /// the seed.
    double seconds = 0.0;
    AnnealingProposal proposal = AnnealingProposal::Uniform;
    /// Local: the search radius for b around a, metres; 0 = 4σ, a few times the spacing of the
    /// models of Sec. 5.4.
    double local_radius = 0.0;
    std::uint64_t seed = 0;
    MemoryBudget memory;  ///< for the cell grid that puts the samples in spatial order
    /// Called after each temperature step with (iterations so far, that step's temperature,
    /// the log-likelihood of the current model).
    std::function<void(std::uint64_t iteration, double temperature, double log_likelihood)>
        progress;
};

struct AnnealingResult {
    Model best;  ///< the best model seen: k distinct sample indices
    /// Its LL (Eq. 2.7 with the 2-D normaliser, as samplemap::log_likelihood with the same σ
    /// and cutoff), as tracked by the search.
    double best_log_likelihood = 0.0;
    double initial_log_likelihood = 0.0;  ///< LL of the initial model
    Model final_model;                    ///< the model at the end of the run
    double final_log_likelihood = 0.0;    ///< its LL, as tracked by the search
    double initial_temperature = 0.0;     ///< t0, given or chosen
    std::uint64_t iterations = 0;         ///< moves evaluated, the trial moves not included
    std::uint64_t trial_moves = 0;        ///< trial moves evaluated to choose t0
    std::uint64_t accepted = 0;           ///< of which accepted
};

/// Runs Alg. 4.3 from `initial` (distinct indices into `samples`, at least one) and returns the
/// best model it saw.
///
/// ΔLL of a move is computed from the samples whose truncated sums (likelihood.h) a or b
/// enter, each sum kept anchored at its nearest model point: a sum that loses its anchor is
/// recomputed from scratch, others gain or lose one term in place. So the tracked LL is within
/// the fast likelihood's error bound n·ln(1 + k·e^(−c²/2)) of the exact one, as
/// samplemap::log_likelihood is (with the automatic cutoff: 1e-12 nats per sample). The running
/// sum is recomputed from the cached per-sample sums after every temperature step.
///
/// All randomness comes from one std::mt19937_64 seeded with `seed`; its integers and reals
/// are drawn by fixed formulas rather than the standard distributions, so the draws do not
/// depend on the standard library. The same inputs give the same result bit for bit (without
/// `seconds`); across platforms only as far as their std::log agrees. Single-threaded. Throws
/// std::invalid_argument for invalid options, an empty model, repeated or out-of-range indices and
/// non-finite samples.
AnnealingResult simulated_annealing(const std::vector<Eigen::Vector2d>& samples,
                                    const Model& initial, const AnnealingOptions& options = {});

/// The length of the schedule from `initial_temperature` (Eq. 4.24): m moves at each of the
/// temperatures t0, α·t0, α²·t0, … while t >= t_f, computed by the same products as
/// simulated_annealing(), so a run that can move and meets no budget (`iterations`,
/// `seconds`) evaluates exactly this many; m = `steps`, or `model_size` when that is 0.
/// Saturates at the largest std::uint64_t. O(temperature steps).
std::uint64_t schedule_length(double initial_temperature, std::size_t model_size,
                              const AnnealingOptions& options);

}  // namespace samplemap
