// reduce --export 3dscene: an mrpt::opengl scene (.3Dscene) of the map, read back as
// SceneViewer3D reads it (COpenGLScene::loadFromFile).
#include <gtest/gtest.h>

#include <mrpt/img/CImage.h>
#include <mrpt/img/color_maps.h>
#include <mrpt/math/CMatrixDynamic.h>
#include <mrpt/opengl/CGridPlaneXY.h>
#include <mrpt/opengl/CMesh.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CPointCloud.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "cli_runner.h"
#include "geometry/bounding_box.h"
#include "io/output_files.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/mrpt/scene_export.h"
#include "test_data.h"

namespace {

using namespace samplemap::test;

struct Exported {
    std::vector<Eigen::Vector2d> map_points;  // of the .samplemap written beside the scene
    mrpt::opengl::COpenGLScene scene;
};

Exported reduce_with_scene(const std::string& flags) {
    Exported exported;
    const std::string input = mrpt_dataset("malaga-cs-fac-building.simplemap.gz");
    const fs::path dir = scratch_dir();
    const std::string map = (dir / "malaga.samplemap").string();
    const CliResult run =
        rawlog_reducer("reduce " + shell_quoted(input) + " --size 2% -o " + shell_quoted(map) +
                       " --export 3dscene " + flags + " --quiet");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("wrote " + (dir / "malaga.3Dscene").string()), std::string::npos)
        << run.out;
    samplemap::mrpt_adapter::CSampleBasedMap loaded;
    loaded.loadFromFile(map);
    exported.map_points = loaded.points();
    EXPECT_TRUE(exported.scene.loadFromFile((dir / "malaga.3Dscene").string()));
    return exported;
}

/// The scene opens on the map: the camera looks at a point of the map's box from a distance
/// at which the whole box fits its view, over a ground grid that covers the box.
void expect_framed_on(const mrpt::opengl::COpenGLScene& scene,
                      const std::vector<Eigen::Vector2d>& map_points) {
    const samplemap::BoundingBox box = samplemap::bounding_box(map_points);
    EXPECT_TRUE(scene.followCamera()) << "SceneViewer3D would keep its camera at the origin";
    const mrpt::opengl::CCamera& camera = scene.getViewport("main")->getCamera();
    EXPECT_TRUE(camera.isProjective());
    const Eigen::Vector2d target(camera.getPointingAtX(), camera.getPointingAtY());
    EXPECT_TRUE((target.array() >= box.lo.array()).all() &&
                (target.array() <= box.hi.array()).all())
        << target.transpose() << " outside the box " << box.lo.transpose() << " - "
        << box.hi.transpose();
    // Seen from the distance, the half field of view spans every corner of the box.
    const double half_view = 0.5 * camera.getProjectiveFOVdeg() * 3.14159265358979323846 / 180;
    const double seen = camera.getZoomDistance() * std::tan(half_view);
    for (const Eigen::Vector2d& corner : {box.lo, box.hi, Eigen::Vector2d(box.lo.x(), box.hi.y()),
                                          Eigen::Vector2d(box.hi.x(), box.lo.y())})
        EXPECT_GE(seen, (corner - target).norm()) << corner.transpose();
    EXPECT_GT(camera.getElevationDegrees(), 20.0f);  // from above, not along the floor
    EXPECT_LT(camera.getElevationDegrees(), 90.0f);

    const auto grid = scene.getByClass<mrpt::opengl::CGridPlaneXY>();
    ASSERT_TRUE(grid) << "no ground grid in the scene";
    float x0, x1, y0, y1;
    grid->getPlaneLimits(x0, x1, y0, y1);
    EXPECT_LE(x0, box.lo.x());
    EXPECT_GE(x1, box.hi.x());
    EXPECT_LE(y0, box.lo.y());
    EXPECT_GE(y1, box.hi.y());
    EXPECT_EQ(grid->getPlaneZcoord(), 0.0f);
    const double lines = std::max(x1 - x0, y1 - y0) / grid->getGridFrequency();
    EXPECT_GE(lines, 4.0);
    EXPECT_LE(lines, 30.0);
}

TEST(SceneExport, HoldsTheMapPoints) {
    SAMPLEMAP_REQUIRE_FILE(mrpt_dataset("malaga-cs-fac-building.simplemap.gz"));
    const Exported exported = reduce_with_scene("");
    const auto cloud = exported.scene.getByClass<mrpt::opengl::CPointCloud>();
    ASSERT_TRUE(cloud) << "no CPointCloud in the scene";
    EXPECT_EQ(cloud->getName(), "map points");
    ASSERT_GT(exported.map_points.size(), 100u);
    ASSERT_EQ(cloud->size(), exported.map_points.size());
    for (std::size_t i = 0; i < cloud->size(); ++i) {
        const mrpt::math::TPoint3Df& p = cloud->getPoint3Df(i);
        EXPECT_FLOAT_EQ(p.x, static_cast<float>(exported.map_points[i].x())) << i;
        EXPECT_FLOAT_EQ(p.y, static_cast<float>(exported.map_points[i].y())) << i;
        EXPECT_EQ(p.z, 0.0f) << i;
    }
    EXPECT_FALSE(exported.scene.getByClass<mrpt::opengl::CMesh>()) << "a field nobody asked for";
    expect_framed_on(exported.scene, exported.map_points);
}

TEST(SceneExport, AMapOfOnePointOrNoneIsFramedToo) {
    for (const std::vector<Eigen::Vector2d>& points :
         {std::vector<Eigen::Vector2d>{{3.5, -2}}, std::vector<Eigen::Vector2d>{}}) {
        const std::string bytes = samplemap::mrpt_adapter::scene_file_bytes(points);
        const fs::path file = scratch_dir() / "tiny.3Dscene";
        samplemap::write_files_atomically({{file.string(), bytes}});
        mrpt::opengl::COpenGLScene scene;
        ASSERT_TRUE(scene.loadFromFile(file.string()));
        expect_framed_on(scene, points.empty() ? std::vector<Eigen::Vector2d>{{0, 0}} : points);
        EXPECT_GE(scene.getViewport("main")->getCamera().getZoomDistance(), 1.0f);
    }
}

TEST(SceneExport, LikelihoodFieldIsAHeightMapOverTheMap) {
    SAMPLEMAP_REQUIRE_FILE(mrpt_dataset("malaga-cs-fac-building.simplemap.gz"));
    const Exported exported = reduce_with_scene("--scene-likelihood");
    ASSERT_TRUE(exported.scene.getByClass<mrpt::opengl::CPointCloud>());
    const auto mesh = exported.scene.getByClass<mrpt::opengl::CMesh>();
    ASSERT_TRUE(mesh) << "no CMesh in the scene";
    EXPECT_EQ(mesh->getName(), "likelihood field");
    mrpt::math::CMatrixFloat z;
    mesh->getZ(z);
    ASSERT_GT(z.rows(), 10);
    ASSERT_GT(z.cols(), 10);
    float highest = 0.0f, lowest = 1.0f;
    for (int i = 0; i < z.rows(); ++i)
        for (int j = 0; j < z.cols(); ++j) {
            highest = std::max(highest, z(i, j));
            lowest = std::min(lowest, z(i, j));
        }
    EXPECT_FLOAT_EQ(highest, 1.0f);  // scaled to SceneOptions::field_height
    EXPECT_GE(lowest, 0.0f);
    EXPECT_LT(lowest, 0.1f);  // the outlier floor, far from walls
    // Coloured by height through a texture of one pixel per cell: the jet colour map, dark
    // blue at the floor, dark red at the top.
    const mrpt::img::CImage& texture = mesh->getTextureImage();
    ASSERT_TRUE(texture.isColor());
    ASSERT_EQ(texture.getChannelsOrder(), "BGR");  // as the texture upload reads the bytes
    ASSERT_EQ(texture.getHeight(), static_cast<std::size_t>(z.rows()));
    ASSERT_EQ(texture.getWidth(), static_cast<std::size_t>(z.cols()));
    for (int i = 0; i < z.rows(); ++i)
        for (int j = 0; j < z.cols(); ++j) {
            const auto* bgr =
                texture.ptr<std::uint8_t>(static_cast<unsigned>(j), static_cast<unsigned>(i));
            const mrpt::img::TColor jet = mrpt::img::colormap(mrpt::img::cmJET, z(i, j) / highest);
            ASSERT_NEAR(bgr[2], jet.R, 1) << i << ", " << j;
            ASSERT_NEAR(bgr[1], jet.G, 1) << i << ", " << j;
            ASSERT_NEAR(bgr[0], jet.B, 1) << i << ", " << j;
        }
    // Drawn below the points (z = 0) so that they stay visible.
    EXPECT_LT(mesh->getPose().z + highest, 0.0);
    expect_framed_on(exported.scene, exported.map_points);
    // The mesh covers every map point.
    float x0, x1, y0, y1;
    mesh->getXBounds(x0, x1);
    mesh->getYBounds(y0, y1);
    for (const Eigen::Vector2d& p : exported.map_points) {
        EXPECT_TRUE(p.x() > x0 && p.x() < x1 && p.y() > y0 && p.y() < y1) << p.transpose();
    }
}

TEST(SceneExport, SceneLikelihoodAloneWritesNoScene) {
    SAMPLEMAP_REQUIRE_FILE(mrpt_dataset("malaga-cs-fac-building.simplemap.gz"));
    const fs::path dir = scratch_dir();
    const CliResult run = rawlog_reducer(
        "reduce " + shell_quoted(mrpt_dataset("malaga-cs-fac-building.simplemap.gz")) +
        " --scene-likelihood -o " + shell_quoted((dir / "m.samplemap").string()));
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("--scene-likelihood needs --export 3dscene"), std::string::npos)
        << run.err;
}

}  // namespace
