// The folding that keeps walking length from several starts (docs/method.md "Several starts"): the turns cover P's
// symmetry, the start kept is the one whose middle walk keeps the most length inside the thresholds, a mesh that fits
// starts as it is once, and the tune loop refolds from the start kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/fold/isometric_fold.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/scene/scene.h"
#include "mesh_builders.h"

namespace foldvr {
namespace {

Project pathProject(const NavMesh& mesh, double width, double depth) {
    Project project;
    project.fold.keepWalkingLength = true;
    glm::dvec2 lo, hi;
    mesh.bounds(lo, hi);
    project.space.width = width;
    project.space.depth = depth;
    project.space.centre = 0.5 * (lo + hi);
    return project;
}

// The fold stage of the isometric folding on `mesh` with S_i = 0 everywhere (no scene needed).
FoldStageResult foldPaths(const Project& project, const NavMesh& mesh, Context& context) {
    const std::vector<double> sensitivity(mesh.interiorEdges().size(), 0.0);
    return runFoldStage(project, Scene{}, mesh, Atlas{}, FeatureMap{}, true, context, FoldMethod::Isometric, &sensitivity);
}

std::vector<double> turnsInDegrees(const FoldRun& run) {
    std::vector<double> turns;
    for (const FoldRun::Start& s : run.starts) turns.push_back(std::round(s.turn * 180.0 / M_PI * 1e6) / 1e6);
    return turns;
}

TEST(FoldStarts, APathThatMustShrinkIsFoldedFromFourTurnsOfASquareRoomsQuarterTurnAndKeepsTheOneThatWalksBest) {
    const NavMesh mesh = test::lCorridor();  // a 12 m corridor, 7 m x 6 m, into 3 m x 3 m
    const Project project = pathProject(mesh, 3, 3);
    RecordingContext context;
    const FoldStageResult result = foldPaths(project, mesh, context);
    for (const FoldRun* run : {&result.withGuidance, &result.withoutGuidance}) {
        EXPECT_EQ(turnsInDegrees(*run), (std::vector<double>{0.0, 22.5, 45.0, 67.5}));
        ASSERT_TRUE(run->report.fitted) << run->report.problem;
        // The kept start is the best by the middle walk, then the covering walk, and the run is its folding.
        for (const FoldRun::Start& s : run->starts) {
            EXPECT_LE(s.middleWalkInside, run->middleWalk.insideFraction);
            if (s.middleWalkInside == run->middleWalk.insideFraction) EXPECT_LE(s.coverWalkInside, run->coverWalk.insideFraction);
        }
        const auto kept = std::find_if(run->starts.begin(), run->starts.end(), [&](const FoldRun::Start& s) { return s.turn == run->startTurn; });
        ASSERT_NE(kept, run->starts.end());
        EXPECT_EQ(kept->middleWalkInside, run->middleWalk.insideFraction);
        EXPECT_EQ(kept->coverWalkInside, run->coverWalk.insideFraction);
        for (const glm::dvec2& p : run->folded.vertices) EXPECT_TRUE(project.space.contains(p)) << p.x << ", " << p.y;
        EXPECT_TRUE(run->folded.flippedQuads.empty());
    }
}

TEST(FoldStarts, TurnedStartsReachOtherFoldingsAndTheChoiceIsDeterministic) {
    const NavMesh mesh = test::lCorridor();
    const Project project = pathProject(mesh, 3, 3);
    RecordingContext context;
    const FoldStageResult result = foldPaths(project, mesh, context);
    // A turned start is another start: the same energy reaches another folding from it (else there is nothing to
    // choose from).
    IsometricFoldOptions a, b;
    b.startTurn = M_PI / 4;
    const IsometricFoldResult turned0 = foldIsometric(mesh, project.space, {}, a, context);
    const IsometricFoldResult turned45 = foldIsometric(mesh, project.space, {}, b, context);
    ASSERT_TRUE(turned0.converged && turned45.converged);
    EXPECT_NE(turned0.vertices, turned45.vertices);
    // Folding again gives the same start and the same M' (the starts run side by side, the choice is deterministic).
    const FoldStageResult again = foldPaths(project, mesh, context);
    EXPECT_EQ(again.withGuidance.startTurn, result.withGuidance.startTurn);
    EXPECT_EQ(again.withGuidance.folded.vertices, result.withGuidance.folded.vertices);
}

TEST(FoldStarts, ARectangularRoomsStartsCoverHalfATurn) {
    const NavMesh mesh = test::lCorridor();
    RecordingContext context;
    const FoldStageResult result = foldPaths(pathProject(mesh, 3.5, 3), mesh, context);
    EXPECT_EQ(turnsInDegrees(result.withGuidance), (std::vector<double>{0.0, 45.0, 90.0, 135.0}));
}

TEST(FoldStarts, AMeshThatFitsStartsAsItIsOnce) {
    const NavMesh mesh = test::grid(3, 2);  // 3 m x 2 m in an 8 m x 8 m room
    RecordingContext context;
    const Project project = pathProject(mesh, 8, 8);
    const FoldStageResult result = foldPaths(project, mesh, context);
    EXPECT_TRUE(result.withGuidance.starts.empty());
    for (size_t v = 0; v < mesh.vertexCount(); ++v) EXPECT_EQ(result.withGuidance.folded.vertices[v], mesh.vertex(int(v)));
    // The turn is of the shrunk start only: M that fits is untouched whatever it says.
    IsometricFoldOptions turned;
    turned.startTurn = 1.0;
    const IsometricFoldResult r = foldIsometric(mesh, project.space, {}, turned, context);
    for (size_t v = 0; v < mesh.vertexCount(); ++v) EXPECT_EQ(r.vertices[v], mesh.vertex(int(v)));
}

TEST(FoldStarts, SamsEnergyAloneFoldsOnceAsTheBaselineItIs) {
    const NavMesh mesh = test::lCorridor();
    Project project = pathProject(mesh, 3, 3);
    project.fold.walkingWeight = 0.0;  // evaluate's isometric baseline
    RecordingContext context;
    const FoldStageResult result = foldPaths(project, mesh, context);
    EXPECT_TRUE(result.withGuidance.starts.empty());
    EXPECT_EQ(result.withGuidance.startTurn, 0.0);
}

TEST(FoldStarts, TheTuneLoopRefoldsOnceFromTheKeptStart) {
    const NavMesh mesh = test::lCorridor();
    const Project project = pathProject(mesh, 3, 3);
    RecordingContext context;
    const FoldStageResult first = foldPaths(project, mesh, context);
    Project wider = project;
    wider.space.width = 3.2;
    const FoldStageResult refolded = refoldStage(wider, mesh, first, first.sensitivity, true, true, context);
    for (const auto& [before, after] : {std::pair{&first.withGuidance, &refolded.withGuidance},
                                        std::pair{&first.withoutGuidance, &refolded.withoutGuidance}}) {
        EXPECT_TRUE(after->starts.empty());
        EXPECT_EQ(after->startTurn, before->startTurn);
        ASSERT_TRUE(after->report.fitted) << after->report.problem;
        for (const glm::dvec2& p : after->folded.vertices) EXPECT_TRUE(wider.space.contains(p)) << p.x << ", " << p.y;
    }
}

}  // namespace
}  // namespace foldvr
