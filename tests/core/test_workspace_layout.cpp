// The editor's tiled workspace: tiles that do not overlap, fill the window between its bars, follow its size, keep
// their minimum while the window allows, and splits that survive a restart (or fall back when the file is broken).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "foldvr/core/authoring/workspace_layout.h"
#include "test_support.h"

using namespace foldvr;

namespace {

std::vector<WorkspaceRect> shownTiles(const WorkspaceTiles& t) {
    std::vector<WorkspaceRect> out{t.project, t.parameters, t.dockTabs, t.dock};
    if (t.viewportShown) out.push_back(t.viewport);
    if (t.rightColumnShown) out.push_back(t.topView), out.push_back(t.layers);
    return out;
}

bool overlap(const WorkspaceRect& a, const WorkspaceRect& b) {
    return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom();
}

double area(const WorkspaceRect& r) { return double(r.width) * r.height; }

void expectTiled(const WorkspaceTiles& t, float width, float height, float top, float bottom) {
    const std::vector<WorkspaceRect> tiles = shownTiles(t);
    double covered = 0.0;
    for (size_t i = 0; i < tiles.size(); ++i) {
        const WorkspaceRect& r = tiles[i];
        EXPECT_GE(r.x, 0.0f) << i;
        EXPECT_GE(r.y, top) << i;
        EXPECT_LE(r.right(), width + 1e-3f) << i;
        EXPECT_LE(r.bottom(), height - bottom + 1e-3f) << i;
        covered += area(r);
        for (size_t j = i + 1; j < tiles.size(); ++j) EXPECT_FALSE(overlap(r, tiles[j])) << i << " and " << j;
    }
    // Everything but the gaps is some tile's: at most three gaps across, two down.
    const double whole = double(width) * (height - top - bottom);
    EXPECT_GT(covered, whole - double(kWorkspaceGap) * (3.0 * (height - top - bottom) + 2.0 * width) - 1.0);
}

}  // namespace

TEST(WorkspaceLayout, TilesFillTheWindowWithoutOverlapAtEverySize) {
    for (const auto& [w, h] : std::vector<std::pair<float, float>>{{1280, 800}, {1920, 1080}, {800, 600}, {3840, 2160}, {300, 200}})
        for (const bool large : {false, true}) {
            WorkspaceSplits s;
            s.previewLarge = large;
            expectTiled(layOutWorkspace(w, h, 20, 24, s), w, h, 20, 24);
        }
}

TEST(WorkspaceLayout, TilesFollowTheWindowsSize) {
    const WorkspaceSplits s;
    const WorkspaceTiles small = layOutWorkspace(1280, 800, 20, 24, s), big = layOutWorkspace(2560, 1600, 20, 24, s);
    EXPECT_NEAR(big.viewport.width / small.viewport.width, 2.0, 0.05);
    EXPECT_NEAR(big.topView.height / small.topView.height, 2.0, 0.1);  // the bars keep their height
    EXPECT_NEAR(big.project.width, 2.0f * small.project.width, 1.0f);
}

TEST(WorkspaceLayout, ExtremeSplitsKeepEveryTileAtItsMinimum) {
    WorkspaceSplits s;
    s.leftWidth = 0.95f;
    s.rightWidth = 0.9f;
    s.projectHeight = 0.001f;
    s.topViewHeight = 1.5f;
    s.dockHeight = -3.0f;
    const WorkspaceTiles t = layOutWorkspace(1280, 800, 20, 24, s);
    expectTiled(t, 1280, 800, 20, 24);
    for (const WorkspaceRect& r : shownTiles(t)) {
        if (r.height == kWorkspaceDockTabs) continue;  // the tab row is as tall as it is
        EXPECT_GE(r.width, kWorkspaceMinimum - 1e-3f);
        EXPECT_GE(r.height, kWorkspaceMinimum - 1e-3f);
    }
    // What was honoured, as fractions: laying out with them gives the same tiles.
    const WorkspaceSplits honoured = clampedSplits(s, 1280, 800 - 44);
    const WorkspaceTiles again = layOutWorkspace(1280, 800, 20, 24, honoured);
    EXPECT_NEAR(again.viewport.width, t.viewport.width, 0.5f);
    EXPECT_NEAR(again.dock.height, t.dock.height, 0.5f);
    EXPECT_NEAR(again.project.height, t.project.height, 0.5f);
}

TEST(WorkspaceLayout, TheEnlargedPreviewTakesMostOfTheWindow) {
    WorkspaceSplits s;
    s.previewLarge = true;
    const WorkspaceTiles t = layOutWorkspace(1280, 800, 20, 24, s);
    EXPECT_FALSE(t.viewportShown);
    EXPECT_FALSE(t.rightColumnShown);
    EXPECT_GT(area(t.dock), 0.5 * 1280.0 * 800.0);
    const WorkspaceTiles normal = layOutWorkspace(1280, 800, 20, 24, WorkspaceSplits{});
    EXPECT_LT(area(normal.dock), area(t.dock) / 2);
}

TEST(WorkspaceLayout, SplitsSurviveARestartAndABrokenFileFallsBackToTheDefault) {
    const std::filesystem::path dir = foldvr::test::scratchDir();
    const std::string path = (dir / "config" / "foldvr" / "workspace.json").string();
    std::string problem;
    const WorkspaceSplits none = loadWorkspaceSplits(path, problem);
    EXPECT_TRUE(problem.empty());
    EXPECT_EQ(none.leftWidth, WorkspaceSplits{}.leftWidth);
    WorkspaceSplits s;
    s.leftWidth = 0.3f;
    s.dockHeight = 0.6f;
    s.previewLarge = true;
    ASSERT_EQ(saveWorkspaceSplits(path, s), "");
    const WorkspaceSplits back = loadWorkspaceSplits(path, problem);
    EXPECT_TRUE(problem.empty()) << problem;
    EXPECT_FLOAT_EQ(back.leftWidth, 0.3f);
    EXPECT_FLOAT_EQ(back.dockHeight, 0.6f);
    EXPECT_TRUE(back.previewLarge);
    for (const char* broken : {"{", "{\"format\": \"foldvr-workspace\", \"left_width\": 7}", "[]"}) {
        std::ofstream(path) << broken;
        const WorkspaceSplits fallback = loadWorkspaceSplits(path, problem);
        EXPECT_NE(problem.find(path), std::string::npos) << broken;
        EXPECT_NE(problem.find("using the default"), std::string::npos) << broken;
        EXPECT_EQ(fallback.leftWidth, WorkspaceSplits{}.leftWidth);
    }
}
