#include "optimisers/snapping.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "geometry/bounding_box.h"
#include "geometry/point_grid.h"

namespace samplemap {

Model snap_to_distinct_samples(const std::vector<Eigen::Vector2d>& samples,
                               const std::vector<Eigen::Vector2d>& means) {
    if (means.size() > samples.size())
        throw std::invalid_argument("snapping: more means than samples");
    Model model;
    if (means.empty()) return model;
    const PointGrid grid(samples, cell_size_for(samples, 1.0));
    std::vector<bool> taken(samples.size(), false);
    model.reserve(means.size());
    for (const Eigen::Vector2d& mean : means) {
        PointGrid::Neighbour best = grid.nearest(mean);
        // Taken: widen a disc around the mean until it holds a free sample; the nearest free
        // one inside is the nearest free one of all, since everything outside is farther.
        for (double radius = std::max(2.0 * std::sqrt(best.squared_distance), grid.cell_size());
             taken[best.index]; radius *= 2.0) {
            PointGrid::Neighbour free;
            grid.for_each_within(mean, radius, [&](std::size_t i, double d2) {
                if (!taken[i] &&
                    (d2 < free.squared_distance || (d2 == free.squared_distance && i < free.index)))
                    free = {i, d2};
            });
            if (free.index != PointGrid::kNone) best = free;
        }
        taken[best.index] = true;
        model.push_back(static_cast<SampleIndex>(best.index));
    }
    return model;
}

}  // namespace samplemap
