// Project edits as commands: each undo restores the project's JSON exactly; redo replays; a new edit drops redo; a
// gesture continued over several frames is one step; no command touches the file's path.
#include <gtest/gtest.h>

#include <random>

#include "foldvr/core/authoring/project_document.h"
#include "foldvr/core/project/project.h"

namespace foldvr {
namespace {

Project sampleProject() {
    Project p = makeProject("/tmp/x/p.foldvr", "/tmp/x/scene.gltf", "/tmp/x/navmesh.obj", PhysicalSpace{});
    p.file = "/tmp/x/p.foldvr";
    return p;
}

TEST(ProjectDocument, UndoRestoresEveryEditExactlyAndRedoReplaysIt) {
    ProjectDocument doc(sampleProject());
    const std::string original = projectToJson(doc.project());
    std::mt19937 random(3);
    std::vector<std::string> states{original};
    for (int i = 0; i < 50; ++i) {
        Project p = doc.project();
        switch (random() % 4) {
            case 0: p.bake.salienceWeight = std::uniform_real_distribution<double>(0, 10)(random); doc.execute(setParameters(doc.project(), p.bake)); break;
            case 1: p.fold.boundaryGain = 1.0 + i * 0.1; doc.execute(setParameters(doc.project(), p.fold)); break;
            case 2: p.space.width = std::uniform_real_distribution<double>(1, 20)(random); doc.execute(setRoom(doc.project(), p.space)); break;
            default: p.render.refinement = !p.render.refinement; doc.execute(setParameters(doc.project(), p.render)); break;
        }
        states.push_back(projectToJson(doc.project()));
    }
    for (int i = 50; i > 0; --i) {
        ASSERT_TRUE(doc.undo());
        EXPECT_EQ(projectToJson(doc.project()), states[size_t(i - 1)]) << "after undoing edit " << i;
        EXPECT_EQ(doc.project().file, "/tmp/x/p.foldvr");
    }
    EXPECT_FALSE(doc.undo());
    EXPECT_EQ(projectToJson(doc.project()), original);
    ASSERT_TRUE(doc.redo());
    EXPECT_EQ(projectToJson(doc.project()), states[1]);
    // A new edit after an undo drops what could be redone.
    WalkParameters walk = doc.project().walk;
    walk.speed = 0.9;
    doc.execute(setParameters(doc.project(), walk));
    EXPECT_FALSE(doc.canRedo());
    EXPECT_EQ(doc.undoName(), "Edit walkthrough parameters");
}

TEST(ProjectDocument, AGestureContinuedOverFramesIsOneStepAndAnotherPartIsNot) {
    ProjectDocument doc(sampleProject());
    const std::string original = projectToJson(doc.project());
    const long long revision = doc.revision();
    // A slider dragged over ten frames: the first frame makes the step, the others continue it.
    for (int frame = 0; frame < 10; ++frame) {
        BakeParameters bake = doc.project().bake;
        bake.edgeWeight = 0.1 * frame;
        EXPECT_EQ(doc.execute(setParameters(doc.project(), bake), frame > 0), frame == 0);
    }
    EXPECT_GT(doc.revision(), revision);
    EXPECT_DOUBLE_EQ(doc.project().bake.edgeWeight, 0.9);
    // Continuing into another part makes a step of its own.
    PhysicalSpace room = doc.project().space;
    room.rotationDegrees = 30.0;
    EXPECT_TRUE(doc.execute(setRoom(doc.project(), room), true));
    ASSERT_TRUE(doc.undo());
    EXPECT_DOUBLE_EQ(doc.project().space.rotationDegrees, 0.0);
    EXPECT_DOUBLE_EQ(doc.project().bake.edgeWeight, 0.9);
    ASSERT_TRUE(doc.undo());  // the whole drag at once
    EXPECT_EQ(projectToJson(doc.project()), original);
    EXPECT_FALSE(doc.canUndo());
}

TEST(ProjectDocument, RecoveredContentKeepsTheFileAndSurvivesSaveAs) {
    ProjectDocument doc(sampleProject());
    Project recovered = doc.project();
    recovered.file = "/elsewhere/autosave.foldvr";
    recovered.fold.walkingWeight = 7.0;
    recovered.space.depth = 9.0;
    doc.execute(replaceContent(doc.project(), recovered, "Recover autosaved edits"));
    EXPECT_EQ(doc.project().file, "/tmp/x/p.foldvr");
    EXPECT_DOUBLE_EQ(doc.project().fold.walkingWeight, 7.0);
    // Save As moves the project; undo then restores the parameters, not the old path.
    Project moved = doc.project();
    moved.file = "/tmp/y/q.foldvr";
    doc.relocate(moved);
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.project().file, "/tmp/y/q.foldvr");
    EXPECT_DOUBLE_EQ(doc.project().fold.walkingWeight, FoldParameters{}.walkingWeight);
    EXPECT_DOUBLE_EQ(doc.project().space.depth, PhysicalSpace{}.depth);
}

}  // namespace
}  // namespace foldvr
