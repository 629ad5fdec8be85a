// The readers of other tools' maps: the layouts Open3D, PCL and CloudCompare write, and
// truncated, garbage and lying files, each refused in one line naming the file and the line.
#include "samplemap/io/point_file_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "samplemap/io/input_error.h"
#include "scratch_files.h"

namespace {

using samplemap::InputError;
using samplemap::read_point_file;
using samplemap::test::write_file;
using Points = std::vector<Eigen::Vector2d>;

template <class T>
std::string bytes_of(T value) {
    std::string out(sizeof value, '\0');
    std::memcpy(out.data(), &value, sizeof value);  // the test machines are little-endian
    return out;
}

/// The message of the InputError reading `name` with `bytes` throws; empty if none.
std::string error_of(const std::string& name, const std::string& bytes) {
    try {
        read_point_file(write_file(name, bytes).string());
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

const Points kTwo = {{1.5, -2.25}, {3.0, 4.0}};

TEST(PointFileReader, ReadsAsciiPly) {
    const std::string ply =
        "ply\nformat ascii 1.0\ncomment CloudCompare\nelement vertex 2\nproperty float x\n"
        "property float y\nproperty float z\nproperty uchar red\nend_header\n"
        "1.5 -2.25 0 255\n3 4 7 0\n";
    EXPECT_EQ(read_point_file(write_file("a.ply", ply).string()), kTwo);
}

TEST(PointFileReader, ReadsBinaryPlyOfDoublesAndFloatsWithOtherElements) {
    std::string doubles =
        "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty double x\n"
        "property double y\nproperty uint scan\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n";
    for (const Eigen::Vector2d& p : kTwo)
        doubles += bytes_of(p.x()) + bytes_of(p.y()) + bytes_of(std::uint32_t{7});
    doubles += "\x03" + bytes_of(0) + bytes_of(1) + bytes_of(1);  // the face, not read
    EXPECT_EQ(read_point_file(write_file("d.ply", doubles).string()), kTwo);

    std::string floats =
        "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float32 x\n"
        "property float32 y\nproperty float32 z\nend_header\n";
    for (const Eigen::Vector2d& p : kTwo)
        floats += bytes_of(static_cast<float>(p.x())) + bytes_of(static_cast<float>(p.y())) +
                  bytes_of(0.0f);
    EXPECT_EQ(read_point_file(write_file("f.ply", floats).string()), kTwo);
}

TEST(PointFileReader, ReadsPcdAsciiAndBinary) {
    const std::string header =
        "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\n"
        "SIZE 4 8 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\n"
        "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\n";
    EXPECT_EQ(
        read_point_file(
            write_file("a.pcd", header + "DATA ascii\n1.5 -2.25 0 4.2e6\n3 4 nan 0\n").string()),
        kTwo);
    std::string binary = header + "DATA binary\n";
    for (const Eigen::Vector2d& p : kTwo)
        binary += bytes_of(static_cast<float>(p.x())) + bytes_of(p.y()) + bytes_of(0.0f) +
                  bytes_of(std::uint32_t{0});
    EXPECT_EQ(read_point_file(write_file("b.pcd", binary).string()), kTwo);
}

TEST(PointFileReader, ReadsTextWithBlanksCommasAndComments) {
    EXPECT_EQ(read_point_file(write_file("a.txt", "# x y\n1.5 -2.25\n\n3\t4  # a wall\n").string()),
              kTwo);
    EXPECT_EQ(read_point_file(write_file("b.txt", "1.5, -2.25, 0\r\n3,4\r\n").string()), kTwo);
}

TEST(PointFileReader, RefusesBrokenTextNamingTheLine) {
    const struct {
        std::string text, message;
    } cases[] = {
        {"1 2\n3\n", "b.txt:2: expected x y"},
        {"1 2\n3 abc\n", "b.txt:2: not a finite number: 'abc'"},
        {"1 nan\n", "b.txt:1: not a finite number"},
        {"1 1e999\n", "b.txt:1: not a finite number"},
        {"1,,2\n", "b.txt:1: expected one number between commas"},
        {"1 2 3 4\n", "b.txt:1: expected x y"},
        {"# nothing\n\n", "b.txt: the map has no points"},
        {std::string("\x89PNG\r\n\x1a\n\0\0", 10), "b.txt:1: expected x y"},
    };
    for (const auto& c : cases) {
        const std::string error = error_of("b.txt", c.text);
        EXPECT_NE(error.find(c.message), std::string::npos) << c.text << " -> " << error;
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    }
}

TEST(PointFileReader, RefusesBrokenPlyAndPcd) {
    const std::string ply_header =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
        "property double y\nend_header\n";
    const std::string ascii_header =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "end_header\n";
    const std::string pcd_header =
        "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\n";
    const struct {
        std::string name, bytes, message;
    } cases[] = {
        {"t.ply", ply_header + bytes_of(1.0) + bytes_of(2.0),
         "binary data ends after 1 of the 3 points declared"},
        {"t.ply", ply_header + std::string(48, '\0') + "x",
         "1 bytes of data after the elements declared"},
        {"t.ply", ply_header + bytes_of(1.0) + bytes_of(std::nan("")) + std::string(32, '\0'),
         "point 1 (byte 100) is not finite"},
        // A header claiming 2^64 - 1 vertices: refused by the data's length, never allocated.
        {"t.ply",
         "ply\nformat ascii 1.0\nelement vertex 18446744073709551615\nproperty float x\n"
         "property float y\nend_header\n1 2\n",
         "t.ply:8: file ends; expected point 2"},
        {"t.ply", ascii_header + "1 2\n3 4\n", "t.ply:9: file ends; expected point 3"},
        {"t.ply", ascii_header + "1 2\n3 4\n5 x\n", "t.ply:9: not a number: 'x'"},
        {"t.ply", ascii_header + "1 2\n3 4\n5 6\n7 8\n", "t.ply:10: data after the points"},
        {"t.ply", "ply\nformat binary_big_endian 1.0\n", "t.ply:2: PLY format"},
        {"t.ply",
         "ply\nformat ascii 1.0\nelement vertex 1\nproperty int x\nproperty int y\n"
         "end_header\n1 2\n",
         "t.ply:4: x must be one float or double value"},
        {"t.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float z\nend_header\n",
         "the points have no x and y"},
        {"t.ply", "ply\nformat ascii 1.0\nelement vertex 1\n", "file ends; expected 'end_header'"},
        {"t.ply", "PK\x03\x04garbage", "t.ply:1: not a PLY file"},
        {"t.pcd", pcd_header + "DATA binary\n" + std::string(20, '\0'),
         "binary data ends after 2 of the 3 points declared"},
        {"t.pcd", pcd_header + "DATA ascii\n1 2\n3 inf\n4 5\n",
         "t.pcd:11: the point is not finite"},
        {"t.pcd", pcd_header + "DATA binary_compressed\n", "t.pcd:9: PCD DATA"},
        {"t.pcd", "FIELDS x y\nSIZE 4\nTYPE F F\nPOINTS 1\nDATA ascii\n1 2\n",
         "must list the same number of fields"},
        {"t.pcd", "FIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 2\nHEIGHT 1\nPOINTS 3\nDATA ascii\n",
         "POINTS is not WIDTH x HEIGHT"},
        {"t.pcd", "FIELDS x y\nSIZE 4 4\nTYPE F F\nPOINTS 1\n", "file ends; expected 'DATA'"},
        {"t.xyz", "1 2\n", "unknown map format '.xyz'"},
    };
    for (const auto& c : cases) {
        const std::string error = error_of(c.name, c.bytes);
        EXPECT_NE(error.find(c.message), std::string::npos) << c.message << " <- " << error;
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    }
}

TEST(PointFileReader, RefusesMissingFiles) {
    EXPECT_THROW(read_point_file((samplemap::test::scratch_dir() / "none.ply").string()),
                 InputError);
}

TEST(PointFileReader, EveryFormatBoundsCoordinatesAsTheLogReadersDo) {
    // ±1e6 m is inside; a hair beyond, 1e300, 1.7e308 and infinity spelled out are not.
    const auto ascii_ply = [](const std::string& x) {
        return "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
               "end_header\n1 2\n" +
               x + " -1\n";
    };
    const auto binary_ply = [](double x) {
        return "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty double x\n"
               "property double y\nend_header\n" +
               bytes_of(1.0) + bytes_of(2.0) + bytes_of(x) + bytes_of(-1.0);
    };
    const std::string pcd_header = "FIELDS x y\nSIZE 8 8\nTYPE F F\nWIDTH 2\nHEIGHT 1\nPOINTS 2\n";
    const auto ascii_pcd = [&](const std::string& x) {
        return pcd_header + "DATA ascii\n1 2\n" + x + " -1\n";
    };
    const auto binary_pcd = [&](double x) {
        return pcd_header + "DATA binary\n" + bytes_of(1.0) + bytes_of(2.0) + bytes_of(x) +
               bytes_of(-1.0);
    };
    const auto text = [](const std::string& x) { return "1 2\n" + x + ",-1\n"; };
    for (const std::string x : {"1e6", "-1000000"}) {
        const Points expected = {{1, 2}, {std::stod(x), -1}};
        EXPECT_EQ(read_point_file(write_file("in.ply", ascii_ply(x)).string()), expected);
        EXPECT_EQ(read_point_file(write_file("in.pcd", ascii_pcd(x)).string()), expected);
        EXPECT_EQ(read_point_file(write_file("in.txt", text(x)).string()), expected);
        EXPECT_EQ(read_point_file(write_file("bin.ply", binary_ply(std::stod(x))).string()),
                  expected);
        EXPECT_EQ(read_point_file(write_file("bin.pcd", binary_pcd(std::stod(x))).string()),
                  expected);
    }
    const std::string beyond = "lies more than 1e6 m from the origin";
    const struct {
        std::string x, message;
    } texts[] = {{"1000000.0000001", beyond},
                 {"-1e300", beyond},
                 {"1.7e308", beyond},
                 {"inf", "not finite"},
                 {"-Infinity", "not finite"}};
    for (const auto& c : texts) {
        const std::string ply = error_of("far.ply", ascii_ply(c.x));
        EXPECT_NE(ply.find("far.ply:8: "), std::string::npos) << ply;
        EXPECT_NE(ply.find(c.message), std::string::npos) << ply;
        const std::string pcd = error_of("far.pcd", ascii_pcd(c.x));
        EXPECT_NE(pcd.find("far.pcd:9: "), std::string::npos) << pcd;
        EXPECT_NE(pcd.find(c.message), std::string::npos) << pcd;
        // The text reader refuses every non-finite word before looking at the point.
        const std::string txt = error_of("far.txt", text(c.x));
        EXPECT_NE(txt.find("far.txt:2: "), std::string::npos) << txt;
        EXPECT_NE(txt.find(c.message == beyond ? beyond : "not a finite number"), std::string::npos)
            << txt;
    }
    for (const double x : {std::nextafter(1e6, 2e6), 1e300, -1.7e308}) {
        EXPECT_NE(error_of("far.ply", binary_ply(x)).find("far.ply: point 2 (byte 116) " + beyond),
                  std::string::npos);
        EXPECT_NE(error_of("far.pcd", binary_pcd(x)).find("point 2 (byte "), std::string::npos);
        EXPECT_NE(error_of("far.pcd", binary_pcd(x)).find(beyond), std::string::npos);
    }
}

TEST(PointFileReader, BinaryPlyElementsInAnyOrderAreSkippedByTheirDeclaredSizes) {
    // A face (a list) and a camera (scalars) before the vertices, an edge list after them:
    // binary and ASCII twins read the same points.
    const std::string header_elements =
        "element face 2\nproperty list uchar int vertex_indices\nproperty uchar flags\n"
        "element camera 1\nproperty float view_px\nproperty double view_py\n"
        "element vertex 2\nproperty float x\nproperty double y\nproperty uchar red\n"
        "element edge 1\nproperty list ushort uint vertices\nend_header\n";
    std::string binary = "ply\nformat binary_little_endian 1.0\n" + header_elements;
    binary += "\x03" + bytes_of(0) + bytes_of(1) + bytes_of(1) + "\x01";  // face 1
    binary += std::string("\x00", 1) + "\x02";                            // face 2: no vertex
    binary += bytes_of(1.0f) + bytes_of(2.0);                             // camera
    for (const Eigen::Vector2d& p : kTwo)
        binary += bytes_of(static_cast<float>(p.x())) + bytes_of(p.y()) + "\x07";
    binary += bytes_of(std::uint16_t{2}) + bytes_of(std::uint32_t{0}) + bytes_of(std::uint32_t{1});
    EXPECT_EQ(read_point_file(write_file("order.ply", binary).string()), kTwo);
    const std::string ascii = "ply\nformat ascii 1.0\n" + header_elements +
                              "3 0 1 1 1\n0 2\n1 2\n1.5 -2.25 7\n3 4 7\n2 0 1\n";
    EXPECT_EQ(read_point_file(write_file("order_ascii.ply", ascii).string()), kTwo);

    // Counts the data cannot hold are refused by the bytes left, never looped over.
    const std::string face_first =
        "ply\nformat binary_little_endian 1.0\nelement face 18446744073709551615\n"
        "property list uchar int vertex_indices\nelement vertex 1\nproperty double x\n"
        "property double y\nend_header\n";
    EXPECT_NE(error_of("lying.ply", face_first + "\x03" + bytes_of(0))
                  .find("lying.ply: binary data ends inside element 'face' (truncated)"),
              std::string::npos);
    EXPECT_NE(error_of("lying.ply", face_first + "\xff" + std::string(64, '\0'))
                  .find("lying.ply: binary data ends inside element 'face' (truncated)"),
              std::string::npos);
    const std::string camera_first =
        "ply\nformat binary_little_endian 1.0\nelement camera 18446744073709551615\n"
        "property double px\nelement vertex 1\nproperty double x\nproperty double y\n"
        "end_header\n";
    EXPECT_NE(error_of("lying.ply", camera_first + std::string(16, '\0'))
                  .find("lying.ply: binary data ends inside element 'camera' (truncated)"),
              std::string::npos);
    const std::string signed_count =
        "ply\nformat binary_little_endian 1.0\nelement face 1\n"
        "property list int int vertex_indices\nelement vertex 1\nproperty double x\n"
        "property double y\nend_header\n";
    EXPECT_NE(error_of("lying.ply", signed_count + bytes_of(-1) + std::string(16, '\0'))
                  .find("negative list length in element 'face'"),
              std::string::npos);
    EXPECT_NE(error_of("after.ply", binary + "x")
                  .find("after.ply: 1 bytes of data after the elements declared"),
              std::string::npos);
}

}  // namespace
