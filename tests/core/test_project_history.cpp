// Undo of project edits: each undo restores the project's JSON exactly; redo replays; a new edit drops redo.
#include <gtest/gtest.h>

#include <random>

#include "foldvr/core/authoring/project_history.h"
#include "foldvr/core/project/project.h"

namespace foldvr {
namespace {

Project sampleProject() {
    Project p = makeProject("/tmp/x/p.foldvr", "/tmp/x/scene.gltf", "/tmp/x/navmesh.obj", PhysicalSpace{});
    p.file = "/tmp/x/p.foldvr";
    return p;
}

TEST(ProjectHistory, UndoRestoresEveryEditExactlyAndRedoReplaysIt) {
    Project p = sampleProject();
    const std::string original = projectToJson(p);
    ProjectHistory history;
    std::mt19937 random(3);
    std::vector<std::string> states{original};
    for (int i = 0; i < 50; ++i) {
        const Project before = p;
        switch (random() % 4) {
            case 0: p.bake.salienceWeight = std::uniform_real_distribution<double>(0, 10)(random); break;
            case 1: p.fold.boundaryGain = 1.0 + i * 0.1; break;
            case 2: p.space.width = std::uniform_real_distribution<double>(1, 20)(random); break;
            default: p.render.refinement = !p.render.refinement; break;
        }
        history.record(before, "Edit parameters");
        states.push_back(projectToJson(p));
    }
    for (int i = 50; i > 0; --i) {
        ASSERT_TRUE(history.undo(p));
        EXPECT_EQ(projectToJson(p), states[size_t(i - 1)]) << "after undoing edit " << i;
        EXPECT_EQ(p.file, "/tmp/x/p.foldvr");
    }
    EXPECT_FALSE(history.undo(p));
    EXPECT_EQ(projectToJson(p), original);
    ASSERT_TRUE(history.redo(p));
    EXPECT_EQ(projectToJson(p), states[1]);
    // A new edit after an undo drops what could be redone.
    const Project before = p;
    p.bake.salienceOffset = 0.123;
    history.record(before, "Edit w2");
    EXPECT_FALSE(history.canRedo());
    EXPECT_EQ(history.undoName(), "Edit w2");
}

}  // namespace
}  // namespace foldvr
