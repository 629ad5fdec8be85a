#include "samplemap/mrpt/scene_export.h"

#include <mrpt/img/CImage.h>
#include <mrpt/img/color_maps.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/math/CMatrixDynamic.h>
#include <mrpt/opengl/CGridPlaneXY.h>
#include <mrpt/opengl/CMesh.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CPointCloud.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "geometry/bounding_box.h"
#include "io/gzip.h"

namespace samplemap::mrpt_adapter {
namespace {

/// An image of z's cells (row i, column j for z(i, j)) in the jet colour map over [0, top].
mrpt::img::CImage height_colours(const mrpt::math::CMatrixDynamic<float>& z, double top) {
    mrpt::img::CImage image(static_cast<unsigned>(z.cols()), static_cast<unsigned>(z.rows()),
                            mrpt::img::CH_RGB);
    for (int i = 0; i < z.rows(); ++i)
        for (int j = 0; j < z.cols(); ++j) {
            const mrpt::img::TColor colour = mrpt::img::colormap(
                mrpt::img::cmJET, std::clamp(static_cast<float>(z(i, j) / top), 0.0f, 1.0f));
            // Written byte by byte in the BGR order colour CImages hold (getChannelsOrder()),
            // which the texture upload reads; MRPT 2.5's setFromRGBMatrices() writes RGB.
            auto* pixel =
                image.ptr<std::uint8_t>(static_cast<unsigned>(j), static_cast<unsigned>(i));
            pixel[0] = colour.B;
            pixel[1] = colour.G;
            pixel[2] = colour.R;
        }
    return image;
}

mrpt::opengl::CMesh::Ptr likelihood_mesh(const std::vector<Eigen::Vector2d>& map_points,
                                         const SceneOptions& options) {
    const ScanLikelihood likelihood(map_points, options.field);
    const double margin = options.field.cutoff * options.field.sigma;
    const BoundingBox box = bounding_box(map_points);
    const Eigen::Vector2d lo = box.lo - Eigen::Vector2d(margin, margin);
    const Eigen::Vector2d extent = box.extent() + Eigen::Vector2d(2 * margin, 2 * margin);
    double step = options.field_step * options.field.sigma;
    const double cells = (extent.x() / step + 1) * (extent.y() / step + 1);
    if (cells > static_cast<double>(SceneOptions::kMaxFieldCells))
        step *= std::sqrt(cells / static_cast<double>(SceneOptions::kMaxFieldCells));
    const auto nx = static_cast<std::size_t>(extent.x() / step) + 2;
    const auto ny = static_cast<std::size_t>(extent.y() / step) + 2;
    // CMesh's Z is indexed (x cell, y cell).
    mrpt::math::CMatrixDynamic<float> z(nx, ny);
    double highest = 0.0;
    for (std::size_t i = 0; i < nx; ++i)
        for (std::size_t j = 0; j < ny; ++j) {
            const Eigen::Vector2d x = lo + step * Eigen::Vector2d(static_cast<double>(i) + 0.5,
                                                                  static_cast<double>(j) + 0.5);
            const double p = std::exp(likelihood.log_density(x));
            z(i, j) = static_cast<float>(p);
            highest = std::max(highest, p);
        }
    const double scale = highest > 0.0 ? options.field_height / highest : 0.0;
    for (std::size_t i = 0; i < nx; ++i)
        for (std::size_t j = 0; j < ny; ++j)
            z(i, j) = static_cast<float>(z(i, j) * scale);
    auto mesh = mrpt::opengl::CMesh::Create();
    mesh->setName("likelihood field");
    mesh->setGridLimits(lo.x(), lo.x() + step * static_cast<double>(nx), lo.y(),
                        lo.y() + step * static_cast<double>(ny));
    // Coloured by height, blue floor to red peaks, through a texture: MRPT 2.5 renders a
    // CMesh without one in a single colour, whatever enableColorFromZ() asks.
    mesh->assignImageAndZ(height_colours(z, options.field_height), z);
    // Lowered so that its peaks, which rise where the map points are, stay below them: an
    // opaque mesh at z >= 0 hides the points.
    mesh->setLocation(0.0, 0.0, -(options.field_height + options.field_clearance));
    return mesh;
}

/// A round grid spacing: 1, 2 or 5 times a power of ten, giving about ten lines over `extent`.
double grid_spacing(double extent) {
    const double rough = std::max(extent, 1e-3) / 10.0;
    const double decade = std::pow(10.0, std::floor(std::log10(rough)));
    for (const double factor : {1.0, 2.0, 5.0})
        if (factor * decade >= rough) return factor * decade;
    return 10.0 * decade;
}

/// A ground grid on the map's plane (z = 0) over the points' box, widened about its centre to
/// the framed disc's diameter where it is narrower, its edges on whole spacings.
mrpt::opengl::CGridPlaneXY::Ptr ground_grid(const BoundingBox& box) {
    const Eigen::Array2d centre = 0.5 * (box.lo + box.hi).array();
    const Eigen::Array2d half = (0.5 * box.extent().array()).max(SceneOptions::kMinFramedRadius);
    const double spacing = grid_spacing(2 * half.maxCoeff());
    const Eigen::Array2d lo = spacing * ((centre - half) / spacing).floor();
    const Eigen::Array2d hi = spacing * ((centre + half) / spacing).ceil();
    auto grid = mrpt::opengl::CGridPlaneXY::Create(
        static_cast<float>(lo.x()), static_cast<float>(hi.x()), static_cast<float>(lo.y()),
        static_cast<float>(hi.y()), 0.0f, static_cast<float>(spacing));
    grid->setName("ground grid");
    grid->setColor(0.75f, 0.75f, 0.75f);
    return grid;
}

/// Points the main viewport's camera at the box's centre from far enough that its whole
/// diagonal fits the field of view, looking down obliquely. SceneViewer3D takes a file's
/// camera only when the scene asks it to follow the camera; else it keeps its own, at the
/// origin.
void frame_camera(mrpt::opengl::COpenGLScene& scene, const BoundingBox& box) {
    scene.enableFollowCamera(true);
    mrpt::opengl::CCamera& camera = scene.getViewport("main")->getCamera();
    const Eigen::Vector2d centre = 0.5 * (box.lo + box.hi);
    camera.setProjectiveModel(true);
    camera.setPointingAt(static_cast<float>(centre.x()), static_cast<float>(centre.y()), 0.0f);
    constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;
    const double half_view = 0.5 * camera.getProjectiveFOVdeg() * kRadiansPerDegree;
    const double radius = std::max(0.5 * box.extent().norm(), SceneOptions::kMinFramedRadius);
    camera.setZoomDistance(static_cast<float>(1.1 * radius / std::tan(half_view)));
    camera.setAzimuthDegrees(-60.0f);
    camera.setElevationDegrees(50.0f);
}

}  // namespace

std::string scene_file_bytes(const std::vector<Eigen::Vector2d>& map_points,
                             const SceneOptions& options) {
    if (options.likelihood_field) {
        if (const std::string problem = options.field.problem(); !problem.empty())
            throw std::invalid_argument(problem);
        if (!(options.field_step > 0.0 && std::isfinite(options.field_step)))
            throw std::invalid_argument("field_step: must be a positive number");
        if (!(options.field_height > 0.0 && std::isfinite(options.field_height)))
            throw std::invalid_argument("field_height: must be a positive number");
        if (!(options.field_clearance >= 0.0 && std::isfinite(options.field_clearance)))
            throw std::invalid_argument("field_clearance: must be a number >= 0");
    }
    mrpt::opengl::COpenGLScene scene;
    auto cloud = mrpt::opengl::CPointCloud::Create();
    cloud->setName("map points");
    for (const Eigen::Vector2d& p : map_points)
        cloud->insertPoint(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f);
    // Dark over the viewer's grey background, light over the field's dark blue floor.
    const bool over_field = options.likelihood_field && !map_points.empty();
    const float shade = over_field ? 1.0f : 0.0f;
    cloud->setColor(shade, shade, shade);
    cloud->setPointSize(3.0f);
    scene.insert(cloud);
    if (over_field) scene.insert(likelihood_mesh(map_points, options));
    const BoundingBox box = bounding_box(map_points);
    scene.insert(ground_grid(box));
    frame_camera(scene, box);
    mrpt::io::CMemoryStream memory;
    mrpt::serialization::archiveFrom(memory) << scene;
    return gzip_compress(std::string(static_cast<const char*>(memory.getRawBufferData()),
                                     static_cast<std::size_t>(memory.getTotalBytesCount())));
}

}  // namespace samplemap::mrpt_adapter
