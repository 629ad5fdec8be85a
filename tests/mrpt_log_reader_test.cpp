// MRPT inputs: simplemaps and the three rawlog layouts, written here from a real simplemap.
#include <gtest/gtest.h>

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/serialization/CArchive.h>

#include <filesystem>
#include <functional>

#include "cli_runner.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/log_reader.h"
#include "test_data.h"

namespace {

using mrpt::poses::CPose2D;
using samplemap::mrpt_adapter::read_log;
using samplemap::mrpt_adapter::ReadOptions;

const std::string kMalaga = samplemap::test::mrpt_dataset("malaga-cs-fac-building.simplemap.gz");

struct Keyframe {
    CPose2D pose;
    mrpt::obs::CSensoryFrame::Ptr frame;
};

std::vector<Keyframe> load_keyframes(const std::string& path) {
    mrpt::maps::CSimpleMap simplemap;
    simplemap.loadFromFile(path);
    std::vector<Keyframe> keyframes;
    for (std::size_t i = 0; i < simplemap.size(); ++i) {
        const auto [pose, frame] = simplemap.get(i);
        keyframes.push_back(
            {CPose2D(pose->getMeanVal()), std::make_shared<mrpt::obs::CSensoryFrame>(*frame)});
    }
    return keyframes;
}

std::string temp_path(const std::string& name) {
    return (samplemap::test::scratch_dir() / name).string();
}

void write_archive(const std::string& path,
                   const std::function<void(mrpt::serialization::CArchive&)>& write) {
    mrpt::io::CFileGZOutputStream out(path);
    auto archive = mrpt::serialization::archiveFrom(out);
    write(archive);
}

// The odometry step from the previous keyframe, as an action MRPT's rawlogs carry.
mrpt::obs::CActionCollection motion(const CPose2D& from, const CPose2D& to) {
    mrpt::obs::CActionRobotMovement2D movement;
    movement.computeFromOdometry(to - from,
                                 mrpt::obs::CActionRobotMovement2D::TMotionModelOptions());
    mrpt::obs::CActionCollection actions;
    actions.insert(movement);
    return actions;
}

class RawlogLayouts : public ::testing::Test {
  protected:
    void SetUp() override {
        SAMPLEMAP_REQUIRE_FILE(kMalaga);
        keyframes_ = load_keyframes(kMalaga);
        reference_ = samplemap::project(read_log(kMalaga));
    }

    // A rawlog whose odometry equals the simplemap's poses reproduces the simplemap's samples.
    void expect_same_samples_as_simplemap(const std::string& path) {
        EXPECT_THROW(read_log(path), samplemap::InputError);  // odometry is refused by default
        ReadOptions accept;
        accept.accept_odometry = true;
        const samplemap::ScanLog log = read_log(path, accept);
        EXPECT_EQ(log.format, "mrpt-rawlog");
        const samplemap::SampleSet samples = samplemap::project(log);
        ASSERT_EQ(samples.size(), reference_.size());
        for (std::size_t i = 0; i < samples.size(); ++i)
            ASSERT_LT((samples.points[i] - reference_.points[i]).norm(), 1e-6) << i;
    }

    std::vector<Keyframe> keyframes_;
    samplemap::SampleSet reference_;
};

TEST_F(RawlogLayouts, RawlogObject) {
    const std::string path = temp_path("layout1.rawlog");
    write_archive(path, [&](auto& archive) {
        mrpt::obs::CRawlog rawlog;
        CPose2D previous;
        for (const Keyframe& k : keyframes_) {
            auto actions = motion(previous, k.pose);
            rawlog.insert(actions);
            rawlog.insert(*k.frame);
            previous = k.pose;
        }
        archive << rawlog;
    });
    expect_same_samples_as_simplemap(path);
}

TEST_F(RawlogLayouts, ActionsAndSensoryFrames) {
    const std::string path = temp_path("layout2.rawlog");
    write_archive(path, [&](auto& archive) {
        CPose2D previous;
        for (const Keyframe& k : keyframes_) {
            archive << motion(previous, k.pose) << *k.frame;
            previous = k.pose;
        }
    });
    expect_same_samples_as_simplemap(path);
}

TEST_F(RawlogLayouts, Observations) {
    const std::string path = temp_path("layout3.rawlog");
    write_archive(path, [&](auto& archive) {
        for (const Keyframe& k : keyframes_) {
            mrpt::obs::CObservationOdometry odometry;
            odometry.odometry = k.pose;
            archive << odometry;
            for (const auto& observation : *k.frame)
                archive << *observation;
        }
    });
    expect_same_samples_as_simplemap(path);
}

TEST(MrptLogReader, SimplemapKeepsSensorPose) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    const samplemap::ScanLog log = read_log(kMalaga);
    const auto keyframes = load_keyframes(kMalaga);
    const auto scan =
        keyframes.front().frame->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
    ASSERT_TRUE(scan);
    EXPECT_DOUBLE_EQ(log.scans.front().sensor_pose.x, scan->sensorPose.x());
    EXPECT_DOUBLE_EQ(log.scans.front().sensor_pose.theta, scan->sensorPose.yaw());
    EXPECT_DOUBLE_EQ(log.scans.front().robot_pose.x, keyframes.front().pose.x());
}

}  // namespace
