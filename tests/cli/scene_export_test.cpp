// reduce --export 3dscene: an mrpt::opengl scene (.3Dscene) of the map, read back as
// SceneViewer3D reads it (COpenGLScene::loadFromFile).
#include <gtest/gtest.h>

#include <mrpt/math/CMatrixDynamic.h>
#include <mrpt/opengl/CMesh.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CPointCloud.h>

#include <algorithm>

#include "cli_runner.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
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
