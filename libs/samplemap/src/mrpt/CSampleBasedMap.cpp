#include "samplemap/mrpt/CSampleBasedMap.h"

#include <mrpt/maps/CPointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/opengl/CPointCloud.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "geometry/bounding_box.h"
#include "geometry/distinct_points.h"
#include "geometry/point_grid.h"
#include "io/output_files.h"
#include "io/scan_checks.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/input_error.h"
#include "samplemap/io/point_file_writer.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/mrpt/scan_conversion.h"
#include "samplemap/output/map_picture.h"

namespace samplemap::mrpt_adapter {

void CSampleBasedMap::forgetDerived() const {
    std::lock_guard<std::mutex> lock(m_derived->mutex);
    forgetDerivedLocked();
}

void CSampleBasedMap::forgetDerivedLocked() const {
    m_derived->likelihood.reset();
    m_derived->simplePoints.reset();
    m_derived->grid.reset();
}

// --- data ------------------------------------------------------------------------------------

CSampleBasedMap::CSampleBasedMap(const CSampleBasedMap& other) : CPointsMap() {
    copyFrom(other);
}

CSampleBasedMap& CSampleBasedMap::operator=(const CSampleBasedMap& other) {
    if (this != &other) copyFrom(other);
    return *this;
}

void CSampleBasedMap::copyFrom(const CSampleBasedMap& other) {
    // Under the other map's lock: a lazy learning there may be writing its points.
    std::lock_guard<std::mutex> lock(other.m_derived->mutex);
    genericMapParams = other.genericMapParams;
    learningOptions = other.learningOptions;
    likelihoodOptions = other.likelihoodOptions;
    loadedMapInsertion = other.loadedMapInsertion;
    m_points = other.m_points;
    m_input = other.m_input;
    m_report = other.m_report;
    m_learningError = other.m_learningError;
    m_learnedScans = other.m_learnedScans;
    m_scans = other.m_scans;
    m_loaded = other.m_loaded;
    m_insertionNoticeGiven = other.m_insertionNoticeGiven;
    m_emptyNoticeGiven = other.m_emptyNoticeGiven;
    forgetDerived();
    storePointsArrays();
}

void CSampleBasedMap::storePointsArrays() const {
    // CPointsMap's arrays are not mutable, but learning on first use fills a const map: they
    // are this map's derived data, as the models in m_derived are.
    auto& self = const_cast<CSampleBasedMap&>(*this);
    self.m_x.resize(m_points.size());
    self.m_y.resize(m_points.size());
    self.m_z.assign(m_points.size(), 0.0f);
    for (std::size_t i = 0; i < m_points.size(); ++i) {
        self.m_x[i] = static_cast<float>(m_points[i].x());
        self.m_y[i] = static_cast<float>(m_points[i].y());
    }
    mark_as_modified();  // MRPT's k-d tree and bounding box follow
}

void CSampleBasedMap::impl_copyFrom(const mrpt::maps::CPointsMap& other) {
    if (const auto* map = dynamic_cast<const CSampleBasedMap*>(&other)) {
        if (map != this) copyFrom(*map);
        return;
    }
    std::vector<Eigen::Vector2d> xy(other.size());
    for (std::size_t i = 0; i < xy.size(); ++i) {
        float x = 0, y = 0;
        other.getPoint(i, x, y);
        xy[i] = {x, y};
    }
    setPoints(std::move(xy), {"a points map", other.size()});
}

void CSampleBasedMap::addFrom_classSpecific(const mrpt::maps::CPointsMap&, std::size_t, bool) {}

void CSampleBasedMap::reserve(std::size_t newLength) {
    m_points.reserve(newLength);
    m_x.reserve(newLength);
    m_y.reserve(newLength);
    m_z.reserve(newLength);
}

void CSampleBasedMap::resize(std::size_t newLength) {
    m_points.resize(newLength, Eigen::Vector2d::Zero());
    forgetDerived();
    storePointsArrays();
}

void CSampleBasedMap::setSize(std::size_t newLength) {
    m_points.assign(newLength, Eigen::Vector2d::Zero());
    forgetDerived();
    storePointsArrays();
}

namespace {

/// A point written through CPointsMap's interface enters the map as a map file's point does:
/// finite and within the coordinate bound (point_problem()), else std::invalid_argument.
void check_point(float x, float y) {
    if (const std::string problem = point_problem(x, y); !problem.empty())
        throw std::invalid_argument("CSampleBasedMap: cannot take point (" + std::to_string(x) +
                                    ", " + std::to_string(y) + "): " + problem);
}

}  // namespace

void CSampleBasedMap::insertPointFast(float x, float y, float) {
    check_point(x, y);
    m_points.emplace_back(x, y);
    m_x.push_back(x);
    m_y.push_back(y);
    m_z.push_back(0.0f);
    forgetDerived();
}

void CSampleBasedMap::getPointAllFieldsFast(std::size_t index,
                                            std::vector<float>& point_data) const {
    point_data = {m_x[index], m_y[index], m_z[index]};
}

void CSampleBasedMap::setPointAllFieldsFast(std::size_t index,
                                            const std::vector<float>& point_data) {
    check_point(point_data.at(0), point_data.at(1));
    m_points[index] = {point_data[0], point_data[1]};
    setPointFast(index, point_data[0], point_data[1], 0.0f);
    forgetDerived();
}

void CSampleBasedMap::PLY_import_set_vertex_count(std::size_t N) {
    setSize(N);
}

void CSampleBasedMap::PLY_import_set_vertex(std::size_t idx, const mrpt::math::TPoint3Df& pt,
                                            const mrpt::img::TColorf*) {
    setPointAllFieldsFast(idx, {pt.x, pt.y, pt.z});
    mark_as_modified();
}

namespace {

/// The end-points a CSimplePointsMap with `options` makes of a scan, added to `map`.
template <class RangeScan>
void add_scan_points(mrpt::maps::CPointsMap& map,
                     const mrpt::maps::CPointsMap::TInsertionOptions& options,
                     const RangeScan& scan, const std::optional<const mrpt::poses::CPose3D>& pose) {
    mrpt::maps::CSimplePointsMap points;
    points.insertionOptions = options;
    points.loadFromRangeScan(scan, pose);
    if (!options.addToExistingPointsMap) map.resize(0);  // as a points map's insertion does
    map.insertAnotherMap(&points, mrpt::poses::CPose3D::Identity());
}

}  // namespace

void CSampleBasedMap::loadFromRangeScan(
    const mrpt::obs::CObservation2DRangeScan& rangeScan,
    const std::optional<const mrpt::poses::CPose3D>& robotPose) {
    add_scan_points(*this, insertionOptions, rangeScan, robotPose);
}

void CSampleBasedMap::loadFromRangeScan(
    const mrpt::obs::CObservation3DRangeScan& rangeScan,
    const std::optional<const mrpt::poses::CPose3D>& robotPose) {
    add_scan_points(*this, insertionOptions, rangeScan, robotPose);
}

void CSampleBasedMap::resetToLoadedLocked() const {
    if (m_loaded) {
        m_points = m_loaded->points;
        m_input = m_loaded->input;
        m_report = m_loaded->report;
    } else {
        m_points.clear();
        m_input = {};
        m_report = {};
    }
    forgetDerivedLocked();
    storePointsArrays();
}

void CSampleBasedMap::internal_clear() {
    std::lock_guard<std::mutex> lock(m_derived->mutex);
    m_learningError.clear();
    m_learnedScans = 0;
    m_scans = {};
    resetToLoadedLocked();  // MRPT's apps clear a map before they fill it: a loaded map stays
}

bool CSampleBasedMap::internal_insertObservation(
    const mrpt::obs::CObservation& obs,
    const std::optional<const mrpt::poses::CPose3D>& robotPose) {
    const auto* scan = dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(&obs);
    if (!scan) return false;
    if (m_loaded && loadedMapInsertion == TLoadedMapInsertion::Ignore) {
        if (!m_insertionNoticeGiven)
            std::fprintf(stderr,
                         "CSampleBasedMap: the map loaded from %s stays as loaded; inserted "
                         "scans are ignored (on_insert=append in _creationOpts learns from "
                         "them and adds their points)\n",
                         m_loaded->source.c_str());
        m_insertionNoticeGiven = true;
        return false;
    }
    Scan converted = to_scan(*scan, to_pose2(robotPose.value_or(mrpt::poses::CPose3D())));
    // Refused here, where the caller fills the map and can report it, rather than as NaN
    // samples that would break learning later in whatever thread first uses the map.
    if (const std::string problem = scan_problem(converted); !problem.empty())
        throw std::invalid_argument("CSampleBasedMap: cannot insert scan " +
                                    std::to_string(m_scans.scans.size() + 1) + ": " + problem);
    if (m_scans.scans.empty()) {
        m_scans.source = "inserted observations";
        m_scans.format = "mrpt-observations";
    }
    m_scans.scans.push_back(std::move(converted));
    return true;
}

bool CSampleBasedMap::hasPendingScans() const {
    std::lock_guard<std::mutex> lock(m_derived->mutex);
    return pendingLocked();
}

bool CSampleBasedMap::pendingLocked() const {
    return m_scans.scans.size() != m_learnedScans;
}

void CSampleBasedMap::learn() {
    std::lock_guard<std::mutex> lock(m_derived->mutex);
    learnLocked();
    m_learningError.clear();
}

void CSampleBasedMap::learnLocked() const {
    LearnedMap learned = samplemap::learn(m_scans, learningOptions);
    m_points = learned.points();
    m_input = {m_scans.source, learned.samples.size()};
    m_report = std::move(learned.report);
    if (m_loaded) {
        // on_insert=append: the loaded points first, then the learned ones the map does not
        // hold yet. Learned points are real samples, so the same scans inserted again (MRPT's
        // apps fill every map from their simplemap, often the map's own) learn the very same
        // points: exact duplicates, which a set of distinct samples holds once.
        std::vector<Eigen::Vector2d> learned_points = std::move(m_points);
        m_points = m_loaded->points;
        append_new_points(m_points, learned_points);
        m_input = {m_loaded->input.name + " + " + m_scans.source,
                   m_loaded->input.samples + learned.samples.size()};
    }
    m_learnedScans = m_scans.scans.size();
    forgetDerivedLocked();
    storePointsArrays();
}

void CSampleBasedMap::learnIfPending() const {
    std::lock_guard<std::mutex> lock(m_derived->mutex);
    learnIfPendingLocked();
}

void CSampleBasedMap::learnIfPendingLocked() const {
    if (!pendingLocked()) return;
    // A first use may come from any of MRPT's threads (pf-localization draws the map in its
    // viewer's), where an exception ends the program: the map stays empty and says why, once.
    try {
        learnLocked();
        m_learningError.clear();
    } catch (const std::exception& e) {
        resetToLoadedLocked();
        m_learnedScans = m_scans.scans.size();
        m_learningError = e.what();
        std::fprintf(stderr, "CSampleBasedMap: cannot learn the map, it stays %s: %s\n",
                     m_loaded ? "as loaded" : "empty", m_learningError.c_str());
    }
}

const std::string& CSampleBasedMap::learningError() const {
    learnIfPending();
    return m_learningError;
}

const std::vector<Eigen::Vector2d>& CSampleBasedMap::points() const {
    learnIfPending();
    return m_points;
}

void CSampleBasedMap::setPoints(std::vector<Eigen::Vector2d> points, TInputFingerprint input) {
    for (const Eigen::Vector2d& p : points)
        if (!p.allFinite()) throw std::invalid_argument("CSampleBasedMap: a point is not finite");
    m_points = std::move(points);
    m_input = std::move(input);
    m_report = {};
    m_scans = {};
    m_learnedScans = 0;
    m_loaded.reset();
    forgetDerived();
    storePointsArrays();
}

void CSampleBasedMap::setLearnedMap(const LearnedMap& learned, const LearningOptions& options,
                                    const std::string& input_name) {
    setPoints(learned.points(), {input_name, learned.samples.size()});
    learningOptions = options;
    m_report = learned.report;
}

const LearningReport& CSampleBasedMap::learningReport() const {
    learnIfPending();
    return m_report;
}

const CSampleBasedMap::TInputFingerprint& CSampleBasedMap::input() const {
    learnIfPending();
    return m_input;
}

void CSampleBasedMap::getPoint(std::size_t index, double& x, double& y) const {
    const std::vector<Eigen::Vector2d>& p = points();
    if (index >= p.size())
        throw std::out_of_range("CSampleBasedMap::getPoint: index " + std::to_string(index) +
                                " of a map with " + std::to_string(p.size()) + " points");
    x = p[index].x();
    y = p[index].y();
}

void CSampleBasedMap::getPoint(std::size_t index, double& x, double& y, double& z) const {
    getPoint(index, x, y);
    z = 0.0;
}

void CSampleBasedMap::getPoint(std::size_t index, float& x, float& y) const {
    double dx = 0, dy = 0;
    getPoint(index, dx, dy);
    x = static_cast<float>(dx);
    y = static_cast<float>(dy);
}

void CSampleBasedMap::getPoint(std::size_t index, float& x, float& y, float& z) const {
    getPoint(index, x, y);
    z = 0.0f;
}

void CSampleBasedMap::getPoint(std::size_t index, mrpt::math::TPoint2D& p) const {
    getPoint(index, p.x, p.y);
}

void CSampleBasedMap::getPoint(std::size_t index, mrpt::math::TPoint3D& p) const {
    getPoint(index, p.x, p.y, p.z);
}

bool CSampleBasedMap::isEmpty() const {
    std::lock_guard<std::mutex> lock(m_derived->mutex);  // a lazy learning may be writing
    return m_points.empty() && m_scans.scans.empty();
}

// --- observation likelihood --------------------------------------------------------------------

void CSampleBasedMap::noteEmptyOnceLocked() const {
    if (m_emptyNoticeGiven) return;
    m_emptyNoticeGiven = true;
    // An empty map scores every pose alike: MRPT's particle filter then runs to the end and
    // reports a pose that means nothing, so this line is all that tells the user.
    std::string why;
    if (!m_learningError.empty())
        why = "its learning failed: " + m_learningError;
    else if (m_loaded)
        why = m_loaded->source + " holds no points";
    else
        why = "nothing was learned or loaded into it: no scans were inserted and no file= given";
    std::fprintf(stderr,
                 "CSampleBasedMap: the map is empty, %s; its likelihood is the same for every "
                 "pose, so a localisation on it means nothing\n",
                 why.c_str());
}

const ScanLikelihood& CSampleBasedMap::likelihoodModel() const {
    // One lock per evaluation: a particle filter comes here for every particle.
    std::lock_guard<std::mutex> lock(m_derived->mutex);
    learnIfPendingLocked();
    if (m_points.empty()) noteEmptyOnceLocked();
    Derived& d = *m_derived;
    if (!d.likelihood || !(d.likelihoodFor == likelihoodOptions)) {
        d.likelihood.emplace(m_points, likelihoodOptions.mixture, memory_budget(learningOptions));
        d.likelihoodFor = likelihoodOptions;
    }
    return *d.likelihood;
}

std::size_t CSampleBasedMap::localisationModelBytes() const {
    return likelihoodModel().memory_bytes();
}

namespace {

/// The beams a scan's likelihood reads (every decimation-th), in the robot's frame: an
/// end-point is origin + range · direction. MRPT spreads a scan's N beams evenly over its
/// aperture (getScanAngle), so they depend on N, the aperture, the direction and the sensor's
/// pose alone, which stay the same scan after scan: kept per thread for the last fan seen, so
/// that a particle costs one sine and cosine, of its own heading.
struct BeamFan {
    std::size_t beams = 0, step = 0;
    float aperture = 0;
    bool rightToLeft = false;
    Pose2 sensor;
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();
    std::vector<Eigen::Vector2d> directions;

    void fit(const mrpt::obs::CObservation2DRangeScan& scan, std::size_t decimation) {
        const Pose2 on_robot = to_pose2(scan.sensorPose);
        if (beams == scan.getScanSize() && step == decimation && aperture == scan.aperture &&
            rightToLeft == scan.rightToLeft && sensor.x == on_robot.x && sensor.y == on_robot.y &&
            sensor.theta == on_robot.theta)
            return;
        beams = scan.getScanSize();
        step = decimation;
        aperture = scan.aperture;
        rightToLeft = scan.rightToLeft;
        sensor = on_robot;
        origin = {sensor.x, sensor.y};
        directions.clear();
        for (std::size_t i = 0; i < beams; i += step) {
            const double angle = sensor.theta + scan.getScanAngle(i);
            directions.emplace_back(std::cos(angle), std::sin(angle));
        }
    }
};

}  // namespace

double CSampleBasedMap::scanLogLikelihood(const mrpt::obs::CObservation2DRangeScan& scan,
                                          const mrpt::poses::CPose3D& robotPose) const {
    const ScanLikelihood& model = likelihoodModel();
    const std::size_t step = std::max(1u, likelihoodOptions.decimation);
    thread_local BeamFan fan;
    fan.fit(scan, step);
    const std::size_t beams = fan.beams;
    if (beams == 0) return model.log_likelihood(nullptr, 0, {});
    // Copied out of the thread-local fan: the compiler would look its address up per beam.
    const Eigen::Vector2d* directions = fan.directions.data();
    const Eigen::Vector2d origin = fan.origin;
    const float* ranges = &scan.getScanRange(0);  // MRPT keeps them in one vector
    const Pose2 robot = to_pose2(robotPose);
    // The end-points in the robot's frame, a chunk at a time on the stack.
    constexpr std::size_t kChunk = 64;
    Eigen::Vector2d chunk[kChunk];
    std::size_t count = 0;
    double total = 0;
    for (std::size_t i = 0, beam = 0; i < beams; i += step, ++beam) {
        const double range = ranges[i];
        if (!(range > 0 && std::isfinite(range) && scan.getScanRangeValidity(i))) continue;
        chunk[count++] = origin + range * directions[beam];
        if (count == kChunk) {
            total += model.log_likelihood(chunk, count, robot);
            count = 0;
        }
    }
    return total + model.log_likelihood(chunk, count, robot);
}

void CSampleBasedMap::reportFailureOnce(const char* operation, const std::exception& e) const {
    {
        std::lock_guard<std::mutex> lock(m_derived->mutex);
        if (!m_derived->reported.insert(operation).second) return;
    }
    std::fprintf(stderr, "CSampleBasedMap: %s failed: %s\n", operation, e.what());
}

double CSampleBasedMap::internal_computeObservationLikelihood(
    const mrpt::obs::CObservation& obs, const mrpt::poses::CPose3D& takenFrom) const {
    const auto* scan = dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(&obs);
    if (!scan) return 0.0;
    // MRPT's particle filter calls this from its threads: a model that cannot be built (a
    // memory budget too small for its lattice, say) scores every pose alike, as an empty map.
    try {
        return scanLogLikelihood(*scan, takenFrom);
    } catch (const std::exception& e) {
        reportFailureOnce("the likelihood", e);
        return 0.0;
    }
}

bool CSampleBasedMap::internal_canComputeObservationLikelihood(
    const mrpt::obs::CObservation& obs) const {
    return dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(&obs) != nullptr;
}

// --- looking at the map ------------------------------------------------------------------------

std::string CSampleBasedMap::asString() const {
    try {
        return describeMap();
    } catch (const std::exception& e) {
        return std::string("CSampleBasedMap: cannot describe the map: ") + e.what();
    }
}

std::string CSampleBasedMap::describeMap() const {
    const std::vector<Eigen::Vector2d>& p = points();
    std::ostringstream out;
    out << "CSampleBasedMap: " << p.size() << " points";
    if (!p.empty()) {
        const BoundingBox box = bounding_box(p);
        out << " in [" << box.lo.x() << ", " << box.hi.x() << "] x [" << box.lo.y() << ", "
            << box.hi.y() << "] m";
    }
    out << ", sigma " << learningOptions.sigma << " m, learned from " << m_input.samples
        << " samples of '" << printable_text(m_input.name) << "' by " << describe(learningOptions);
    if (m_loaded)
        out << "; loaded from " << printable_text(m_loaded->source)
            << (loadedMapInsertion == TLoadedMapInsertion::Ignore ? ", insertions ignored"
                                                                  : ", insertions appended");
    return out.str();
}

void CSampleBasedMap::saveRepresentationFiles(const std::string& prefix) const {
    const std::vector<Eigen::Vector2d>& p = points();
    write_files_atomically({{prefix + "_points.txt", xy_text(p)},
                            {prefix + ".png", map_picture({}, p)},
                            {prefix + ".samplemap", toFileBytes()}});
}

void CSampleBasedMap::saveMetricMapRepresentationToFile(const std::string& prefix) const {
    // pf-localization saves from a worker thread, where an exception ends the program; MRPT's
    // own maps write what they can and return, whatever the disk says.
    try {
        saveRepresentationFiles(prefix);
    } catch (const std::exception& e) {
        reportFailureOnce("saving the map", e);
    }
}

void CSampleBasedMap::getVisualizationInto(mrpt::opengl::CSetOfObjects& outObj) const {
    if (!genericMapParams.enableSaveAs3DObject) return;
    try {  // drawn in the viewer's thread
        auto cloud = mrpt::opengl::CPointCloud::Create();
        for (const Eigen::Vector2d& x : points())
            cloud->insertPoint(static_cast<float>(x.x()), static_cast<float>(x.y()), 0.0f);
        cloud->setColor(0.1f, 0.1f, 0.65f);
        cloud->setPointSize(3.0f);
        outObj.insert(cloud);
    } catch (const std::exception& e) {
        reportFailureOnce("drawing the map", e);
    }
}

const mrpt::maps::CSimplePointsMap* CSampleBasedMap::getAsSimplePointsMap() const {
    try {
        return simplePointsMap();
    } catch (const std::exception& e) {
        reportFailureOnce("converting to a points map", e);
        return nullptr;  // what CMetricMap returns for a map that is not a points map
    }
}

const mrpt::maps::CSimplePointsMap* CSampleBasedMap::simplePointsMap() const {
    learnIfPending();
    std::lock_guard<std::mutex> lock(m_derived->mutex);
    Derived& d = *m_derived;
    if (!d.simplePoints) {
        d.simplePoints.emplace();
        d.simplePoints->reserve(m_points.size());
        for (const Eigen::Vector2d& x : m_points)
            d.simplePoints->insertPointFast(static_cast<float>(x.x()), static_cast<float>(x.y()),
                                            0.0f);
        d.simplePoints->mark_as_modified();
    }
    return &*d.simplePoints;
}

// --- ICP: matching another map's points to this map's ------------------------------------------

namespace {

/// Spacing of the virtual map points along the segment between two map points. They are a
/// finite set, so that ICP's pairs settle exactly: MRPT's CICP narrows its pairing threshold
/// only after a step below minAbsStep, which a pairing that moved continuously with the pose
/// would reach only in the limit. 1 cm is far below the map's sigma and ICP's thresholds.
constexpr double kVirtualPointSpacing = 0.01;

/// Of the points dividing segment [a, b] into equal parts at most kVirtualPointSpacing long
/// (its ends included), the one closest to q; a when the segment is a point.
Eigen::Vector2d virtual_map_point(const Eigen::Vector2d& q, const Eigen::Vector2d& a,
                                  const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double length2 = ab.squaredNorm();
    if (!(length2 > 0)) return a;
    const double parts = std::ceil(std::sqrt(length2) / kVirtualPointSpacing);
    const double t = std::clamp((q - a).dot(ab) / length2, 0.0, 1.0);
    return a + (std::round(t * parts) / parts) * ab;
}

}  // namespace

const PointGrid& CSampleBasedMap::pointGrid() const {
    learnIfPending();
    std::lock_guard<std::mutex> lock(m_derived->mutex);
    Derived& d = *m_derived;
    if (!d.grid) {
        // Half the spacing the points would have spread evenly over their box: map points
        // crowd along walls, so such cells hold a few each there. The cell size changes the
        // speed only, never a result (bench/icp_matching_bench).
        double cell = 0.25;
        if (m_points.size() > 1) {
            const BoundingBox box = bounding_box(m_points);
            const Eigen::Vector2d extent = box.hi - box.lo;
            const double area = std::max(extent.x(), 1e-3) * std::max(extent.y(), 1e-3);
            cell = std::clamp(0.5 * std::sqrt(area / static_cast<double>(m_points.size())), 0.01,
                              10.0);
        }
        d.grid = std::make_shared<const PointGrid>(m_points, cell);
    }
    return *d.grid;
}

void CSampleBasedMap::determineMatching2D(const mrpt::maps::CMetricMap* otherMap,
                                          const mrpt::poses::CPose2D& otherMapPose,
                                          mrpt::tfest::TMatchingPairList& correspondences,
                                          const mrpt::maps::TMatchingParams& params,
                                          mrpt::maps::TMatchingExtraResults& extraResults) const {
    determineMatching(otherMap, mrpt::poses::CPose3D(otherMapPose), false,
                      "CSampleBasedMap::determineMatching2D", correspondences, params,
                      extraResults);
}

void CSampleBasedMap::determineMatching3D(const mrpt::maps::CMetricMap* otherMap,
                                          const mrpt::poses::CPose3D& otherMapPose,
                                          mrpt::tfest::TMatchingPairList& correspondences,
                                          const mrpt::maps::TMatchingParams& params,
                                          mrpt::maps::TMatchingExtraResults& extraResults) const {
    determineMatching(otherMap, otherMapPose, true, "CSampleBasedMap::determineMatching3D",
                      correspondences, params, extraResults);
}

void CSampleBasedMap::determineMatching(const mrpt::maps::CMetricMap* otherMap,
                                        const mrpt::poses::CPose3D& otherMapPose, bool in_space,
                                        const char* caller,
                                        mrpt::tfest::TMatchingPairList& correspondences,
                                        const mrpt::maps::TMatchingParams& params,
                                        mrpt::maps::TMatchingExtraResults& extraResults) const {
    extraResults = {};
    correspondences.clear();
    const auto* other = dynamic_cast<const mrpt::maps::CPointsMap*>(otherMap);
    if (!other)
        throw std::invalid_argument(std::string(caller) +
                                    ": the other map must be a points map (a CPointsMap such as "
                                    "CSimplePointsMap)");
    if (params.decimation_other_map_points < 1 ||
        params.offset_other_map_points >= params.decimation_other_map_points)
        throw std::invalid_argument(std::string(caller) +
                                    ": need decimation_other_map_points >= 1 and "
                                    "offset_other_map_points below it");
    if (params.onlyUniqueRobust && !params.onlyKeepTheClosest)
        throw std::invalid_argument(std::string(caller) +
                                    ": onlyUniqueRobust needs onlyKeepTheClosest");
    // Parameters are the caller's to get right (CPointsMap asserts them too); a failure of the
    // map's own (its grid refused, memory) leaves no pairs, as an empty map does.
    try {
        // A sample map as the other map reads its float arrays: learn its waiting scans first.
        if (const auto* samples = dynamic_cast<const CSampleBasedMap*>(other)) samples->points();
        matchPoints(*other, otherMapPose, in_space, correspondences, params, extraResults);
    } catch (const std::exception& e) {
        correspondences.clear();
        extraResults = {};
        reportFailureOnce("matching", e);
    }
}

void CSampleBasedMap::matchPoints(const mrpt::maps::CPointsMap& otherPoints,
                                  const mrpt::poses::CPose3D& otherMapPose, bool in_space,
                                  mrpt::tfest::TMatchingPairList& correspondences,
                                  const mrpt::maps::TMatchingParams& params,
                                  mrpt::maps::TMatchingExtraResults& extraResults) const {
    const mrpt::maps::CPointsMap* other = &otherPoints;
    const PointGrid& grid = pointGrid();
    const std::vector<Eigen::Vector2d>& here = m_points;  // pointGrid() has learned
    const std::size_t n_other = other->size();
    if (grid.empty() || n_other == 0) return;

    // In the plane only the pose's x, y and yaw act and z is ignored, as CPointsMap's 2-D
    // matching ignores it; in space the full rotation places each point.
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    if (in_space) {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                rotation(r, c) = otherMapPose.getRotationMatrix()(r, c);
    } else {
        const double c = std::cos(otherMapPose.yaw()), s = std::sin(otherMapPose.yaw());
        rotation.topLeftCorner<2, 2>() << c, -s, s, c;
    }
    const Eigen::Vector3d translation(otherMapPose.x(), otherMapPose.y(),
                                      in_space ? otherMapPose.z() : 0.0);
    const Eigen::Vector3d pivot(params.angularDistPivotPoint.x, params.angularDistPivotPoint.y,
                                in_space ? params.angularDistPivotPoint.z : 0.0);
    const auto& xs = other->getPointsBufferRef_x();
    const auto& ys = other->getPointsBufferRef_y();
    const auto& zs = other->getPointsBufferRef_z();
    mrpt::tfest::TMatchingPairList pairs;
    pairs.reserve(n_other / params.decimation_other_map_points + 1);
    double sum_squared = 0.0;
    for (std::size_t i = params.offset_other_map_points; i < n_other;
         i += params.decimation_other_map_points) {
        const Eigen::Vector3d q =
            translation + rotation * Eigen::Vector3d(xs[i], ys[i], in_space ? zs[i] : 0.0f);
        // The threshold grows with the distance from the pivot, so that a small rotation
        // error still pairs far points (CPointsMap's rule).
        const double reach = params.maxAngularDistForCorrespondence * (q - pivot).norm() +
                             params.maxDistForCorrespondence;
        if (!(reach > 0)) continue;
        const Eigen::Vector2d q_plane = q.head<2>();
        const double height2 = q.z() * q.z();  // the map lies in z = 0
        const auto [first, second] = grid.nearest_two(q_plane);
        if (first.index == PointGrid::kNone || !(first.squared_distance + height2 < reach * reach))
            continue;
        // A sample-based map is sparse: its nearest point is often well off the surface the
        // scan point lies on, and pairing with it biases the fit. The segment to the second
        // nearest point follows that surface; its nearest endpoint lies on it, so the virtual
        // point is never farther than the nearest map point.
        const Eigen::Vector2d on_map =
            virtual_map_point(q_plane, here[first.index],
                              here[second.index == PointGrid::kNone ? first.index : second.index]);
        const double squared_distance = (q_plane - on_map).squaredNorm() + height2;
        mrpt::tfest::TMatchingPair& pair = pairs.emplace_back();
        pair.globalIdx = static_cast<std::uint32_t>(first.index);
        pair.global = {static_cast<float>(on_map.x()), static_cast<float>(on_map.y()), 0.0f};
        pair.localIdx = static_cast<std::uint32_t>(i);
        pair.local = {xs[i], ys[i], zs[i]};
        pair.errorSquareAfterTransformation = static_cast<float>(squared_distance);
        sum_squared += squared_distance;
    }
    if (!pairs.empty()) extraResults.sumSqrDist = sum_squared / static_cast<double>(pairs.size());
    extraResults.correspondencesRatio =
        static_cast<float>(params.decimation_other_map_points * pairs.size()) /
        static_cast<float>(n_other);
    if (params.onlyUniqueRobust)
        pairs.filterUniqueRobustPairs(here.size(), correspondences);
    else
        correspondences = std::move(pairs);
}

float CSampleBasedMap::compute3DMatchingRatio(
    const mrpt::maps::CMetricMap* otherMap, const mrpt::poses::CPose3D& otherMapPose,
    const mrpt::maps::TMatchingRatioParams& params) const {
    // CPointsMap's ratio: every point of the other map, the distance threshold alone.
    const mrpt::maps::CMetricMap* points = dynamic_cast<const mrpt::maps::CPointsMap*>(otherMap);
    if (!points && otherMap) points = otherMap->getAsSimplePointsMap();
    if (!points) return 0.0f;
    mrpt::maps::TMatchingParams matching;
    matching.maxDistForCorrespondence = params.maxDistForCorr;
    mrpt::tfest::TMatchingPairList pairs;
    mrpt::maps::TMatchingExtraResults extra;
    determineMatching3D(points, otherMapPose, pairs, matching, extra);
    return extra.correspondencesRatio;
}

float CSampleBasedMap::squareDistanceToClosestCorrespondence(float x0, float y0) const {
    // CICP's Levenberg-Marquardt differentiates this by finite steps. The nearest map point's
    // distance is continuous in (x0, y0); the virtual point's jumps where the second nearest
    // point changes, and converged less often (docs/results.md, "ICP against the map").
    try {
        const PointGrid::Neighbour nearest = pointGrid().nearest({x0, y0});
        if (nearest.index == PointGrid::kNone) return std::numeric_limits<float>::max();
        return static_cast<float>(nearest.squared_distance);
    } catch (const std::exception& e) {
        reportFailureOnce("matching", e);
        return std::numeric_limits<float>::max();  // as far as an empty map
    }
}

std::size_t CSampleBasedMap::pointsBytes() const {
    learnIfPending();
    std::lock_guard<std::mutex> lock(m_derived->mutex);
    std::size_t bytes = m_points.capacity() * sizeof(Eigen::Vector2d) +
                        (m_x.capacity() + m_y.capacity() + m_z.capacity()) * sizeof(float);
    if (m_derived->simplePoints) bytes += 3 * m_derived->simplePoints->size() * sizeof(float);
    if (m_derived->grid) bytes += m_derived->grid->heap_bytes();
    return bytes;
}

}  // namespace samplemap::mrpt_adapter
