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

}  // namespace samplemap::defaults
