#pragma once
// Hand-written .samplemap archives in the layouts older releases wrote (versions 0 to 2; the
// layouts are described in CSampleBasedMap_files.cpp), so that the loader's support for them is
// tested against bytes no current writer produces.

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/serialization/CArchive.h>
#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "samplemap/mrpt/CSampleBasedMap.h"

namespace samplemap::test {

/// The class header MRPT writes before an object's payload: name length with the high bit set,
/// the name, and the payload's version.
inline void begin_sample_map_object(mrpt::serialization::CArchive& out, std::uint8_t version) {
    const std::string name = "samplemap::mrpt_adapter::CSampleBasedMap";
    out << static_cast<std::int8_t>(name.size() | 0x80);
    out.WriteBuffer(name.data(), name.size());
    out << version;
}

inline std::string end_sample_map_object(mrpt::serialization::CArchive& out,
                                         const mrpt::io::CMemoryStream& buffer) {
    out << static_cast<std::uint8_t>(0x88);  // MRPT's end-of-object flag
    const auto* data = static_cast<const char*>(buffer.getRawBufferData());
    return std::string(data, data + buffer.getTotalBytesCount());
}

inline void write_likelihood_options(
    mrpt::serialization::CArchive& out,
    const mrpt_adapter::CSampleBasedMap::TLikelihoodOptions& likelihood) {
    out << likelihood.mixture.sigma << likelihood.mixture.cutoff
        << likelihood.mixture.outlier_weight << static_cast<std::uint32_t>(likelihood.decimation)
        << likelihood.mixture.lattice_step;
}

/// Version 0: the map and its learning as binary fields, no likelihood options; version 1: the
/// same followed by `likelihood`.
inline std::string binary_options_archive(
    const std::vector<Eigen::Vector2d>& points,
    const std::optional<mrpt_adapter::CSampleBasedMap::TLikelihoodOptions>& likelihood =
        std::nullopt) {
    mrpt::io::CMemoryStream buffer;
    auto out = mrpt::serialization::archiveFrom(buffer);
    begin_sample_map_object(out, likelihood ? 1 : 0);
    out << static_cast<std::uint64_t>(points.size());
    for (const auto& p : points)
        out << p.x() << p.y();
    out << 0.05;                                                    // sigma
    out << std::string("gbs") << 0.1 << 0.0 << 0.0 << 0.05 << 0.5;  // reducer, res, origin, r, ψ
    out << std::string("") << static_cast<std::uint32_t>(1) << std::string("kmeans");
    out << 0.01 << static_cast<std::uint64_t>(0) << 10.0 << static_cast<std::int32_t>(0);
    out << std::string("old.log") << static_cast<std::uint64_t>(1234);
    if (likelihood) write_likelihood_options(out, *likelihood);
    return end_sample_map_object(out, buffer);
}

/// What a version-2 file holds besides its two points (1.5, -2.25) and (0.1, 0.2).
struct Version2Contents {
    struct Stage {
        std::string optimiser;
        std::int32_t iterations = 0;  // version 2 stored iteration counts as int32
        double log_likelihood_before = 0.0;
        double log_likelihood_after = 0.0;
    };
    std::vector<std::pair<std::string, std::string>> options;  // (key, value) text, in order
    std::string input_name = "hand-made.log";
    std::uint64_t input_scans = 2;
    double parameter = 0.05;
    std::int32_t reducer_runs = 1;
    std::vector<Stage> stages;
    double log_likelihood = -1.0;
    double squared_error = 0.0;
};

/// Version 2: options as (key, value) text, the input fingerprint, default likelihood options
/// and the learning report.
inline std::string version_2_archive(const Version2Contents& contents) {
    mrpt::io::CMemoryStream buffer;
    auto out = mrpt::serialization::archiveFrom(buffer);
    begin_sample_map_object(out, 2);
    out << static_cast<std::uint64_t>(2) << 1.5 << -2.25 << 0.1 << 0.2;
    out << static_cast<std::uint32_t>(contents.options.size());
    for (const auto& [key, value] : contents.options)
        out << key << value;
    out << contents.input_name << contents.input_scans;
    write_likelihood_options(out, mrpt_adapter::CSampleBasedMap::TLikelihoodOptions{});
    out << contents.parameter << contents.reducer_runs
        << static_cast<std::uint32_t>(contents.stages.size());
    for (const auto& stage : contents.stages)
        out << stage.optimiser << stage.iterations << stage.log_likelihood_before
            << stage.log_likelihood_after;
    out << contents.log_likelihood << contents.squared_error;
    return end_sample_map_object(out, buffer);
}

}  // namespace samplemap::test
