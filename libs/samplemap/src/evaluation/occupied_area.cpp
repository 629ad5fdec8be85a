#include "evaluation/occupied_area.h"

#include "geometry/cell_groups.h"
#include "reducers/occupancy_grid_sampling.h"
#include "samplemap/geometry/projection.h"

namespace samplemap {

OccupiedArea occupied_area(const ScanLog& log, double cell_size,
                           const std::vector<double>& thresholds, const MemoryBudget& memory) {
    OccupiedArea area;
    area.cell_size = cell_size;
    const ProjectionOptions ranges;
    GridFrame frame;
    frame.resolution = cell_size;
    const CellGroups groups = group_by_cell(project(log, ranges).points, frame, memory);
    area.end_point_cells = groups.size();
    const CellCounts counts = count_hits_and_misses(log, groups.cells, frame, ranges, memory);
    for (const double threshold : thresholds) {
        std::size_t occupied = 0;
        for (std::size_t c = 0; c < groups.size(); ++c)
            occupied += is_occupied(counts.hits[c], counts.misses[c], threshold);
        area.counted_cells.push_back(occupied);
    }
    return area;
}

}  // namespace samplemap
