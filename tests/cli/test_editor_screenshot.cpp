// The editor under Xvfb (ctest runs the suite through xvfb-run): it opens the sample project, draws the top-view
// panel over the floor plan, saves a screenshot and quits without touching the project's files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "cli/cli_support.h"
#include "cli/corridor_project.h"
#include "foldvr/core/authoring/workspace_layout.h"
#include "foldvr/core/scene/image.h"

namespace {

using foldvr::test::runFoldvr;
using foldvr::test::sample;

#define REQUIRE_DISPLAY() \
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: run under xvfb-run"

// Pixels in the rectangle that look like the top view's navigation-mesh quads (translucent blue over the plan) and
// whether the rectangle holds more than one colour at all.
struct RegionStats {
    int meshBlue = 0;
    bool uniform = true;
};

RegionStats regionStats(const foldvr::ImageRGBA8& image, int x0, int y0, int x1, int y1) {
    RegionStats stats;
    const std::uint8_t* first = image.at(x0, y0);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::uint8_t* p = image.at(x, y);
            if (p[0] != first[0] || p[1] != first[1] || p[2] != first[2]) stats.uniform = false;
            if (p[2] > p[0] + 40 && p[2] > p[1] + 10) ++stats.meshBlue;
        }
    return stats;
}

}  // namespace

TEST(EditorScreenshot, SampleProjectShowsTheTopViewWithItsNavigationMesh) {
    REQUIRE_DISPLAY();
    const std::string project = sample("warehouse.foldvr");
    const std::string projectBytes = foldvr::test::readFile(project);
    const std::string meshBytes = foldvr::test::readFile(sample("navmesh.obj"));
    const std::string png = (foldvr::test::scratchDir() / "editor.png").string();
    const auto r = runFoldvr("editor " + project + " --size 1280x800 --frames 5 --screenshot " + png);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const foldvr::ImageRGBA8 image = foldvr::readPng(png);
    ASSERT_EQ(image.width, 1280);
    ASSERT_EQ(image.height, 800);
    // The top view takes the right 45 % of the window below its toolbar: the floor plan with the 1690 quads over
    // it cover a good part of it (about 22 % of these pixels read as mesh blue).
    const RegionStats top = regionStats(image, 720, 90, 1270, 760);
    EXPECT_FALSE(top.uniform);
    EXPECT_GT(top.meshBlue, (550 * 670) / 8) << "the navigation mesh is not drawn in the top view";
    // The left column (project and parameters panels) drew too, and the 3D viewport between them.
    EXPECT_FALSE(regionStats(image, 0, 0, 320, 760).uniform);
    EXPECT_FALSE(regionStats(image, 340, 0, 690, 760).uniform);
    // Opening and closing is not an edit.
    EXPECT_EQ(foldvr::test::readFile(project), projectBytes);
    EXPECT_EQ(foldvr::test::readFile(sample("navmesh.obj")), meshBytes);
}

TEST(EditorScreenshot, AProjectThatDoesNotOpenLeavesTheEditorRunning) {
    REQUIRE_DISPLAY();
    const std::string png = (foldvr::test::scratchDir() / "editor.png").string();
    const auto r = runFoldvr("editor /nonexistent/missing.foldvr --size 800x600 --frames 3 --screenshot " + png);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const foldvr::ImageRGBA8 image = foldvr::readPng(png);
    EXPECT_EQ(image.width, 800);
    EXPECT_FALSE(regionStats(image, 0, 0, 330, 300).uniform);  // the project panel with the error in its log
}

// The tiled workspace follows the window's size, and the splits the designer left are read at start; a session that
// drags no splitter leaves them as they are (docs/editor.md "Workspace").
TEST(EditorScreenshot, TheWorkspaceFollowsTheWindowAndKeepsTheSavedSplits) {
    REQUIRE_DISPLAY();
    const std::filesystem::path dir = foldvr::test::scratchDir();
    // A configuration folder of this test's own: the suite's shared one must not carry these splits to other tests.
    setenv("XDG_CONFIG_HOME", (dir / "config").c_str(), 1);
    const std::string project = sample("warehouse.foldvr");
    const std::string wide = (dir / "wide.png").string(), split = (dir / "split.png").string();
    ASSERT_EQ(runFoldvr("editor " + project + " --size 1600x900 --frames 5 --screenshot " + wide).exitCode, 0);
    const foldvr::ImageRGBA8 a = foldvr::readPng(wide);
    ASSERT_EQ(a.width, 1600);
    // The top view keeps its 45 % of the wider window: the mesh fills its part, right of 55 %.
    EXPECT_GT(regionStats(a, 900, 100, 1590, 700).meshBlue, (690 * 600) / 8);

    const std::string store = foldvr::defaultWorkspaceStorePath();
    ASSERT_NE(store.rfind(dir.string(), 0), std::string::npos) << store;  // the test's own folder, not the user's
    foldvr::WorkspaceSplits splits;
    splits.leftWidth = 0.45f;
    ASSERT_EQ(foldvr::saveWorkspaceSplits(store, splits), "");
    const std::string stored = foldvr::test::readFile(store);
    ASSERT_EQ(runFoldvr("editor " + project + " --size 1600x900 --frames 5 --screenshot " + split).exitCode, 0);
    const foldvr::ImageRGBA8 b = foldvr::readPng(split);
    // From 26 % to 45 % of the width the 3D viewport gave way to the Project and Parameters windows.
    int differing = 0;
    for (int y = 100; y < 700; ++y)
        for (int x = 440; x < 700; ++x) differing += std::memcmp(a.at(x, y), b.at(x, y), 3) != 0;
    EXPECT_GT(differing, (260 * 600) / 2) << "the saved split was not applied";
    EXPECT_EQ(foldvr::test::readFile(store), stored);
}

// The top view shows where the stored folding lays quads that are near along M over each other in P (docs/editor.md
// "Layout"): a 16 m corridor folded length-keeping into 2 x 2 m overlaps itself within the 8 m draw radius; with a
// radius of half a metre (shorter than any two non-adjacent quads are apart) nothing is near.
TEST(EditorScreenshot, TheTopViewShowsTheFoldingsNearOverlaps) {
    REQUIRE_DISPLAY();
    const std::filesystem::path dir = foldvr::test::scratchDir();
    setenv("XDG_CONFIG_HOME", (dir / "config").c_str(), 1);
    const std::string project = foldvr::test::corridorProject(dir / "p", "2x2");
    nlohmann::json j = nlohmann::json::parse(foldvr::test::readFile(project));
    j["fold"]["keep_walking_length"] = true;
    foldvr::test::writeFile(project, j.dump(2));
    ASSERT_EQ(runFoldvr("bake " + project).exitCode, 0);
    const auto folded = runFoldvr("fold " + project);
    ASSERT_EQ(folded.exitCode, 0) << folded.output;
    const nlohmann::json fold = nlohmann::json::parse(foldvr::test::readFile(dir / "p" / "corridor.foldvr.d" / "fold.json"));
    ASSERT_GT(fold["with_feature_guidance"]["near_overlaps"].get<int>(), 0) << "the corridor does not overlap itself: the test shows nothing";
    const auto magenta = [&](const std::string& png) {
        const foldvr::ImageRGBA8 image = foldvr::readPng(png);
        int n = 0;
        for (int y = 90; y < 610; ++y)
            for (int x = 716; x < 1270; ++x) {
                const std::uint8_t* p = image.at(x, y);
                n += p[0] > p[1] + 60 && p[2] > p[1] + 40;
            }
        return n;
    };
    const std::string near = (dir / "near.png").string(), none = (dir / "none.png").string();
    ASSERT_EQ(runFoldvr("editor " + project + " --size 1280x800 --frames 5 --screenshot " + near).exitCode, 0);
    j["render"]["geodesic_radius"] = 0.5;  // a render parameter: the folding stays fresh
    foldvr::test::writeFile(project, j.dump(2));
    ASSERT_EQ(runFoldvr("editor " + project + " --size 1280x800 --frames 5 --screenshot " + none).exitCode, 0);
    const int shown = magenta(near), without = magenta(none);
    EXPECT_GT(shown, 200) << "no near overlap is drawn in the top view";
    EXPECT_LT(without, shown / 20) << "overlaps drawn although none is near along M";
}
