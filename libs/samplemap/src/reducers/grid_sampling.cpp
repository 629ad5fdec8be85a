#include "reducers/grid_sampling.h"

#include <algorithm>
#include <numeric>

namespace samplemap {

Model cell_representatives(const std::vector<Eigen::Vector2d>& points, const CellGroups& groups,
                           const std::vector<std::size_t>& cells) {
    Model model;
    model.reserve(cells.size());
    for (std::size_t c : cells)
        model.push_back(nearest_to_centroid(points, groups.members.data() + groups.offsets[c],
                                            groups.members.data() + groups.offsets[c + 1]));
    std::sort(model.begin(), model.end());
    return model;
}

Model grid_sampling(const std::vector<Eigen::Vector2d>& points, const GridFrame& frame,
                    const MemoryBudget& memory) {
    const CellGroups groups = group_by_cell(points, frame, memory);
    std::vector<std::size_t> all(groups.size());
    std::iota(all.begin(), all.end(), 0);
    return cell_representatives(points, groups, all);
}

}  // namespace samplemap
