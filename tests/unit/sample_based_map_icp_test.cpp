// MRPT's ICP against a CSampleBasedMap: determineMatching2D(), determineMatching3D() and
// squareDistanceToClosestCorrespondence() against a brute-force reference, CMultiMetricMap's
// matching ratio, and CICP's classic, Levenberg-Marquardt and 3-D alignments from offset poses
// on real scans, next to the same alignments against a CSimplePointsMap of every sample.
#include <gtest/gtest.h>
#include <mrpt/maps/CMultiMetricMap.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/poses/CPosePDF.h>
#include <mrpt/slam/CICP.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "samplemap/geometry/projection.h"
#include "samplemap/io/carmen_reader.h"
#include "samplemap/learning/learn.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/mrpt/log_reader.h"
#include "test_data.h"

namespace {

using samplemap::mrpt_adapter::CSampleBasedMap;

const std::string kMalaga = samplemap::test::mrpt_dataset("malaga-cs-fac-building.simplemap.gz");

/// A scan's end-points in the robot's frame, as MRPT's ICP takes them.
mrpt::maps::CSimplePointsMap robot_frame_points(const samplemap::Scan& scan) {
    mrpt::maps::CSimplePointsMap points;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        if (!samplemap::is_sample_range(scan.ranges[i], {})) continue;
        const Eigen::Vector2d p =
            samplemap::beam_end(scan.sensor_pose, scan.angles[i], scan.ranges[i]);
        points.insertPointFast(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f);
    }
    points.mark_as_modified();
    return points;
}

/// The log split into the scans the maps are made of and every `step`-th scan, kept out of
/// them to be aligned.
struct Split {
    samplemap::ScanLog training;
    std::vector<samplemap::Scan> test_scans;
};

Split split(const samplemap::ScanLog& log, std::size_t step) {
    Split s;
    s.training.source = log.source;
    s.training.format = log.format;
    for (std::size_t i = 0; i < log.scans.size(); ++i)
        (i % step == step / 2 ? s.test_scans : s.training.scans).push_back(log.scans[i]);
    return s;
}

/// The reference matching, read off every map point: each other point whose nearest map point
/// lies within CPointsMap's reach pairs with the closest of the virtual points that divide the
/// segment to its second nearest map point into parts of at most 1 cm (of equidistant map
/// points, the lower index first). `height` lifts the other points above the map's plane, as a
/// 3-D pose does: distances and the reach are then measured in space.
mrpt::tfest::TMatchingPairList brute_force_matching(const std::vector<Eigen::Vector2d>& map,
                                                    const mrpt::maps::CSimplePointsMap& other,
                                                    const mrpt::poses::CPose2D& pose,
                                                    const mrpt::maps::TMatchingParams& params,
                                                    double height = 0.0) {
    mrpt::tfest::TMatchingPairList pairs;
    const double c = std::cos(pose.phi()), s = std::sin(pose.phi());
    const auto& xs = other.getPointsBufferRef_x();
    const auto& ys = other.getPointsBufferRef_y();
    for (std::size_t i = params.offset_other_map_points; i < other.size();
         i += params.decimation_other_map_points) {
        const Eigen::Vector2d q(pose.x() + c * xs[i] - s * ys[i], pose.y() + s * xs[i] + c * ys[i]);
        std::vector<std::size_t> order(map.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            return (map[a] - q).squaredNorm() < (map[b] - q).squaredNorm();
        });
        const double reach = params.maxAngularDistForCorrespondence *
                                 std::hypot(q.x() - params.angularDistPivotPoint.x,
                                            q.y() - params.angularDistPivotPoint.y,
                                            height - params.angularDistPivotPoint.z) +
                             params.maxDistForCorrespondence;
        if (order.empty() || !((map[order[0]] - q).squaredNorm() + height * height < reach * reach))
            continue;
        const Eigen::Vector2d a = map[order[0]];
        const Eigen::Vector2d b = order.size() > 1 ? map[order[1]] : a;
        // Every virtual point: the segment divided into equal parts of at most 1 cm.
        const double parts = std::max(1.0, std::ceil((b - a).norm() / 0.01));
        Eigen::Vector2d best = a;
        for (double k = 1; k <= parts; ++k) {
            const Eigen::Vector2d x = a + (k / parts) * (b - a);
            if ((x - q).squaredNorm() < (best - q).squaredNorm()) best = x;
        }
        const double best_d2 = (best - q).squaredNorm() + height * height;
        auto& pair = pairs.emplace_back();
        pair.globalIdx = static_cast<std::uint32_t>(order[0]);
        pair.global = {static_cast<float>(best.x()), static_cast<float>(best.y()), 0.0f};
        pair.localIdx = static_cast<std::uint32_t>(i);
        pair.errorSquareAfterTransformation = static_cast<float>(best_d2);
    }
    return pairs;
}

samplemap::LearningOptions ten_percent_learning() {
    samplemap::LearningOptions options;
    options.sigma = 0.05;
    options.reducer = samplemap::ReduceMethod::IncrementalClustering;
    options.size = "10%";
    options.seed = 0;
    return options;
}

/// The scan's pose moved by up to 0.3 m in x and y and 0.17 rad, drawn from `rng`.
mrpt::poses::CPose2D moved_pose(const samplemap::Scan& scan, std::mt19937& rng) {
    std::uniform_real_distribution<double> offset(-0.3, 0.3), turn(-0.17, 0.17);
    const double x = scan.robot_pose.x + offset(rng), y = scan.robot_pose.y + offset(rng);
    return {x, y, scan.robot_pose.theta + turn(rng)};
}

/// Malaga's scans, every 5th held out, and the map learned from the others.
struct MalagaCase {
    Split data = split(samplemap::mrpt_adapter::read_log(kMalaga), 5);
    CSampleBasedMap map;
    MalagaCase() {
        map.setLearnedMap(samplemap::learn(data.training, ten_percent_learning()),
                          ten_percent_learning(), "malaga");
    }
};

/// The matching's pairs are the reference's: the same points, virtual map points and errors.
void expect_pairs_as_the_reference(const mrpt::tfest::TMatchingPairList& pairs,
                                   const mrpt::tfest::TMatchingPairList& reference) {
    ASSERT_EQ(pairs.size(), reference.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        EXPECT_EQ(pairs[k].localIdx, reference[k].localIdx);
        EXPECT_EQ(pairs[k].globalIdx, reference[k].globalIdx);
        EXPECT_NEAR(pairs[k].errorSquareAfterTransformation,
                    reference[k].errorSquareAfterTransformation, 1e-6);
        EXPECT_NEAR(pairs[k].global.x, reference[k].global.x, 1e-4);
        EXPECT_NEAR(pairs[k].global.y, reference[k].global.y, 1e-4);
        EXPECT_EQ(pairs[k].global.z, 0.0f);
    }
}

TEST(CSampleBasedMapIcp, MatchingEqualsTheBruteForceReferenceOnRealScans) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    const MalagaCase malaga;
    const auto& [data, map] = malaga;
    ASSERT_GT(map.size(), 1000u);

    std::mt19937 rng(3);
    std::size_t compared = 0;
    for (const samplemap::Scan& scan : data.test_scans) {
        const mrpt::maps::CSimplePointsMap points = robot_frame_points(scan);
        const mrpt::poses::CPose2D pose = moved_pose(scan, rng);
        mrpt::maps::TMatchingParams params;
        params.maxDistForCorrespondence = 0.5;
        params.maxAngularDistForCorrespondence = 0.02;
        params.angularDistPivotPoint = {pose.x(), pose.y(), 0};
        params.decimation_other_map_points = 3;
        params.offset_other_map_points = compared % 3;
        mrpt::tfest::TMatchingPairList pairs;
        mrpt::maps::TMatchingExtraResults extra;
        map.determineMatching2D(&points, pose, pairs, params, extra);
        const auto reference = brute_force_matching(map.points(), points, pose, params);
        expect_pairs_as_the_reference(pairs, reference);
        double sum = 0;
        for (const auto& pair : pairs) {
            EXPECT_EQ(pair.local.x, points.getPointsBufferRef_x()[pair.localIdx]);
            sum += pair.errorSquareAfterTransformation;
        }
        if (!pairs.empty()) {
            EXPECT_NEAR(extra.sumSqrDist, sum / pairs.size(), 1e-6);
        }
        EXPECT_FLOAT_EQ(extra.correspondencesRatio,
                        3.0f * pairs.size() / static_cast<float>(points.size()));
        compared += pairs.size();

        params.onlyUniqueRobust = true;  // one pair per map point, the closest
        mrpt::tfest::TMatchingPairList unique;
        map.determineMatching2D(&points, pose, unique, params, extra);
        EXPECT_LE(unique.size(), pairs.size());
        std::vector<bool> used(map.size(), false);
        for (const auto& pair : unique) {
            EXPECT_FALSE(used[pair.globalIdx]);
            used[pair.globalIdx] = true;
        }
    }
    EXPECT_GT(compared, 1000u);
}

TEST(CSampleBasedMapIcp, RefusesWhatItCannotMatch) {
    CSampleBasedMap map;
    map.setPoints({{0, 0}, {1, 0}}, {"two", 2});
    mrpt::tfest::TMatchingPairList pairs;
    mrpt::maps::TMatchingExtraResults extra;
    mrpt::maps::TMatchingParams params;
    const mrpt::maps::COccupancyGridMap2D grid;  // no points map
    EXPECT_THROW(map.determineMatching2D(&grid, {}, pairs, params, extra), std::invalid_argument);
    EXPECT_THROW(map.determineMatching3D(&grid, {}, pairs, params, extra), std::invalid_argument);
    mrpt::maps::CSimplePointsMap points;
    points.insertPoint(0.1f, 0.0f, 0.0f);
    params.decimation_other_map_points = 0;
    EXPECT_THROW(map.determineMatching2D(&points, {}, pairs, params, extra), std::invalid_argument);
    params.decimation_other_map_points = 1;
    map.determineMatching2D(&points, {}, pairs, params, extra);
    ASSERT_EQ(pairs.size(), 1u);
    EXPECT_EQ(pairs[0].globalIdx, 0u);
    CSampleBasedMap empty;
    empty.determineMatching2D(&points, {}, pairs, params, extra);
    EXPECT_TRUE(pairs.empty());
}

TEST(CSampleBasedMapIcp, Matching3DEqualsTheBruteForceReferenceOnRealScans) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    const MalagaCase malaga;
    const auto& [data, map] = malaga;
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> lift(-0.2, 0.2);
    std::size_t compared = 0;
    for (const samplemap::Scan& scan : data.test_scans) {
        const mrpt::maps::CSimplePointsMap points = robot_frame_points(scan);
        const mrpt::poses::CPose2D pose = moved_pose(scan, rng);
        const double height = lift(rng);
        mrpt::maps::TMatchingParams params;
        params.maxDistForCorrespondence = 0.3;
        params.maxAngularDistForCorrespondence = 0.02;
        params.angularDistPivotPoint = {pose.x(), pose.y(), 0};
        mrpt::tfest::TMatchingPairList pairs;
        mrpt::maps::TMatchingExtraResults extra;
        map.determineMatching3D(&points,
                                mrpt::poses::CPose3D(pose.x(), pose.y(), height, pose.phi(), 0, 0),
                                pairs, params, extra);
        expect_pairs_as_the_reference(
            pairs, brute_force_matching(map.points(), points, pose, params, height));
        EXPECT_FLOAT_EQ(extra.correspondencesRatio,
                        static_cast<float>(pairs.size()) / static_cast<float>(points.size()));
        compared += pairs.size();
    }
    EXPECT_GT(compared, 1000u);
}

TEST(CSampleBasedMapIcp, ClosestCorrespondenceDistanceEqualsTheBruteForceReference) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    const MalagaCase malaga;
    const auto& [data, map] = malaga;
    // Every end-point of every 4th held-out scan, at its own pose moved by up to 0.5 m, against
    // the squared distance to every map point.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> offset(-0.5, 0.5);
    std::size_t compared = 0;
    for (std::size_t s = 0; s < data.test_scans.size(); s += 4) {
        const samplemap::Scan& scan = data.test_scans[s];
        const mrpt::maps::CSimplePointsMap in_robot = robot_frame_points(scan);
        const mrpt::poses::CPose2D pose(scan.robot_pose.x + offset(rng),
                                        scan.robot_pose.y + offset(rng), scan.robot_pose.theta);
        for (std::size_t i = 0; i < in_robot.size(); ++i) {
            float x = 0, y = 0;
            in_robot.getPoint(i, x, y);
            double gx = 0, gy = 0;
            pose.composePoint(x, y, gx, gy);
            const Eigen::Vector2d q(static_cast<float>(gx), static_cast<float>(gy));
            double nearest = std::numeric_limits<double>::infinity();
            for (const Eigen::Vector2d& p : map.points())
                nearest = std::min(nearest, (p - q).squaredNorm());
            EXPECT_NEAR(map.squareDistanceToClosestCorrespondence(static_cast<float>(q.x()),
                                                                  static_cast<float>(q.y())),
                        nearest, 1e-6 * std::max(1.0, nearest));
            ++compared;
        }
    }
    EXPECT_GT(compared, 1000u);
    EXPECT_EQ(CSampleBasedMap().squareDistanceToClosestCorrespondence(0, 0),
              std::numeric_limits<float>::max());
}

TEST(CSampleBasedMapIcp, MultiMetricMatchingRatioIsTheSimplePointsMapsOne) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    const MalagaCase malaga;
    const Split& data = malaga.data;
    auto map = std::make_shared<CSampleBasedMap>(malaga.map);  // a copy, as MRPT's clone()
    auto points = std::make_shared<mrpt::maps::CSimplePointsMap>();
    for (const Eigen::Vector2d& p : map->points())
        points->insertPointFast(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f);
    points->mark_as_modified();
    mrpt::maps::CMultiMetricMap with_sample_map, with_points_map;
    with_sample_map.maps.push_back(map);
    with_points_map.maps.push_back(points);

    // Both count the scan points whose nearest map point lies within maxDistForCorr; the
    // distances differ only by the map's float copy, so a point or two may fall either side.
    mrpt::maps::TMatchingRatioParams params;
    params.maxDistForCorr = 0.1f;
    double sum_at_truth = 0, sum_off = 0;
    for (const samplemap::Scan& scan : data.test_scans) {
        const mrpt::maps::CSimplePointsMap scan_points = robot_frame_points(scan);
        const mrpt::poses::CPose3D truth(scan.robot_pose.x, scan.robot_pose.y, 0,
                                         scan.robot_pose.theta, 0, 0);
        const mrpt::poses::CPose3D off(scan.robot_pose.x + 0.5, scan.robot_pose.y, 0,
                                       scan.robot_pose.theta, 0, 0);
        for (const auto& [pose, sum] : {std::pair{truth, &sum_at_truth}, {off, &sum_off}}) {
            const float ratio = with_sample_map.compute3DMatchingRatio(&scan_points, pose, params);
            ASSERT_TRUE(std::isfinite(ratio));
            EXPECT_NEAR(ratio, with_points_map.compute3DMatchingRatio(&scan_points, pose, params),
                        2.0 / static_cast<double>(scan_points.size()));
            *sum += ratio;
        }
    }
    // Sensible: most held-out points lie near the map at their true pose, fewer half a metre off.
    const double n = static_cast<double>(data.test_scans.size());
    EXPECT_GT(sum_at_truth / n, 0.5);
    EXPECT_LT(sum_off / n, sum_at_truth / n);
}

TEST(CSampleBasedMapIcp, IsAPointsMapOfItsPoints) {
    CSampleBasedMap map;
    EXPECT_TRUE(map.GetRuntimeClass()->derivedFrom(CLASS_ID(mrpt::maps::CPointsMap)));
    map.setPoints({{0.25, 1.5}, {-2.0, 3.125}}, {"two", 2});
    const mrpt::maps::CPointsMap& view = map;
    ASSERT_EQ(view.size(), 2u);
    EXPECT_EQ(view.getPointsBufferRef_x()[1], -2.0f);
    EXPECT_EQ(view.getPointsBufferRef_y()[1], 3.125f);
    EXPECT_EQ(view.getPointsBufferRef_z()[1], 0.0f);
    // CPointsMap's writers reach the map's points, and a clone holds them.
    map.insertPoint(4.0f, 5.0f, 1.0f);
    // What enters that way is checked as a map file's points are; a refused point is not added.
    EXPECT_THROW(map.insertPoint(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f),
                 std::invalid_argument);
    EXPECT_THROW(map.insertPoint(0.0f, 1e30f, 0.0f), std::invalid_argument);
    ASSERT_EQ(map.points().size(), 3u);
    ASSERT_EQ(view.size(), 3u);
    EXPECT_EQ(map.points()[2], Eigen::Vector2d(4.0, 5.0));
    const auto clone =
        std::dynamic_pointer_cast<CSampleBasedMap>(mrpt::rtti::CObject::Ptr(map.clone()));
    ASSERT_TRUE(clone);
    EXPECT_EQ(clone->points(), map.points());
    EXPECT_EQ(static_cast<const mrpt::maps::CPointsMap&>(*clone).size(), 3u);
    EXPECT_GE(map.pointsBytes(), 3 * (2 * sizeof(double) + 3 * sizeof(float)));
    // Learned points fill the arrays too.
    CSampleBasedMap learned;
    mrpt::obs::CObservation2DRangeScan scan;
    scan.aperture = static_cast<float>(M_PI);
    scan.resizeScan(3);
    for (std::size_t i = 0; i < 3; ++i)
        scan.setScanRange(i, 2.0f), scan.setScanRangeValidity(i, true);
    learned.learningOptions.reducer = samplemap::ReduceMethod::GridSampling;
    learned.learningOptions.resolution = 0.05;
    learned.insertObservation(scan, mrpt::poses::CPose3D());
    EXPECT_EQ(learned.points().size(), 3u);
    EXPECT_EQ(static_cast<const mrpt::maps::CPointsMap&>(learned).size(), 3u);
}

/// The ways CICP aligns a scan to a map.
enum class Alignment {
    Classic,             ///< Align(), CICP's default options (what a user gets)
    LevenbergMarquardt,  ///< Align() with ICP_algorithm = icpLevenbergMarquardt
    Classic3D            ///< Align3D() (its one algorithm, icpClassic) from the 3-D pose
};

const char* alignment_name(Alignment alignment) {
    switch (alignment) {
        case Alignment::Classic:
            return "ICP";
        case Alignment::LevenbergMarquardt:
            return "Levenberg-Marquardt ICP";
        case Alignment::Classic3D:
            return "3-D ICP";
    }
    return "";
}

/// Where `alignment` takes the scan's points from `start`.
mrpt::poses::CPose2D align(mrpt::slam::CICP& icp, Alignment alignment,
                           const mrpt::maps::CMetricMap& map,
                           const mrpt::maps::CSimplePointsMap& points,
                           const mrpt::poses::CPose2D& start) {
    if (alignment != Alignment::Classic3D) return icp.Align(&map, &points, start)->getMeanVal();
    const mrpt::poses::CPose3D found =
        icp.Align3D(&map, &points, mrpt::poses::CPose3D(start))->getMeanVal();
    return {found.x(), found.y(), found.yaw()};
}

/// Aligns every test scan from `offsets` wrong poses around its true one (drawn from `seed`),
/// with CICP's default options but for the algorithm; counts the alignments that end within
/// 0.1 m and 2 degrees of the true pose.
int converged_alignments(const mrpt::maps::CMetricMap& map,
                         const std::vector<samplemap::Scan>& scans, int offsets, unsigned seed,
                         Alignment alignment = Alignment::Classic) {
    mrpt::slam::CICP icp;
    if (alignment == Alignment::LevenbergMarquardt)
        icp.options.ICP_algorithm = mrpt::slam::icpLevenbergMarquardt;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> offset(-0.3, 0.3),
        turn(-10 * M_PI / 180, 10 * M_PI / 180);
    int converged = 0;
    for (const samplemap::Scan& scan : scans) {
        const mrpt::maps::CSimplePointsMap points = robot_frame_points(scan);
        const mrpt::poses::CPose2D truth(scan.robot_pose.x, scan.robot_pose.y,
                                         scan.robot_pose.theta);
        for (int k = 0; k < offsets; ++k) {
            const mrpt::poses::CPose2D start(truth.x() + offset(rng), truth.y() + offset(rng),
                                             truth.phi() + turn(rng));
            const mrpt::poses::CPose2D found = align(icp, alignment, map, points, start);
            const double error_xy = std::hypot(found.x() - truth.x(), found.y() - truth.y());
            const double error_phi = std::abs(mrpt::math::wrapToPi(found.phi() - truth.phi()));
            if (error_xy < 0.1 && error_phi < 2 * M_PI / 180) ++converged;
        }
    }
    return converged;
}

/// Learns a map from the training scans and aligns the test scans against it and against a
/// CSimplePointsMap of all the training samples, for each seed of the starts; expects the
/// sample-based map to converge at least as often for every seed, and for half the starts.
void expect_aligns_as_often_as_all_samples(const std::string& name, const Split& data, int offsets,
                                           const std::vector<unsigned>& seeds,
                                           Alignment alignment = Alignment::Classic) {
    const samplemap::LearnedMap learned = samplemap::learn(data.training, ten_percent_learning());
    CSampleBasedMap sample_map;
    sample_map.setLearnedMap(learned, ten_percent_learning(), name);
    mrpt::maps::CSimplePointsMap all_samples;
    for (const Eigen::Vector2d& p : learned.samples.points)
        all_samples.insertPointFast(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f);
    all_samples.mark_as_modified();

    const int tries = offsets * static_cast<int>(data.test_scans.size());
    for (const unsigned seed : seeds) {
        const int on_samples =
            converged_alignments(sample_map, data.test_scans, offsets, seed, alignment);
        const int on_all =
            converged_alignments(all_samples, data.test_scans, offsets, seed, alignment);
        std::printf(
            "%s from +-0.3 m / +-10 deg on %zu held-out %s scans, %d offsets each (seed %u): "
            "converged %d of %d against the sample-based map (%zu points), %d of %d "
            "against all %zu samples\n",
            alignment_name(alignment), data.test_scans.size(), name.c_str(), offsets, seed,
            on_samples, tries, sample_map.size(), on_all, tries, all_samples.size());
        EXPECT_GE(on_samples, on_all) << name << ", seed " << seed;
        EXPECT_GE(on_samples, tries / 2) << name << ", seed " << seed;  // it does converge
    }
}

TEST(CSampleBasedMapIcp, AlignsScansFromOffsetsAsOftenAsAPointsMapOfAllSamples) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    expect_aligns_as_often_as_all_samples(
        "Malaga", split(samplemap::mrpt_adapter::read_log(kMalaga), 5), 25, {11, 12, 13});
}

TEST(CSampleBasedMapIcp, LevenbergMarquardtAlignsFromOffsetsAsOftenAsAPointsMapOfAllSamples) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    expect_aligns_as_often_as_all_samples("Malaga",
                                          split(samplemap::mrpt_adapter::read_log(kMalaga), 5), 25,
                                          {11, 12, 13}, Alignment::LevenbergMarquardt);
}

TEST(CSampleBasedMapIcp, Align3DAlignsFromOffsetsAsOftenAsAPointsMapOfAllSamples) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    expect_aligns_as_often_as_all_samples("Malaga",
                                          split(samplemap::mrpt_adapter::read_log(kMalaga), 5), 25,
                                          {11, 12, 13}, Alignment::Classic3D);
}

// Intel's 910 scans, every 10th held out, 10 starts each: a denser map than Malaga's, where
// nearest-point pairing was only on par with all samples.
TEST(CSampleBasedMapIcp, AlignsIntelScansFromOffsetsAsOftenAsAPointsMapOfAllSamples) {
    const std::string intel = samplemap::test::carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(intel);
    expect_aligns_as_often_as_all_samples("intel", split(samplemap::read_carmen(intel), 10), 10,
                                          {11, 12, 13, 14});
}

}  // namespace
