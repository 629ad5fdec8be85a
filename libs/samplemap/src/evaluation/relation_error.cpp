#include "evaluation/relation_error.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "geometry/angle.h"
#include "io/number_text.h"
#include "io/scan_checks.h"
#include "samplemap/io/input_error.h"

namespace samplemap {
namespace {

/// The lines of `text` that hold data, each as its fields and its line number (from 1).
struct Line {
    std::size_t number = 0;
    std::vector<std::string_view> fields;
};

std::vector<Line> data_lines(std::string_view text) {
    std::vector<Line> lines;
    std::size_t number = 0;
    while (!text.empty()) {
        ++number;
        const std::size_t end = std::min(text.find('\n'), text.size());
        std::string_view line = text.substr(0, end);
        text.remove_prefix(std::min(end + 1, text.size()));
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        Line parsed{number, {}};
        std::size_t at = 0;
        while (at < line.size()) {
            while (at < line.size() && (line[at] == ' ' || line[at] == '\t'))
                ++at;
            const std::size_t start = at;
            while (at < line.size() && line[at] != ' ' && line[at] != '\t')
                ++at;
            if (at > start) parsed.fields.push_back(line.substr(start, at - start));
        }
        if (parsed.fields.empty() || parsed.fields[0][0] == '#') continue;
        lines.push_back(std::move(parsed));
    }
    return lines;
}

/// The fields of `line` as finite numbers, exactly `count` of them.
std::vector<double> numbers(const Line& line, std::size_t count, const std::string& source,
                            const char* layout) {
    if (line.fields.size() != count)
        throw InputError::at(source, line.number,
                             "expected " + std::to_string(count) + " numbers (" + layout +
                                 "), got " + std::to_string(line.fields.size()) + " fields");
    std::vector<double> values;
    for (const std::string_view field : line.fields) {
        const std::optional<double> v = parse_number(field);
        if (!v) throw InputError::at(source, line.number, "not a number: " + quoted_excerpt(field));
        if (!std::isfinite(*v))
            throw InputError::at(source, line.number,
                                 "not a finite number: " + quoted_excerpt(field));
        values.push_back(*v);
    }
    return values;
}

void check_position(double x, double y, const Line& line, const std::string& source) {
    if (std::abs(x) > kMaxCoordinate || std::abs(y) > kMaxCoordinate)
        throw InputError::at(source, line.number,
                             "position beyond " + round_trip_decimal(kMaxCoordinate) + " m");
}

ErrorStatistics statistics(const std::vector<double>& values) {
    ErrorStatistics s;
    if (values.empty()) return s;
    double sum = 0.0;
    for (const double v : values)
        sum += v;
    s.mean = sum / static_cast<double>(values.size());
    double squares = 0.0;
    for (const double v : values)
        squares += (v - s.mean) * (v - s.mean);
    s.deviation = std::sqrt(squares / static_cast<double>(values.size()));
    s.max = *std::max_element(values.begin(), values.end());
    return s;
}

}  // namespace

std::vector<Relation> parse_relations(std::string_view text, const std::string& source) {
    std::vector<Relation> relations;
    for (const Line& line : data_lines(text)) {
        const std::vector<double> v = numbers(line, 8, source, "t1 t2 x y z roll pitch yaw");
        if (v[4] != 0.0 || v[5] != 0.0 || v[6] != 0.0)
            throw InputError::at(source, line.number,
                                 "not a planar relation: z, roll and pitch must be 0");
        check_position(v[2], v[3], line, source);
        if (std::abs(v[7]) > kMaxAngle)
            throw InputError::at(source, line.number,
                                 "yaw beyond " + round_trip_decimal(kMaxAngle) + " rad");
        relations.push_back({v[0], v[1], {v[2], v[3], v[7]}});
    }
    if (relations.empty()) throw InputError::at(source, "no relations");
    return relations;
}

std::string relations_text(const std::vector<Relation>& relations) {
    std::string out;
    for (const Relation& r : relations) {
        for (const double v : {r.time1, r.time2, r.motion.x, r.motion.y, 0.0, 0.0, 0.0})
            out += round_trip_decimal(v) + ' ';
        out += round_trip_decimal(r.motion.theta) + '\n';
    }
    return out;
}

std::vector<TimedPose> parse_tum_trajectory(std::string_view text, const std::string& source) {
    std::vector<TimedPose> trajectory;
    for (const Line& line : data_lines(text)) {
        const std::vector<double> v = numbers(line, 8, source, "timestamp x y z qx qy qz qw");
        const double norm = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
        if (std::abs(norm - 1.0) > 1e-6)
            throw InputError::at(source, line.number, "the quaternion is not of unit length");
        if (std::abs(v[3]) > 1e-9 || std::abs(v[4]) > 1e-9 || std::abs(v[5]) > 1e-9)
            throw InputError::at(source, line.number, "not a planar pose: z, qx and qy must be 0");
        check_position(v[1], v[2], line, source);
        trajectory.push_back({v[0], {v[1], v[2], 2 * std::atan2(v[6], v[7])}});
    }
    if (trajectory.empty()) throw InputError::at(source, "no poses");
    return trajectory;
}

RelationScore score_motions(const std::vector<Pose2>& estimated,
                            const std::vector<Pose2>& measured) {
    RelationScore score;
    score.relations = score.scored = estimated.size();
    std::vector<double> translation, translation_squared, rotation, rotation_squared;
    for (std::size_t r = 0; r < estimated.size(); ++r) {
        const Pose2 e = compose(inverse(measured[r]), estimated[r]);
        const double t = std::hypot(e.x, e.y), q = std::abs(wrap_angle(e.theta));
        translation.push_back(t);
        translation_squared.push_back(t * t);
        rotation.push_back(q);
        rotation_squared.push_back(q * q);
    }
    score.translation = statistics(translation);
    score.translation_squared = statistics(translation_squared);
    score.rotation = statistics(rotation);
    score.rotation_squared = statistics(rotation_squared);
    return score;
}

RelationScore score_relations(const std::vector<TimedPose>& trajectory,
                              const std::vector<Relation>& relations, double tolerance) {
    std::vector<TimedPose> by_time = trajectory;
    std::stable_sort(by_time.begin(), by_time.end(),
                     [](const TimedPose& a, const TimedPose& b) { return a.time < b.time; });
    // The pose nearest `time` (the earlier on a tie), if within the tolerance.
    const auto pose_at = [&](double time) -> const Pose2* {
        const auto after =
            std::lower_bound(by_time.begin(), by_time.end(), time,
                             [](const TimedPose& p, double t) { return p.time < t; });
        const TimedPose* best = nullptr;
        if (after != by_time.end()) best = &*after;
        if (after != by_time.begin() &&
            (!best || time - std::prev(after)->time <= best->time - time))
            best = &*std::prev(after);
        return best && std::abs(best->time - time) <= tolerance ? &best->pose : nullptr;
    };
    std::vector<Pose2> estimated, measured;
    for (const Relation& r : relations) {
        const Pose2* a = pose_at(r.time1);
        const Pose2* b = pose_at(r.time2);
        if (!a || !b) continue;
        estimated.push_back(compose(inverse(*a), *b));
        measured.push_back(r.motion);
    }
    RelationScore score = score_motions(estimated, measured);
    score.relations = relations.size();
    return score;
}

std::vector<std::size_t> match_scans_by_ranges(const ScanLog& subset, const ScanLog& log,
                                               const std::string& subset_source) {
    std::map<std::vector<double>, std::vector<std::size_t>> by_ranges;
    for (std::size_t k = 0; k < log.scans.size(); ++k)
        by_ranges[log.scans[k].ranges].push_back(k);
    std::vector<std::size_t> matched;
    for (std::size_t s = 0; s < subset.scans.size(); ++s) {
        const auto it = by_ranges.find(subset.scans[s].ranges);
        const std::size_t after = matched.empty() ? 0 : matched.back() + 1;
        const std::vector<std::size_t>* candidates = it == by_ranges.end() ? nullptr : &it->second;
        const auto next = candidates
                              ? std::lower_bound(candidates->begin(), candidates->end(), after)
                              : std::vector<std::size_t>::const_iterator{};
        if (!candidates || next == candidates->end())
            throw InputError::at(subset_source, "scan " + std::to_string(s + 1) + " of " +
                                                    std::to_string(subset.scans.size()) +
                                                    " has no scan with the same ranges in " +
                                                    printable_text(log.source) +
                                                    " after the previous one's");
        matched.push_back(*next);
    }
    return matched;
}

}  // namespace samplemap
