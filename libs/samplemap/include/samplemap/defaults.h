// The defaults of the learning options (learning/learning_options.h) that the stages' own
// options state as well: a stage struct's default is its key's, so a stage run without options
// does what learn() does with the default options. The option table's help shows these values;
// memory_budget_mb's is MemoryBudget::kDefaultMiB.
#pragma once

namespace samplemap::defaults {

inline constexpr double sigma = 0.05;                  ///< m: σ of the mixture (Eq. 2.7)
inline constexpr double max_range = 10.0;              ///< m: the thesis's 0 < d <= 10 m (Eq. 2.1)
inline constexpr double resolution = 0.05;             ///< m: gbs' and ogs' cell side
inline constexpr double radius = 0.05;                 ///< m: ic's r_max
inline constexpr double threshold = 0.5;               ///< ogs' occupancy threshold ψ
inline constexpr double free_space_resolution = 0.05;  ///< m: the free-space model's cell side
inline constexpr double epsilon = 0.01;  ///< m: fuzzy k-means' stop (fuzzy_kmeans.h: why)
inline constexpr int fuzzy_iterations = 1000;
inline constexpr double sa_cooling = 0.95;                    ///< α (Sec. 5.4)
inline constexpr double sa_final_temperature = 0.05;          ///< t_f, nats (Sec. 5.4)
inline constexpr double sa_acceptance = 0.36787944117144233;  ///< p0 = e^-1 (Sec. 5.4)

/// size=auto: the k* minimising BIC_E(k) = α·E(k) + k ln n (Sec. 2.2) along one farthest-point
/// run over at most this share of the samples, with the largest α of Fig. 2.7, the one that
/// weighs the error most (a map for localisation is judged by its accuracy).
inline constexpr const char* auto_size = "auto";
inline constexpr double auto_size_alpha = 200.0;    ///< α, 1/m²
inline constexpr double auto_size_max_share = 0.5;  ///< of the n samples
/// CSampleBasedMap's size when its section picks none (no size, no resolution or radius of
/// the reducer, a reducer that takes one): a map learned for localisation follows the data.
inline constexpr const char* localisation_size = auto_size;

}  // namespace samplemap::defaults
