// foldvr bake end to end on the sample scene at coarse settings: stamps, up-to-date skip, Ctrl-C, dumps, layers.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/cli_support.h"

namespace fs = std::filesystem;
using foldvr::test::runFoldvr;
using foldvr::test::sample;

namespace {

// A copy of the sample project with coarse Step 1 settings, so that a bake takes seconds.
std::string coarseProject(const fs::path& dir) {
    const std::string project = (dir / "coarse.foldvr").string();
    const auto r = runFoldvr("new " + project + " --scene " + sample("scene.gltf") + " --navmesh " + sample("navmesh.obj"));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    nlohmann::json j = nlohmann::json::parse(foldvr::test::readFile(project));
    j["bake"]["viewpoint_spacing"] = 4.0;
    j["bake"]["view_resolution"] = 64;
    foldvr::test::writeFile(project, j.dump(2));
    return project;
}

}  // namespace

TEST(CliBake, BakesMarksFreshAndSkipsWhenUpToDate) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = coarseProject(dir);
    auto r = runFoldvr("bake " + project);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir / "coarse.foldvr.d" / "feature_map.bin"));
    r = runFoldvr("info " + project);
    EXPECT_NE(r.output.find("bake      fresh"), std::string::npos) << r.output;
    r = runFoldvr("bake " + project);
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.output.find("up to date"), std::string::npos) << r.output;
    // A Step 1 parameter change makes it stale.
    nlohmann::json j = nlohmann::json::parse(foldvr::test::readFile(project));
    j["bake"]["salience_weight"] = 0.5;
    foldvr::test::writeFile(project, j.dump(2));
    r = runFoldvr("info " + project);
    EXPECT_NE(r.output.find("bake      stale"), std::string::npos) << r.output;
    // The layer renders with a legend.
    r = runFoldvr("render " + project + " --top --layer f --size 200x220 --out " + (dir / "f.png").string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("legend:"), std::string::npos) << r.output;
}

TEST(CliBake, AWeightChangeOnlyRecombinesAndALayerSettingBakesEveryViewpoint) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = coarseProject(dir);
    auto r = runFoldvr("bake " + project);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir / "coarse.foldvr.d" / "feature_terms.bin"));
    nlohmann::json j = nlohmann::json::parse(foldvr::test::readFile(project));
    j["bake"]["edge_weight"] = 1.5;
    foldvr::test::writeFile(project, j.dump(2));
    r = runFoldvr("bake " + project);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("combined f from the kept terms (no viewpoint rendered)"), std::string::npos) << r.output;
    EXPECT_NE(runFoldvr("info " + project).output.find("bake      fresh"), std::string::npos);
    const std::string recombined = foldvr::test::readFile(dir / "coarse.foldvr.d" / "feature_map.bin");
    r = runFoldvr("bake " + project + " --force");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(foldvr::test::readFile(dir / "coarse.foldvr.d" / "feature_map.bin"), recombined) << "recombined differs from a new bake";
    // Canny's thresholds change the layers themselves: every viewpoint again.
    j["bake"]["canny_low"] = 30.0;
    foldvr::test::writeFile(project, j.dump(2));
    r = runFoldvr("bake " + project);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("kept terms"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("wrote"), std::string::npos) << r.output;
}

TEST(CliBake, CtrlCLeavesThePreviousFeatureMap) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = coarseProject(dir);
    ASSERT_EQ(runFoldvr("bake " + project).exitCode, 0);
    const fs::path map = dir / "coarse.foldvr.d" / "feature_map.bin";
    const std::string before = foldvr::test::readFile(map);
    // A much finer bake, interrupted once it runs.
    nlohmann::json j = nlohmann::json::parse(foldvr::test::readFile(project));
    j["bake"]["viewpoint_spacing"] = 0.5;
    foldvr::test::writeFile(project, j.dump(2));
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        const std::string log = (dir / "bake.log").string();
        freopen(log.c_str(), "w", stdout);
        freopen(log.c_str(), "a", stderr);
        execl(FOLDVR_EXECUTABLE, FOLDVR_EXECUTABLE, "bake", project.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    // Wait until the viewpoints loop has started (the first progress line), then press Ctrl-C.
    for (int i = 0; i < 600 && foldvr::test::readFile(dir / "bake.log").find("viewpoints") == std::string::npos; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    kill(child, SIGINT);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << foldvr::test::readFile(dir / "bake.log");
    EXPECT_EQ(WEXITSTATUS(status), 130) << foldvr::test::readFile(dir / "bake.log");
    EXPECT_EQ(foldvr::test::readFile(map), before);
    const auto r = runFoldvr("info " + project);
    EXPECT_NE(r.output.find("bake      stale"), std::string::npos) << r.output;  // old map kept, marked stale
}

TEST(CliBake, DumpViewsWritesEveryLayerOfEveryFace) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = coarseProject(dir);
    const auto r = runFoldvr("bake " + project + " --dump-views " + (dir / "views").string() + " --views 1");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* face : {"px", "nx", "py", "ny", "pz", "nz"})
        for (const char* layer : {"colour", "depth", "detail", "salience", "edges", "lines_corners", "combined"})
            EXPECT_TRUE(fs::exists(dir / "views" / (std::string("view1_") + face + "_" + layer + ".png"))) << face << " " << layer;
    EXPECT_EQ(runFoldvr("bake " + project + " --dump-views " + (dir / "v").string() + " --views 99999").exitCode, 2);
}
