// The occupied area of a corrected log's kept scans in MRPT's own occupancy grid, at the
// corrected poses and at a trajectory's (docs/slam-alignment.md): the counting model's figure
// of score-poses, by MRPT's inverse sensor model (log-odds updates, clamped) instead of Eq. 3.2.
//
// Usage: slam_area_grid CORRECTED.log.gz RAW.clf.bz2 POSES.txt [CELL_SIZE]
//
// POSES is the raw log's TUM trajectory (reduce --save-poses); the kept scans are found in the
// raw log by identical ranges, as score-poses finds them. Each set of poses builds a
// COccupancyGridMap2D of CELL_SIZE (default 0.05 m) cells from the kept scans, beams up to 10 m
// (longer ones and no-returns clear 10 m), and prints its occupied area: the cells whose
// occupancy probability exceeds 0.5.
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "evaluation/relation_error.h"
#include "geometry/bounding_box.h"
#include "localisation_scans.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/mrpt/scan_conversion.h"

namespace {

samplemap::ScanLog read_scans(const std::string& path) {
    samplemap::mrpt_adapter::ReadOptions options;
    options.accept_odometry = true;
    return samplemap::mrpt_adapter::read_log(path, options);
}

/// The area (m²) of the cells with p(occupied) > 0.5 in MRPT's grid of the log's scans.
double grid_occupied_area(const samplemap::ScanLog& log, double cell_size) {
    const samplemap::ProjectionOptions ranges;
    std::vector<Eigen::Vector2d> extent = samplemap::project(log, ranges).points;
    for (const samplemap::Scan& scan : log.scans) {
        const samplemap::Pose2 sensor = scan.sensor_in_world();
        extent.emplace_back(sensor.x, sensor.y);
    }
    const samplemap::BoundingBox box = samplemap::bounding_box(extent);
    const double margin = ranges.max_range + 1.0;  // no-returns clear max_range from the sensor
    mrpt::maps::COccupancyGridMap2D grid(
        static_cast<float>(box.lo.x() - margin), static_cast<float>(box.hi.x() + margin),
        static_cast<float>(box.lo.y() - margin), static_cast<float>(box.hi.y() + margin),
        static_cast<float>(cell_size));
    grid.insertionOptions.maxDistanceInsertion = static_cast<float>(ranges.max_range);
    grid.insertionOptions.considerInvalidRangesAsFreeSpace = true;
    for (const samplemap::Scan& scan : log.scans) {
        mrpt::obs::CObservation2DRangeScan observation =
            samplemap::mrpt_adapter::to_observation(scan);
        samplemap::bench::lay_out_for_grid(observation);
        const samplemap::Pose2 pose = scan.robot_pose;
        grid.insertObservation(observation,
                               mrpt::poses::CPose3D(pose.x, pose.y, 0, pose.theta, 0, 0));
    }
    std::size_t occupied = 0;
    for (unsigned y = 0; y < grid.getSizeY(); ++y)
        for (unsigned x = 0; x < grid.getSizeX(); ++x)
            occupied += grid.getCell(x, y) < 0.5f ? 1 : 0;  // getCell is p(free)
    return static_cast<double>(occupied) * cell_size * cell_size;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 4 || argc > 5) {
        std::fprintf(stderr, "usage: slam_area_grid CORRECTED RAW POSES.txt [CELL_SIZE]\n");
        return 2;
    }
    try {
        const double cell_size = argc == 5 ? std::atof(argv[4]) : 0.05;
        if (!(cell_size > 0.001 && cell_size <= 10)) {
            std::fprintf(stderr, "slam_area_grid: CELL_SIZE must be in (0.001, 10] m\n");
            return 2;
        }
        samplemap::ScanLog corrected = read_scans(argv[1]);
        const samplemap::ScanLog raw = read_scans(argv[2]);
        const std::vector<samplemap::TimedPose> trajectory =
            samplemap::parse_tum_trajectory(samplemap::read_input_file(argv[3]), argv[3]);
        if (trajectory.size() != raw.scans.size()) {
            std::fprintf(stderr, "%s: %zu poses for %zu scans\n", argv[3], trajectory.size(),
                         raw.scans.size());
            return 1;
        }
        const std::vector<std::size_t> match =
            samplemap::match_scans_by_ranges(corrected, raw, argv[1]);
        const double with_corrected = grid_occupied_area(corrected, cell_size);
        for (std::size_t s = 0; s < match.size(); ++s)
            corrected.scans[s].robot_pose = trajectory[match[s]].pose;
        const double with_poses = grid_occupied_area(corrected, cell_size);
        std::printf(
            "%zu kept scans, %g m cells: MRPT grid, p(occupied) > 0.5: %.2f m^2 with these "
            "poses, %.2f m^2 with the corrected ones (%+.1f %%)\n",
            match.size(), cell_size, with_poses, with_corrected,
            100.0 * (with_poses / with_corrected - 1.0));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "slam_area_grid: %s\n", e.what());
        return 1;
    }
    return 0;
}
