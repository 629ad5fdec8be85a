#include "samplemap/mrpt/log_reader.h"

#include <mrpt/io/CStream.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/CSerializable.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <new>
#include <stdexcept>
#include <utility>

#include "io/log_format.h"
#include "io/scan_checks.h"
#include "mrpt/isolated_decoding.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/scan_conversion.h"

namespace samplemap::mrpt_adapter {
namespace {

using mrpt::obs::CObservation2DRangeScan;

constexpr double kPi = 3.14159265358979323846;

// Converts the scans of one file, applying ReadOptions::aperture and counting those that look
// like carmen2simplemap's import of 180° FLASER scans.
class ScanCollector {
  public:
    ScanCollector(ScanLog& log, const ReadOptions& options) : log_(log), options_(options) {}

    void add(const CObservation2DRangeScan& observation, const Pose2& robot) {
        if (options_.aperture) {
            // The file's scans came from CARMEN (or were written as if): lay the beams out as
            // CARMEN does, so that the file reads as the CARMEN log it came from.
            Scan scan = to_scan(observation, robot);
            scan.angles = carmen_laser_angles(scan.angles.size(), *options_.aperture);
            if (!observation.rightToLeft)
                for (double& a : scan.angles)
                    a = -a;
            log_.scans.push_back(std::move(scan));
            return;
        }
        if (observation.getScanSize() == 180 && std::abs(observation.aperture - kPi / 2) < 1e-4)
            ++carmen_imports_;
        log_.scans.push_back(to_scan(observation, robot));
    }
    void add_scans_of(const mrpt::obs::CSensoryFrame& frame, const Pose2& robot) {
        for (const auto& observation : frame)
            if (const auto scan = std::dynamic_pointer_cast<CObservation2DRangeScan>(observation))
                add(*scan, robot);
    }
    // Adds the warning, if any, to the log.
    void finish() const {
        if (carmen_imports_ == 0) return;
        log_.warnings.push_back(
            log_.source + ": " + std::to_string(carmen_imports_) + " of " +
            std::to_string(log_.scans.size()) +
            " scans have 180 beams over a 90 degree aperture, as MRPT's carmen2simplemap "
            "writes 180 degree CARMEN FLASER scans (it assumes 0.5 degree steps), which folds "
            "the map; read the CARMEN log itself, or correct the aperture (--fix-aperture 180)");
    }

  private:
    ScanLog& log_;
    const ReadOptions& options_;
    std::size_t carmen_imports_ = 0;
};

// Rawlogs place scans by dead reckoning: actions add odometry increments (action/frame
// layouts), CObservationOdometry gives the odometry pose (observation-only layout).
class OdometryTrack {
  public:
    explicit OdometryTrack(ScanCollector& scans) : scans_(scans) {}

    void on_action(const mrpt::obs::CActionCollection& actions) {
        if (const auto motion = actions.getBestMovementEstimation()) {
            const mrpt::poses::CPose2D step = motion->poseChange->getMeanVal();
            pose_ = compose(pose_, {step.x(), step.y(), step.phi()});
        }
    }
    void on_frame(const mrpt::obs::CSensoryFrame& frame) { scans_.add_scans_of(frame, pose_); }
    void on_observation(const mrpt::obs::CObservation::Ptr& observation) {
        if (const auto odometry =
                std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(observation))
            pose_ = {odometry->odometry.x(), odometry->odometry.y(), odometry->odometry.phi()};
        else if (const auto scan = std::dynamic_pointer_cast<CObservation2DRangeScan>(observation))
            scans_.add(*scan, pose_);
    }

  private:
    ScanCollector& scans_;
    Pose2 pose_;
};

// MRPT exceptions nest every enclosing object's message and a stack trace; the user gets the
// innermost message, on one line, with bytes of a corrupt file made printable.
std::string innermost_message(const std::string& text) {
    const std::size_t at = text.rfind("Message:");
    if (at == std::string::npos) return text.substr(0, text.find('\n'));
    const std::size_t start = text.find_first_not_of(' ', at + 8);
    if (start == std::string::npos) return {};
    std::string line = text.substr(start, text.find('\n', start) - start);
    for (char& c : line)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
    return line;
}

// The file's bytes as an MRPT stream whose reads are all or nothing. MRPT's archive fails
// only a read that returns no byte at all, so a read cut short by the end of a truncated file
// would leave the rest of a number unset, and a size read that way can ask for gigabytes;
// here such a read returns nothing, which the archive reports as an exception.
class WholeReads : public mrpt::io::CStream {
  public:
    explicit WholeReads(const std::string& bytes) : bytes_(bytes) {}

    std::size_t Read(void* buffer, std::size_t count) override {
        if (count > bytes_.size() - position_) {
            cut_short_ = true;
            return 0;
        }
        std::memcpy(buffer, bytes_.data() + position_, count);
        position_ += count;
        return count;
    }
    std::size_t Write(const void*, std::size_t) override { return 0; }
    std::uint64_t Seek(std::int64_t offset, TSeekOrigin origin) override {
        const std::int64_t base = origin == sFromBeginning ? 0
                                  : origin == sFromCurrent
                                      ? static_cast<std::int64_t>(position_)
                                      : static_cast<std::int64_t>(bytes_.size());
        position_ = static_cast<std::size_t>(
            std::clamp<std::int64_t>(base + offset, 0, static_cast<std::int64_t>(bytes_.size())));
        return position_;
    }
    std::uint64_t getTotalBytesCount() const override { return bytes_.size(); }
    std::uint64_t getPosition() const override { return position_; }
    /// A read asked for more bytes than were left.
    bool cut_short() const { return cut_short_; }

  private:
    const std::string& bytes_;
    std::size_t position_ = 0;
    bool cut_short_ = false;
};

// The archive's top-level objects read one at a time, so that the whole file is accounted for:
// MRPT's own rawlog readers (CRawlog::getActionObservationPairOrObservation and friends) end
// the log quietly at the first object they cannot read, after dumping the exception on
// stderr, which takes a cut file for a shorter log.
class ObjectReader {
  public:
    ObjectReader(const std::string& bytes, const std::string& path, DecodeProgress& progress)
        : bytes_(bytes), path_(path), stream_(bytes), progress_(progress) {}

    bool at_end() const { return stream_.getPosition() >= stream_.getTotalBytesCount(); }

    mrpt::serialization::CSerializable::Ptr next() {
        mrpt::serialization::CSerializable::Ptr object;
        read([&] { archive_ >> object; });
        return object;
    }
    /// Reads the next object into `object`, which must be of the stored class.
    template <class T>
    void next_into(T& object) {
        read([&] { archive_ >> object; });
    }

    /// The file holds nothing after the objects read so far.
    void expect_end(const char* what) const {
        if (at_end()) return;
        throw InputError::at(
            path_, "corrupt MRPT archive: " +
                       std::to_string(stream_.getTotalBytesCount() - stream_.getPosition()) +
                       " bytes follow the " + what + " that ends at byte " +
                       std::to_string(stream_.getPosition()));
    }

  private:
    // The stored class name at `at`: its length (one byte with the high bit set, or four
    // before MRPT 0.5), then its characters.
    std::string class_at(std::uint64_t at) const {
        if (at >= bytes_.size()) return "?";
        const auto first = static_cast<unsigned char>(bytes_[at]);
        std::uint64_t length = first & 0x7f, start = at + 1;
        if (!(first & 0x80)) {
            if (bytes_.size() - at < 4) return "?";
            std::uint32_t stored = 0;
            std::memcpy(&stored, bytes_.data() + at, 4);
            length = stored;
            start = at + 4;
        }
        return printable_excerpt(std::string_view(bytes_).substr(
            start, std::min<std::uint64_t>(length, bytes_.size() - start)));
    }

    // Reads one object, telling `progress_` which, so that a child killed while MRPT reads it
    // can name it; MRPT's failures become InputError here, but bad_alloc, which depends on
    // the memory allowed, goes to the caller.
    template <class F>
    void read(F&& read_one) {
        const std::uint64_t from = stream_.getPosition();
        const std::string name = class_at(from);
        progress_.object = objects_ + 1;
        progress_.from_byte = from;
        std::snprintf(progress_.class_name, sizeof progress_.class_name, "%s", name.c_str());
        const std::string where =
            "object " + std::to_string(objects_ + 1) + " (from byte " + std::to_string(from) + ")";
        try {
            read_one();
        } catch (const std::bad_alloc&) {
            throw;
        } catch (const std::exception& e) {
            // A cut file leaves its last object reading past the end of the data.
            if (stream_.cut_short())
                throw InputError::at(
                    path_, "truncated MRPT archive: " + where + " runs past the end of the file (" +
                               std::to_string(stream_.getTotalBytesCount()) + " bytes)");
            throw InputError::at(
                path_, "corrupt MRPT archive: " + where + ": " + innermost_message(e.what()));
        }
        ++objects_;
    }

    const std::string& bytes_;
    std::string path_;
    WholeReads stream_;
    DecodeProgress& progress_;
    mrpt::serialization::CArchiveStreamBase<WholeReads> archive_{stream_};
    std::size_t objects_ = 0;
};

// A CSimpleMap or CRawlog object starts with its number of entries, after the object's header
// (the class name, then its version: 1 byte, or 4 before MRPT 0.5), and MRPT makes room for
// that many before it reads one: a corrupt count would ask for gigabytes. Every entry holds at
// least `objects_per_entry` stored objects of at least 4 bytes each (name length, name,
// version, end mark), so a count that the rest of the file cannot hold is refused first.
void check_entry_count(const std::string& bytes, const std::string& path, const char* what,
                       std::uint64_t objects_per_entry) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(bytes[i]); };
    const auto le32 = [&](std::size_t at) {
        return std::uint64_t{byte(at)} | std::uint64_t{byte(at + 1)} << 8 |
               std::uint64_t{byte(at + 2)} << 16 | std::uint64_t{byte(at + 3)} << 24;
    };
    if (bytes.size() < 4) return;
    const bool compact = byte(0) & 0x80;
    const std::uint64_t name = compact ? byte(0) & 0x7f : le32(0);
    const std::uint64_t at = compact ? 1 + name + 1 : 4 + name + 4;
    if (bytes.size() < at + 4) return;  // MRPT reports the cut
    const std::uint64_t entries = le32(at);
    const std::uint64_t room = (bytes.size() - at - 4) / (4 * objects_per_entry);
    if (entries > room)
        throw InputError::at(
            path, "truncated or corrupt MRPT archive: the " + std::string(what) + " claims " +
                      std::to_string(entries) + " entries, more than the " +
                      std::to_string(bytes.size() - at - 4) + " bytes after its header can hold");
}

void read_simplemap(ObjectReader& reader, ScanCollector& scans) {
    mrpt::maps::CSimpleMap simplemap;
    reader.next_into(simplemap);
    reader.expect_end("CSimpleMap");
    for (std::size_t i = 0; i < simplemap.size(); ++i) {
        const auto [pose, frame] = simplemap.get(i);
        if (!pose || !frame) continue;
        scans.add_scans_of(*frame, to_pose2(pose->getMeanVal()));
    }
}

void read_rawlog_object(ObjectReader& reader, ScanCollector& scans) {
    mrpt::obs::CRawlog rawlog;
    reader.next_into(rawlog);
    reader.expect_end("CRawlog");
    OdometryTrack track(scans);
    for (std::size_t i = 0; i < rawlog.size(); ++i) {
        switch (rawlog.getType(i)) {
            case mrpt::obs::CRawlog::etActionCollection:
                track.on_action(*rawlog.getAsAction(i));
                break;
            case mrpt::obs::CRawlog::etSensoryFrame:
                track.on_frame(*rawlog.getAsObservations(i));
                break;
            case mrpt::obs::CRawlog::etObservation:
                track.on_observation(rawlog.getAsObservation(i));
                break;
            default:
                break;
        }
    }
}

// The two stream layouts, read alike: actions move the odometry, sensory frames and
// observations are taken in file order, other objects are skipped (as MRPT does).
void read_rawlog_stream(ObjectReader& reader, ScanCollector& scans) {
    OdometryTrack track(scans);
    while (!reader.at_end()) {
        const auto object = reader.next();
        if (const auto actions = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(object))
            track.on_action(*actions);
        else if (const auto frame = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(object))
            track.on_frame(*frame);
        else if (const auto observation =
                     std::dynamic_pointer_cast<mrpt::obs::CObservation>(object))
            track.on_observation(observation);
    }
}

ScanLog read_mrpt(const std::string& bytes, const std::string& qualified_class,
                  const std::string& path, const ReadOptions& options) {
    if (options.aperture && !(*options.aperture > 0.0 && *options.aperture <= 2.0 * kPi))
        throw std::invalid_argument("ReadOptions::aperture must lie in (0, 2 pi]");
    // MRPT 2 writes "mrpt::maps::CSimpleMap", older versions "CSimpleMap", and older still
    // "CSensFrameProbSequence".
    const std::string first_class = qualified_class.substr(qualified_class.rfind(':') + 1);
    const bool simplemap = first_class == "CSimpleMap" || first_class == "CSensFrameProbSequence";
    if (simplemap) check_entry_count(bytes, path, "CSimpleMap", 2);  // a pose and a frame each
    if (first_class == "CRawlog") check_entry_count(bytes, path, "CRawlog", 1);
    // Where MRPT's deserialisers run: in the child when isolated.
    const auto decode = [&](DecodeProgress& progress) {
        ScanLog log;
        log.source = path;
        log.format = simplemap ? "mrpt-simplemap" : "mrpt-rawlog";
        ObjectReader reader(bytes, path, progress);
        ScanCollector scans(log, options);
        try {
            if (simplemap)
                read_simplemap(reader, scans);
            else if (first_class == "CRawlog")
                read_rawlog_object(reader, scans);
            else
                read_rawlog_stream(reader, scans);
        } catch (const InputError&) {
            throw;
        } catch (const std::bad_alloc&) {
            throw;
        } catch (const std::exception& e) {
            // Objects that deserialised but cannot be used (e.g. an action MRPT cannot
            // evaluate).
            throw InputError::at(path, "corrupt MRPT archive: " + innermost_message(e.what()));
        }
        scans.finish();
        return log;
    };
    ScanLog log;
    if (options.isolate_mrpt_decoding) {
        // A legitimate file needs a few times its size, held by MRPT's objects, our scans and
        // their copy sent back (a beam: 5 bytes stored, 16 in a Scan): 16 times and 64 MiB
        // for the runtime. A minute, and a second per MiB: MRPT decodes tens of MiB a second.
        const DecodeLimits limits{options.memory.bytes,
                                  (std::uint64_t{64} << 20) + 16 * bytes.size(),
                                  60.0 + static_cast<double>(bytes.size() >> 20)};
        log = decode_in_child(decode, limits, path);
    } else {
        DecodeProgress progress;
        try {
            log = decode(progress);
        } catch (const std::bad_alloc&) {
            throw InputError::at(path,
                                 "corrupt MRPT archive: MRPT's deserialiser ran out of memory " +
                                     decoding_position(progress));
        }
    }
    if (log.scans.empty())
        throw InputError::at(path,
                             "no 2-D laser scans (CObservation2DRangeScan) in this " + log.format);
    check_scans(log);
    if (!simplemap) {
        log.poses_are_odometry = true;
        log.pose_evidence = "rawlog poses come from odometry only";
        for (Scan& scan : log.scans)
            scan.odometry = scan.robot_pose;
    }
    require_aligned(log, options.accept_odometry);
    return log;
}

}  // namespace

ScanLog read_log(const std::string& path, const ReadOptions& options) {
    return parse_log(read_input_file(path, options.max_input_bytes), path, options);
}

ScanLog parse_log(const std::string& bytes, const std::string& path, const ReadOptions& options) {
    const DetectedFormat detected = detect_format(bytes);
    if (detected.format == LogFormat::MrptArchive)
        return read_mrpt(bytes, detected.first_class, path, options);
    ScanLog log = samplemap::parse_log(bytes, path, options);  // CARMEN, or the core's refusal
    if (options.aperture)
        log.warnings.push_back(path +
                               ": a CARMEN log states its own field of view; the "
                               "aperture given (--fix-aperture) applies to MRPT files only");
    return log;
}

}  // namespace samplemap::mrpt_adapter
