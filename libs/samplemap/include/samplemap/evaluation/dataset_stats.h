// The description of a data set that the thesis gives in its Appendix A.
#pragma once

#include <cstddef>

#include "samplemap/geometry/memory_budget.h"
#include "samplemap/types.h"

namespace samplemap {

struct DatasetStatsOptions {
    /// Cell size of the grid that measures the occupied area (Appendix A uses 5 cm). The grid
    /// is anchored at the world origin: cells are [i·r, (i+1)·r) × [j·r, (j+1)·r).
    double cell_size = 0.05;
    MemoryBudget memory;  ///< for that grid
};

struct DatasetStats {
    std::size_t scans = 0;
    std::size_t beams_per_scan = 0;  ///< the most common beam count
    std::size_t min_beams = 0;
    std::size_t max_beams = 0;
    std::size_t samples = 0;
    Eigen::Vector2d min_corner = Eigen::Vector2d::Zero();  ///< bounding box of the samples
    Eigen::Vector2d max_corner = Eigen::Vector2d::Zero();
    std::size_t occupied_cells = 0;  ///< cells holding at least one sample
    double cell_size = 0.05;

    double width() const { return max_corner.x() - min_corner.x(); }
    double height() const { return max_corner.y() - min_corner.y(); }
    double occupied_area() const {
        return static_cast<double>(occupied_cells) * cell_size * cell_size;
    }
    /// Samples per square metre of the environment's bounding box.
    double sample_density() const {
        const double area = width() * height();
        return area > 0 ? static_cast<double>(samples) / area : 0.0;
    }
};

DatasetStats dataset_stats(const ScanLog& log, const SampleSet& samples,
                           const DatasetStatsOptions& options = {});

}  // namespace samplemap
