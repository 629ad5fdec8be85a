// The core's map writers (io/point_file_writer.h) read back by its readers to the bit.
#include "samplemap/io/point_file_writer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "samplemap/io/point_file_reader.h"

namespace {

samplemap::SampleSet three_samples() {
    samplemap::SampleSet samples;
    samples.points = {{1.5, -2.25}, {0.1, 1.0 / 3.0}, {-1e-17, 3e5}};
    samples.origins = {{0, 1}, {2, 3}, {4, 5}};
    return samples;
}

TEST(PointFileWriter, PlyAndTextReadBackToTheBit) {
    const samplemap::SampleSet samples = three_samples();
    const samplemap::Model model = {2, 0};
    const std::vector<Eigen::Vector2d> points = samplemap::model_points(samples.points, model);
    EXPECT_EQ(samplemap::parse_point_file(samplemap::ply_bytes(samples, model), "map.ply"), points);
    EXPECT_EQ(samplemap::parse_point_file(samplemap::xy_text(points), "map.txt"), points);
}

TEST(PointFileWriter, TextIsOnePointALineWith17Digits) {
    EXPECT_EQ(samplemap::xy_text({{0, 0}, {1, 0.5}, {0.1, -2}}),
              "0 0\n1 0.5\n0.10000000000000001 -2\n");
    EXPECT_EQ(samplemap::xy_text({}), "");
}

TEST(PointFileWriter, PlyHeaderNamesEveryProperty) {
    const std::string ply = samplemap::ply_bytes(three_samples(), {1});
    const std::string header =
        "ply\nformat binary_little_endian 1.0\ncomment samplemap map points\nelement vertex 1\n"
        "property double x\nproperty double y\nproperty double z\n"
        "property uint scan\nproperty uint beam\nproperty uint sample\nend_header\n";
    ASSERT_EQ(ply.substr(0, header.size()), header);
    EXPECT_EQ(ply.size(), header.size() + 3 * 8 + 3 * 4);
}

}  // namespace
