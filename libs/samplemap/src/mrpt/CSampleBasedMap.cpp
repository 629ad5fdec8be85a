#include "samplemap/mrpt/CSampleBasedMap.h"

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/opengl/CPointCloud.h>
#include <mrpt/opengl/CSetOfObjects.h>

#include <numeric>
#include <sstream>
#include <stdexcept>

#include "samplemap/geometry/bounding_box.h"
#include "samplemap/output/map_picture.h"
#include "samplemap/mrpt/scan_conversion.h"
#include "samplemap/io/output_files.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/reducers/size_targeting.h"

namespace samplemap::mrpt_adapter {

void CSampleBasedMap::forgetDerived() const {
    std::lock_guard<std::mutex> lock(m_derived->mutex);
    forgetDerivedLocked();
}

void CSampleBasedMap::forgetDerivedLocked() const {
    m_derived->likelihood.reset();
    m_derived->simplePoints.reset();
}

// --- data ------------------------------------------------------------------------------------

void CSampleBasedMap::internal_clear() {
    m_points.clear();
    m_input = {};
    m_learnedScans = 0;
    m_scans = {};
    forgetDerived();
}

bool CSampleBasedMap::internal_insertObservation(
    const mrpt::obs::CObservation& obs,
    const std::optional<const mrpt::poses::CPose3D>& robotPose) {
    const auto* scan = dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(&obs);
    if (!scan) return false;
    if (m_scans.scans.empty()) {
        m_scans.source = "inserted observations";
        m_scans.format = "mrpt-observations";
    }
    m_scans.scans.push_back(to_scan(*scan, to_pose2(robotPose.value_or(mrpt::poses::CPose3D()))));
    return true;
}

std::string CSampleBasedMap::map_sigma_problem(double sigma) {
    return sigma >= 1e-4 && sigma <= 1e3 ? "" : "sigma: must lie between 0.0001 and 1000 m";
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
}

void CSampleBasedMap::learnLocked() const {
    const ProjectionOptions ranges{0.0, learningOptions.max_range};
    const SampleSet samples = project(m_scans, ranges);
    Model model;
    if (!learningOptions.reducer) {
        model.resize(samples.size());
        std::iota(model.begin(), model.end(), SampleIndex{0});
    } else if (!samples.empty()) {
        ReduceOptions options;
        options.method = *learningOptions.reducer;
        options.frame.resolution = learningOptions.resolution;
        options.frame.origin = learningOptions.origin;
        options.radius = learningOptions.radius;
        options.threshold = learningOptions.threshold;
        options.seed = learningOptions.seed;
        options.ranges = ranges;
        if (!learningOptions.size.empty()) {
            options.size = parse_map_size(learningOptions.size, samples.size());
            if (!options.size)
                throw std::invalid_argument("CSampleBasedMap: bad size '" + learningOptions.size +
                                            "'");
            options.size = std::min(*options.size, samples.size());
        } else if (options.method == ReduceMethod::FarthestPoint) {
            throw std::invalid_argument("CSampleBasedMap: reducer fps needs a size");
        }
        model = reduce(m_scans, samples, options).model;
    }
    OptimiseOptions optimise_options;
    optimise_options.sigma = sigma;
    optimise_options.epsilon = learningOptions.epsilon;
    optimise_options.threads = learningOptions.threads;
    optimise_options.annealing.seed = learningOptions.seed;
    for (const Optimiser optimiser : learningOptions.optimisers) {
        if (model.empty()) break;
        OptimiseReport report;
        model = optimise(samples.points, model, optimiser, optimise_options, report);
    }
    std::vector<Eigen::Vector2d> points;
    points.reserve(model.size());
    for (const SampleIndex i : model)
        points.push_back(samples.points[i]);
    m_points = std::move(points);
    m_input = {m_scans.source, samples.size()};
    m_learnedScans = m_scans.scans.size();
    forgetDerivedLocked();
}

void CSampleBasedMap::learnIfPending() const {
    std::lock_guard<std::mutex> lock(m_derived->mutex);
    if (pendingLocked()) learnLocked();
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
    m_scans = {};
    m_learnedScans = 0;
    forgetDerived();
}

const CSampleBasedMap::TInputFingerprint& CSampleBasedMap::input() const {
    learnIfPending();
    return m_input;
}

bool CSampleBasedMap::isEmpty() const {
    std::lock_guard<std::mutex> lock(m_derived->mutex);  // a lazy learning may be writing
    return m_points.empty() && m_scans.scans.empty();
}

// --- observation likelihood --------------------------------------------------------------------

const ScanLikelihood& CSampleBasedMap::likelihoodModel() const {
    learnIfPending();
    std::lock_guard<std::mutex> lock(m_derived->mutex);
    Derived& d = *m_derived;
    if (!d.likelihood || !(d.likelihoodFor == likelihoodOptions)) {
        d.likelihood.emplace(m_points, likelihoodOptions.mixture);
        d.likelihoodFor = likelihoodOptions;
    }
    return *d.likelihood;
}

double CSampleBasedMap::scanLogLikelihood(const mrpt::obs::CObservation2DRangeScan& scan,
                                          const mrpt::poses::CPose3D& robotPose) const {
    const ScanLikelihood& model = likelihoodModel();
    const Pose2 sensor = to_pose2(scan.sensorPose);
    const std::size_t step = std::max(1u, likelihoodOptions.decimation);
    std::vector<Eigen::Vector2d> end_points;
    end_points.reserve(scan.getScanSize() / step + 1);
    for (std::size_t i = 0; i < scan.getScanSize(); i += step) {
        if (!scan.getScanRangeValidity(i)) continue;
        const double range = scan.getScanRange(i);
        if (!(range > 0) || !std::isfinite(range)) continue;
        end_points.push_back(beam_end(sensor, scan.getScanAngle(i), range));
    }
    return model.log_likelihood(end_points, to_pose2(robotPose));
}

double CSampleBasedMap::internal_computeObservationLikelihood(
    const mrpt::obs::CObservation& obs, const mrpt::poses::CPose3D& takenFrom) const {
    const auto* scan = dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(&obs);
    return scan ? scanLogLikelihood(*scan, takenFrom) : 0.0;
}

bool CSampleBasedMap::internal_canComputeObservationLikelihood(
    const mrpt::obs::CObservation& obs) const {
    return dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(&obs) != nullptr;
}

// --- looking at the map ------------------------------------------------------------------------

std::string CSampleBasedMap::asString() const {
    const std::vector<Eigen::Vector2d>& p = points();
    std::ostringstream out;
    out << "CSampleBasedMap: " << p.size() << " points";
    if (!p.empty()) {
        const BoundingBox box = bounding_box(p);
        out << " in [" << box.lo.x() << ", " << box.hi.x() << "] x [" << box.lo.y() << ", "
            << box.hi.y() << "] m";
    }
    out << ", sigma " << sigma << " m, learned from " << m_input.samples << " samples of '"
        << m_input.name << "' by " << learningOptions.describe();
    return out.str();
}

void CSampleBasedMap::saveMetricMapRepresentationToFile(const std::string& prefix) const {
    const std::vector<Eigen::Vector2d>& p = points();
    std::ostringstream text;
    text.precision(17);
    for (const Eigen::Vector2d& x : p)
        text << x.x() << ' ' << x.y() << '\n';
    write_files_atomically(
        {{prefix + "_points.txt", text.str()}, {prefix + ".png", map_picture({}, p)}});
}

void CSampleBasedMap::getVisualizationInto(mrpt::opengl::CSetOfObjects& outObj) const {
    if (!genericMapParams.enableSaveAs3DObject) return;
    auto cloud = mrpt::opengl::CPointCloud::Create();
    for (const Eigen::Vector2d& x : points())
        cloud->insertPoint(static_cast<float>(x.x()), static_cast<float>(x.y()), 0.0f);
    cloud->setColor(0.1f, 0.1f, 0.65f);
    cloud->setPointSize(3.0f);
    outObj.insert(cloud);
}

const mrpt::maps::CSimplePointsMap* CSampleBasedMap::getAsSimplePointsMap() const {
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

}  // namespace samplemap::mrpt_adapter
