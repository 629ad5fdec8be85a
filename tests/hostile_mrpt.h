// MRPT archives that MRPT 2.5's own deserialisers cannot survive, made at test time from a
// rawlog that MRPT writes here: a flipped field that makes MRPT dereference a null pointer
// (SIGSEGV), and a scan size that makes it allocate gigabytes.
#pragma once

#include <gtest/gtest.h>

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace samplemap::test {

/// Beams of each scan in small_rawlog(), and the range each reads.
constexpr std::uint32_t kHostileBeams = 361;
constexpr float kHostileRange = 1.25f;

/// An MRPT rawlog in the actions-and-sensory-frames layout, as MRPT writes it: `frames` times
/// an odometry step of 0.1 m and a frame with one 180-degree scan of kHostileBeams beams.
inline std::string small_rawlog(int frames = 3) {
    mrpt::io::CMemoryStream buffer;
    auto out = mrpt::serialization::archiveFrom(buffer);
    for (int f = 0; f < frames; ++f) {
        mrpt::obs::CActionCollection actions;
        mrpt::obs::CActionRobotMovement2D motion;
        motion.computeFromOdometry(mrpt::poses::CPose2D(0.1, 0, 0), {});
        actions.insert(motion);
        const auto scan = mrpt::obs::CObservation2DRangeScan::Create();
        scan->aperture = static_cast<float>(M_PI);
        scan->maxRange = 10.0f;
        scan->resizeScan(kHostileBeams);
        for (std::size_t i = 0; i < kHostileBeams; ++i) {
            scan->setScanRange(i, kHostileRange);
            scan->setScanRangeValidity(i, true);
        }
        mrpt::obs::CSensoryFrame frame;
        frame.insert(scan);
        out << actions << frame;
    }
    const auto* data = static_cast<const char*>(buffer.getRawBufferData());
    return std::string(data, data + buffer.getTotalBytesCount());
}

/// Where the first occurrence of `pattern` starts in `bytes` at or after `from`; fails the test
/// (returning npos) when there is none.
inline std::size_t find_bytes(const std::string& bytes, const std::string& pattern,
                              std::size_t from = 0) {
    const std::size_t at = bytes.find(pattern, from);
    EXPECT_NE(at, std::string::npos) << "the MRPT-written rawlog changed layout";
    return at;
}

inline std::string le32_bytes(std::uint32_t v) {
    std::string out(4, '\0');
    for (std::size_t i = 0; i < 4; ++i)
        out[i] = static_cast<char>(v >> (8 * i) & 0xff);
    return out;
}

/// `rawlog` with the first CActionRobotMovement2D's estimation method (the int32 after its
/// class name and version byte) set to 2, which is neither odometry nor scan matching: MRPT
/// 2.5 then reads no pose change and dereferences the null one (SIGSEGV).
inline std::string with_null_pose_change(std::string rawlog) {
    const std::string name = "CActionRobotMovement2D";
    const std::size_t at = find_bytes(rawlog, name);
    if (at == std::string::npos) return rawlog;
    const std::size_t method = at + name.size() + 1;
    EXPECT_EQ(rawlog.substr(method, 4), le32_bytes(0)) << "not an odometry estimate";
    rawlog.replace(method, 4, le32_bytes(2));
    return rawlog;
}

/// `rawlog` with the first scan's beam count (stored before its ranges) set to `beams`: MRPT
/// makes room for that many before it reads one.
inline std::string with_scan_size(std::string rawlog, std::uint32_t beams) {
    float range = kHostileRange;
    std::string first_range(4, '\0');
    std::memcpy(first_range.data(), &range, 4);
    const std::size_t scan = find_bytes(rawlog, "CObservation2DRangeScan");
    if (scan == std::string::npos) return rawlog;
    const std::size_t at = find_bytes(rawlog, le32_bytes(kHostileBeams) + first_range, scan);
    if (at == std::string::npos) return rawlog;
    rawlog.replace(at, 4, le32_bytes(beams));
    return rawlog;
}

}  // namespace samplemap::test
