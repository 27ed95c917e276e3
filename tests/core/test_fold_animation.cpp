// The folding view's solver thread: stepping, running to the end and resetting match the solver run directly.
#include <gtest/gtest.h>

#include "foldvr/core/fold/fold_animation.h"
#include "foldvr/core/fold/mass_spring.h"
#include "mesh_builders.h"

namespace foldvr {
namespace {

struct FoldCase {
    MassSpringSystem system;
    PhysicalSpace space;
    FoldParameters params;
};

FoldCase corridorIntoSmallRoom() {
    FoldCase s;
    const NavMesh mesh = test::lCorridor();
    s.system = buildMassSpringSystem(mesh);
    s.system.levels.assign(s.system.massCount(), 0);
    s.system.levels[2] = 3;
    glm::dvec2 lo, hi;
    mesh.bounds(lo, hi);
    s.space.width = s.space.depth = 3.0;
    s.space.centre = 0.5 * (lo + hi);
    return s;
}

TEST(FoldAnimation, RunningToTheEndGivesTheSolversOwnResult) {
    const FoldCase s = corridorIntoSmallRoom();
    FoldSolver direct(s.system, s.space, s.params, 1.0);
    while (!direct.finished()) direct.step();
    FoldAnimation animation(s.system, s.space, s.params, 1.0);
    animation.run();
    animation.waitIdle();
    const FoldSnapshot snap = animation.snapshot();
    EXPECT_TRUE(snap.finished);
    EXPECT_TRUE(snap.converged) << snap.problem;
    EXPECT_GT(snap.iterations, 10u);
    EXPECT_FALSE(snap.running);
    EXPECT_EQ(snap.converged, direct.converged());
    EXPECT_EQ(snap.iterations, direct.iterations());
    EXPECT_EQ(snap.positions, direct.positions());  // bit for bit: the same deterministic steps
    EXPECT_EQ(snap.energyHistory.size(), direct.iterations());
    EXPECT_EQ(snap.energy, direct.energy());
}

TEST(FoldAnimation, StepsOneAtATimeAndResetsToTheStart) {
    const FoldCase s = corridorIntoSmallRoom();
    FoldAnimation animation(s.system, s.space, s.params, 2.0);
    const FoldSnapshot start = animation.snapshot();
    EXPECT_EQ(start.iterations, 0u);
    for (int i = 0; i < 3; ++i) animation.step();
    animation.waitIdle();
    FoldSnapshot after = animation.snapshot();
    EXPECT_EQ(after.iterations, 3u);
    EXPECT_EQ(after.angleHistory.size(), 3u);
    EXPECT_FALSE(after.running);
    EXPECT_NE(after.positions, start.positions);
    FoldSolver direct(s.system, s.space, s.params, 2.0);
    for (int i = 0; i < 3; ++i) direct.step();
    EXPECT_EQ(after.positions, direct.positions());
    animation.reset();
    animation.waitIdle();
    const FoldSnapshot again = animation.snapshot();
    EXPECT_EQ(again.iterations, 0u);
    EXPECT_EQ(again.positions, start.positions);
    EXPECT_TRUE(again.energyHistory.empty());
}

TEST(FoldAnimation, MassAngleChangeIsZeroAtRestAndAveragesItsPairs) {
    const FoldCase s = corridorIntoSmallRoom();
    FoldAnimation animation(s.system, s.space, s.params, 1.0);
    const FoldSnapshot start = animation.snapshot();
    ASSERT_EQ(start.massAngleChange.size(), s.system.massCount());
    for (double a : start.massAngleChange) EXPECT_NEAR(a, 0.0, 1e-9);  // M as it is: no angle changed yet
    animation.run();
    animation.waitIdle();
    const FoldSnapshot end = animation.snapshot();
    const std::vector<double> pairs = pairAngleChanges(s.system, end.positions);
    double sum = 0.0;
    int n = 0;
    const int centre = s.system.pairs.at(0).centre;
    for (size_t i = 0; i < pairs.size(); ++i)
        if (s.system.pairs[i].centre == centre) sum += pairs[i], ++n;
    ASSERT_GT(n, 0);
    EXPECT_GT(sum, 0.0);  // the corridor had to bend to fit
    EXPECT_NEAR(end.massAngleChange[size_t(centre)], sum / n, 1e-12);
}

}  // namespace
}  // namespace foldvr
