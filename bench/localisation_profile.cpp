// How sharply two likelihoods place a localised scan along its own heading, for
// docs/localisation-experiment.md: the scan's log-likelihood, relative to its best, at shifts
// of its true (corrected) pose along the heading, once in the sample-based map's mixture
// (ScanLikelihood, exact: Eq. 2.4 with the outlier floor) and once in a likelihood field of
// the map's samples (Thrun's: ln(0.95 e^(-d²/2σ²) + 0.05 / 10 m), d the distance to the
// nearest sample, capped at 0.6 m, as the experiment's grid). In a corridor the scan fixes
// the pose across it and hardly along it: there the field is flat, and whatever slope the
// mixture has comes from how many of its points lie within reach, not from a wall.
//
// The split is the experiment's: even scans of the corrected log are the map samples, odd scan
// 2k+1 is localised step k. POINTS_TXT is the map (b) pf-localization saved ("x y" per line).
//
// Usage: localisation_profile CORRECTED_LOG POINTS_TXT SIGMA STEP[,STEP...] [DECIMATION]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/point_grid.h"
#include "localisation_points.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/log_reader.h"
#include "samplemap/localisation/scan_likelihood.h"

namespace {

using samplemap::Pose2;
using samplemap::Scan;

constexpr double kHit = 0.95, kRandomOverRange = 0.05 / 10.0, kMaxCorrespondence = 0.6;
constexpr int kShifts = 10;         // each side
constexpr double kShiftStep = 0.1;  // m

double number(const std::string& text, const char* what) {
    std::size_t used = 0;
    double value = 0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(value))
        throw std::invalid_argument(std::string(what) + " '" + text + "' is not a number");
    return value;
}

std::size_t whole_number(const std::string& text, const char* what) {
    const double value = number(text, what);
    if (value < 0 || value != std::floor(value) || value > 1e9)
        throw std::invalid_argument(std::string(what) + " '" + text + "' is not a count");
    return static_cast<std::size_t>(value);
}

/// End-points of every `decimation`-th sample beam, in the sensor's frame.
std::vector<Eigen::Vector2d> sensor_end_points(const Scan& scan, unsigned decimation) {
    std::vector<Eigen::Vector2d> out;
    for (std::size_t i = 0; i < scan.ranges.size(); i += decimation)
        if (samplemap::is_sample_range(scan.ranges[i], {}))
            out.push_back(samplemap::beam_end({}, scan.angles[i], scan.ranges[i]));
    return out;
}

double field_log_likelihood(const samplemap::PointGrid& samples,
                            const std::vector<Eigen::Vector2d>& end_points, const Pose2& sensor,
                            double sigma) {
    double total = 0;
    for (const Eigen::Vector2d& z : end_points) {
        const Pose2 hit = samplemap::compose(sensor, {z.x(), z.y(), 0.0});
        const double d2 = std::min(samples.nearest({hit.x, hit.y}).squared_distance,
                                   kMaxCorrespondence * kMaxCorrespondence);
        total += std::log(kHit * std::exp(-d2 / (2 * sigma * sigma)) + kRandomOverRange);
    }
    return total;
}

void print_relative(const char* name, const std::vector<double>& values) {
    const double best = *std::max_element(values.begin(), values.end());
    std::printf("  %-22s", name);
    for (double v : values)
        std::printf(" %5.1f", v - best);
    std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
    try {
        if (argc != 5 && argc != 6) throw std::invalid_argument("wrong number of arguments");
        const samplemap::ScanLog log = samplemap::read_log(argv[1]);
        const std::vector<Eigen::Vector2d> points = samplemap::bench::read_saved_points(argv[2]);
        if (points.empty()) throw std::runtime_error(std::string(argv[2]) + ": no points");
        const double sigma = number(argv[3], "SIGMA");
        const unsigned decimation =
            argc == 6 ? static_cast<unsigned>(whole_number(argv[5], "DECIMATION")) : 10;
        if (decimation == 0) throw std::invalid_argument("decimation must be positive");

        // Every step is checked before anything is printed: no partial output.
        std::vector<std::size_t> steps;
        std::stringstream step_list(argv[4]);
        std::string item;
        while (std::getline(step_list, item, ',')) {
            const std::size_t step = whole_number(item, "step");
            if (2 * step + 1 >= log.scans.size())
                throw std::invalid_argument("step " + item + " is not in the log");
            steps.push_back(step);
        }

        std::vector<Eigen::Vector2d> samples;
        for (std::size_t i = 0; i < log.scans.size(); i += 2)
            for (const Eigen::Vector2d& z : sensor_end_points(log.scans[i], 1)) {
                const Pose2 hit =
                    samplemap::compose(log.scans[i].sensor_in_world(), {z.x(), z.y(), 0.0});
                samples.emplace_back(hit.x, hit.y);
            }
        const samplemap::PointGrid sample_grid(samples, kMaxCorrespondence);
        samplemap::ScanLikelihoodOptions options;
        options.sigma = sigma;
        options.lattice_step = 0;  // exact: the lattice is not what is measured
        const samplemap::ScanLikelihood mixture(points, options);

        std::printf("shifts along the heading: %+.1f … %+.1f m by %.1f m; ln p minus its best\n",
                    -kShifts * kShiftStep, kShifts * kShiftStep, kShiftStep);
        for (const std::size_t step : steps) {
            const std::size_t index = 2 * step + 1;
            const Scan& scan = log.scans[index];
            const std::vector<Eigen::Vector2d> ends = sensor_end_points(scan, decimation);
            std::vector<double> field, model;
            for (int s = -kShifts; s <= kShifts; ++s) {
                Pose2 sensor = scan.sensor_in_world();
                sensor.x += s * kShiftStep * std::cos(sensor.theta);
                sensor.y += s * kShiftStep * std::sin(sensor.theta);
                field.push_back(field_log_likelihood(sample_grid, ends, sensor, sigma));
                model.push_back(mixture.log_likelihood(ends, sensor));
            }
            // The map scans either side, along this scan's heading: where a density's pull
            // would take it.
            const Pose2 here = scan.sensor_in_world();
            const auto along = [&](const Scan& other) {
                const Pose2 there = other.sensor_in_world();
                return std::cos(here.theta) * (there.x - here.x) +
                       std::sin(here.theta) * (there.y - here.y);
            };
            std::printf(
                "step %zu (scan %zu at %.2f, %.2f), %zu beams; map scans %zu and %zu at "
                "%+.2f and %+.2f m along:\n",
                step, index, here.x, here.y, ends.size(), index - 1, index + 1,
                along(log.scans[index - 1]),
                index + 1 < log.scans.size() ? along(log.scans[index + 1]) : NAN);
            print_relative("likelihood field", field);
            print_relative("sample-based mixture", model);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "localisation_profile: %s\n", e.what());
        std::fprintf(stderr,
                     "usage: localisation_profile CORRECTED_LOG POINTS_TXT SIGMA STEP[,STEP...] "
                     "[DECIMATION]\n");
        return 1;
    }
    return 0;
}
