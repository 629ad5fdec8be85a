// CSampleBasedMap: a sample-based map as a metric map of MRPT's framework, so that stock MRPT
// applications (pf-localization, rawlog-edit, observations2map) create, fill, save, align to
// and localise with it from .ini text once libsamplemap is loaded.
#pragma once

#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/maps/CMetricMap.h>
#include <mrpt/maps/CPointsMap.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPoint3D.h>
#include <mrpt/obs/obs_frwds.h>

#include <Eigen/Core>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "samplemap/io/map_file.h"
#include "samplemap/learning/learn.h"
#include "samplemap/localisation/scan_likelihood.h"
#include "samplemap/mrpt/register_classes.h"
#include "samplemap/types.h"

namespace samplemap {
class PointGrid;
}

namespace samplemap::mrpt_adapter {

/// A set of real laser end-points (samples) learned from aligned scans, and the mixture of
/// Gaussians over them (Eq. 2.4) as its observation model.
///
/// A CPointsMap whose points are the learned samples, so that MRPT code written for points maps
/// (CICP's Levenberg-Marquardt and 3-D alignment, CMultiMetricMap's matching ratio, k-d tree
/// queries) takes it. Unlike a points map it keeps double coordinates (every point is a
/// measurement, to the bit; CPointsMap's float arrays are a copy of them, refreshed whenever the
/// points change), learns its points from the inserted scans with Chapter 3's reducers and
/// Chapter 4's optimisers rather than keeping every insertion, and scores scans by the thesis's
/// mixture rather than clamped nearest-neighbour distances: CPointsMap's insertion, likelihood
/// and their options (insertionOptions, CPointsMap::likelihoodOptions) are not used. CPointsMap's
/// writers through its virtual storage (insertPoint, setSize, resize, insertAnotherMap,
/// addFrom, loadFromRangeScan, PLY import, assignment) change the map's points; those that write
/// the float arrays directly (setPoint, setPointFast, setAllPoints, changeCoordinatesReference,
/// applyDeletionMask and the clipping built on it) change that copy only: change the map
/// through setPoints().
///
/// Life cycle: insertObservation() stores 2-D scans (and throws std::invalid_argument for a
/// scan with a non-finite or absurd pose or bearing); learn() runs the pipeline of
/// learningOptions over every scan inserted since clear() and replaces the points. Any use of
/// the points (likelihood, saving, drawing) learns first when scans are waiting, so a map
/// MRPT fills by itself (pf-localization's map_file=*.simplemap) is learned when first used.
/// The scans stay until clear(), so a later learning step sees all the data. Learning on
/// first use never throws (MRPT may first use the map in any thread): if it fails, the map
/// stays empty and says why once on stderr and in learningError(). An empty map (nothing
/// learned or loaded, an empty file, a failed learning) scores every scan 0 at every pose and
/// says so, and why, once per map object on stderr when first asked for a likelihood.
///
/// A loaded map (loadFromFile(), an MRPT archive, or `file=` in the .ini) is the map: MRPT's
/// apps fill every map they create (pf-localization from map_file=, observations2map from
/// its simplemap), and a learned map must survive that. So for a loaded map
///   - clear() drops the inserted scans and returns to the loaded points (MRPT clears a map
///     before filling it, e.g. in loadFromProbabilisticPosesAndObservations());
///   - with loadedMapInsertion Ignore (the default; .ini `on_insert=ignore`) insertions are
///     ignored: insertObservation() returns false, and the first one says so on stderr;
///   - with Append (`on_insert=append`) the inserted scans are learned with the map's own
///     pipeline (learningOptions, as loaded) and the points learned from them that the map
///     does not hold yet are added to the loaded ones. "Holds" is exact equality of the
///     coordinates: the points are real samples, so the same scans inserted again (the map's
///     own simplemap) learn the very same points and add none, while a point a new scan puts
///     a millimetre from a held one is new data and is added.
/// setPoints() and setLearnedMap() make a map that is not loaded.
///
/// ICP: determineMatching2D() and determineMatching3D() pair the points of a points map (a
/// scan's, say) with virtual points between this map's points, so
/// mrpt::slam::CICP::Align(&sampleMap, &scanPoints, ...) works with every ICP_algorithm MRPT
/// has and CICP::Align3D() with its classic one. size() and getPoint() read the points as
/// CSimplePointsMap's accessors do.
///
/// In an .ini (`[MetricMap] CSampleBasedMap_count=1`), with prefix MetricMap_CSampleBasedMap_00:
///   _creationOpts:   file (a learned .samplemap to start from), on_insert (ignore or append:
///                    what insertions do to that loaded map, see above), and MRPT's generic
///                    enableSaveAs3DObject, enableObservationLikelihood, enableObservationInsertion
///   _learningOpts:   the keys of samplemap::learning_option_keys() (sigma, reducer, resolution,
///                    origin, radius, threshold, size, optimisers, epsilon, sa_*, seed,
///                    max_range, threads)
///   _likelihoodOpts: sigma, cutoff, outlier_weight, decimation, lattice_step (see
///                    TLikelihoodOptions)
/// A key these sections do not know is an error, not silently ignored.
class CSampleBasedMap : public mrpt::maps::CPointsMap {
    DEFINE_SERIALIZABLE(CSampleBasedMap, samplemap::mrpt_adapter)

  public:
    /// The learning pipeline (samplemap::LearningOptions: σ, reducer, size, optimisers, seed …)
    /// as MRPT loadable options: the .ini section holds the same keys, checked by the same
    /// rules, as rawlog-reducer's flags.
    /// A map learned for localisation takes its size from the data: size=auto
    /// (defaults::localisation_size) unless the section picks the size otherwise (size=, the
    /// reducer's resolution= or radius=, reducer=none).
    struct TLearningOptions : public mrpt::config::CLoadableOptions, public LearningOptions {
        TLearningOptions() { size = defaults::localisation_size; }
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

    /// The observation model for localisation (samplemap::MapLikelihoodOptions) as MRPT
    /// loadable options.
    struct TLikelihoodOptions : public mrpt::config::CLoadableOptions, public MapLikelihoodOptions {
        TLikelihoodOptions() = default;
        TLikelihoodOptions(const MapLikelihoodOptions& options) : MapLikelihoodOptions(options) {}
        void loadFromConfigFile(const mrpt::config::CConfigFileBase& source,
                                const std::string& section) override;
        void saveToConfigFile(mrpt::config::CConfigFileBase& target,
                              const std::string& section) const override;
    };

    /// What the points were learned from.
    using TInputFingerprint = samplemap::InputFingerprint;

    /// What inserting observations does to a loaded map.
    enum class TLoadedMapInsertion {
        Ignore,  ///< the map stays the loaded one; insertions return false (one notice)
        Append   ///< inserted scans are learned and their points added to the loaded ones
    };

    /// How the points are learned; learningOptions.sigma is the mixture's σ (Eq. 2.7).
    TLearningOptions learningOptions;
    TLikelihoodOptions likelihoodOptions;
    /// Used only when the map is loaded (isLoaded()).
    TLoadedMapInsertion loadedMapInsertion = TLoadedMapInsertion::Ignore;

    CSampleBasedMap() = default;
    /// CPointsMap cannot be copied by the compiler (its copy calls a virtual): a copy holds the
    /// same points, scans, options and state, and builds its derived models afresh.
    CSampleBasedMap(const CSampleBasedMap& other);
    CSampleBasedMap& operator=(const CSampleBasedMap& other);
    ~CSampleBasedMap() override = default;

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
    /// True when the map's points came from a file or an archive (see the class comment).
    bool isLoaded() const { return m_loaded.has_value(); }
    /// What the last learning did (the size search's result, each optimiser's iterations and
    /// log-likelihoods, the final log-likelihood and squared error); recorded in .samplemap
    /// files without the timings. Empty stages and zeros for a map given by setPoints().
    const LearningReport& learningReport() const;

    /// The map's content as the core stores it (samplemap/io/map_file.h); learns first if
    /// scans are waiting.
    samplemap::StoredMap toStoredMap() const;
    /// The .samplemap file (samplemap::map_file_bytes(toStoredMap())): this map as a gzipped
    /// MRPT archive.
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

    // Read access as CSimplePointsMap's (z is 0); points() is the same data in double.
    /// Number of points; learns first if scans are waiting.
    std::size_t size() const { return points().size(); }
    /// Point `index`; throws std::out_of_range for index >= size().
    void getPoint(std::size_t index, double& x, double& y) const;
    void getPoint(std::size_t index, double& x, double& y, double& z) const;
    void getPoint(std::size_t index, float& x, float& y) const;
    void getPoint(std::size_t index, float& x, float& y, float& z) const;
    void getPoint(std::size_t index, mrpt::math::TPoint2D& p) const;
    void getPoint(std::size_t index, mrpt::math::TPoint3D& p) const;

    /// ln p(scan | pose): Σ over every decimation-th valid beam of ln p(end-point), the
    /// mixture of Eq. 2.4 over the map points with an outlier floor.
    double scanLogLikelihood(const mrpt::obs::CObservation2DRangeScan& scan,
                             const mrpt::poses::CPose3D& robotPose) const;
    /// Every byte of the likelihood model scanLogLikelihood() builds for likelihoodOptions
    /// (ScanLikelihood::memory_bytes: its lattice, or its search grid), besides the points;
    /// builds the model if it is not built yet.
    std::size_t localisationModelBytes() const;
    /// Every byte the points take as this map holds them: the double coordinates and
    /// CPointsMap's float arrays (x, y, z), their capacity counted; and, while MRPT keeps them,
    /// the simple points map getAsSimplePointsMap() made and the matching grid.
    std::size_t pointsBytes() const;

    // CMetricMap
    bool isEmpty() const override;
    /// PREFIX_points.txt ("x y" per line), PREFIX.png (a top-down picture) and PREFIX.samplemap
    /// (the map, for loadFromFile() and `file=`), all or none. Throws OutputError naming the
    /// file.
    void saveRepresentationFiles(const std::string& prefix) const;

    // CMetricMap overrides MRPT may call from its threads (pf-localization saves and draws in
    // worker threads, where an exception ends the program) never throw: a failure is one line
    // on stderr, once per map and kind ("CSampleBasedMap: saving the map failed: ..."), and
    // the override returns what MRPT's own maps return: nothing saved or drawn, likelihood 0
    // (every pose alike, as an empty map), no matching pairs, no points map.
    /// saveRepresentationFiles(), its failure reported.
    void saveMetricMapRepresentationToFile(const std::string& prefix) const override;
    std::string asString() const override;
    void getVisualizationInto(mrpt::opengl::CSetOfObjects& outObj) const override;
    /// The points in float precision, for MRPT algorithms that need a points map (ICP).
    const mrpt::maps::CSimplePointsMap* getAsSimplePointsMap() const override;
    /// Pairs every decimation-th point of `otherMap` (a CPointsMap, else std::invalid_argument),
    /// placed at otherMapPose, whose nearest point of this map lies closer than
    /// params.maxDistForCorrespondence + params.maxAngularDistForCorrespondence × its distance
    /// from params.angularDistPivotPoint, as CPointsMap does. The pair's map point is virtual:
    /// the point closest to it of those dividing the segment from the nearest map point
    /// (globalIdx) to the second nearest into parts of at most 1 cm, so that ICP fits the
    /// surface between a sparse map's points rather than the points. onlyUniqueRobust keeps,
    /// of pairs sharing a nearest map point, the closest. Neighbours come from a PointGrid.
    /// Parameters it cannot use throw std::invalid_argument, as CPointsMap asserts them.
    void determineMatching2D(const mrpt::maps::CMetricMap* otherMap,
                             const mrpt::poses::CPose2D& otherMapPose,
                             mrpt::tfest::TMatchingPairList& correspondences,
                             const mrpt::maps::TMatchingParams& params,
                             mrpt::maps::TMatchingExtraResults& extraResults) const override;
    /// determineMatching2D() in space: the other map's points placed by a 3-D pose, each paired
    /// as there by its (x, y), with the squared distance and the reach measured in 3-D. The
    /// map lies in z = 0, so the nearest map point in 3-D is the nearest in the plane.
    void determineMatching3D(const mrpt::maps::CMetricMap* otherMap,
                             const mrpt::poses::CPose3D& otherMapPose,
                             mrpt::tfest::TMatchingPairList& correspondences,
                             const mrpt::maps::TMatchingParams& params,
                             mrpt::maps::TMatchingExtraResults& extraResults) const override;
    /// The share of the other map's points (its getAsSimplePointsMap() when it is no points
    /// map), placed at otherMapPose, whose nearest map point lies within params.maxDistForCorr
    /// in 3-D: determineMatching3D()'s ratio, CPointsMap's rule; 0 for a map that has no
    /// points to offer.
    float compute3DMatchingRatio(const mrpt::maps::CMetricMap* otherMap,
                                 const mrpt::poses::CPose3D& otherMapPose,
                                 const mrpt::maps::TMatchingRatioParams& params) const override;
    /// The squared distance from (x0, y0) to its nearest map point, as CPointsMap's (CICP's
    /// Levenberg-Marquardt differentiates it, and converges more often on it than on the
    /// distance to the virtual point, which jumps); the largest float for an empty map.
    float squareDistanceToClosestCorrespondence(float x0, float y0) const override;

    // CPointsMap's storage, kept equal to points(): z is always 0, a 2-D map's plane.
    void reserve(std::size_t newLength) override;
    void resize(std::size_t newLength) override;
    void setSize(std::size_t newLength) override;
    void insertPointFast(float x, float y, float z = 0) override;
    void getPointAllFieldsFast(std::size_t index, std::vector<float>& point_data) const override;
    void setPointAllFieldsFast(std::size_t index, const std::vector<float>& point_data) override;
    /// Add the scan's end-points (CPointsMap's insertion options) to the map's points, as a
    /// points map does; the map's own way to learn from scans is insertObservation().
    void loadFromRangeScan(
        const mrpt::obs::CObservation2DRangeScan& rangeScan,
        const std::optional<const mrpt::poses::CPose3D>& robotPose = std::nullopt) override;
    void loadFromRangeScan(
        const mrpt::obs::CObservation3DRangeScan& rangeScan,
        const std::optional<const mrpt::poses::CPose3D>& robotPose = std::nullopt) override;

    MAP_DEFINITION_START(CSampleBasedMap)
    std::string file;  ///< a learned .samplemap the map starts from; empty: start empty
    TLoadedMapInsertion onInsert = TLoadedMapInsertion::Ignore;  ///< for the map from `file`
    TLearningOptions learningOpts;
    TLikelihoodOptions likelihoodOpts;
    MAP_DEFINITION_END(CSampleBasedMap)

  protected:
    /// A copy of another points map's (x, y); of a CSampleBasedMap, everything operator= copies.
    void impl_copyFrom(const mrpt::maps::CPointsMap& other) override;
    /// Nothing to add: insertAnotherMap() has appended the points through insertPointFast().
    void addFrom_classSpecific(const mrpt::maps::CPointsMap& anotherMap,
                               std::size_t nPreviousPoints, bool filterOutPointsAtZero) override;
    void PLY_import_set_vertex_count(std::size_t N) override;
    void PLY_import_set_vertex(std::size_t idx, const mrpt::math::TPoint3Df& pt,
                               const mrpt::img::TColorf* pt_color = nullptr) override;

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
    void learnIfPendingLocked() const;
    /// The model scanLogLikelihood() reads; for an empty map it also says once on stderr that
    /// the map is empty, and why (noteEmptyOnceLocked()).
    const ScanLikelihood& likelihoodModel() const;
    void noteEmptyOnceLocked() const;
    const PointGrid& pointGrid() const;
    /// determineMatching2D() and determineMatching3D(): the parameter checks, then
    /// matchPoints() with failures of the map's own reported; `in_space` measures z too.
    void determineMatching(const mrpt::maps::CMetricMap* otherMap,
                           const mrpt::poses::CPose3D& otherMapPose, bool in_space,
                           const char* caller, mrpt::tfest::TMatchingPairList& correspondences,
                           const mrpt::maps::TMatchingParams& params,
                           mrpt::maps::TMatchingExtraResults& extraResults) const;
    /// The matching past its parameter checks; may throw.
    void matchPoints(const mrpt::maps::CPointsMap& other, const mrpt::poses::CPose3D& otherMapPose,
                     bool in_space, mrpt::tfest::TMatchingPairList& correspondences,
                     const mrpt::maps::TMatchingParams& params,
                     mrpt::maps::TMatchingExtraResults& extraResults) const;
    /// CPointsMap's float arrays from m_points; called wherever m_points changes, under the
    /// lock when it is a learning (a const map's points are learned on first use).
    void storePointsArrays() const;
    /// Copies everything but the derived models (copy construction and assignment).
    void copyFrom(const CSampleBasedMap& other);
    std::string describeMap() const;                              ///< asString(); may throw
    const mrpt::maps::CSimplePointsMap* simplePointsMap() const;  ///< may throw
    /// One line on stderr, the first time `operation` fails on this map.
    void reportFailureOnce(const char* operation, const std::exception& e) const;
    /// Takes `map` as loaded content from `source` (named in messages).
    void setStoredMap(StoredMap map, const std::string& source);
    /// Back to the loaded points, or to none for a map that is not loaded.
    void resetToLoadedLocked() const;

    // The map's data. Mutable because the first use of a map with waiting scans learns.
    mutable std::vector<Eigen::Vector2d> m_points;
    mutable TInputFingerprint m_input;
    mutable LearningReport m_report;
    mutable std::string m_learningError;
    mutable std::size_t m_learnedScans = 0;  ///< scans of m_scans the points were learned from
    ScanLog m_scans;
    /// What a loaded map was loaded with, to return to on clear().
    struct LoadedContent {
        std::string source;  ///< the file, for messages
        std::vector<Eigen::Vector2d> points;
        TInputFingerprint input;
        LearningReport report;
    };
    std::optional<LoadedContent> m_loaded;
    bool m_insertionNoticeGiven = false;
    mutable bool m_emptyNoticeGiven = false;  ///< guarded by m_derived->mutex

    /// What is derived from the data on demand, and the lock that guards deriving it.
    struct Derived {
        std::mutex mutex;
        std::optional<ScanLikelihood> likelihood;
        TLikelihoodOptions likelihoodFor;  ///< the options `likelihood` was built with
        std::optional<mrpt::maps::CSimplePointsMap> simplePoints;
        std::shared_ptr<const PointGrid> grid;  ///< over the points, for determineMatching2D()
        std::set<std::string> reported;         ///< operations whose failure was reported
    };
    /// Holds a Derived that a copied or assigned map starts afresh (MRPT's clone() copies maps).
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
