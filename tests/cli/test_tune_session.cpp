// The tune loop (tune_session.h) on the small corridor project: what a change recomputes, that a weight change
// gives the f of a new bake, that a rigid move of the room moves the folding rigidly, and what needs a bake.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "cli/cli_support.h"
#include "corridor_project.h"
#include "foldvr/core/authoring/tune_session.h"
#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/runtime/errors.h"

namespace fs = std::filesystem;
using foldvr::test::runFoldvr;

namespace foldvr {
namespace {

Project bakedCorridor(const fs::path& dir) {
    const std::string path = test::corridorProject(dir);
    const auto r = runFoldvr("bake " + path);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return loadProject(path);
}

}  // namespace

TEST(TuneSession, AWeightChangeGivesTheFeatureMapOfANewBakeAndRefoldsOnlyTheGuidedRun) {
    const fs::path dir = test::scratchDir();
    const Project project = bakedCorridor(dir);
    RecordingContext context;
    TuneSession session(project, context);
    const FoldRun unguidedBefore = session.result().withoutGuidance;
    Project edited = project;
    edited.bake.salienceWeight = 2.0, edited.bake.cornerWeight = 1.5;
    const TuneSession::Update u = session.retune(edited, context);
    EXPECT_TRUE(u.recombined && u.sensitivity && u.guided);
    EXPECT_FALSE(u.unguided);
    EXPECT_EQ(session.result().withoutGuidance.report.positions, unguidedBefore.report.positions);
    // Its figures are those of the same run in a session started on the edited project (those that read S_i again).
    TuneSession fresh(edited, context);
    const FoldRun& kept = session.result().withoutGuidance;
    const FoldRun& cold = fresh.result().withoutGuidance;
    EXPECT_EQ(kept.distortion.highSensitivity.average, cold.distortion.highSensitivity.average);
    EXPECT_EQ(kept.distortion.all.average, cold.distortion.all.average);
    EXPECT_EQ(kept.middleWalk.insideFraction, cold.middleWalk.insideFraction);
    EXPECT_EQ(kept.overlaps.safeRadius, cold.overlaps.safeRadius);
    // The same weights baked from scratch give the same f.
    const std::string rebaked = (dir / "rebaked.foldvr").string();
    Project copy = edited;
    saveProject(copy, rebaked);
    const auto r = runFoldvr("bake " + rebaked);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const FeatureMapFile file = loadFeatureMap((dir / "rebaked.foldvr.d" / "feature_map.bin").string());
    ASSERT_EQ(file.map.f.size(), session.featureMap().f.size());
    double largest = 0.0;
    for (size_t i = 0; i < file.map.f.size(); ++i) largest = std::max(largest, double(std::abs(file.map.f[i] - session.featureMap().f[i])));
    EXPECT_LE(largest, 1e-4);
}

TEST(TuneSession, ARigidMoveOfTheRoomMovesTheFoldingRigidlyAndTheExponentRefoldsOnlyTheGuidedRun) {
    const fs::path dir = test::scratchDir();
    const Project project = bakedCorridor(dir);
    RecordingContext context;
    TuneSession session(project, context);
    const FoldStageResult before = session.result();
    Project moved = project;
    moved.space.centre += glm::dvec2(3.0, -2.0);
    moved.space.rotationDegrees += 30.0;
    const TuneSession::Update u = session.retune(moved, context);
    EXPECT_TRUE(u.guided && u.unguided);
    EXPECT_FALSE(u.recombined);
    ASSERT_TRUE(session.result().withGuidance.report.fitted);
    // The energy does not see a rigid motion: the warm start is already the minimum, moved with the room.
    double largest = 0.0;
    for (size_t i = 0; i < before.withGuidance.folded.vertices.size(); ++i) {
        const glm::dvec2 expected = moveIntoRoom(before.withGuidance.folded.vertices[i], project.space, moved.space);
        largest = std::max(largest, glm::length(session.result().withGuidance.folded.vertices[i] - expected));
    }
    EXPECT_LT(largest, 1e-3) << "metres";
    Project steeper = moved;
    steeper.fold.sensitivityExponent += 0.5;
    const TuneSession::Update v = session.retune(steeper, context);
    EXPECT_TRUE(v.guided);
    EXPECT_FALSE(v.unguided || v.recombined || v.sensitivity);
}

TEST(TuneSession, ALayerSettingNeedsABakeAndACancelledUpdateLeavesTheSessionAsItWas) {
    const fs::path dir = test::scratchDir();
    const Project project = bakedCorridor(dir);
    RecordingContext context;
    TuneSession session(project, context);
    Project edited = project;
    edited.bake.cannyLow = 10.0;
    EXPECT_THROW(session.retune(edited, context), InputError);
    edited = project;
    edited.fold.sensitivityExponent += 1.0;
    RecordingContext cancelled;
    cancelled.requestCancel();
    EXPECT_THROW(session.retune(edited, cancelled), Cancelled);
    EXPECT_EQ(session.project().fold.sensitivityExponent, project.fold.sensitivityExponent);
    // Without kept terms there is nothing to tune from.
    fs::remove(dir / "corridor.foldvr.d" / "feature_terms.bin");
    EXPECT_THROW(TuneSession(project, context), InputError);
}

}  // namespace foldvr
