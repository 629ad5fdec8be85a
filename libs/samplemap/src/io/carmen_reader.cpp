#include "samplemap/io/carmen_reader.h"

#include "io/carmen_pose_source.h"
#include "io/log_format.h"
#include "io/number_text.h"
#include "io/scan_checks.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "samplemap/io/file_reader.h"
#include "samplemap/io/input_error.h"

namespace samplemap {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxBeams = 1 << 16;  // far above any real scanner; guards garbage counts

// Which laser a line belongs to: the no-return threshold is tracked per laser.
enum Laser { kFront = 0, kRear = 1, kLaserCount = 2 };

class LineParser {
  public:
    LineParser(std::string_view line, const std::string& source, std::size_t line_number)
        : line_(line), source_(source), line_number_(line_number) {}

    std::string_view word() {
        skip_blanks();
        const std::size_t start = pos_;
        while (pos_ < line_.size() && !is_blank(line_[pos_]))
            ++pos_;
        return line_.substr(start, pos_ - start);
    }

    bool at_end() {
        skip_blanks();
        return pos_ >= line_.size();
    }

    /// The next field as a finite number; `what` names it in the error.
    double number(const char* what) {
        const std::string_view w = last_ = word();
        if (w.empty()) fail(std::string("too few numbers: missing ") + what);
        const auto value = parse_number(w);
        if (!value) fail(std::string("bad ") + what + " " + quoted_excerpt(w));
        if (!std::isfinite(*value))
            fail(std::string("non-finite ") + what + " " + quoted_excerpt(w));
        return *value;
    }

    std::size_t count(const char* what) {
        const double value = number(what);
        if (value < 0 || value != std::floor(value) || value > kMaxBeams)
            fail(std::string("bad ") + what + " " + quoted_excerpt(last_));
        return static_cast<std::size_t>(value);
    }

    double range() {
        const double r = number("range");
        if (r < 0) fail("negative range " + quoted_excerpt(last_));
        return r;
    }

    [[noreturn]] void fail(const std::string& what) const {
        throw InputError::at(source_, line_number_, what);
    }

  private:
    static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
    void skip_blanks() {
        while (pos_ < line_.size() && is_blank(line_[pos_]))
            ++pos_;
    }

    std::string_view line_;
    const std::string& source_;
    std::size_t line_number_;
    std::size_t pos_ = 0;
    std::string_view last_;  // the field read last, quoted in errors
};

Pose2 read_pose(LineParser& p) {
    Pose2 pose;
    pose.x = p.number("x");
    pose.y = p.number("y");
    pose.theta = p.number("theta");
    return pose;
}

// The ipc_timestamp, when the line goes on to state one.
std::optional<double> read_time(LineParser& p) {
    if (p.at_end()) return std::nullopt;
    return p.number("timestamp");
}

// FLASER n r1..rn x y θ odom_x odom_y odom_θ [timestamp host logger_timestamp].
// The first pose is the laser's own pose (corrected, or odometry: classify_carmen_poses), so
// the sensor offset is the identity.
Scan parse_old_laser(LineParser& p) {
    Scan scan;
    const std::size_t n = p.count("number of readings");
    scan.ranges.resize(n);
    for (double& r : scan.ranges)
        r = p.range();
    scan.robot_pose = read_pose(p);
    scan.odometry = read_pose(p);
    scan.time = read_time(p);
    scan.angles = carmen_laser_angles(n, kPi);  // FLASER/RLASER carry no angles: 180°
    return scan;
}

// ROBOTLASER1 type start_angle fov resolution max_range accuracy remission_mode
//             n r1..rn m rem1..remm laser_x laser_y laser_θ robot_x robot_y robot_θ …
Scan parse_robot_laser(LineParser& p) {
    Scan scan;
    p.number("laser type");
    const double start_angle = p.number("start angle");
    p.number("field of view");
    const double resolution = p.number("angular resolution");
    const double max_range = p.number("maximum range");
    p.number("accuracy");
    p.number("remission mode");
    const std::size_t n = p.count("number of readings");
    scan.ranges.resize(n);
    scan.angles.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double r = p.range();
        scan.ranges[i] = (max_range > 0 && r >= max_range) ? Scan::kNoReturn : r;
        scan.angles[i] = start_angle + resolution * static_cast<double>(i);
    }
    const std::size_t remissions = p.count("number of remissions");
    for (std::size_t i = 0; i < remissions; ++i)
        p.number("remission");
    const Pose2 laser = read_pose(p);
    scan.robot_pose = read_pose(p);
    scan.sensor_pose = compose(inverse(scan.robot_pose), laser);
    scan.odometry = scan.robot_pose;  // the robot's pose as the line states it
    if (!p.at_end()) {
        for (const char* what : {"translational velocity", "rotational velocity",
                                 "forward safety distance", "side safety distance", "turn axis"})
            p.number(what);
        scan.time = read_time(p);
    }
    return scan;
}

// Without a PARAM, a log's "no return" is a repeated maximal reading (81.83, 50.0 m …);
// near-equal values within `tolerance` of it are the same sentinel written with other digits.
// Returns the sentinel, 0 when there is none.
double mark_sentinel(std::vector<Scan>& scans, const std::vector<Laser>& lasers, Laser laser,
                     double tolerance) {
    double maximum = -1.0;
    std::size_t times = 0;
    for (std::size_t s = 0; s < scans.size(); ++s) {
        if (lasers[s] != laser) continue;
        for (double r : scans[s].ranges) {
            if (is_no_return(r)) continue;
            if (r > maximum) {
                maximum = r;
                times = 1;
            } else if (r == maximum) {
                ++times;
            }
        }
    }
    if (times < 2) return 0.0;
    const double threshold = maximum * (1.0 - tolerance);
    for (std::size_t s = 0; s < scans.size(); ++s)
        if (lasers[s] == laser)
            for (double& r : scans[s].ranges)
                if (r >= threshold) r = Scan::kNoReturn;
    return maximum;
}

}  // namespace

std::vector<double> carmen_laser_angles(std::size_t n, double field_of_view) {
    const double step =
        field_of_view / static_cast<double>(n % 2 == 0 ? n : std::max<std::size_t>(n - 1, 1));
    std::vector<double> angles(n);
    for (std::size_t i = 0; i < n; ++i)
        angles[i] = -field_of_view / 2 + step * static_cast<double>(i);
    return angles;
}

ScanLog parse_carmen(std::string_view text, const std::string& source,
                     const CarmenOptions& options) {
    text = without_utf8_bom(text);  // line and column numbers stay the editor's
    ScanLog log;
    log.source = source;
    log.format = "carmen";
    std::vector<Laser> lasers;                     // which laser each scan came from
    double max_reading[kLaserCount] = {0.0, 0.0};  // from PARAM; 0 = not given
    CarmenMessages messages;

    std::size_t line_number = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        // Lines end in LF, CR LF or (old Mac files) CR alone.
        std::size_t end = text.find_first_of("\r\n", pos);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        if (end < text.size() && text[end] == '\r' && pos < text.size() && text[pos] == '\n') ++pos;
        ++line_number;

        LineParser p(line, source, line_number);
        const std::string_view message = p.word();
        if (message == "FLASER" || message == "RLASER" || message == "ROBOTLASER1") {
            const bool old_style = message != "ROBOTLASER1";
            log.scans.push_back(old_style ? parse_old_laser(p) : parse_robot_laser(p));
            // ROBOTLASER1 carries its own maximum range.
            lasers.push_back(!old_style ? kLaserCount : message == "FLASER" ? kFront : kRear);
            if (const std::string problem = scan_problem(log.scans.back()); !problem.empty())
                p.fail(problem);
        } else if (message == "PARAM") {
            const std::string_view name = p.word();
            if (name == "robot_front_laser_max") max_reading[kFront] = p.number("parameter value");
            if (name == "robot_rear_laser_max") max_reading[kRear] = p.number("parameter value");
        } else if (message == "ODOM") {
            ++messages.odom_lines;
        } else if (message == "NEFF") {
            ++messages.neff_lines;
        }
    }
    if (log.scans.empty())
        throw InputError::at(source, "no laser scans (no FLASER, RLASER or ROBOTLASER1 line)");

    double no_return[kLaserCount] = {0.0, 0.0};
    for (Laser laser : {kFront, kRear}) {
        if (max_reading[laser] > 0) {
            for (std::size_t s = 0; s < log.scans.size(); ++s)
                if (lasers[s] == laser)
                    for (double& r : log.scans[s].ranges)
                        if (r >= max_reading[laser]) r = Scan::kNoReturn;
            no_return[laser] = max_reading[laser];
        } else {
            no_return[laser] = mark_sentinel(log.scans, lasers, laser, options.sentinel_tolerance);
        }
    }
    // What a log whose every reading is a no-return is told by (its first laser's sentinel).
    if (lasers.front() != kLaserCount) log.no_return_range = no_return[lasers.front()];
    classify_carmen_poses(log, messages);
    return log;
}

ScanLog read_carmen(const std::string& path, const CarmenOptions& options) {
    return parse_carmen(read_input_file(path), path, options);
}

}  // namespace samplemap
