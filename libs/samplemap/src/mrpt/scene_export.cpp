#include "samplemap/mrpt/scene_export.h"

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/math/CMatrixDynamic.h>
#include <mrpt/opengl/CMesh.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CPointCloud.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/bounding_box.h"
#include "io/gzip.h"

namespace samplemap::mrpt_adapter {
namespace {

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
    mesh->setZ(z);
    mesh->enableColorFromZ(true);
    return mesh;
}

}  // namespace

std::string scene_file_bytes(const std::vector<Eigen::Vector2d>& map_points,
                             const SceneOptions& options) {
    if (options.likelihood_field) {
        if (const std::string problem = options.field.problem(); !problem.empty())
            throw std::invalid_argument(problem);
        if (!(options.field_step > 0.0 && std::isfinite(options.field_step)))
            throw std::invalid_argument("field_step: must be a positive number");
    }
    mrpt::opengl::COpenGLScene scene;
    auto cloud = mrpt::opengl::CPointCloud::Create();
    cloud->setName("map points");
    for (const Eigen::Vector2d& p : map_points)
        cloud->insertPoint(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f);
    cloud->setColor(0.1f, 0.1f, 0.6f);
    cloud->setPointSize(3.0f);
    scene.insert(cloud);
    if (options.likelihood_field && !map_points.empty())
        scene.insert(likelihood_mesh(map_points, options));
    mrpt::io::CMemoryStream memory;
    mrpt::serialization::archiveFrom(memory) << scene;
    return gzip_compress(std::string(static_cast<const char*>(memory.getRawBufferData()),
                                     static_cast<std::size_t>(memory.getTotalBytesCount())));
}

}  // namespace samplemap::mrpt_adapter
