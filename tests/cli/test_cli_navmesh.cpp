// foldvr navmesh: generation from the sample scene's floor, written as a valid navigation mesh.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/cli_support.h"
#include "foldvr/core/navmesh/navmesh.h"

namespace fs = std::filesystem;
using foldvr::test::runFoldvr;
using foldvr::test::sample;

TEST(CliNavMesh, GeneratesAValidMeshOnTheSampleFloor) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string out = (dir / "generated.obj").string();
    const auto r = runFoldvr("navmesh " + sample("scene.gltf") + " --out " + out + " --cell 1");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("floor at y = -7.500"), std::string::npos) << r.output;
    const foldvr::NavMesh mesh = foldvr::NavMesh::load(out);
    // The drawn sample mesh covers 422.5 m^2; the generator keeps whole 1 m cells clear of walls, so less.
    EXPECT_GT(mesh.walkableArea(), 0.6 * 422.5);
    EXPECT_LT(mesh.walkableArea(), 1.1 * 422.5);
    EXPECT_NEAR(mesh.floorHeight(), -7.5, 1e-6);
    const auto project = (dir / "generated.foldvr").string();
    EXPECT_EQ(runFoldvr("new " + project + " --scene " + sample("scene.gltf") + " --navmesh " + out).exitCode, 0);
}

TEST(CliNavMesh, BadParametersAndNoFloorAreClearErrors) {
    const fs::path dir = foldvr::test::scratchDir();
    const auto bad = runFoldvr("navmesh " + sample("scene.gltf") + " --out " + (dir / "a.obj").string() + " --cell 0");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.output.find("scene.gltf: cell size"), std::string::npos) << bad.output;
    const auto high = runFoldvr("navmesh " + sample("scene.gltf") + " --out " + (dir / "b.obj").string() + " --floor 100");
    EXPECT_EQ(high.exitCode, 1);
    EXPECT_NE(high.output.find("no walkable cell"), std::string::npos) << high.output;
    EXPECT_FALSE(fs::exists(dir / "b.obj"));
}
