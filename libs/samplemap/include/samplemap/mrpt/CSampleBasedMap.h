// CSampleBasedMap: a sample-based map as a metric map of MRPT's framework, so that stock MRPT
// applications (pf-localization, rawlog-edit) create, fill, save and localise with it from
// .ini text once libsamplemap is loaded.
#pragma once

#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/maps/CMetricMap.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/obs_frwds.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "samplemap/learning/learn.h"
#include "samplemap/localisation/scan_likelihood.h"
#include "samplemap/mrpt/register_classes.h"
#include "samplemap/types.h"

namespace samplemap::mrpt_adapter {

/// A set of real laser end-points (samples) learned from aligned scans, and the mixture of
/// Gaussians over them (Eq. 2.4) as its observation model.
///
/// Derived from CMetricMap, not CSimplePointsMap: a points map stores float coordinates,
/// treats every insertion as final map content, and scores scans by clamped nearest-neighbour
/// distances; this map keeps double coordinates (every point is a measurement, to the bit),
/// learns its points from the inserted scans with Chapter 3's reducers and Chapter 4's
/// optimisers, and scores scans by the thesis's mixture. What a points map offers (ICP,
/// rendering) stays available through getAsSimplePointsMap().
///
/// Life cycle: insertObservation() stores 2-D scans (and throws std::invalid_argument for a
/// scan with a non-finite or absurd pose or bearing); learn() runs the pipeline of
/// learningOptions over every scan inserted since clear() and replaces the points. Any use of
/// the points (likelihood, saving, drawing) learns first when scans are waiting, so a map
/// MRPT fills by itself (pf-localization's map_file=*.simplemap) is learned when first used.
/// The scans stay until clear(), so a later learning step sees all the data. Learning on
/// first use never throws (MRPT may first use the map in any thread): if it fails, the map
/// stays empty and says why once on stderr and in learningError().
///
/// In an .ini (`[MetricMap] CSampleBasedMap_count=1`), with prefix MetricMap_CSampleBasedMap_00:
///   _creationOpts:   file (a learned .samplemap to start from), and MRPT's generic
///                    enableSaveAs3DObject, enableObservationLikelihood, enableObservationInsertion
///   _learningOpts:   the keys of samplemap::learning_option_keys() (sigma, reducer, resolution,
///                    origin, radius, threshold, size, optimisers, epsilon, sa_*, seed,
///                    max_range, threads)
///   _likelihoodOpts: sigma, cutoff, outlier_weight, decimation, lattice_step (see
///                    TLikelihoodOptions)
/// A key these sections do not know is an error, not silently ignored.
class CSampleBasedMap : public mrpt::maps::CMetricMap {
    DEFINE_SERIALIZABLE(CSampleBasedMap, samplemap::mrpt_adapter)

  public:
    /// The learning pipeline (samplemap::LearningOptions: σ, reducer, size, optimisers, seed …)
    /// as MRPT loadable options: the .ini section holds the same keys, checked by the same
    /// rules, as rawlog-reducer's flags.
    struct TLearningOptions : public mrpt::config::CLoadableOptions, public LearningOptions {
        TLearningOptions() = default;
        TLearningOptions(const LearningOptions& options) : LearningOptions(options) {}
        /// Throws std::invalid_argument naming section and key for an unknown key or a bad
        /// value.
        void loadFromConfigFile(const mrpt::config::CConfigFileBase& source,
                                const std::string& section) override;
        void saveToConfigFile(mrpt::config::CConfigFileBase& target,
                              const std::string& section) const override;
        /// Equal in every key a map file records.
        bool operator==(const TLearningOptions& other) const {
            return same_recorded_options(*this, other);
        }
    };

    /// The observation model for localisation (see ScanLikelihoodOptions).
    struct TLikelihoodOptions : public mrpt::config::CLoadableOptions {
        ScanLikelihoodOptions mixture;
        unsigned decimation = 10;  ///< use every n-th beam of a scan

        void loadFromConfigFile(const mrpt::config::CConfigFileBase& source,
                                const std::string& section) override;
        void saveToConfigFile(mrpt::config::CConfigFileBase& target,
                              const std::string& section) const override;
        /// Empty when the options can be used, else the first problem as "key: what is wrong".
        std::string problem() const;
        bool operator==(const TLikelihoodOptions& other) const;
    };

    /// What the points were learned from.
    struct TInputFingerprint {
        std::string name;           ///< the log's file name, or what inserted the scans
        std::uint64_t samples = 0;  ///< samples in the data the map was learned from
        bool operator==(const TInputFingerprint& other) const {
            return name == other.name && samples == other.samples;
        }
    };

    /// How the points are learned; learningOptions.sigma is the mixture's σ (Eq. 2.7).
    TLearningOptions learningOptions;
    TLikelihoodOptions likelihoodOptions;

    CSampleBasedMap() = default;

    /// Runs the learning pipeline over every scan inserted since clear(), replacing the points.
    /// Throws OptionError or std::invalid_argument when the options cannot work on the data
    /// (a size larger than the data).
    void learn();
    /// Why the last learning on first use failed (the map then stays empty), or empty. A first
    /// use never throws: it may come from any of MRPT's threads.
    const std::string& learningError() const;
    /// Scans inserted but not learned yet.
    bool hasPendingScans() const;
    /// The scans inserted since clear().
    const ScanLog& insertedScans() const { return m_scans; }

    /// The map's points; learns first if scans are waiting.
    const std::vector<Eigen::Vector2d>& points() const;
    /// Sets the points directly and forgets any scans and learning report.
    void setPoints(std::vector<Eigen::Vector2d> points, TInputFingerprint input);
    /// Takes a map learned by samplemap::learn() with `options` (rawlog-reducer's way), from the
    /// log named `input_name`, with its report; forgets any scans.
    void setLearnedMap(const LearnedMap& learned, const LearningOptions& options,
                       const std::string& input_name);
    const TInputFingerprint& input() const;
    /// What the last learning did (the size search's result, each optimiser's iterations and
    /// log-likelihoods, the final log-likelihood and squared error); recorded in .samplemap
    /// files without the timings. Empty stages and zeros for a map given by setPoints().
    const LearningReport& learningReport() const;

    /// The .samplemap file: this map as a gzipped MRPT archive.
    std::string toFileBytes() const;
    /// Writes toFileBytes() to a temporary file beside `path`, then renames it into place.
    /// Throws OutputError naming the file.
    void saveToFile(const std::string& path) const;
    /// Reads a .samplemap archive. Throws InputError (one line, naming the file) for anything
    /// unreadable, including options outside their limits; the map is left unchanged then.
    void loadFromFile(const std::string& path);
    /// loadFromFile() from a file's bytes (gunzipped), read by the caller; `path` names it in
    /// errors.
    void loadFromData(const std::string& bytes, const std::string& path);
    /// True when `bytes` (gunzipped) start like a .samplemap archive, so a caller that has read
    /// a file once can tell maps from logs.
    static bool isSampleMapData(const std::string& bytes);

    /// ln p(scan | pose): Σ over every decimation-th valid beam of ln p(end-point), the
    /// mixture of Eq. 2.4 over the map points with an outlier floor.
    double scanLogLikelihood(const mrpt::obs::CObservation2DRangeScan& scan,
                             const mrpt::poses::CPose3D& robotPose) const;

    // CMetricMap
    bool isEmpty() const override;
    /// PREFIX_points.txt ("x y" per line) and PREFIX.png (a top-down picture).
    void saveMetricMapRepresentationToFile(const std::string& prefix) const override;
    std::string asString() const override;
    void getVisualizationInto(mrpt::opengl::CSetOfObjects& outObj) const override;
    /// The points in float precision, for MRPT algorithms that need a points map (ICP).
    const mrpt::maps::CSimplePointsMap* getAsSimplePointsMap() const override;

    MAP_DEFINITION_START(CSampleBasedMap)
    std::string file;  ///< a learned .samplemap the map starts from; empty: start empty
    TLearningOptions learningOpts;
    TLikelihoodOptions likelihoodOpts;
    MAP_DEFINITION_END(CSampleBasedMap)

  private:
    void internal_clear() override;
    bool internal_insertObservation(
        const mrpt::obs::CObservation& obs,
        const std::optional<const mrpt::poses::CPose3D>& robotPose = std::nullopt) override;
    double internal_computeObservationLikelihood(
        const mrpt::obs::CObservation& obs, const mrpt::poses::CPose3D& takenFrom) const override;
    bool internal_canComputeObservationLikelihood(
        const mrpt::obs::CObservation& obs) const override;

    /// Learning is the one step that changes a const map's data: it computes the points the
    /// inserted scans already determine. The caller holds m_derived->mutex.
    void learnLocked() const;
    bool pendingLocked() const;
    void learnIfPending() const;
    const ScanLikelihood& likelihoodModel() const;

    // The map's data. Mutable because the first use of a map with waiting scans learns.
    mutable std::vector<Eigen::Vector2d> m_points;
    mutable TInputFingerprint m_input;
    mutable LearningReport m_report;
    mutable std::string m_learningError;
    mutable std::size_t m_learnedScans = 0;  ///< scans of m_scans the points were learned from
    ScanLog m_scans;

    /// What is derived from the data on demand, and the lock that guards deriving it.
    struct Derived {
        std::mutex mutex;
        std::optional<ScanLikelihood> likelihood;
        TLikelihoodOptions likelihoodFor;  ///< the options `likelihood` was built with
        std::optional<mrpt::maps::CSimplePointsMap> simplePoints;
    };
    /// Holds a Derived that a copied or assigned map starts afresh, so that the map's own
    /// copy and assignment stay the compiler's (MRPT's clone() copies maps).
    struct FreshOnCopy {
        std::unique_ptr<Derived> value = std::make_unique<Derived>();
        FreshOnCopy() = default;
        FreshOnCopy(const FreshOnCopy&) : FreshOnCopy() {}
        FreshOnCopy& operator=(const FreshOnCopy&) {
            value = std::make_unique<Derived>();
            return *this;
        }
        Derived* operator->() const { return value.get(); }
        Derived& operator*() const { return *value; }
    };
    FreshOnCopy m_derived;
    void forgetDerived() const;
    void forgetDerivedLocked() const;
};

}  // namespace samplemap::mrpt_adapter
