// The child process MRPT's deserialisers run in (mrpt/isolated_decoding.h, internal to the
// library), driven by decode functions that behave as a corrupt file makes MRPT behave: hang,
// crash, ask for more memory than the budget, or refuse the file. Each must end as one
// InputError naming the file and the object, with no child left behind.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "mrpt/isolated_decoding.h"
#include "samplemap/io/input_error.h"

namespace {

using samplemap::InputError;
using samplemap::ScanLog;
using samplemap::mrpt_adapter::decode_in_child;
using samplemap::mrpt_adapter::DecodeLimits;
using samplemap::mrpt_adapter::DecodeProgress;

constexpr std::uint64_t kMiB = 1ull << 20;

void at_object(DecodeProgress& progress, std::uint64_t object, const char* class_name) {
    progress.object = object;
    progress.from_byte = 100 * object;
    std::strncpy(progress.class_name, class_name, sizeof progress.class_name - 1);
}

/// The message of the InputError decode_in_child throws, or "" if it returned.
std::string error_of(const std::function<ScanLog(DecodeProgress&)>& decode,
                     const DecodeLimits& limits) {
    try {
        decode_in_child(decode, limits, "hostile.rawlog");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

void expect_no_child_left() {
    errno = 0;
    EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);
    EXPECT_EQ(errno, ECHILD);
}

TEST(IsolatedDecoding, TheChildsLogArrivesWhole) {
    ScanLog sent;
    sent.source = "a.rawlog";
    sent.format = "MRPT rawlog";
    sent.warnings = {"first", ""};
    sent.scans.resize(3);
    for (std::size_t i = 0; i < sent.scans.size(); ++i) {
        sent.scans[i].robot_pose = {1.0 * i, -2.5, 0.25};
        sent.scans[i].sensor_pose = {0.1, 0.0, -0.5 * i};
        sent.scans[i].angles = std::vector<double>(i * 7, 0.125);
        sent.scans[i].ranges = std::vector<double>(i * 7, 3.5 + i);
    }
    const ScanLog got = decode_in_child([&](DecodeProgress&) { return sent; },
                                        DecodeLimits{256 * kMiB, 0, 30.0}, "a.rawlog");
    EXPECT_EQ(got.source, sent.source);
    EXPECT_EQ(got.format, sent.format);
    EXPECT_EQ(got.warnings, sent.warnings);
    ASSERT_EQ(got.scans.size(), sent.scans.size());
    for (std::size_t i = 0; i < sent.scans.size(); ++i) {
        EXPECT_EQ(got.scans[i].robot_pose.x, sent.scans[i].robot_pose.x);
        EXPECT_EQ(got.scans[i].sensor_pose.theta, sent.scans[i].sensor_pose.theta);
        EXPECT_EQ(got.scans[i].angles, sent.scans[i].angles);
        EXPECT_EQ(got.scans[i].ranges, sent.scans[i].ranges);
    }
    expect_no_child_left();
}

TEST(IsolatedDecoding, AHangIsStoppedAtTheTimeLimit) {
    const std::string error = error_of(
        [](DecodeProgress& progress) -> ScanLog {
            at_object(progress, 3, "CObservation2DRangeScan");
            for (;;)
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
        },
        DecodeLimits{256 * kMiB, 0, 1.0});
    EXPECT_EQ(error,
              "hostile.rawlog: corrupt MRPT archive: MRPT's deserialiser took more than 1 s in "
              "object 3 (class CObservation2DRangeScan, from byte 300)");
    expect_no_child_left();
}

TEST(IsolatedDecoding, ACrashNamesTheSignalAndTheObject) {
    const std::string error = error_of(
        [](DecodeProgress& progress) -> ScanLog {
            at_object(progress, 2, "CActionCollection");
            // Ends the child as a null dereference in MRPT does, past the errno-noting handler.
            std::signal(SIGSEGV, SIG_DFL);
            std::raise(SIGSEGV);
            return {};
        },
        DecodeLimits{256 * kMiB, 0, 30.0});
    EXPECT_EQ(error,
              "hostile.rawlog: corrupt MRPT archive: MRPT's deserialiser crashed (SIGSEGV) in "
              "object 2 (class CActionCollection, from byte 200)");
    expect_no_child_left();
}

TEST(IsolatedDecoding, MemoryBeyondTheBudgetIsRefusedInTheChild) {
    const std::string error = error_of(
        [](DecodeProgress& progress) -> ScanLog {
            at_object(progress, 1, "CSimpleMap");
            std::vector<char> huge(std::size_t{8} << 30);  // 8 GiB against a budget of 64 MiB
            huge.back() = 1;
            return {};
        },
        DecodeLimits{64 * kMiB, 0, 30.0});
    EXPECT_EQ(error,
              "hostile.rawlog: MRPT's deserialiser would need more memory than the budget of 64 "
              "MiB in object 1 (class CSimpleMap, from byte 100): a corrupt size, or raise the "
              "memory budget");
    expect_no_child_left();
}

TEST(IsolatedDecoding, TheChildsInputErrorIsPassedOnAsItWas) {
    const std::string error = error_of(
        [](DecodeProgress&) -> ScanLog {
            throw InputError("hostile.rawlog: truncated MRPT archive: object 4 runs past the end");
        },
        DecodeLimits{256 * kMiB, 0, 30.0});
    EXPECT_EQ(error, "hostile.rawlog: truncated MRPT archive: object 4 runs past the end");
    expect_no_child_left();
}

}  // namespace
