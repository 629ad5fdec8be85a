// Kidnapped-robot trials from a uniform start over free space (bench/global_localisation): a
// CSampleBasedMap (its mixture likelihood, Eq. 2.4, at its default size, free space learned with
// it) next to MRPT's 5 cm COccupancyGridMap2D (Thrun's likelihood field), both driven by the same
// CMonteCarloLocalization2D and CParticleFilter with the same particle count.
//
// Usage: global_localisation DATA_DIR [--trials T] [--updates U] [--particles N |
//            --particles-per-m2 D] [--sigma S] [--outlier-weight W] [--pow-factor P]
//            [--size S] [--start own|grid] [--clearance R] [--rank-poses M] [--seed K]
//            [--trials-out FILE]
//
// DATA_DIR is what bench/localisation_data writes: map.simplemap and map-grid.simplemap (the
// even scans), localise.rawlog (per odd scan its odometry step and the scan) and
// ground_truth.txt. The odometry is whatever localise.rawlog holds (the raw log's or simulated), so
// both maps see the very same steps.
//
// Trial t starts at entry s_t, spread evenly over the entries that leave U updates; the particles
// are drawn uniformly over the map's own free space (the sample map: SpaceQueries over its
// learned free cells, with --clearance only those that far from its points; the grid: MRPT's
// resetUniformFreeSpace over cells with p(free) >= 0.7),
// then U updates run with entries s_t + 1 ... s_t + U. MRPT's random generator is seeded with
// K + t before each trial, so every trial is repeatable.
//
// Prints, per map, one markdown row to stdout (the columns of
// bench/global_localisation_experiment's HEADER, the log's aside); with --rank-poses M, per map a
// line "rank | map | trials in which a pose more than 1 m off scores at least the truth | share of
// such poses |"; with --trials-out, one line per trial and map: map, trial, start entry, updates to
// converge (0: not converged), the translation error after each update.
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/random/RandomGenerators.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/slam/CMonteCarloLocalization2D.h>

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/io/CFileGZInputStream.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "evaluation/memory.h"
#include "localisation/odometry_noise.h"
#include "samplemap/freespace/space_queries.h"
#include "samplemap/mrpt/CSampleBasedMap.h"

namespace {

namespace fs = std::filesystem;
using samplemap::Pose2;
using samplemap::mrpt_adapter::CSampleBasedMap;

// Converged: the filter's mean within 0.3 m and 5° of the truth, and staying so to the end.
constexpr double kConvergedDistance = 0.3;
constexpr double kConvergedAngle = 5.0 * M_PI / 180.0;
// MRPT's resetUniformFreeSpace default: a cell is free from p(free) >= 0.7.
constexpr double kGridFreeThreshold = 0.7;

struct Options {
    fs::path data;
    int trials = 30;
    int updates = 30;
    std::optional<std::size_t> particles;
    double particles_per_m2 = 10.0;
    double sigma = 0.20;
    double outlier_weight = 0.05;
    /// MRPT's PF_options.powFactor for both maps: each scan's log-likelihood times P, so a first
    /// scan over a uniform cloud does not leave a handful of effective particles.
    double pow_factor = 1.0;
    std::string size = "auto";  ///< the sample map's learning size (size=auto: its default)
    std::size_t rank_poses = 0;
    /// Draw the sample map's start over the grid's free cells instead of its own free space:
    /// separates what the start costs from what the likelihood does.
    bool sample_start_on_grid = false;
    /// The sample map's own start only over free cells at least this far from every map point
    /// (SpaceQueries::clear_free_cells): not where a robot cannot stand or one beam grazed a wall.
    double clearance = 0.0;
    unsigned seed = 0;
    std::optional<fs::path> trials_out;
};

/// A positive number, and a whole one below 2^31 for an integer T.
template <class T>
T positive(const std::string& key, const std::string& text) {
    std::size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::logic_error&) {
        used = 0;  // not a number: refused below
    }
    const bool whole =
        !std::is_integral_v<T> || (value == std::floor(value) && value < 2147483648.0);
    if (used != text.size() || !(value > 0.0) || !std::isfinite(value) || !whole)
        throw std::invalid_argument(key + " needs a positive " +
                                    (std::is_integral_v<T> ? "whole number" : "number") +
                                    ", not '" + text + "'");
    return static_cast<T>(value);
}

Options parse(int argc, char** argv) {
    if (argc < 2) throw std::invalid_argument("missing DATA_DIR");
    Options o;
    o.data = argv[1];
    for (int a = 2; a < argc; ++a) {
        const std::string arg = argv[a];
        if (a + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
        const std::string value = argv[++a];
        if (arg == "--trials") {
            o.trials = positive<int>(arg, value);
        } else if (arg == "--updates") {
            o.updates = positive<int>(arg, value);
        } else if (arg == "--particles") {
            o.particles = positive<std::size_t>(arg, value);
        } else if (arg == "--particles-per-m2") {
            o.particles_per_m2 = positive<double>(arg, value);
        } else if (arg == "--sigma") {
            o.sigma = positive<double>(arg, value);
        } else if (arg == "--outlier-weight") {
            o.outlier_weight = positive<double>(arg, value);
        } else if (arg == "--pow-factor") {
            o.pow_factor = positive<double>(arg, value);
        } else if (arg == "--start") {
            if (value != "own" && value != "grid")
                throw std::invalid_argument("--start takes own or grid, not '" + value + "'");
            o.sample_start_on_grid = value == "grid";
        } else if (arg == "--clearance") {
            o.clearance = positive<double>(arg, value);
        } else if (arg == "--size") {
            o.size = value;
        } else if (arg == "--rank-poses") {
            o.rank_poses = positive<std::size_t>(arg, value);
        } else if (arg == "--seed") {
            o.seed = static_cast<unsigned>(std::stoul(value));
        } else if (arg == "--trials-out") {
            o.trials_out = value;
        } else {
            throw std::invalid_argument("unknown option " + arg);
        }
    }
    return o;
}

mrpt::maps::CSimpleMap read_simplemap(const fs::path& path) {
    mrpt::maps::CSimpleMap map;
    mrpt::io::CFileGZInputStream in;
    if (!in.open(path.string())) throw std::runtime_error("cannot read " + path.string());
    mrpt::serialization::archiveFrom(in) >> map;
    return map;
}

struct Entry {
    mrpt::obs::CActionCollection::Ptr action;
    mrpt::obs::CSensoryFrame::Ptr frame;
    Pose2 truth;
};

std::vector<Entry> read_entries(const fs::path& dir) {
    for (const char* name :
         {"map.simplemap", "map-grid.simplemap", "localise.rawlog", "ground_truth.txt"})
        if (!fs::is_regular_file(dir / name))
            throw std::runtime_error((dir / name).string() +
                                     " not found (bench/localisation_data writes it)");
    mrpt::obs::CRawlog rawlog;
    if (!rawlog.loadFromRawLogFile((dir / "localise.rawlog").string()))
        throw std::runtime_error("cannot read " + (dir / "localise.rawlog").string());
    std::ifstream truth(dir / "ground_truth.txt");
    if (!truth) throw std::runtime_error("cannot read " + (dir / "ground_truth.txt").string());
    std::vector<Entry> entries;
    for (std::size_t i = 0; i + 1 < rawlog.size(); i += 2) {
        Entry e;
        e.action = rawlog.getAsAction(i);
        e.frame = rawlog.getAsObservations(i + 1);
        double time = 0.0;
        if (!(truth >> time >> e.truth.x >> e.truth.y >> e.truth.theta))
            throw std::runtime_error("ground_truth.txt: fewer lines than rawlog entries");
        entries.push_back(e);
    }
    if (entries.size() * 2 != rawlog.size())
        throw std::runtime_error("localise.rawlog is not action/observation pairs");
    if (double extra = 0.0; truth >> extra)
        throw std::runtime_error("ground_truth.txt: more lines than rawlog entries");
    return entries;
}

/// The maps' options as .ini sections, read by the maps' own loaders: the sample map learned as
/// in bench/localisation_experiment (ic + fuzzy k-means, σ = 0.05 m, seed 0) at --size; both
/// likelihoods read every 10th beam and score it as a Gaussian of --sigma with outliers (5 % for
/// the grid, --outlier-weight for the sample map).
mrpt::config::CConfigFileMemory map_config(const Options& o) {
    const std::string s = std::to_string(o.sigma);
    return mrpt::config::CConfigFileMemory(
        "[learning]\nsigma=0.05\nreducer=ic\noptimisers=fuzzy\nseed=0\nsize=" + o.size +
        "\n"
        "[likelihood]\nsigma=" +
        s + "\ndecimation=10\noutlier_weight=" + std::to_string(o.outlier_weight) +
        "\n"
        "[grid_insert]\nmaxDistanceInsertion=15\nconsiderInvalidRangesAsFreeSpace=1\n"
        "[grid_likelihood]\nlikelihoodMethod=4\nLF_decimation=10\nLF_stdHit=" +
        s + "\nLF_zHit=0.95\nLF_zRandom=0.05\nLF_maxRange=10\nLF_maxCorrsDistance=0.6\n" +
        "enableLikelihoodCache=1\n");
}

/// A map ready for the filter: its likelihood map, how to draw the uniform start, its free
/// area and its bytes.
struct TrialMap {
    std::string label;
    mrpt::maps::CMetricMap::Ptr map;
    double free_area = 0.0;  ///< m²
    std::size_t bytes = 0;   ///< map + likelihood caches + free space
    std::string bytes_note;  ///< what the bytes are
    std::string size_note;   ///< points or cells
    double build_seconds = 0.0;
    /// Sets the filter's particles uniformly over the map's free space.
    std::function<void(mrpt::slam::CMonteCarloLocalization2D&, std::size_t, unsigned)> start;
};

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string kilobytes(std::size_t bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f kB", static_cast<double>(bytes) / 1e3);
    return text;
}

TrialMap sample_map(const mrpt::maps::CSimpleMap& scans, const mrpt::config::CConfigFileMemory& ini,
                    double clearance) {
    const auto began = std::chrono::steady_clock::now();
    auto map = std::make_shared<CSampleBasedMap>();
    map->learningOptions.loadFromConfigFile(ini, "learning");
    map->likelihoodOptions.loadFromConfigFile(ini, "likelihood");
    map->loadFromProbabilisticPosesAndObservations(scans);
    map->learn();
    const auto& free_space = map->learningReport().free_space;
    if (!free_space) throw std::runtime_error("the sample map learned no free space");
    auto queries = std::make_shared<samplemap::SpaceQueries>(map->points(), *free_space);
    const std::size_t model = map->localisationModelBytes();
    TrialMap t;
    t.build_seconds = seconds_since(began);
    t.label = "CSampleBasedMap (size=" + map->learningOptions.size + ", ic + fuzzy)";
    t.map = map;
    const double cell = free_space->frame().resolution;
    // The area the start is drawn over: the clear free cells.
    t.free_area = static_cast<double>(queries->clear_free_cells(clearance).size()) * cell * cell;
    const std::size_t points = map->points().size() * samplemap::kDoublePointBytes;
    t.bytes = points + model + free_space->memory_bytes();
    t.bytes_note = kilobytes(points) + " points + " + kilobytes(model) + " likelihood lattice + " +
                   kilobytes(free_space->memory_bytes()) + " free space";
    t.size_note = std::to_string(map->points().size()) + " points";
    if (clearance > 0.0)
        t.label += ", start clear by " + std::to_string(clearance).substr(0, 4) + " m";
    t.start = [queries, clearance](mrpt::slam::CMonteCarloLocalization2D& pdf, std::size_t n,
                                   unsigned seed) {
        const std::vector<Pose2> poses = queries->draw_free_poses(n, seed, clearance);
        pdf.resetDeterministic(mrpt::math::TPose2D(0, 0, 0), n);
        for (std::size_t i = 0; i < n; ++i) {
            pdf.m_particles[i].d = mrpt::math::TPose2D(poses[i].x, poses[i].y, poses[i].theta);
            pdf.m_particles[i].log_w = 0.0;
        }
    };
    return t;
}

TrialMap grid_map(const mrpt::maps::CSimpleMap& scans, const mrpt::config::CConfigFileMemory& ini) {
    const auto began = std::chrono::steady_clock::now();
    auto grid = std::make_shared<mrpt::maps::COccupancyGridMap2D>(-10, 10, -10, 10, 0.05);
    grid->insertionOptions.loadFromConfigFile(ini, "grid_insert");
    grid->likelihoodOptions.loadFromConfigFile(ini, "grid_likelihood");
    grid->loadFromProbabilisticPosesAndObservations(scans);
    TrialMap t;
    t.build_seconds = seconds_since(began);
    t.label = "5 cm COccupancyGridMap2D (likelihood field)";
    t.map = grid;
    std::size_t free = 0;
    for (unsigned y = 0; y < grid->getSizeY(); ++y)
        for (unsigned x = 0; x < grid->getSizeX(); ++x)
            free += grid->getCell(x, y) >= kGridFreeThreshold ? 1 : 0;
    const double r = grid->getResolution();
    t.free_area = static_cast<double>(free) * r * r;
    const std::size_t cells = std::size_t{grid->getSizeX()} * grid->getSizeY();
    // 8-bit cells (Debian's MRPT) and the likelihood field's cache, 8 B per cell, allocated whole
    // on first use; the cells are also its free space.
    t.bytes = cells * (sizeof(mrpt::maps::COccupancyGridMap2D::cellType) + sizeof(double));
    t.bytes_note =
        kilobytes(cells) + " cells + " + kilobytes(cells * sizeof(double)) + " likelihood cache";
    t.size_note =
        std::to_string(grid->getSizeX()) + " × " + std::to_string(grid->getSizeY()) + " cells";
    t.start = [grid](mrpt::slam::CMonteCarloLocalization2D& pdf, std::size_t n, unsigned) {
        pdf.resetUniformFreeSpace(grid.get(), kGridFreeThreshold, static_cast<int>(n));
    };
    return t;
}

struct TrialResult {
    std::size_t start = 0;
    int converged_at = 0;         ///< update from which it stays converged; 0: never
    std::vector<double> errors;   ///< translation error after each update, m
    double tracking_error = 0.0;  ///< mean translation error from converged_at on, m
    double seconds = 0.0;         ///< filter time over the trial's updates
};

TrialResult run_trial(const TrialMap& m, const std::vector<Entry>& entries, std::size_t start,
                      std::size_t particles, int updates, double pow_factor, unsigned seed) {
    mrpt::bayes::CParticleFilter filter;
    filter.setMinLoggingLevel(mrpt::system::LVL_ERROR);
    // As bench/localisation_experiment: the standard proposal, systematic resampling when the
    // effective sample size falls below half, a fixed particle count.
    filter.m_options.PF_algorithm = mrpt::bayes::CParticleFilter::pfStandardProposal;
    filter.m_options.resamplingMethod = mrpt::bayes::CParticleFilter::prSystematic;
    filter.m_options.BETA = 0.5;
    filter.m_options.adaptiveSampleSize = false;
    filter.m_options.powFactor = pow_factor;
    mrpt::slam::CMonteCarloLocalization2D pdf(particles);
    pdf.setMinLoggingLevel(mrpt::system::LVL_ERROR);
    pdf.options.metricMap = m.map;
    mrpt::random::getRandomGenerator().randomize(seed);
    m.start(pdf, particles, seed);

    TrialResult r;
    r.start = start;
    std::vector<bool> within;
    for (int u = 1; u <= updates; ++u) {
        const Entry& e = entries[start + static_cast<std::size_t>(u)];
        const auto began = std::chrono::steady_clock::now();
        filter.executeOn(pdf, e.action.get(), e.frame.get());
        r.seconds += seconds_since(began);
        mrpt::poses::CPose2D mean;
        pdf.getMean(mean);
        const double d = std::hypot(mean.x() - e.truth.x, mean.y() - e.truth.y);
        const double a = std::abs(samplemap::wrap_angle(mean.phi() - e.truth.theta));
        r.errors.push_back(d);
        within.push_back(d <= kConvergedDistance && a <= kConvergedAngle);
    }
    int from = updates;
    while (from > 0 && within[static_cast<std::size_t>(from - 1)])
        --from;
    if (from < updates) {
        r.converged_at = from + 1;
        r.tracking_error = std::accumulate(r.errors.begin() + from, r.errors.end(), 0.0) /
                           static_cast<double>(updates - from);
    }
    return r;
}

/// Why a map misleads a uniform start: at the first update of each trial, `poses` poses drawn
/// over the grid's free cells (the same for both maps) are scored by each map; counted are those
/// more than 1 m from the truth that score at least as high as the truth itself.
void rank_truth(const std::vector<TrialMap>& maps, const std::vector<Entry>& entries,
                const std::vector<std::size_t>& starts, std::size_t poses, unsigned seed) {
    for (std::size_t m = 0; m < maps.size(); ++m) {
        std::size_t trials_beaten = 0, far_above = 0, far = 0;
        for (std::size_t t = 0; t < starts.size(); ++t) {
            const Entry& e = entries[starts[t] + 1];
            const mrpt::obs::CObservation& scan = *e.frame->getObservationByIndex(0);
            mrpt::slam::CMonteCarloLocalization2D drawn;
            mrpt::random::getRandomGenerator().randomize(seed + static_cast<unsigned>(t));
            maps[1].start(drawn, poses, seed);
            const double at_truth = maps[m].map->computeObservationLikelihood(
                scan, mrpt::poses::CPose3D(e.truth.x, e.truth.y, 0, e.truth.theta, 0, 0));
            std::size_t above = 0;
            for (const auto& p : drawn.m_particles) {
                if (std::hypot(p.d.x - e.truth.x, p.d.y - e.truth.y) <= 1.0) continue;
                ++far;
                const mrpt::poses::CPose3D pose(p.d.x, p.d.y, 0, p.d.phi, 0, 0);
                above += maps[m].map->computeObservationLikelihood(scan, pose) >= at_truth;
            }
            far_above += above;
            trials_beaten += above > 0;
        }
        std::printf("rank | %s | %zu/%zu | %.4f %% |\n", maps[m].label.c_str(), trials_beaten,
                    starts.size(), 100.0 * static_cast<double>(far_above) / far);
    }
}

/// "median of `sorted` | mean of `averaged`" to one decimal; "– | –" when both are empty (no
/// trial converged).
std::string median_and_mean(std::vector<double> sorted, const std::vector<double>& averaged) {
    if (sorted.empty()) return "– | –";
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    const double mean = std::accumulate(averaged.begin(), averaged.end(), 0.0) /
                        static_cast<double>(averaged.size());
    char text[64];
    std::snprintf(text, sizeof text, "%.1f | %.1f", median, mean);
    return text;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const Options o = parse(argc, argv);
        const std::vector<Entry> entries = read_entries(o.data);
        const std::size_t horizon = static_cast<std::size_t>(o.updates);
        if (entries.size() <= horizon + 1)
            throw std::runtime_error(o.data.string() + ": fewer entries than --updates + 2");
        const auto ini = map_config(o);
        std::vector<TrialMap> maps;
        maps.push_back(sample_map(read_simplemap(o.data / "map.simplemap"), ini, o.clearance));
        maps.push_back(grid_map(read_simplemap(o.data / "map-grid.simplemap"), ini));
        if (o.sample_start_on_grid) {
            maps[0].start = maps[1].start;
            maps[0].free_area = maps[1].free_area;  // the area its particles are spread over
            maps[0].label += ", started over the grid's free cells";
        }
        // One count for both maps: a density over the grid's free area (MRPT's reference).
        const std::size_t particles =
            o.particles
                ? *o.particles
                : static_cast<std::size_t>(std::ceil(o.particles_per_m2 * maps[1].free_area));

        std::FILE* trials_out = nullptr;
        if (o.trials_out && !(trials_out = std::fopen(o.trials_out->c_str(), "w")))
            throw std::runtime_error("cannot write " + o.trials_out->string());
        // Start entries spread evenly over [0, entries - updates - 1).
        const std::size_t last_start = entries.size() - horizon - 1;
        std::vector<std::size_t> starts;
        for (int t = 0; t < o.trials; ++t)
            starts.push_back(o.trials == 1 ? 0
                                           : last_start * static_cast<std::size_t>(t) /
                                                 static_cast<std::size_t>(o.trials - 1));
        std::vector<std::vector<TrialResult>> results(maps.size());
        for (int t = 0; t < o.trials; ++t) {
            const std::size_t start = starts[static_cast<std::size_t>(t)];
            for (std::size_t m = 0; m < maps.size(); ++m) {
                results[m].push_back(run_trial(maps[m], entries, start, particles, o.updates,
                                               o.pow_factor, o.seed + static_cast<unsigned>(t)));
                const TrialResult& r = results[m].back();
                std::fprintf(stderr, "trial %d/%d start %zu %s: %s (%.0f ms/update)\n", t + 1,
                             o.trials, start, m == 0 ? "sample map" : "grid",
                             r.converged_at
                                 ? ("converged at " + std::to_string(r.converged_at)).c_str()
                                 : "not converged",
                             1e3 * r.seconds / o.updates);
                if (trials_out) {
                    std::fprintf(trials_out, "%s %d %zu %d", m == 0 ? "sample" : "grid", t, start,
                                 r.converged_at);
                    for (double e : r.errors)
                        std::fprintf(trials_out, " %.3f", e);
                    std::fprintf(trials_out, "\n");
                }
            }
        }
        if (trials_out) std::fclose(trials_out);

        std::vector<double> per_update(maps.size());
        for (std::size_t m = 0; m < maps.size(); ++m) {
            double seconds = 0.0;
            for (const TrialResult& r : results[m])
                seconds += r.seconds;
            per_update[m] = seconds / (o.trials * o.updates);
        }
        for (std::size_t m = 0; m < maps.size(); ++m) {
            std::vector<double> updates, tracking;
            for (const TrialResult& r : results[m]) {
                if (!r.converged_at) continue;
                updates.push_back(r.converged_at);
                tracking.push_back(100.0 * r.tracking_error);
            }
            std::printf(
                "| %s | %s | %.0f m² | %zu | %.1f | %zu/%d (%.0f %%) | %s | %.2f | "
                "%.2f | %.2f MB (%s) |\n",
                maps[m].label.c_str(), maps[m].size_note.c_str(), maps[m].free_area, particles,
                particles / maps[m].free_area, updates.size(), o.trials,
                100.0 * static_cast<double>(updates.size()) / o.trials,
                median_and_mean(updates, tracking).c_str(), 1e3 * per_update[m],
                per_update[m] / per_update[1], static_cast<double>(maps[m].bytes) / 1e6,
                maps[m].bytes_note.c_str());
        }
        if (o.rank_poses) rank_truth(maps, entries, starts, o.rank_poses, o.seed);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "global_localisation: %s\n", e.what());
        std::fprintf(stderr,
                     "usage: global_localisation DATA_DIR [--trials T] [--updates U] "
                     "[--particles N | --particles-per-m2 D] [--sigma S] [--outlier-weight W] "
                     "[--pow-factor P] "
                     "[--size S] [--start own|grid] [--rank-poses M] [--seed K] "
                     "[--trials-out FILE]\n");
        return 1;
    }
    return 0;
}
