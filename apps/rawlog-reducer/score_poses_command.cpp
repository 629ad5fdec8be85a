// rawlog-reducer score-poses: a trajectory scored by the relation-based metric of Kümmerle et
// al. (2009), on a benchmark's relations or on relations taken from a corrected log's poses.
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "app_options.h"
#include "commands.h"
#include "evaluation/occupied_area.h"
#include "evaluation/relation_error.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/log_reader.h"

namespace rawlog_reducer {
namespace {

const char* const kScorePosesDescription =
    R"(Scores a trajectory (POSES, a TUM file as reduce --save-poses writes it) by the metric of
R. Kuemmerle et al., "On measuring the accuracy of SLAM algorithms" (Autonomous Robots 27(4),
2009): for each relation, the pose of one scan in the frame of another, the error between the
trajectory's relative pose and the measured one, e = d*^-1 + d; the mean, standard deviation
and largest of |e.xy| (m) and |e.theta| (degrees), and of their squares. Relation times match
the pose nearest in time within 0.1 s, as the benchmark's metricEvaluator matches them.

--relations FILE: the benchmark's relations ("t1 t2 x y z roll pitch yaw" a line; the Freiburg
SLAM evaluation publishes aces.relations). --corrected LOG --raw LOG: relations taken from a
corrected log's poses instead (between each two consecutive scans it keeps; POSES must be the
raw log's trajectory, one pose per scan, matched by position), the corrected scans found in the raw log by identical
ranges; it also compares the occupied area (--cell-size cells) of the kept scans at POSES' poses
with that at the corrected poses, measured two ways: the cells holding an end-point (as info
counts them), and the cells the counting model calls occupied, p = hits / (hits + misses) >= 0.5
(hits: beams ending in the cell, misses: beams passing through it), the threshold where a cell is
hit more often than crossed, an occupancy grid's "occupied"; 0.25 and 0.75 beside it show how
much rests on that choice. A wall drawn thicker by jittered poses gains end-point cells that the
other scans' beams cross, which the counting model calls free.)";

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
// The counting model's thresholds, the first the measure (see the description).
const std::vector<double> kOccupancyThresholds = {0.5, 0.25, 0.75};

struct ScoreFlags {
    std::string poses;
    std::string relations;
    std::string corrected;
    std::string raw;
    double max_input_mb = 2048;
    double cell_size = 0.05;
    bool json = false;
};

std::string read_file(const ScoreFlags& flags, const std::string& path) {
    return samplemap::read_input_file(path,
                                      static_cast<std::size_t>(flags.max_input_mb * (1 << 20)));
}

samplemap::ScanLog read_scans(const ScoreFlags& flags, const std::string& path) {
    samplemap::mrpt_adapter::ReadOptions options;
    options.accept_odometry = true;  // the raw log's poses play no part
    return samplemap::mrpt_adapter::parse_log(read_file(flags, path), path, options);
}

samplemap::OccupiedArea occupied_area(const samplemap::ScanLog& log, double cell_size) {
    return samplemap::occupied_area(log, cell_size, kOccupancyThresholds);
}

/// The percentage by which `area` exceeds `reference`.
double change_percent(double area, double reference) {
    return 100.0 * (area / reference - 1.0);
}

Json statistics_json(const samplemap::ErrorStatistics& s, double scale) {
    return {{"mean", s.mean * scale}, {"std", s.deviation * scale}, {"max", s.max * scale}};
}

void run_score(const ScoreFlags& flags) {
    if (flags.relations.empty() == (flags.corrected.empty() && flags.raw.empty()))
        throw UsageError("give either --relations, or --corrected and --raw");
    if (flags.corrected.empty() != flags.raw.empty())
        throw UsageError("--corrected and --raw go together");
    const std::vector<samplemap::TimedPose> trajectory =
        samplemap::parse_tum_trajectory(read_file(flags, flags.poses), flags.poses);

    std::string source;
    samplemap::RelationScore score;
    std::vector<samplemap::Pose2> estimated, measured;  // --corrected
    Json json;
    json["poses"] = flags.poses;
    // With POSES' poses, with the corrected poses.
    std::optional<std::pair<samplemap::OccupiedArea, samplemap::OccupiedArea>> areas;
    std::size_t kept = 0;
    if (!flags.relations.empty()) {
        const std::vector<samplemap::Relation> relations =
            samplemap::parse_relations(read_file(flags, flags.relations), flags.relations);
        score = samplemap::score_relations(trajectory, relations);
        source = flags.relations;
        json["relations"] = flags.relations;
    } else {
        const samplemap::ScanLog raw = read_scans(flags, flags.raw);
        samplemap::ScanLog corrected = read_scans(flags, flags.corrected);
        if (trajectory.size() != raw.scans.size())
            throw samplemap::InputError::at(
                flags.poses, "holds " + std::to_string(trajectory.size()) + " poses, but " +
                                 samplemap::printable_text(flags.raw) + " has " +
                                 std::to_string(raw.scans.size()) +
                                 " scans: not that log's trajectory");
        const std::vector<std::size_t> match =
            samplemap::match_scans_by_ranges(corrected, raw, flags.corrected);
        kept = match.size();
        // Matched by index, not time: raw logs' clocks can repeat or step back.
        for (std::size_t s = 1; s < match.size(); ++s) {
            measured.push_back(
                samplemap::compose(samplemap::inverse(corrected.scans[s - 1].robot_pose),
                                   corrected.scans[s].robot_pose));
            estimated.push_back(samplemap::compose(
                samplemap::inverse(trajectory[match[s - 1]].pose), trajectory[match[s]].pose));
        }
        if (measured.empty())
            throw samplemap::InputError::at(flags.corrected, "fewer than two scans: no relation");
        const samplemap::OccupiedArea with_corrected = occupied_area(corrected, flags.cell_size);
        for (std::size_t s = 0; s < match.size(); ++s)
            corrected.scans[s].robot_pose = trajectory[match[s]].pose;
        areas = {occupied_area(corrected, flags.cell_size), with_corrected};
        score = samplemap::score_motions(estimated, measured);
        source = "relations from the corrected poses of " + flags.corrected;
        json["relations"] = {{"corrected", flags.corrected}, {"raw", flags.raw}, {"scans", kept}};
    }
    if (score.scored == 0)
        throw samplemap::InputError::at(flags.poses,
                                        "no pose within 0.1 s of any relation's times");

    if (flags.json) {
        json["relation_count"] = score.relations;
        json["scored"] = score.scored;
        json["translation_m"] = statistics_json(score.translation, 1);
        json["translation_squared_m2"] = statistics_json(score.translation_squared, 1);
        json["rotation_deg"] = statistics_json(score.rotation, kRadToDeg);
        json["rotation_squared_deg2"] =
            statistics_json(score.rotation_squared, kRadToDeg * kRadToDeg);
        if (areas) {
            json["occupied_area_m2"] = {{"poses", areas->first.end_point_area()},
                                        {"corrected", areas->second.end_point_area()},
                                        {"cell_size_m", flags.cell_size}};
            Json counted = Json::array();
            for (std::size_t t = 0; t < kOccupancyThresholds.size(); ++t)
                counted.push_back({{"threshold", kOccupancyThresholds[t]},
                                   {"poses", areas->first.counted_area(t)},
                                   {"corrected", areas->second.counted_area(t)}});
            json["counting_model_area_m2"] = counted;
        }
        print_json(json);
        return;
    }
    std::printf("%s on %s\n", samplemap::printable_text(flags.poses).c_str(),
                samplemap::printable_text(source).c_str());
    std::printf("  relations        %zu, %zu scored (a pose within 0.1 s of both times)\n",
                score.relations, score.scored);
    const auto line = [](const char* name, const samplemap::ErrorStatistics& s, double scale,
                         const char* unit) {
        std::printf("  %-16s mean %.4f %s, std %.4f %s, max %.4f %s\n", name, s.mean * scale, unit,
                    s.deviation * scale, unit, s.max * scale, unit);
    };
    line("translation", score.translation, 1, "m");
    line("translation^2", score.translation_squared, 1, "m^2");
    line("rotation", score.rotation, kRadToDeg, "deg");
    line("rotation^2", score.rotation_squared, kRadToDeg * kRadToDeg, "deg^2");
    if (!areas) return;
    const auto area_line = [&](const char* name, double with_poses, double with_corrected) {
        std::printf(
            "    %-18s %.2f m^2 with these poses, %.2f m^2 with the corrected ones (%+.1f %%)\n",
            name, with_poses, with_corrected, change_percent(with_poses, with_corrected));
    };
    std::printf(
        "  occupied area of the %zu kept scans, %g m cells (counting p = hits / (hits + "
        "misses)):\n",
        kept, flags.cell_size);
    area_line("end-point cells", areas->first.end_point_area(), areas->second.end_point_area());
    for (std::size_t t = 0; t < kOccupancyThresholds.size(); ++t) {
        char name[32];
        std::snprintf(name, sizeof name, "counting p >= %.2f", kOccupancyThresholds[t]);
        area_line(name, areas->first.counted_area(t), areas->second.counted_area(t));
    }
}

}  // namespace

void add_score_poses_command(CLI::App& app) {
    auto flags = std::make_shared<ScoreFlags>();
    CLI::App* command = app.add_subcommand(
        "score-poses", "score a trajectory on relations (Kuemmerle et al. 2009's SLAM metric)");
    command->footer(kScorePosesDescription);
    command->add_option("POSES", flags->poses, "the trajectory, a TUM file")->required();
    command->add_option("--relations", flags->relations, "the benchmark's relations file")
        ->type_name("FILE");
    command->add_option("--corrected", flags->corrected, "a corrected log of the same scans")
        ->type_name("LOG");
    command->add_option("--raw", flags->raw, "the raw log POSES belongs to")->type_name("LOG");
    add_real(*command, "--cell-size", flags->cell_size, 0.001, 10,
             "with --corrected, the cells (m) of the occupied area");
    add_real(*command, "--max-input-mb", flags->max_input_mb, 1, 1 << 20,
             "the most MiB each input may hold, before and after decompression");
    command->add_flag("--json", flags->json, "print a JSON summary instead of text");
    command->callback([flags] { run_score(*flags); });
}

}  // namespace rawlog_reducer
