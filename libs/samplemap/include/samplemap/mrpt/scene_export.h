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
    /// Height (m) of the field from its floor to its highest point; p ∝ height above the floor
    /// level.
    double field_height = 1.0;
    /// How far (m) below the map points (z = 0) the field's highest point lies, so that the
    /// points are drawn above it.
    double field_clearance = 0.05;
    /// The field's cells, in units of σ; coarser when the box would need more than
    /// kMaxFieldCells of them.
    double field_step = 0.5;
    static constexpr std::size_t kMaxFieldCells = std::size_t{1} << 22;  // 16 MB of floats
    /// The camera frames at least a disc of this radius (m), for a map of one point.
    static constexpr double kMinFramedRadius = 1.0;
};

/// The scene: a CPointCloud named "map points" holding every map point at z = 0, a
/// CGridPlaneXY named "ground grid" at z = 0 over the points' box (round spacing, about ten
/// lines), and, with likelihood_field, a CMesh named "likelihood field" coloured by height
/// (jet colour map) whose highest point lies field_clearance below the points. The main
/// viewport's camera points at the box's centre from a distance at which the box's diagonal
/// fits its field of view, from 50° elevation. Returned as the gzipped archive of a
/// COpenGLScene that COpenGLScene::loadFromFile and SceneViewer3D read. Throws
/// std::invalid_argument for options whose field would be ill-defined (field.problem()).
std::string scene_file_bytes(const std::vector<Eigen::Vector2d>& map_points,
                             const SceneOptions& options = {});

}  // namespace samplemap::mrpt_adapter
