#include "occupancy_grids.h"

#include <fcntl.h>
#include <unistd.h>

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "samplemap/geometry/projection.h"
#include "samplemap/mrpt/occupancy_grid.h"
#include "samplemap/mrpt/scan_conversion.h"

namespace rawlog_reducer {

namespace {

/// [lo, hi] in float, widened by a cell (or more, where floats are coarser) each way when it is
/// narrower than a cell.
std::pair<float, float> float_span(double lo, double hi, double resolution) {
    float a = static_cast<float>(lo), b = static_cast<float>(hi);
    if (b - a >= static_cast<float>(resolution)) return {a, b};
    a = static_cast<float>(lo - resolution);
    b = static_cast<float>(hi + resolution);
    while (!(b - a >= static_cast<float>(resolution))) {
        a = std::nextafter(a, -std::numeric_limits<float>::infinity());
        b = std::nextafter(b, std::numeric_limits<float>::infinity());
    }
    return {a, b};
}

/// A COccupancyGridMap2D whose likelihood cache can be measured (MRPT keeps it protected).
class MeasuredGrid : public mrpt::maps::COccupancyGridMap2D {
  public:
    using COccupancyGridMap2D::COccupancyGridMap2D;
    std::size_t likelihood_cache_bytes() const {
        return m_precomputedLikelihood.capacity() * sizeof(m_precomputedLikelihood[0]);
    }
};

}  // namespace

MrptGridMemory mrpt_grid_memory(const samplemap::ScanLog& log, const samplemap::BoundingBox& box,
                                double resolution, double max_range) {
    const auto [x0, x1] = float_span(box.lo.x(), box.hi.x(), resolution);
    const auto [y0, y1] = float_span(box.lo.y(), box.hi.y(), resolution);
    MeasuredGrid grid(x0, x1, y0, y1, static_cast<float>(resolution));
    grid.insertionOptions.maxDistanceInsertion = static_cast<float>(max_range);
    grid.insertionOptions.considerInvalidRangesAsFreeSpace = true;
    for (const samplemap::Scan& scan : log.scans) {
        const samplemap::Pose2& p = scan.robot_pose;
        grid.insertObservation(samplemap::mrpt_adapter::to_observation(scan),
                               mrpt::poses::CPose3D(p.x, p.y, 0.0, p.theta, 0.0, 0.0));
    }
    using Cell = mrpt::maps::COccupancyGridMap2D::cellType;
    MrptGridMemory memory;
    memory.cells_x = grid.getSizeX();
    memory.cells_y = grid.getSizeY();
    memory.cell_bytes = grid.getRawMap().size() * sizeof(Cell);
    const auto& basis = grid.getBasisMap();
    const auto& voronoi = grid.getVoronoiDiagram();
    memory.bytes = sizeof(grid) + grid.getRawMap().capacity() * sizeof(Cell) +
                   basis.getSizeX() * basis.getSizeY() * sizeof(std::uint8_t) +
                   voronoi.getSizeX() * voronoi.getSizeY() * sizeof(std::uint16_t);

    memory.file_bytes = samplemap::mrpt_adapter::gridmap_file_bytes(grid).size();
    if (!log.scans.empty()) {
        const samplemap::Pose2& p = log.scans.front().robot_pose;
        grid.computeObservationLikelihood(
            samplemap::mrpt_adapter::to_observation(log.scans.front()),
            mrpt::poses::CPose3D(p.x, p.y, 0.0, p.theta, 0.0, 0.0));
    }
    memory.likelihood_cache_bytes = grid.likelihood_cache_bytes();
    return memory;
}

namespace {

/// Sends stderr to /dev/null while it lives, for libraries that print progress there.
class QuietStderr {
  public:
    QuietStderr() : saved_(dup(STDERR_FILENO)) {
        std::fflush(stderr);
        const int null = open("/dev/null", O_WRONLY);
        if (null >= 0) {
            dup2(null, STDERR_FILENO);
            close(null);
        }
    }
    ~QuietStderr() {
        std::fflush(stderr);
        if (saved_ >= 0) {
            dup2(saved_, STDERR_FILENO);
            close(saved_);
        }
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

  private:
    int saved_;
};

/// One scan as OctoMap takes it: the sensor's position and the beams' end-points, at z = 0.
/// Beams longer than max_range keep their end-point: insertPointCloud clips them to maxrange
/// and clears the way without a hit. A no-return beam gets one at twice max_range.
struct PlanarCloud {
    octomap::point3d origin;
    octomap::Pointcloud points;
};

PlanarCloud planar_cloud(const samplemap::Scan& scan, double max_range,
                         const Eigen::Vector2d& centre) {
    samplemap::Pose2 sensor = scan.sensor_in_world();
    sensor.x -= centre.x();
    sensor.y -= centre.y();
    PlanarCloud cloud;
    cloud.origin = octomap::point3d(static_cast<float>(sensor.x), static_cast<float>(sensor.y), 0);
    for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
        const double range =
            samplemap::is_no_return(scan.ranges[b]) ? 2 * max_range : scan.ranges[b];
        if (!(range > 0.0)) continue;
        const Eigen::Vector2d end = samplemap::beam_end(sensor, scan.angles[b], range);
        cloud.points.push_back(static_cast<float>(end.x()), static_cast<float>(end.y()), 0.0f);
    }
    return cloud;
}

/// The log-odds every voxel of the plane z = 0 reaches when the clouds are inserted one after
/// the other as OcTree::insertPointCloud(cloud, origin, maxrange) inserts them: per cloud, each
/// voxel holding an end-point within maxrange gets one hit, every other voxel on a ray (OctoMap's
/// computeRayKeys) one miss, each added to the voxel's log-odds and clamped, in cloud order, as
/// updateNode does. Kept on a dense window of keys around the sensors, so that a voxel costs an
/// array access where insertPointCloud's hash sets and tree descents cost a microsecond each
/// at 1 cm; the tree is then built from the final values, once per voxel.
class PlaneTally {
  public:
    PlaneTally(const octomap::OcTree& tree, const std::vector<PlanarCloud>& clouds,
               double max_range)
        : tree_(tree) {
        const int reach = static_cast<int>(std::ceil(max_range / tree.getResolution())) + 2;
        x0_ = y0_ = std::numeric_limits<int>::max();
        int x1 = std::numeric_limits<int>::min(), y1 = x1;
        for (const PlanarCloud& cloud : clouds) {
            const octomap::OcTreeKey key = tree.coordToKey(cloud.origin);
            x0_ = std::min(x0_, key[0] - reach);
            y0_ = std::min(y0_, key[1] - reach);
            x1 = std::max(x1, key[0] + reach);
            y1 = std::max(y1, key[1] + reach);
        }
        width_ = x1 - x0_ + 1;
        const std::size_t cells = static_cast<std::size_t>(width_) * (y1 - y0_ + 1);
        log_odds_.assign(cells, std::numeric_limits<float>::quiet_NaN());  // NaN: never seen
        last_cloud_.assign(cells, 0);
    }

    void insert(const PlanarCloud& cloud, double max_range) {
        ++cloud_;  // voxels already updated by this cloud hold it in last_cloud_
        for (const octomap::point3d& p : cloud.points) {
            octomap::OcTreeKey key;
            if ((p - cloud.origin).norm() <= max_range && tree_.coordToKeyChecked(p, key))
                update(key, tree_.getProbHitLog());
        }
        for (const octomap::point3d& p : cloud.points) {
            const octomap::point3d end = (p - cloud.origin).norm() <= max_range
                                             ? p
                                             : cloud.origin + (p - cloud.origin).normalized() *
                                                                  static_cast<float>(max_range);
            if (tree_.computeRayKeys(cloud.origin, end, ray_))
                for (const octomap::OcTreeKey& key : ray_)
                    update(key, tree_.getProbMissLog());
        }
    }

    /// Sets every voxel seen to its final log-odds, then the inner nodes, then prunes, as the
    /// tree stands after insertPointCloud.
    void build(octomap::OcTree& tree) const {
        const octomap::key_type z = tree.coordToKey(0.0);
        for (std::size_t i = 0; i < log_odds_.size(); ++i)
            if (!std::isnan(log_odds_[i]))
                tree.setNodeValue(
                    octomap::OcTreeKey(
                        static_cast<octomap::key_type>(x0_ + static_cast<int>(i % width_)),
                        static_cast<octomap::key_type>(y0_ + static_cast<int>(i / width_)), z),
                    log_odds_[i], true);
        tree.updateInnerOccupancy();
        tree.prune();
    }

  private:
    void update(const octomap::OcTreeKey& key, float change) {
        const std::size_t i = static_cast<std::size_t>(key[1] - y0_) * width_ + (key[0] - x0_);
        if (last_cloud_[i] == cloud_) return;  // one update per voxel and cloud, hits first
        last_cloud_[i] = cloud_;
        float& value = log_odds_[i];
        value = std::clamp((std::isnan(value) ? 0.0f : value) + change,
                           tree_.getClampingThresMinLog(), tree_.getClampingThresMaxLog());
    }

    const octomap::OcTree& tree_;
    int x0_ = 0, y0_ = 0, width_ = 0;
    std::vector<float> log_odds_;
    std::vector<std::uint32_t> last_cloud_;
    std::uint32_t cloud_ = 0;
    octomap::KeyRay ray_;
};

}  // namespace

OctreeMemory octree_memory(const samplemap::ScanLog& log, double resolution, double max_range) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const samplemap::Scan& scan : log.scans) {
        const samplemap::Pose2 s = scan.sensor_in_world();
        lo = lo.cwiseMin(Eigen::Vector2d(s.x, s.y));
        hi = hi.cwiseMax(Eigen::Vector2d(s.x, s.y));
    }
    // A whole number of voxels: a shift by whole voxels keeps every point in its voxel.
    const Eigen::Vector2d centre =
        log.scans.empty()
            ? Eigen::Vector2d::Zero()
            : Eigen::Vector2d((0.5 * (lo + hi) / resolution).array().round() * resolution);
    std::vector<PlanarCloud> clouds;
    for (const samplemap::Scan& scan : log.scans)
        clouds.push_back(planar_cloud(scan, max_range, centre));
    octomap::OcTree tree(resolution);
    {
        PlaneTally tally(tree, clouds, max_range);
        for (const PlanarCloud& cloud : clouds)
            tally.insert(cloud, max_range);
        tally.build(tree);
    }
    OctreeMemory memory;
    memory.memory_bytes = tree.memoryUsage();
    memory.nodes = tree.size();
    std::ostringstream file;
    {
        const QuietStderr quiet;  // Debian's liboctomap reports " done." on stderr here
        tree.writeBinary(file);   // converts the tree to maximum likelihood and prunes it: last
    }
    memory.file_bytes = file.str().size();
    return memory;
}

}  // namespace rawlog_reducer
