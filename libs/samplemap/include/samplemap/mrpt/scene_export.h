// A map as an mrpt::opengl scene, the .3Dscene files MRPT's SceneViewer3D opens.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "samplemap/localisation/scan_likelihood.h"

namespace samplemap::mrpt_adapter {

struct SceneOptions {
    /// Also draw the map's likelihood field: the localisation density p(x) that
    /// CSampleBasedMap scores scans with (ScanLikelihood), as a height map over the map's
    /// bounding box grown by cutoff·σ.
    bool likelihood_field = false;
    ScanLikelihoodOptions field;
    /// Height (m) of the field's highest point; the field is scaled to it, p ∝ height.
    double field_height = 1.0;
    /// The field's cells, in units of σ; coarser when the box would need more than
    /// kMaxFieldCells of them.
    double field_step = 0.5;
    static constexpr std::size_t kMaxFieldCells = std::size_t{1} << 22;  // 16 MB of floats
};

/// The scene: a CPointCloud named "map points" holding every map point at z = 0 and, with
/// likelihood_field, a CMesh named "likelihood field". Returned as the gzipped archive of a
/// COpenGLScene that COpenGLScene::loadFromFile and SceneViewer3D read. Throws
/// std::invalid_argument for options whose field would be ill-defined (field.problem()).
std::string scene_file_bytes(const std::vector<Eigen::Vector2d>& map_points,
                             const SceneOptions& options = {});

}  // namespace samplemap::mrpt_adapter
