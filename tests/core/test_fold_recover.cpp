// Recovery of the folded mesh M' from the masses: rest and rigid motions are reproduced exactly, folds are reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/project/context.h"
#include "mesh_builders.h"

namespace foldvr {
namespace {

using test::cellMesh;
using test::grid;
using test::lCorridor;

glm::dvec2 rigid(glm::dvec2 p, double radians, glm::dvec2 t) {
    const double c = std::cos(radians), s = std::sin(radians);
    return glm::dvec2(c * p.x - s * p.y, s * p.x + c * p.y) + t;
}

void expectRigidMotionReproduced(const NavMesh& mesh, double radians, glm::dvec2 t) {
    const MassSpringSystem s = buildMassSpringSystem(mesh);
    std::vector<glm::dvec2> masses;
    for (const glm::dvec2& r : s.rest) masses.push_back(rigid(r, radians, t));
    const FoldedMesh folded = recoverFoldedMesh(mesh, s, masses);
    ASSERT_EQ(folded.vertices.size(), mesh.vertexCount());
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        const glm::dvec2 expected = rigid(mesh.vertex(int(v)), radians, t);
        EXPECT_NEAR(folded.vertices[v].x, expected.x, 1e-9) << "vertex " << v;
        EXPECT_NEAR(folded.vertices[v].y, expected.y, 1e-9) << "vertex " << v;
    }
    EXPECT_TRUE(folded.flippedQuads.empty());
    EXPECT_TRUE(folded.degenerateQuads.empty());
}

TEST(FoldRecover, MassesAtRestGiveMItself) { expectRigidMotionReproduced(grid(3, 2), 0.0, {0.0, 0.0}); }

TEST(FoldRecover, RigidMotionOfMassesMovesMRigidly) {
    expectRigidMotionReproduced(grid(3, 2), 0.7, {12.5, -3.25});
    expectRigidMotionReproduced(lCorridor(), -2.9, {-40.0, 7.0});
    expectRigidMotionReproduced(grid(6, 6, 0.5), M_PI, {1e3, 1e3});
    expectRigidMotionReproduced(grid(8, 1), 1.0, {0.1, 0.2});  // dead-end quads take their neighbour's rotation
}

TEST(FoldRecover, FoldedLCorridorFollowsItsMasses) {
    const NavMesh mesh = lCorridor();
    const MassSpringSystem s = buildMassSpringSystem(mesh);
    RecordingContext context;
    const FoldReport r = foldNavMesh(s, PhysicalSpace{}, FoldParameters{}, context);
    ASSERT_TRUE(r.fitted) << r.problem;
    const FoldedMesh folded = recoverFoldedMesh(mesh, s, r.positions);
    double worst = 0.0;
    for (size_t i = 0; i < s.massCount(); ++i) {
        const glm::dvec2 mid = 0.5 * (folded.vertices[size_t(s.edges[i].v0)] + folded.vertices[size_t(s.edges[i].v1)]);
        worst = std::max(worst, std::hypot(mid.x - r.positions[i].x, mid.y - r.positions[i].y));
    }
    EXPECT_LT(worst, 0.05);  // metres; the midpoint weight dominates the rigidity of the quads
    EXPECT_TRUE(folded.flippedQuads.empty());
}

TEST(FoldRecover, ContainedFitPullsTheEndQuadsIntoP) {
    // A 12 m corridor folded into 3 x 3 m: the masses end inside P, the free halves of the end quads beyond them do
    // not, unless the fit holds them in; the rigid motion of a mesh that fits stays exact either way.
    const NavMesh mesh = grid(12, 1);
    const MassSpringSystem s = buildMassSpringSystem(mesh);
    PhysicalSpace space;
    space.width = space.depth = 3.0;
    space.centre = {6.0, 0.5};
    RecordingContext context;
    const FoldReport r = foldNavMesh(s, space, FoldParameters{}, context);
    ASSERT_TRUE(r.fitted) << r.problem;
    const auto worstOutside = [&](const FoldedMesh& f) {
        double worst = 0.0;
        for (const glm::dvec2& v : f.vertices) worst = std::max(worst, space.distanceOutside(v));
        return worst;
    };
    const FoldedMesh plain = recoverFoldedMesh(mesh, s, r.positions);
    const FoldedMesh held = recoverFoldedMesh(mesh, s, r.positions, &space);
    EXPECT_GT(worstOutside(plain), 0.05);
    EXPECT_LT(worstOutside(held), FoldSolver::kInsideMargin);  // held to the masses' own margin
    EXPECT_TRUE(held.flippedQuads.empty());
    // Masses at rest inside a large P: nothing is held, M' is M.
    PhysicalSpace large;
    large.width = large.depth = 100.0;
    large.centre = {6.0, 0.5};
    const FoldedMesh rest = recoverFoldedMesh(mesh, s, s.rest, &large);
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        EXPECT_NEAR(rest.vertices[v].x, mesh.vertex(int(v)).x, 1e-9);
        EXPECT_NEAR(rest.vertices[v].y, mesh.vertex(int(v)).y, 1e-9);
    }
}

TEST(FoldRecover, MirroredMassesFlipQuads) {
    // A mirror image cannot be reached by rotations: the quads that follow their mirrored midpoints turn over.
    const NavMesh mesh = grid(4, 4);
    const MassSpringSystem s = buildMassSpringSystem(mesh);
    std::vector<glm::dvec2> masses;
    for (const glm::dvec2& p : s.rest) masses.push_back({-p.x, p.y});
    const FoldedMesh folded = recoverFoldedMesh(mesh, s, masses);
    EXPECT_FALSE(folded.flippedQuads.empty() && folded.degenerateQuads.empty());
}

}  // namespace
}  // namespace foldvr
