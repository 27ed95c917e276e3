// foldvr render --layer: the baked feature map on the scene; errors before a bake and for bad options.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/cli_support.h"

namespace fs = std::filesystem;

namespace {

using foldvr::test::runFoldvr;
using foldvr::test::sample;
using Result = foldvr::test::CommandResult;

std::string newProject(const fs::path& dir) {
    const std::string project = (dir / "p.foldvr").string();
    const Result r = runFoldvr("new " + project + " --scene " + sample("scene.gltf") + " --navmesh " + sample("navmesh.obj") + " --space 5x4");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return project;
}

}  // namespace

TEST(CliLayer, RenderLayerWithoutABakeIsAnInputErrorPointingAtBake) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = newProject(dir);
    const std::string out = (dir / "layer.png").string();
    const Result r = runFoldvr("render " + project + " --layer g --size 64x48 --out " + out);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("foldvr bake"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("feature_map.bin"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST(CliLayer, BadLayerOrRangeIsAUsageError) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = newProject(dir);
    const std::string out = (dir / "layer.png").string();
    for (const std::string options : {"--layer h", "--layer f --range 1,0", "--layer f --range x", "--range 0,1"}) {
        const Result r = runFoldvr("render " + project + " " + options + " --out " + out);
        EXPECT_EQ(r.exitCode, 2) << options << "\n" << r.output;
    }
}
