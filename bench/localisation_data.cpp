// Writes the inputs of bench/localisation_experiment from an aligned log: the map data, a rawlog
// to localise with MRPT's pf-localization, its ground truth and dead reckoning.
//
// Usage: localisation_data LOG OUT_DIR [--raw RAW_LOG] [--seed N] [--alpha A1,A2,A3,A4]
//                          [--motion MIN_XY,A1,A2,MIN_PHI_DEG,A3,A4] [--max-range M]
//
// Hold-out: scans are numbered in log order from 0. The even ones build the maps, the odd ones
// are localised, so no scan is ever matched against itself; the map still covers every place
// the robot passes, from the scans taken just before and after.
//
// Odometry: with --raw, the robot's own. RAW_LOG is the log as recorded (e.g. a Radish .clf),
// of which LOG's scans are a subset; each scan of LOG is found there by its ranges and takes the
// odometry pose the raw log records for it (localisation/raw_odometry.h), and a localised step is
// the raw odometry between two consecutive localised scans, in the frame of the earlier one.
// Without --raw, the odometry is simulated from the corrected poses: the true step with the noise
// of the library's localisation/odometry_noise.h, --alpha (default 0.05,0.035,0.08,0.01) and
// t_min = 5 cm, drawn from std::mt19937_64 seeded with --seed (default 0).
//
// Beams become MRPT beams only where they are samples (0 < d <= --max-range, 10 m as
// everywhere in samplemap); the others, no-returns included, are marked invalid. So a map built
// from every map scan holds exactly the samples of the even scans, and the localised scans see
// the same range window.
//
// Files written to OUT_DIR:
//   map.simplemap       the even scans at their corrected poses, in MRPT's scan layout
//                       (CObservation2DRangeScan::getScanAngle), for points maps.
//   map-grid.simplemap  the same scans laid out for COccupancyGridMap2D: MRPT 2.5's grid
//                       insertion steps its rays by aperture/N where getScanAngle steps by
//                       aperture/(N-1), which would turn the last of 180 beams by 1° (17 cm at
//                       10 m). Here aperture = N·step, so the grid's rays hit the true end-points.
//   localise.rawlog     action/observation pairs, one per odd scan (write_odometry_rawlog): a
//                       CActionRobotMovement2D from the odometry step (the first is zero, as
//                       pf-localization skips its first entry), then a CSensoryFrame with the
//                       scan. Entry k is stamped kTime0 + k·kTimeStep.
//   ground_truth.txt    "time x y phi" per entry: the corrected pose, in the format
//                       pf-localization's ground_truth_path_file reads (fractional times, so it
//                       looks them up by time; MRPT 2.5 never advances the entry index it would
//                       otherwise use).
//   odometry.txt        "time x y phi": the odometry steps integrated from the true first pose.
//   steps.txt           "dx dy dphi odo_dx odo_dy odo_dphi" per step 1 ...: the true step (from
//                       the corrected poses) and the odometry's, each in the frame of the earlier
//                       pose, so that the odometry's error can be set against the motion model.
//   summary.txt         "key value" lines: counts, the first pose, the odometry, the motion model.
//
// The particle filter samples its motion from the Gaussian model stored with each action
// (--motion, default filter_motion below). MRPT's Thrun model cannot be used there:
// pf-localization's standard proposal draws from its particle set as if the weights were
// normalised, so every particle gets the set's first sample.
#include <mrpt/core/bits_math.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "localisation/odometry_noise.h"
#include "localisation/raw_odometry.h"
#include "localisation_scans.h"
#include "mrpt/odometry_rawlog.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/mrpt/scan_conversion.h"

namespace {

using samplemap::Pose2;
using samplemap::Scan;

// Entry times: exact in binary, fractional (so pf-localization reads the first column as time)
// and closer than the 200 ms its ground-truth interpolation accepts.
constexpr double kTime0 = 1e9 + 0.0625;
constexpr double kTimeStep = 0.125;

struct Options {
    std::string log;
    std::filesystem::path out_dir;
    std::string raw_log;  ///< empty: simulated odometry
    unsigned long long seed = 0;
    samplemap::OdometryNoise noise;
    mrpt::obs::CActionRobotMovement2D::TMotionModelOptions motion;
    /// Which beams are samples: the pipeline's own.
    samplemap::ProjectionOptions range =
        samplemap::projection_options(samplemap::LearningOptions{});
};

// The filter's motion model by default (MRPT's mmGaussian): for a step of length s and turn φ,
// σ_xy = 2 cm + 0.10·s + 0.02 m/rad·|φ| and σ_φ = 1° + 0.05 rad/m·s + 0.08·|φ|. On intel's
// localised steps that is 1.5 (x, y) and 1.3 (φ) times the default --alpha's noise for the
// median step and at least 0.8 times on every step: a filter's model should not be tighter
// than the truth. Real odometry is set against it with steps.txt (the experiment's --motion).
mrpt::obs::CActionRobotMovement2D::TMotionModelOptions filter_motion() {
    mrpt::obs::CActionRobotMovement2D::TMotionModelOptions m;
    m.modelSelection = mrpt::obs::CActionRobotMovement2D::mmGaussian;
    m.gaussianModel.minStdXY = 0.02;
    m.gaussianModel.a1 = 0.10;
    m.gaussianModel.a2 = 0.02;
    m.gaussianModel.minStdPHI = mrpt::DEG2RAD(1.0);
    m.gaussianModel.a3 = 0.05;
    m.gaussianModel.a4 = 0.08;
    return m;
}

// `count` comma-separated numbers.
std::vector<double> numbers(const std::string& value, std::size_t count, const std::string& flag) {
    std::vector<double> v;
    std::size_t start = 0;
    while (start <= value.size()) {
        const std::size_t end = std::min(value.find(',', start), value.size());
        std::size_t used = 0;
        const std::string field = value.substr(start, end - start);
        v.push_back(std::stod(field, &used));
        if (used != field.size()) throw std::invalid_argument(flag + ": not a number: " + field);
        start = end + 1;
    }
    if (v.size() != count)
        throw std::invalid_argument(flag + " needs " + std::to_string(count) + " numbers");
    return v;
}

Options parse(int argc, char** argv) {
    if (argc < 3) throw std::invalid_argument("missing LOG or OUT_DIR");
    Options o;
    o.motion = filter_motion();
    o.log = argv[1];
    o.out_dir = argv[2];
    for (int a = 3; a < argc; ++a) {
        const std::string arg = argv[a];
        if (a + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
        const std::string value = argv[++a];
        if (arg == "--raw") {
            o.raw_log = value;
        } else if (arg == "--motion") {
            const std::vector<double> v = numbers(value, 6, arg);
            for (double x : v)
                if (!(x >= 0.0) || !std::isfinite(x))
                    throw std::invalid_argument(arg + " takes 6 finite numbers >= 0");
            auto& g = o.motion.gaussianModel;
            g.minStdXY = static_cast<float>(v[0]);
            g.a1 = static_cast<float>(v[1]);
            g.a2 = static_cast<float>(v[2]);
            g.minStdPHI = static_cast<float>(mrpt::DEG2RAD(v[3]));
            g.a3 = static_cast<float>(v[4]);
            g.a4 = static_cast<float>(v[5]);
        } else if (arg == "--seed") {
            o.seed = std::stoull(value);
        } else if (arg == "--max-range") {
            samplemap::LearningOptions learning;
            samplemap::set_learning_option(learning, "max_range", value);
            samplemap::validate(learning);
            o.range = samplemap::projection_options(learning);
        } else if (arg == "--alpha") {
            const std::vector<double> v = numbers(value, 4, arg);
            o.noise.rot_per_rot = v[0];
            o.noise.rot_per_trans = v[1];
            o.noise.trans_per_trans = v[2];
            o.noise.trans_per_rot = v[3];
        } else {
            throw std::invalid_argument("unknown option " + arg);
        }
    }
    return o;
}

mrpt::poses::CPose3D to_pose3d(const Pose2& p) {
    return mrpt::poses::CPose3D(p.x, p.y, 0.0, p.theta, 0.0, 0.0);
}

std::size_t write_maps(const std::vector<const Scan*>& scans, const Options& o) {
    mrpt::maps::CSimpleMap points, grid;
    std::size_t samples = 0;
    for (const Scan* scan : scans) {
        const auto pose = mrpt::poses::CPose3DPDFGaussian::Create(to_pose3d(scan->robot_pose));
        auto obs = samplemap::mrpt_adapter::sample_observation(*scan, o.range, 0.0);
        for (std::size_t i = 0; i < obs->getScanSize(); ++i)
            samples += obs->getScanRangeValidity(i) ? 1 : 0;
        auto frame = mrpt::obs::CSensoryFrame::Create();
        frame->insert(obs);
        points.insert(pose, frame);

        auto grid_obs = mrpt::obs::CObservation2DRangeScan::Create(*obs);
        samplemap::bench::lay_out_for_grid(*grid_obs);
        auto grid_frame = mrpt::obs::CSensoryFrame::Create();
        grid_frame->insert(grid_obs);
        grid.insert(pose, grid_frame);
    }
    for (const auto& [map, name] :
         {std::pair{&points, "map.simplemap"}, std::pair{&grid, "map-grid.simplemap"}}) {
        mrpt::io::CFileGZOutputStream out((o.out_dir / name).string());
        mrpt::serialization::archiveFrom(out) << *map;
    }
    return samples;
}

struct Track {
    double path_length = 0.0;  // metres, of the true track
    double final_odometry_error = 0.0;
};

// `real_steps`: the recorded odometry's step to each scan, empty for simulated odometry.
Track write_localisation(const std::vector<const Scan*>& scans,
                         const std::vector<Pose2>& real_steps, const Options& o) {
    mrpt::io::CFileOutputStream rawlog((o.out_dir / "localise.rawlog").string());
    auto archive = mrpt::serialization::archiveFrom(rawlog);
    std::FILE* truth = std::fopen((o.out_dir / "ground_truth.txt").c_str(), "w");
    std::FILE* odometry = std::fopen((o.out_dir / "odometry.txt").c_str(), "w");
    std::FILE* steps = std::fopen((o.out_dir / "steps.txt").c_str(), "w");
    if (!truth || !odometry || !steps)
        throw std::runtime_error("cannot write to " + o.out_dir.string());

    samplemap::mrpt_adapter::OdometryRawlogOptions options;
    options.noise = o.noise;
    options.seed = o.seed;
    options.range = o.range;
    options.time0 = kTime0;
    options.time_step = kTimeStep;
    options.motion = o.motion;
    const std::vector<samplemap::mrpt_adapter::OdometryEntry> entries =
        real_steps.empty()
            ? samplemap::mrpt_adapter::write_odometry_rawlog(archive, scans, options)
            : samplemap::mrpt_adapter::write_odometry_rawlog(archive, scans, real_steps, options);
    Track track;
    for (std::size_t k = 0; k < entries.size(); ++k) {
        const samplemap::mrpt_adapter::OdometryEntry& e = entries[k];
        if (k > 0) {
            const samplemap::mrpt_adapter::OdometryEntry& before = entries[k - 1];
            track.path_length += std::hypot(e.truth.x - before.truth.x, e.truth.y - before.truth.y);
            const Pose2 step = samplemap::compose(samplemap::inverse(before.truth), e.truth);
            const Pose2 odometry_step =
                samplemap::compose(samplemap::inverse(before.dead_reckoning), e.dead_reckoning);
            std::fprintf(steps, "%.6f %.6f %.6f %.6f %.6f %.6f\n", step.x, step.y,
                         samplemap::wrap_angle(step.theta), odometry_step.x, odometry_step.y,
                         samplemap::wrap_angle(odometry_step.theta));
        }
        std::fprintf(truth, "%.4f %.6f %.6f %.6f\n", e.time, e.truth.x, e.truth.y,
                     samplemap::wrap_angle(e.truth.theta));
        std::fprintf(odometry, "%.4f %.6f %.6f %.6f\n", e.time, e.dead_reckoning.x,
                     e.dead_reckoning.y, e.dead_reckoning.theta);
    }
    const Pose2& last = entries.back().dead_reckoning;
    track.final_odometry_error =
        std::hypot(last.x - scans.back()->robot_pose.x, last.y - scans.back()->robot_pose.y);
    std::fclose(truth);
    std::fclose(odometry);
    std::fclose(steps);
    return track;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const Options o = parse(argc, argv);
        const auto log = samplemap::mrpt_adapter::read_log(o.log);
        std::vector<const Scan*> map_scans, localise_scans;
        for (std::size_t i = 0; i < log.scans.size(); ++i)
            (i % 2 == 0 ? map_scans : localise_scans).push_back(&log.scans[i]);
        if (localise_scans.size() < 2) throw std::runtime_error(o.log + ": too few scans");
        std::filesystem::create_directories(o.out_dir);

        const std::size_t map_samples = write_maps(map_scans, o);
        std::vector<Pose2> real_steps;
        if (!o.raw_log.empty()) {
            samplemap::mrpt_adapter::ReadOptions raw_options;
            raw_options.accept_odometry = true;
            const auto raw = samplemap::mrpt_adapter::read_log(o.raw_log, raw_options);
            const std::vector<Pose2> odometry = samplemap::raw_odometry_at(log, o.log, raw);
            std::vector<Pose2> localised_odometry;
            for (std::size_t i = 1; i < odometry.size(); i += 2)
                localised_odometry.push_back(odometry[i]);
            real_steps = samplemap::relative_steps(localised_odometry);
        }
        const Track track = write_localisation(localise_scans, real_steps, o);

        const Pose2& start = localise_scans.front()->robot_pose;
        std::FILE* summary = std::fopen((o.out_dir / "summary.txt").c_str(), "w");
        if (!summary) throw std::runtime_error("cannot write to " + o.out_dir.string());
        for (std::FILE* out : {stdout, summary}) {
            std::fprintf(out, "source %s\nscans %zu\nmax_range %g\n", o.log.c_str(),
                         log.scans.size(), o.range.max_range);
            std::fprintf(out, "map_scans %zu\nmap_samples %zu\nsteps %zu\n", map_scans.size(),
                         map_samples, localise_scans.size());
            std::fprintf(out, "beams %zu\n", localise_scans.front()->ranges.size());
            std::fprintf(out, "start %.6f %.6f %.6f\n", start.x, start.y,
                         samplemap::wrap_angle(start.theta));
            if (o.raw_log.empty()) {
                std::fprintf(out, "odometry simulated\nseed %llu\nalpha %g %g %g %g\n", o.seed,
                             o.noise.rot_per_rot, o.noise.rot_per_trans, o.noise.trans_per_trans,
                             o.noise.trans_per_rot);
            } else {
                std::fprintf(out, "odometry real\nraw %s\n", o.raw_log.c_str());
            }
            const auto& g = o.motion.gaussianModel;
            std::fprintf(out, "motion %g %g %g %g %g %g\n", g.minStdXY, g.a1, g.a2,
                         mrpt::RAD2DEG(g.minStdPHI), g.a3, g.a4);
            std::fprintf(out, "path_length %.2f\nfinal_odometry_error %.2f\n", track.path_length,
                         track.final_odometry_error);
        }
        std::fclose(summary);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "localisation_data: %s\n", e.what());
        std::fprintf(stderr,
                     "usage: localisation_data LOG OUT_DIR [--raw RAW_LOG] [--seed N] "
                     "[--alpha A1,A2,A3,A4] [--motion MIN_XY,A1,A2,MIN_PHI_DEG,A3,A4] "
                     "[--max-range M]\n");
        return 1;
    }
    return 0;
}
