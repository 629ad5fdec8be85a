// CSampleBasedMap inside MRPT: created from .ini text, filled by MRPT, learned, scored,
// serialised, and loaded back from good, old and damaged files.
#include "samplemap/mrpt/CSampleBasedMap.h"

#include <gtest/gtest.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/maps/CMultiMetricMap.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <optional>

#include "io/gzip.h"
#include "legacy_samplemap_archives.h"
#include "metric_maps_from_ini.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/reducers/reduce.h"
#include "scratch_files.h"
#include "test_data.h"

namespace {

using samplemap::mrpt_adapter::CSampleBasedMap;
namespace fs = std::filesystem;

const std::string kMalaga = samplemap::test::mrpt_dataset("malaga-cs-fac-building.simplemap.gz");

mrpt::maps::CSimpleMap load_simplemap(const std::string& path) {
    mrpt::maps::CSimpleMap simplemap;
    simplemap.loadFromFile(path);
    return simplemap;
}

using samplemap::test::binary_options_archive;
using samplemap::test::error_of;
using samplemap::test::maps_from_ini;

TEST(CSampleBasedMapIni, CreatesTheMapWithTheConfiguredOptions) {
    const auto maps = maps_from_ini(R"ini(
[MetricMap]
CSampleBasedMap_count=1
[MetricMap_CSampleBasedMap_00_creationOpts]
enableSaveAs3DObject=false
[MetricMap_CSampleBasedMap_00_learningOpts]
sigma=0.07
reducer=ic
radius=0.08
size=5%
optimisers=kmeans, fuzzy
epsilon=0.002
seed=42
max_range=8
[MetricMap_CSampleBasedMap_00_likelihoodOpts]
sigma=0.3
cutoff=4
outlier_weight=0.2
decimation=5
lattice_step=0
)ini");
    ASSERT_EQ(maps.maps.size(), 1u);
    const auto map = maps.mapByClass<CSampleBasedMap>();
    ASSERT_TRUE(map);
    EXPECT_EQ(map->learningOptions.sigma, 0.07);
    EXPECT_FALSE(map->genericMapParams.enableSaveAs3DObject);
    const CSampleBasedMap::TLearningOptions& l = map->learningOptions;
    EXPECT_EQ(l.reducer, samplemap::ReduceMethod::IncrementalClustering);
    EXPECT_EQ(l.radius, 0.08);
    EXPECT_EQ(l.size, "5%");
    EXPECT_EQ(l.optimisers, (std::vector<samplemap::Optimiser>{samplemap::Optimiser::KMeans,
                                                               samplemap::Optimiser::Fuzzy}));
    EXPECT_EQ(l.epsilon, 0.002);
    EXPECT_EQ(l.seed, 42u);
    EXPECT_EQ(l.max_range, 8.0);
    const CSampleBasedMap::TLikelihoodOptions& m = map->likelihoodOptions;
    EXPECT_EQ(m.mixture.sigma, 0.3);
    EXPECT_EQ(m.mixture.cutoff, 4.0);
    EXPECT_EQ(m.mixture.outlier_weight, 0.2);
    EXPECT_EQ(m.decimation, 5u);
    EXPECT_EQ(m.mixture.lattice_step, 0.0);
    EXPECT_EQ(samplemap::describe(l),
              "ic size=5% seed=42 max_range=8 > kmeans > fuzzy epsilon=0.002");
}

TEST(CSampleBasedMapIni, AKeyGivenTwiceInASectionIsRefusedNotTheLastTaken) {
    // MRPT's .ini reading keeps the last of a repeated key; the file's text shows both.
    const std::string section = "[MetricMap_CSampleBasedMap_00_learningOpts]\n";
    const std::string repeated = "[MetricMap]\nCSampleBasedMap_count=1\n" + section +
                                 "sigma=0.1\nreducer=gbs\n\n[Other]\nsigma=3\n" + section +
                                 "  SIGMA = 0.2\n";
    const auto path = samplemap::test::write_file("repeated.ini", repeated);
    const std::string message = error_of([&] {
        mrpt::config::CConfigFile config(path.string());
        mrpt::maps::TSetOfMetricMapInitializers initializers;
        initializers.loadFromConfigFile(config, "MetricMap");
    });
    EXPECT_NE(message.find("section MetricMap_CSampleBasedMap_00_learningOpts, key sigma: given "
                           "twice in the section"),
              std::string::npos)
        << message;
    // One key in two sections, and comments, are no repetition.
    const auto maps = maps_from_ini("[MetricMap]\nCSampleBasedMap_count=1\n" + section +
                                    "; sigma=0.3\nsigma=0.1\n[Other]\nsigma=3\n");
    const auto map = maps.mapByClass<CSampleBasedMap>();
    ASSERT_TRUE(map);
    EXPECT_EQ(map->learningOptions.sigma, 0.1);
}

TEST(CSampleBasedMapIni, DefaultsWithoutOptionSections) {
    const auto maps = maps_from_ini("[MetricMap]\nCSampleBasedMap_count=2\n");
    ASSERT_EQ(maps.maps.size(), 2u);
    const auto map = maps.mapByClass<CSampleBasedMap>();
    ASSERT_TRUE(map);
    EXPECT_EQ(map->learningOptions, CSampleBasedMap::TLearningOptions());
    EXPECT_EQ(map->likelihoodOptions, CSampleBasedMap::TLikelihoodOptions());
    EXPECT_TRUE(map->isEmpty());
}

TEST(CSampleBasedMapIni, ReportsUnknownKeysAndBadValuesByName) {
    const auto expect_error = [](const std::string& body, const std::string& what) {
        const std::string message =
            error_of([&] { maps_from_ini("[MetricMap]\nCSampleBasedMap_count=1\n" + body); });
        EXPECT_NE(message.find(what), std::string::npos) << "got: " << message;
    };
    expect_error("[MetricMap_CSampleBasedMap_00_learningOpts]\nradiuss=0.1\n",
                 "section MetricMap_CSampleBasedMap_00_learningOpts, key radiuss: unknown key");
    expect_error("[MetricMap_CSampleBasedMap_00_learningOpts]\nsigma=0.o5\n",
                 "key sigma: expected a number, got '0.o5'");
    expect_error("[MetricMap_CSampleBasedMap_00_creationOpts]\nsigma=0.05\n",
                 "section MetricMap_CSampleBasedMap_00_creationOpts, key sigma: unknown key");
    expect_error("[MetricMap_CSampleBasedMap_00_learningOpts]\nreducer=kmeans\n",
                 "reducer: expected none, gbs, ogs, ic or fps");
    expect_error("[MetricMap_CSampleBasedMap_00_learningOpts]\noptimisers=fuzzy,em\n",
                 "unknown optimiser 'em'");
    // fps without a size takes the map's default, size=auto; an empty size is none.
    expect_error("[MetricMap_CSampleBasedMap_00_learningOpts]\nreducer=fps\nsize=\n",
                 "size: reducer fps needs a size");
    expect_error("[MetricMap_CSampleBasedMap_00_likelihoodOpts]\noutlier_weight=1.5\n",
                 "outlier_weight: must be > 0 and <= 1");
    expect_error("[MetricMap_CSampleBasedMap_00_likelihoodOpts]\ncutoff=0.001\n",
                 "key cutoff: must lie between 1 and 10");
    expect_error("[MetricMap_CSampleBasedMap_00_likelihoodOpts]\nlattice_step=1e-9\n",
                 "key lattice_step: must be 0 (exact) or lie between 0.01 and 2");
    expect_error("[MetricMap_CSampleBasedMap_00_learningOpts]\nthreads=5000\n",
                 "key threads: must lie from 0 to 1024");
    expect_error("[MetricMap_CSampleBasedMap_00_learningOpts]\nseed=-1\n",
                 "key seed: expected a whole number");
    expect_error("[MetricMap_CSampleBasedMap_00_learningOpts]\nsize=1e30\n",
                 "key size: expected a count from 1 to 2^53 or a percentage");
    expect_error("[MetricMap_CSampleBasedMap_00_learningOpts]\nsigma=1e-300\n",
                 "key sigma: must lie from 0.0001 to 1000 m");
    expect_error("[MetricMap_CSampleBasedMap_00_insertOpts]\nminDistBetweenLaserPoints=0.1\n",
                 "CSampleBasedMap has no such section");
    expect_error(
        "[MetricMap_CSampleBasedMap_00_creationOpts]\nfile=x.samplemap\n"
        "[MetricMap_CSampleBasedMap_00_learningOpts]\nsigma=0.1\n",
        "a learned map brings its own learning pipeline");
}

TEST(CSampleBasedMapIni, SizeFollowsTheDataUnlessTheSectionPicksIt) {
    const auto size_of = [](const std::string& keys) {
        const auto maps = maps_from_ini(
            "[MetricMap]\nCSampleBasedMap_count=1\n[MetricMap_CSampleBasedMap_00_learningOpts]\n" +
            keys);
        const auto map = maps.mapByClass<CSampleBasedMap>();
        return map ? map->learningOptions.size : std::string("no map");
    };
    const std::pair<const char*, const char*> cases[] = {
        {"", "auto"},
        {"reducer=ic\n", "auto"},
        {"reducer=fps\n", "auto"},
        {"size=5%\n", "5%"},
        {"reducer=gbs\nresolution=0.05\nsize=auto\n", "auto"},
        // The reducer's own parameter, or no reducer, picks the size: no target then.
        {"reducer=gbs\nresolution=0.05\n", ""},
        {"reducer=ogs\nresolution=0.1\n", ""},
        {"reducer=ic\nradius=0.1\n", ""},
        {"reducer=none\n", ""},
        // A radius means nothing to gbs, so it leaves the data's size in place.
        {"reducer=gbs\nradius=0.1\n", "auto"},
    };
    for (const auto& [keys, size] : cases)
        EXPECT_EQ(size_of(keys), size) << keys;
}

/// Malaga's scans inserted by MRPT itself, as pf-localization does with map_file=*.simplemap.
TEST(CSampleBasedMapLearning, LearnsOnFirstUseWhatTheCorePipelineGives) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    auto maps = maps_from_ini(R"ini(
[MetricMap]
CSampleBasedMap_count=1
[MetricMap_CSampleBasedMap_00_learningOpts]
reducer=ic
radius=0.1
seed=3
)ini");
    maps.loadFromProbabilisticPosesAndObservations(load_simplemap(kMalaga));
    const auto map = maps.mapByClass<CSampleBasedMap>();
    ASSERT_TRUE(map);
    EXPECT_TRUE(map->hasPendingScans());
    EXPECT_EQ(map->insertedScans().scans.size(), 99u);

    // The reference: the same scans through the core, as rawlog-reducer runs them.
    const samplemap::ScanLog log = samplemap::mrpt_adapter::read_log(kMalaga);
    const samplemap::SampleSet samples = samplemap::project(log);
    ASSERT_EQ(samples.size(), 18506u);
    samplemap::ReduceOptions options;
    options.method = samplemap::ReduceMethod::IncrementalClustering;
    options.radius = 0.1;
    options.seed = 3;
    const samplemap::Model model = samplemap::reduce(log, samples, options).model;

    const std::vector<Eigen::Vector2d>& points = map->points();  // first use: learns
    EXPECT_FALSE(map->hasPendingScans());
    ASSERT_EQ(points.size(), model.size());
    for (std::size_t i = 0; i < model.size(); ++i)
        ASSERT_EQ(points[i], samples.points[model[i]]) << "point " << i;
    EXPECT_EQ(map->input().samples, 18506u);
    EXPECT_NE(map->asString().find(std::to_string(model.size()) + " points"), std::string::npos);
}

TEST(CSampleBasedMapLearning, SameSeedSameMapAndTheOptimisersKeepItASubset) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    const mrpt::maps::CSimpleMap simplemap = load_simplemap(kMalaga);
    const auto learned = [&](std::uint64_t seed) {
        CSampleBasedMap map;
        map.learningOptions.reducer = samplemap::ReduceMethod::FarthestPoint;
        map.learningOptions.size = "5%";
        map.learningOptions.optimisers = {samplemap::Optimiser::KMeans,
                                          samplemap::Optimiser::Fuzzy};
        map.learningOptions.seed = seed;
        map.loadFromProbabilisticPosesAndObservations(simplemap);
        map.learn();
        return map.points();
    };
    const std::vector<Eigen::Vector2d> a = learned(1), b = learned(1), c = learned(2);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    EXPECT_EQ(a.size(), 925u);  // 5 % of 18,506
    const auto& all = samplemap::project(samplemap::mrpt_adapter::read_log(kMalaga)).points;
    for (const Eigen::Vector2d& p : a)
        ASSERT_NE(std::find(all.begin(), all.end(), p), all.end())
            << "not a sample: " << p.transpose();
}

TEST(CSampleBasedMapLikelihood, PeaksAtTheTruePoseOfItsOwnScans) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    const mrpt::maps::CSimpleMap simplemap = load_simplemap(kMalaga);
    CSampleBasedMap map;  // default pipeline: gbs 5 cm
    map.loadFromProbabilisticPosesAndObservations(simplemap);
    int better = 0, scans = 0;
    for (std::size_t i = 0; i < simplemap.size(); i += 10) {
        const auto& [pose_pdf, frame] = simplemap.get(i);
        const auto scan = frame->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
        ASSERT_TRUE(scan);
        const mrpt::poses::CPose3D pose = pose_pdf->getMeanVal();
        const double at_truth = map.computeObservationLikelihood(*scan, pose);
        for (const auto& offset :
             {mrpt::poses::CPose3D(0.3, 0, 0, 0, 0, 0), mrpt::poses::CPose3D(0, -0.3, 0, 0, 0, 0),
              mrpt::poses::CPose3D(0, 0, 0, 0.1, 0, 0)}) {
            better += at_truth > map.computeObservationLikelihood(*scan, pose + offset);
            ++scans;
        }
    }
    EXPECT_EQ(better, scans);
    const auto first =
        std::get<1>(simplemap.get(0))->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
    EXPECT_TRUE(map.canComputeObservationLikelihood(*first));
}

// --- files -----------------------------------------------------------------------------------

CSampleBasedMap intel_map() {
    CSampleBasedMap map;
    const auto& samples = samplemap::test::carmen_samples("intel");
    map.setPoints(samplemap::test::every_nth(samples, 20),
                  {"intel-corrected.log.gz", samples.size()});
    map.learningOptions.sigma = 0.06;
    map.learningOptions.reducer = samplemap::ReduceMethod::IncrementalClustering;
    map.learningOptions.size = "5%";
    map.learningOptions.optimisers = {samplemap::Optimiser::Fuzzy};
    map.learningOptions.seed = 9;
    map.likelihoodOptions.mixture.sigma = 0.25;
    map.likelihoodOptions.decimation = 4;
    map.likelihoodOptions.mixture.lattice_step = 0.125;
    return map;
}

void expect_same_map(const CSampleBasedMap& a, const CSampleBasedMap& b) {
    EXPECT_EQ(a.points(), b.points());  // bit for bit: doubles are stored as they are
    EXPECT_EQ(a.learningOptions.sigma, b.learningOptions.sigma);
    EXPECT_EQ(a.learningOptions, b.learningOptions);
    EXPECT_EQ(a.likelihoodOptions, b.likelihoodOptions);
    EXPECT_EQ(a.input(), b.input());
}

struct SampleMapFiles : ::testing::Test {
    fs::path dir = samplemap::test::scratch_dir();
    static std::string write_file(const std::string& name, const std::string& bytes) {
        return samplemap::test::write_file(name, bytes).string();
    }
};

TEST_F(SampleMapFiles, SaveAndLoadGiveTheSameMap) {
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log("intel"));
    const CSampleBasedMap map = intel_map();
    const std::string path = (dir / "intel.samplemap").string();
    map.saveToFile(path);
    const std::string bytes = samplemap::test::slurp(path);
    ASSERT_GE(bytes.size(), 2u);
    EXPECT_EQ(static_cast<unsigned char>(bytes[0]), 0x1f);  // gzip
    CSampleBasedMap loaded;
    loaded.loadFromFile(path);
    expect_same_map(map, loaded);

    // Through MRPT's own archive, as a CSerializable inside any other MRPT file.
    mrpt::io::CMemoryStream buffer;
    mrpt::serialization::archiveFrom(buffer) << map;
    buffer.Seek(0);
    const mrpt::serialization::CSerializable::Ptr object =
        mrpt::serialization::archiveFrom(buffer).ReadObject();
    const auto copy = std::dynamic_pointer_cast<CSampleBasedMap>(object);
    ASSERT_TRUE(copy);
    expect_same_map(map, *copy);
}

std::string gzipped(const std::string& raw) {
    return samplemap::gzip_compress(raw);
}

TEST_F(SampleMapFiles, LoadsTheVersion0Layout) {
    const std::vector<Eigen::Vector2d> points = {{1.5, -2.25}, {0.1, 0.2}, {1e-17, 3e5}};
    const std::string path = write_file("old.samplemap", gzipped(binary_options_archive(points)));
    CSampleBasedMap map;
    map.loadFromFile(path);
    EXPECT_EQ(map.points(), points);
    EXPECT_EQ(map.learningOptions.resolution, 0.1);
    EXPECT_EQ(map.learningOptions.optimisers,
              std::vector<samplemap::Optimiser>{samplemap::Optimiser::KMeans});
    EXPECT_EQ(map.input(), (CSampleBasedMap::TInputFingerprint{"old.log", 1234}));
    EXPECT_EQ(map.likelihoodOptions, CSampleBasedMap::TLikelihoodOptions());
    // Before the key fuzzy_rule, fuzzy k-means stopped each independent part on its own.
    EXPECT_EQ(map.learningOptions.fuzzy_rule, samplemap::FuzzyRule::PerPart);
}

TEST_F(SampleMapFiles, LoadsTheVersion1Layout) {
    const std::vector<Eigen::Vector2d> points = {{1.5, -2.25}, {0.1, 0.2}};
    CSampleBasedMap::TLikelihoodOptions likelihood;
    likelihood.mixture.sigma = 0.2;
    likelihood.decimation = 7;
    const std::string path =
        write_file("v1.samplemap", gzipped(binary_options_archive(points, likelihood)));
    CSampleBasedMap map;
    map.loadFromFile(path);
    EXPECT_EQ(map.points(), points);
    EXPECT_EQ(map.learningOptions.resolution, 0.1);
    EXPECT_EQ(map.likelihoodOptions, likelihood);
    EXPECT_TRUE(map.learningReport().stages.empty());
}

/// A version-2 file: options as (key, value) text, and the report with int32 iterations per
/// optimiser stage.
std::string version_2_archive(std::int32_t sa_iterations) {
    samplemap::test::Version2Contents contents;
    contents.options = {{"sigma", "0.07"}, {"optimisers", "sa"}};
    contents.input_name = "v2.log";
    contents.input_scans = 99;
    contents.parameter = 0.25;
    contents.reducer_runs = 3;
    contents.stages = {{"sa", sa_iterations, -100.5, -90.25}};
    contents.log_likelihood = -90.25;
    contents.squared_error = 0.001;
    return samplemap::test::version_2_archive(contents);
}

TEST_F(SampleMapFiles, LoadsTheVersion2LayoutWithItsInt32Iterations) {
    const std::string path = write_file("v2.samplemap", gzipped(version_2_archive(2'000'000'000)));
    CSampleBasedMap map;
    map.loadFromFile(path);
    EXPECT_EQ(map.points(), (std::vector<Eigen::Vector2d>{{1.5, -2.25}, {0.1, 0.2}}));
    EXPECT_EQ(map.learningOptions.sigma, 0.07);
    EXPECT_EQ(map.learningOptions.fuzzy_rule, samplemap::FuzzyRule::PerPart);
    EXPECT_EQ(map.input(), (CSampleBasedMap::TInputFingerprint{"v2.log", 99}));
    const samplemap::LearningReport& report = map.learningReport();
    EXPECT_EQ(report.parameter, 0.25);
    EXPECT_EQ(report.reducer_runs, 3);
    ASSERT_EQ(report.stages.size(), 1u);
    EXPECT_EQ(report.stages[0].optimiser, samplemap::Optimiser::Annealing);
    EXPECT_EQ(report.stages[0].iterations, 2'000'000'000u);
    EXPECT_EQ(report.stages[0].log_likelihood_after, -90.25);
    EXPECT_EQ(report.squared_error, 0.001);

    const std::string negative =
        write_file("v2-negative.samplemap", gzipped(version_2_archive(-5)));
    try {
        map.loadFromFile(negative);
        ADD_FAILURE() << "a negative iteration count loaded";
    } catch (const samplemap::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("claims -5 iterations"), std::string::npos)
            << e.what();
    }
}

TEST_F(SampleMapFiles, TruncatedAndCorruptFilesAreOneLineErrorsAndLeaveTheMapAlone) {
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log("intel"));
    const CSampleBasedMap original = intel_map();
    mrpt::io::CMemoryStream buffer;
    mrpt::serialization::archiveFrom(buffer) << original;
    const auto* data = static_cast<const char*>(buffer.getRawBufferData());
    const std::string raw(data, data + buffer.getTotalBytesCount());
    const std::size_t header = 1 + std::string(CSampleBasedMap::className).size() + 1;

    CSampleBasedMap target;
    target.setPoints({{1, 2}}, {"kept", 1});
    const auto expect_error = [&](const std::string& name, const std::string& bytes,
                                  const std::string& what) {
        const std::string path = write_file(name, bytes);
        try {
            target.loadFromFile(path);
            ADD_FAILURE() << name << " loaded";
        } catch (const samplemap::InputError& e) {
            const std::string message = e.what();
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
            EXPECT_NE(message.find(path), std::string::npos) << message;
            EXPECT_NE(message.find(what), std::string::npos) << message;
        }
        EXPECT_EQ(target.points(), (std::vector<Eigen::Vector2d>{{1, 2}}));
    };
    // Cut anywhere: in the header, inside the points, inside the options, before the end flag.
    for (const std::size_t cut :
         {std::size_t{3}, header + 5, header + 8 + 16 * 100 + 3, raw.size() - 20, raw.size() - 1})
        expect_error("cut" + std::to_string(cut), gzipped(raw.substr(0, cut)), "");
    expect_error("cut-gz", gzipped(raw).substr(0, 200), "truncated");

    // A count the file cannot back: an error after reading what is there, no 16 GB allocation.
    // (Cut after the real points, whose bytes are all in range: what follows them, read as
    // points, would be refused for lying beyond the coordinate bound first.)
    const std::size_t points_end = header + 8 + 16 * original.points().size();
    std::string huge = raw.substr(0, points_end);
    const std::uint64_t billion = 1'000'000'000;
    std::memcpy(&huge[header], &billion, sizeof billion);
    expect_error("billion", gzipped(huge), "truncated");
    std::string absurd = raw;
    const std::uint64_t too_many = std::uint64_t{1} << 40;
    std::memcpy(&absurd[header], &too_many, sizeof too_many);
    expect_error("absurd", gzipped(absurd), "claims 1099511627776 points");

    std::string newer = raw;
    newer[header - 1] = 7;
    expect_error("newer", gzipped(newer), "archive version 7 is newer");
    std::string other_class = raw;
    other_class[5] = 'X';
    expect_error("other", gzipped(other_class),
                 "corrupt .samplemap: unknown class 'sampXemap::mrpt_adapter::CSampleBasedMap'");
    expect_error("text", "format samplemap-text 1\npoints 3\n1 2 0 0 0\n", "not a .samplemap file");
    expect_error("empty-ish", "hello\n", "not a .samplemap file");

    // Values an .ini would refuse are refused in a file too: the options are (key, value)
    // strings, and sigma's "0.06" becomes "6000".
    const std::string sigma_entry = std::string("\x05\0\0\0sigma\x04\0\0\0", 13) + "0.06";
    const std::size_t sigma_at = raw.find(sigma_entry);
    ASSERT_NE(sigma_at, std::string::npos);
    std::string wide = raw;
    wide.replace(sigma_at + 13, 4, "6000");
    expect_error("sigma", gzipped(wide), "option sigma: must lie from 0.0001 to 1000 m");

    // Every single-byte corruption of the options either loads, with options that pass the
    // .ini's checks, or is an InputError.
    for (std::size_t i = header + 8 + 16 * original.points().size(); i < raw.size(); ++i) {
        std::string flipped = raw;
        flipped[i] = static_cast<char>(flipped[i] ^ 0x5a);
        const std::string path = write_file("flip", gzipped(flipped));
        CSampleBasedMap map;
        try {
            map.loadFromFile(path);
            EXPECT_NO_THROW(samplemap::validate(map.learningOptions)) << "byte " << i;
            EXPECT_EQ(map.likelihoodOptions.problem(), "") << "byte " << i;
        } catch (const samplemap::InputError&) {
        }
    }
}

TEST_F(SampleMapFiles, WritesItsRepresentationAndDrawsItself) {
    CSampleBasedMap map;
    map.setPoints({{0, 0}, {1, 0.5}, {2, 1}}, {"three", 3});
    const std::string prefix = (dir / "map").string();
    map.saveMetricMapRepresentationToFile(prefix);
    EXPECT_EQ(samplemap::test::slurp(prefix + "_points.txt"), "0 0\n1 0.5\n2 1\n");
    EXPECT_EQ(samplemap::test::slurp(prefix + ".png").substr(1, 3), "PNG");
    mrpt::opengl::CSetOfObjects scene;
    map.getVisualizationInto(scene);
    EXPECT_EQ(scene.size(), 1u);
    ASSERT_TRUE(map.getAsSimplePointsMap());
    EXPECT_EQ(map.getAsSimplePointsMap()->size(), 3u);
}

}  // namespace

namespace {

TEST(CSampleBasedMapIni, TheSharedExampleLoadsWithItsComments) {
    const std::string path =
        std::string(SAMPLEMAP_SOURCE_DIR) + "/share/samplemap/sample-based-map.ini";
    const auto maps = maps_from_ini(samplemap::test::slurp(path));
    const auto map = maps.mapByClass<CSampleBasedMap>();
    ASSERT_TRUE(map);
    EXPECT_EQ(map->learningOptions.reducer, samplemap::ReduceMethod::IncrementalClustering);
    EXPECT_EQ(map->learningOptions.size, "auto");
    EXPECT_EQ(map->likelihoodOptions.mixture.sigma, 0.10);
    EXPECT_EQ(map->likelihoodOptions.mixture.cutoff, 4.0);  // commented out: the default
}

}  // namespace

namespace {

TEST(CSampleBasedMapLearning, CopiesAndClonesCarryTheDataNotTheCaches) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    const mrpt::maps::CSimpleMap simplemap = load_simplemap(kMalaga);
    CSampleBasedMap map;
    map.loadFromProbabilisticPosesAndObservations(simplemap);
    const CSampleBasedMap pending = map;  // scans not learned yet: the copy learns them alike
    const auto scan =
        std::get<1>(simplemap.get(5))->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
    const mrpt::poses::CPose3D pose = std::get<0>(simplemap.get(5))->getMeanVal();
    const double value = map.computeObservationLikelihood(*scan, pose);  // learns, builds
    EXPECT_EQ(pending.points(), map.points());

    const std::unique_ptr<mrpt::rtti::CObject> clone(map.clone());
    auto* copy = dynamic_cast<CSampleBasedMap*>(clone.get());
    ASSERT_NE(copy, nullptr);
    EXPECT_EQ(copy->points(), map.points());
    EXPECT_EQ(copy->computeObservationLikelihood(*scan, pose), value);
    copy->likelihoodOptions.mixture.sigma = 0.3;  // the copy rebuilds its own lattice
    EXPECT_NE(copy->computeObservationLikelihood(*scan, pose), value);
    EXPECT_EQ(map.computeObservationLikelihood(*scan, pose), value);
    copy->clear();
    EXPECT_TRUE(copy->isEmpty());
    EXPECT_FALSE(map.isEmpty());
}

}  // namespace

namespace {

TEST(CSampleBasedMapIni, FileLoadsALearnedMapAndTheIniSetsItsLikelihood) {
    CSampleBasedMap learned;
    learned.learningOptions.sigma = 0.04;
    learned.learningOptions.reducer = samplemap::ReduceMethod::FarthestPoint;
    learned.learningOptions.size = "3";
    learned.setPoints({{0.5, 1.5}, {2, -1}, {3.25, 0}}, {"toy.log", 30});
    const std::string path = (samplemap::test::scratch_dir() / "learned.samplemap").string();
    learned.saveToFile(path);

    const auto maps = maps_from_ini(
        "[MetricMap]\nCSampleBasedMap_count=1\n"
        "[MetricMap_CSampleBasedMap_00_creationOpts]\nfile=" +
        path +
        "\n[MetricMap_CSampleBasedMap_00_likelihoodOpts]\n"
        "sigma=0.15\n");
    const auto map = maps.mapByClass<CSampleBasedMap>();
    ASSERT_TRUE(map);
    EXPECT_EQ(map->points(), learned.points());
    EXPECT_EQ(map->learningOptions.sigma, 0.04);
    EXPECT_EQ(map->learningOptions, learned.learningOptions);
    EXPECT_EQ(map->input(), learned.input());
    EXPECT_EQ(map->likelihoodOptions.mixture.sigma, 0.15);

    const std::string missing = error_of([&] {
        maps_from_ini(
            "[MetricMap]\nCSampleBasedMap_count=1\n"
            "[MetricMap_CSampleBasedMap_00_creationOpts]\nfile=" +
            path + ".nope\n");
    });
    EXPECT_NE(missing.find(path + ".nope: no such file"), std::string::npos) << missing;
}

}  // namespace
