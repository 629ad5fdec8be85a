// MRPT inputs: simplemaps and the three rawlog layouts, written here from a real simplemap.
#include <gtest/gtest.h>

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/serialization/CArchive.h>

#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "hostile_mrpt.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/log_reader.h"
#include "scratch_files.h"
#include "test_data.h"

namespace {

using mrpt::poses::CPose2D;
using samplemap::mrpt_adapter::parse_log;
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

// Where each top-level object of an (uncompressed) archive starts, as MRPT reads them, and
// the end of the last one.
std::vector<std::uint64_t> object_boundaries(const std::string& bytes) {
    mrpt::io::CMemoryStream memory;
    memory.assignMemoryNotOwn(bytes.data(), bytes.size());
    auto archive = mrpt::serialization::archiveFrom(memory);
    std::vector<std::uint64_t> starts{0};
    while (memory.getPosition() < bytes.size()) {
        archive.ReadObject();
        starts.push_back(memory.getPosition());
    }
    return starts;
}

// Cuts the archive every `stride` bytes and next to every object boundary. A cut between two
// objects is a shorter archive, which an object stream cannot tell from a whole one; every
// other cut is refused, naming the file and the object it breaks.
void expect_cuts_refused(const std::string& bytes, std::size_t stride) {
    ReadOptions accept;
    accept.accept_odometry = true;
    const std::vector<std::uint64_t> starts = object_boundaries(bytes);
    ASSERT_EQ(starts.back(), bytes.size());
    std::vector<std::size_t> cuts;
    for (std::size_t cut = 1; cut < bytes.size(); cut += stride)
        cuts.push_back(cut);
    for (const std::uint64_t start : starts)
        for (const std::uint64_t cut : {start - 1, start + 1})
            if (cut > 0 && cut < bytes.size()) cuts.push_back(cut);
    std::size_t refused = 0, between = 0;
    for (const std::size_t cut : cuts) {
        // The object the cut falls in: the last that starts before it.
        const auto next = std::upper_bound(starts.begin(), starts.end(), cut - 1);
        const std::size_t object = static_cast<std::size_t>(next - starts.begin());
        const std::uint64_t from = starts[object - 1];
        if (*next == cut) {  // between objects: a shorter archive, read as such
            ++between;
            EXPECT_NO_THROW(parse_log(bytes.substr(0, cut), "cut.rawlog", accept)) << cut;
            continue;
        }
        try {
            parse_log(bytes.substr(0, cut), "cut.rawlog", accept);
            ADD_FAILURE() << "a cut at byte " << cut << " of " << bytes.size() << " was accepted";
        } catch (const samplemap::InputError& e) {
            ++refused;
            // A cut inside the first object's header leaves no recognisable archive.
            if (cut < 64) continue;
            // A simplemap or rawlog object cut short of what its entries need is refused on
            // its count, before any entry is read.
            const std::string by_count = "cut.rawlog: truncated or corrupt MRPT archive: the ";
            if (object == 1 && std::string(e.what()).rfind(by_count, 0) == 0) continue;
            EXPECT_EQ(std::string(e.what()),
                      "cut.rawlog: truncated MRPT archive: object " + std::to_string(object) +
                          " (from byte " + std::to_string(from) +
                          ") runs past the end of the file (" + std::to_string(cut) + " bytes)");
        }
    }
    EXPECT_EQ(refused + between, cuts.size());
    EXPECT_GT(refused, 9 * cuts.size() / 10);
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
        const std::string bytes = samplemap::read_input_file(path);
        expect_cuts_refused(bytes, bytes.size() / 300);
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

// MRPT's demo rawlog (actions and sensory frames), uncompressed: every cut that is not between
// two objects is refused. MRPT's own stream reader ends such a log at the cut, quietly but for
// an exception dump on stderr, and the map then comes from fewer scans.
TEST(MrptLogReader, EveryCutOfAnUncompressedRawlogIsRefused) {
    const std::string path = samplemap::test::mrpt_dataset("localization_demo.rawlog");
    SAMPLEMAP_REQUIRE_FILE(path);
    expect_cuts_refused(samplemap::read_input_file(path), 17);
}

TEST(MrptLogReader, EveryCutOfAnUncompressedSimplemapIsRefused) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    const std::string bytes = samplemap::read_input_file(kMalaga);
    ASSERT_EQ(object_boundaries(bytes).size(), 2u);  // one CSimpleMap
    expect_cuts_refused(bytes, 211);
}

// Cuts of the gzipped files, the form MRPT writes, are refused by gunzip before any object.
TEST(MrptLogReader, CutsOfGzippedArchivesAreRefused) {
    for (const std::string name :
         {"localization_demo.rawlog", "malaga-cs-fac-building.simplemap.gz"}) {
        const std::string path = samplemap::test::mrpt_dataset(name);
        SAMPLEMAP_REQUIRE_FILE(path);
        std::ifstream in(path, std::ios::binary);
        const std::string gz((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
        const std::string cut_path = temp_path("cut.gz");
        for (std::size_t cut = 3; cut < gz.size(); cut += gz.size() / 97) {
            std::ofstream(cut_path, std::ios::binary) << gz.substr(0, cut);
            ReadOptions accept;
            accept.accept_odometry = true;
            try {
                read_log(cut_path, accept);
                ADD_FAILURE() << name << " cut at byte " << cut << " was accepted";
            } catch (const samplemap::InputError& e) {
                EXPECT_EQ(std::string(e.what()), cut_path + ": truncated gzip file");
            }
        }
    }
}

// Where a CSimpleMap's or CRawlog's entry count lies: after the class name and the version
// (1 byte, or 4 in files from before MRPT 0.5).
std::size_t entry_count_offset(const std::string& bytes) {
    const auto head = static_cast<unsigned char>(bytes[0]);
    if (head & 0x80) return 1 + (head & 0x7f) + 1;
    return 4 + static_cast<unsigned char>(bytes[0]) + 4;  // names are shorter than 256 bytes
}

std::uint32_t le32(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i)
        v = v << 8 | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
    return v;
}

void set_le32(std::string& bytes, std::size_t at, std::uint32_t v) {
    for (std::size_t i = 0; i < 4; ++i)
        bytes[at + i] = static_cast<char>(v >> (8 * i) & 0xff);
}

// MRPT makes room for all of a simplemap's or rawlog object's entries before it reads one, so
// a corrupt count made it allocate (and fill) gigabytes, 21 GB for a 4 KB file the fuzzer
// found. A count the rest of the file cannot hold is refused first: one just beyond what fits
// (which MRPT alone would refuse later, as a cut file, after a small allocation), then 2^32 - 1.
void expect_count_refused(std::string bytes, std::uint32_t count, const std::string& what) {
    const std::size_t at = entry_count_offset(bytes);
    ASSERT_EQ(le32(bytes, at), count) << "not the entry count";
    const std::size_t after = bytes.size() - at - 4;
    const std::uint32_t objects = what == "CSimpleMap" ? 2 : 1;
    for (const std::uint64_t claimed : {after / (4 * objects) + 1, std::uint64_t{0xffffffff}}) {
        set_le32(bytes, at, static_cast<std::uint32_t>(claimed));
        ReadOptions accept;
        accept.accept_odometry = true;
        try {
            parse_log(bytes, "count", accept);
            ADD_FAILURE() << claimed << " entries accepted";
        } catch (const samplemap::InputError& e) {
            ASSERT_EQ(std::string(e.what()),
                      "count: truncated or corrupt MRPT archive: the " + what + " claims " +
                          std::to_string(claimed) + " entries, more than the " +
                          std::to_string(after) + " bytes after its header can hold");
        }
    }
}

TEST(MrptLogReader, AnEntryCountTheFileCannotHoldIsRefused) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    expect_count_refused(samplemap::read_input_file(kMalaga), 99, "CSimpleMap");
    const std::string demo = samplemap::test::mrpt_dataset("localization_demo.simplemap.gz");
    SAMPLEMAP_REQUIRE_FILE(demo);
    expect_count_refused(samplemap::read_input_file(demo), 72, "CSimpleMap");  // MRPT 0.x file
    mrpt::obs::CRawlog rawlog;
    for (const Keyframe& k : load_keyframes(kMalaga))
        rawlog.insert(*k.frame);
    mrpt::io::CMemoryStream buffer;
    auto out = mrpt::serialization::archiveFrom(buffer);
    out << rawlog;
    const auto* data = static_cast<const char*>(buffer.getRawBufferData());
    expect_count_refused(std::string(data, data + buffer.getTotalBytesCount()), 99, "CRawlog");
}

// Trailing bytes after a simplemap's one object are refused too: the file is not what it says.
TEST(MrptLogReader, BytesAfterTheSimplemapAreRefused) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    const std::string bytes = samplemap::read_input_file(kMalaga);
    try {
        parse_log(bytes + "xyz", "long.simplemap");
        ADD_FAILURE() << "accepted";
    } catch (const samplemap::InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "long.simplemap: corrupt MRPT archive: 3 bytes follow the CSimpleMap that ends "
                  "at byte " +
                      std::to_string(bytes.size()));
    }
}

// The stored class name of the object that starts at `at` (MRPT 2's one-byte length).
std::string class_at(const std::string& bytes, std::size_t at) {
    return bytes.substr(at + 1, static_cast<unsigned char>(bytes[at]) & 0x7f);
}

// The start of the first object stored under the class name `name` (its length byte).
std::size_t object_start(const std::string& bytes, const std::string& name) {
    return bytes.find(static_cast<char>(0x80 | name.size()) + name);
}

// MRPT's deserialisers run in a child process: the one that crashes ends there, and the
// reader names the object; no child is left behind.
TEST(MrptLogReader, ACrashInMrptsDeserialiserIsAnInputError) {
    const std::string bytes =
        samplemap::test::with_null_pose_change(samplemap::test::small_rawlog());
    ReadOptions accept;
    accept.accept_odometry = true;
    try {
        parse_log(bytes, "crash.rawlog", accept);
        ADD_FAILURE() << "accepted";
    } catch (const samplemap::InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "crash.rawlog: corrupt MRPT archive: MRPT's deserialiser crashed (SIGSEGV) in "
                  "object 1 (class " +
                      class_at(bytes, 0) + ", from byte 0)");
    }
    errno = 0;
    EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);
    EXPECT_EQ(errno, ECHILD) << "a child was left";
}

// A scan size MRPT would make room for, beyond the memory budget, ends the child's decoding:
// 10^8 beams take 500 MB (ranges and validity flags) of a 256 MiB budget.
TEST(MrptLogReader, AScanBeyondTheMemoryBudgetIsAnInputError) {
    const std::string bytes =
        samplemap::test::with_scan_size(samplemap::test::small_rawlog(), 100'000'000);
    ReadOptions accept;
    accept.accept_odometry = true;
    accept.memory = samplemap::MemoryBudget::mebibytes(256);
    const std::size_t frame =
        object_start(bytes, "mrpt::obs::CSensoryFrame");  // as MRPT 2 names it
    ASSERT_NE(frame, std::string::npos);
    try {
        parse_log(bytes, "huge-scan.rawlog", accept);
        ADD_FAILURE() << "accepted";
    } catch (const samplemap::InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "huge-scan.rawlog: MRPT's deserialiser would need more memory than the budget "
                  "of 256 MiB in object 2 (class " +
                      class_at(bytes, frame) + ", from byte " + std::to_string(frame) +
                      "): a corrupt size, or raise the memory budget");
    }
    // The same scan fits a budget of 2 GiB, and the file is then refused as what it is: a
    // scan that runs past the end.
    accept.memory = samplemap::MemoryBudget::mebibytes(2048);
    try {
        parse_log(bytes, "huge-scan.rawlog", accept);
        ADD_FAILURE() << "accepted";
    } catch (const samplemap::InputError& e) {
        EXPECT_EQ(
            std::string(e.what()).rfind("huge-scan.rawlog: truncated MRPT archive: object 2", 0),
            0u)
            << e.what();
    }
}

// The child's scans are the scans: read in the child or in this process, the same numbers.
TEST(MrptLogReader, DecodingInAChildGivesTheSameLog) {
    const std::string demo = samplemap::test::mrpt_dataset("localization_demo.rawlog");
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    SAMPLEMAP_REQUIRE_FILE(demo);
    for (const std::string& path : {kMalaga, demo}) {
        ReadOptions isolated, in_process;
        isolated.accept_odometry = in_process.accept_odometry = true;
        in_process.isolate_mrpt_decoding = false;
        const samplemap::ScanLog a = read_log(path, isolated), b = read_log(path, in_process);
        EXPECT_EQ(a.source, b.source);
        EXPECT_EQ(a.format, b.format);
        EXPECT_EQ(a.warnings, b.warnings);
        ASSERT_EQ(a.scans.size(), b.scans.size());
        ASSERT_GT(a.scans.size(), 0u);
        for (std::size_t i = 0; i < a.scans.size(); ++i) {
            const samplemap::Scan &s = a.scans[i], &t = b.scans[i];
            EXPECT_EQ(s.angles, t.angles) << i;
            EXPECT_EQ(s.ranges, t.ranges) << i;
            for (const auto& [p, q] :
                 {std::pair{s.robot_pose, t.robot_pose}, std::pair{s.sensor_pose, t.sensor_pose}}) {
                EXPECT_EQ(p.x, q.x) << i;
                EXPECT_EQ(p.y, q.y) << i;
                EXPECT_EQ(p.theta, q.theta) << i;
            }
        }
    }
}

}  // namespace
