#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/redirection/preview_walk.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "foldvr/runtime/bezier_map.h"
#include "mesh_builders.h"

using namespace foldvr;

namespace {

// An L of unit quads: a 1 x 4 column (x in [0, 1], z in [0, 4]) and a 3 x 1 row to its right at z in [3, 4].
NavMesh lShape() {
    RawPolygonMesh raw;
    auto vertex = [&](double x, double z) {
        for (size_t i = 0; i < raw.vertices.size(); ++i)
            if (raw.vertices[i].x == x && raw.vertices[i].z == z) return int(i);
        raw.vertices.push_back({x, 0.0, z});
        return int(raw.vertices.size() - 1);
    };
    auto quad = [&](double x, double z) { raw.faces.push_back({vertex(x, z), vertex(x, z + 1), vertex(x + 1, z + 1), vertex(x + 1, z)}); };
    for (int z = 0; z < 4; ++z) quad(0, z);
    for (int x = 1; x < 4; ++x) quad(x, 3);
    return NavMesh::fromRaw(raw, "L");
}

std::vector<glm::dvec2> midpoints(const NavMesh& m, const std::vector<glm::dvec2>& vertices) {
    std::vector<glm::dvec2> out;
    for (const InteriorEdge& e : m.interiorEdges()) out.push_back(0.5 * (vertices[e.v0] + vertices[e.v1]));
    return out;
}

glm::dvec2 rigid(glm::dvec2 p) {
    const double c = std::cos(0.7), s = std::sin(0.7);
    return {c * p.x - s * p.y + 10.0, s * p.x + c * p.y - 3.0};
}

// M folded by rigid(): vertices and interior-edge midpoints moved alike.
BezierMap rigidFolding(const NavMesh& m) {
    std::vector<glm::dvec2> v;
    for (size_t i = 0; i < m.vertexCount(); ++i) v.push_back(rigid(m.vertex(int(i))));
    std::vector<glm::dvec2> mid;
    for (const InteriorEdge& e : m.interiorEdges()) mid.push_back(rigid(0.5 * (m.vertex(e.v0) + m.vertex(e.v1))));
    return BezierMap(m.quadMesh(), v, mid);
}

}  // namespace

TEST(Walkthrough, CoveringPathVisitsEveryQuadThroughSharedEdges) {
    const NavMesh m = lShape();
    const std::vector<glm::dvec2> path = coveringPath(m);
    std::vector<char> seen(m.faceCount(), 0);
    for (const glm::dvec2& p : path) {
        const int f = m.locate(p);
        ASSERT_GE(f, 0) << "path point off M";
        seen[f] = 1;
    }
    for (char s : seen) EXPECT_TRUE(s);
    for (size_t i = 1; i < path.size(); ++i) EXPECT_LE(glm::length(path[i] - path[i - 1]), 0.5 + 1e-12);  // half a quad
}

TEST(Walkthrough, IdentityFoldingGivesEqualVirtualAndPhysicalPoses) {
    const NavMesh m = lShape();
    std::vector<glm::dvec2> v;
    for (size_t i = 0; i < m.vertexCount(); ++i) v.push_back(m.vertex(int(i)));
    const BezierMap map(m.quadMesh(), v, midpoints(m, v));
    const auto frames = walkPath(m, map, coveringPath(m), 1.2, 30.0);
    ASSERT_GT(frames.size(), 100u);
    for (const WalkFrame& f : frames) {
        EXPECT_NEAR(glm::length(f.physicalPosition - f.virtualPosition), 0.0, 1e-9);
        EXPECT_GE(f.quad, 0);
    }
    // 1.2 m/s at 30 fps: 4 cm a frame.
    EXPECT_NEAR(glm::length(frames[2].virtualPosition - frames[1].virtualPosition), 0.04, 1e-9);
}

TEST(Walkthrough, TrackingInvertsARigidFoldingAlongTheWalk) {
    const NavMesh m = lShape();
    const BezierMap map = rigidFolding(m);
    const auto frames = walkPath(m, map, coveringPath(m), 1.2, 30.0);
    Tracker tracker(m.quadMesh(), map, frames.front().quad);
    for (const WalkFrame& f : frames) {
        EXPECT_NEAR(glm::length(f.physicalPosition - rigid(f.virtualPosition)), 0.0, 1e-9);
        const Tracker::Result r = tracker.update(f.physicalPosition);
        ASSERT_TRUE(r.onMesh);
        EXPECT_NEAR(glm::length(r.virtualPosition - f.virtualPosition), 0.0, 1e-7);
        // The physical heading is the virtual one turned by the folding's 0.7 rad (40.1 degrees).
        double turn = f.physicalYawDegrees - f.virtualYawDegrees;
        while (turn > 180) turn -= 360;
        while (turn < -180) turn += 360;
        EXPECT_NEAR(std::abs(turn), glm::degrees(0.7), 1e-6);
    }
}

TEST(Walkthrough, AtACornerThePhysicalHeadingIsTheNewVirtualOne) {
    // Up the L's column, round its corner, along the row and back: a 90-degree corner and a dead end. With the
    // identity folding every frame's physical heading is its virtual one, also the first frame past a corner,
    // where the motion since the last frame is a chord across the turn (at the dead end it points back).
    const NavMesh m = lShape();
    std::vector<glm::dvec2> v;
    for (size_t i = 0; i < m.vertexCount(); ++i) v.push_back(m.vertex(int(i)));
    const BezierMap map(m.quadMesh(), v, midpoints(m, v));
    const auto frames = walkPath(m, map, {{0.5, 0.5}, {0.5, 3.5}, {3.5, 3.5}, {1.3, 3.5}}, 1.2, 30.0);
    ASSERT_GT(frames.size(), 150u);
    for (const WalkFrame& f : frames) {
        double turn = f.physicalYawDegrees - f.virtualYawDegrees;
        while (turn > 180) turn -= 360;
        while (turn < -180) turn += 360;
        EXPECT_NEAR(turn, 0.0, 1e-6) << "at t = " << f.time;
    }
}

TEST(Walkthrough, TrackingFollowsThePreviousQuadWhereFoldsOverlap) {
    // Fold the L's row back onto its column: quads 4..6 map onto the column's quads (M' overlaps itself).
    const NavMesh m = lShape();
    std::vector<glm::dvec2> v;
    for (size_t i = 0; i < m.vertexCount(); ++i) {
        const glm::dvec2 p = m.vertex(int(i));
        // Reflect x > 1 across x = 1 onto [−2, 1]: the row lies over empty space left of the column, then on it.
        v.push_back(p.x > 1.0 ? glm::dvec2(2.0 - p.x, p.y) : p);
    }
    const BezierMap map(m.quadMesh(), v, midpoints(m, v));
    Tracker tracker(m.quadMesh(), map, 4);  // in the row's first quad (x in [1, 2])
    const Tracker::Result r = tracker.update({0.5, 3.5});  // physically over column quad 3 and row quad 4
    EXPECT_EQ(r.quad, 4);  // the previous quad wins
    tracker.reset(3);
    EXPECT_EQ(tracker.update({0.5, 3.5}).quad, 3);
}

// Walks `path` and checks every frame's physical position lies in `space` (within `margin` metres outside) and
// moves continuously; returns how far the physical heading turned overall (degrees).
double walkInside(const NavMesh& mesh, const BezierMap& map, const std::vector<glm::dvec2>& path, const PhysicalSpace& space,
                  double margin) {
    const auto frames = walkPath(mesh, map, path, 1.2, 30.0);
    EXPECT_GT(frames.size(), 100u);
    double turned = 0.0;
    for (size_t i = 0; i < frames.size(); ++i) {
        const WalkFrame& f = frames[i];
        EXPECT_TRUE(space.contains(f.physicalPosition, -margin))
            << "t " << f.time << " at " << f.physicalPosition.x << ", " << f.physicalPosition.y;
        if (i == 0) continue;
        // 4 cm of virtual walking a frame; the translation gain stays well under 3.
        EXPECT_LT(glm::length(f.physicalPosition - frames[i - 1].physicalPosition), 0.12);
        double turn = f.physicalYawDegrees - frames[i - 1].physicalYawDegrees;
        while (turn > 180) turn -= 360;
        while (turn < -180) turn += 360;
        turned += turn;
    }
    return std::abs(turned);
}

TEST(Walkthrough, AStraightCorridorFoldedIntoPStaysInsidePAtEveryFrame) {
    const NavMesh mesh = test::grid(12, 1);  // 12 unit quads in a row: 11 masses on an 11 m line
    {
        // Step 2 for real into a 3 x 3 m space turned by 30 degrees, M' recovered inside P, the corridor walked
        // along its centre line from end to end (quad centre to quad centre: Step 2 puts the masses inside P, and the
        // recovery of M' pulls the outer halves of the two end quads in after them; it squeezes this corridor
        // rather than bending it).
        const MassSpringSystem system = buildMassSpringSystem(mesh);
        PhysicalSpace space;
        space.width = space.depth = 3.0;
        space.centre = {6.0, 0.5};
        space.rotationDegrees = 30.0;
        RecordingContext context;
        const FoldReport report = foldNavMesh(system, space, FoldParameters{}, context);
        ASSERT_TRUE(report.fitted) << report.problem;
        const FoldedMesh folded = recoverFoldedMesh(mesh, system, report.positions, &space);
        const BezierMap map(mesh.quadMesh(), folded.vertices, report.positions);  // masses are in interiorEdges() order
        walkInside(mesh, map, {{0.5, 0.5}, {11.5, 0.5}}, space, FoldSolver::kInsideMargin);
    }
    {
        // Bent: the corridor wound along an arc of mid radius 1.2 m (10 rad, so it also overlaps itself) inside a
        // 4 x 4 m space, walked end to end (quad centre to quad centre). The patches stay within their control
        // nets, all inside P, so every frame must be inside P, and the heading turns by the arc's 12 m / 1.2 m
        // less the two half quads (9.2 rad).
        const auto wind = [](glm::dvec2 p) {
            const double angle = -p.x / 1.2, radius = 0.7 + p.y;  // clockwise, so M' keeps M's orientation
            return glm::dvec2(radius * std::cos(angle), radius * std::sin(angle));
        };
        std::vector<glm::dvec2> vertices, masses;
        for (size_t v = 0; v < mesh.vertexCount(); ++v) vertices.push_back(wind(mesh.vertex(int(v))));
        for (const InteriorEdge& e : mesh.interiorEdges()) masses.push_back(wind(0.5 * (mesh.vertex(e.v0) + mesh.vertex(e.v1))));
        const BezierMap map(mesh.quadMesh(), vertices, masses);
        PhysicalSpace space;  // 4 x 4 m at the origin
        const double turned = walkInside(mesh, map, {{0.5, 0.5}, {11.5, 0.5}}, space, 0.0);
        EXPECT_NEAR(turned, glm::degrees(11.0 / 1.2), 2.0);
    }
}

TEST(Walkthrough, TrackingNeverJumpsBetweenOverlappingFoldsAlongAWalk) {
    // A 12 m corridor wound around a circle of mid radius 1.5 m (8 rad > 2 pi): its last 2.3 m lie over its first,
    // so a physical point there belongs to two quads of M, far apart along M. Walking the corridor, the tracker
    // must follow the walked quad: same virtual position as the walk, quads only ever stepping to a neighbour.
    const NavMesh mesh = test::grid(12, 1);
    const auto wind = [](glm::dvec2 p) {
        const double angle = -p.x / 1.5, radius = 1.0 + p.y;  // clockwise, so M' keeps M's orientation
        return glm::dvec2(radius * std::cos(angle), radius * std::sin(angle));
    };
    std::vector<glm::dvec2> vertices, masses;
    for (size_t v = 0; v < mesh.vertexCount(); ++v) vertices.push_back(wind(mesh.vertex(int(v))));
    for (const InteriorEdge& e : mesh.interiorEdges()) masses.push_back(wind(0.5 * (mesh.vertex(e.v0) + mesh.vertex(e.v1))));
    const BezierMap map(mesh.quadMesh(), vertices, masses);
    for (const bool forward : {true, false}) {
        const std::vector<glm::dvec2> path = forward ? std::vector<glm::dvec2>{{0.5, 0.5}, {11.5, 0.5}}
                                                     : std::vector<glm::dvec2>{{11.5, 0.3}, {0.5, 0.7}};
        const auto frames = walkPath(mesh, map, path, 1.2, 30.0);
        Tracker tracker(mesh.quadMesh(), map, frames.front().quad);
        int previous = frames.front().quad;
        size_t overlapping = 0;
        for (const WalkFrame& f : frames) {
            const Tracker::Result r = tracker.update(f.physicalPosition);
            ASSERT_TRUE(r.onMesh);
            EXPECT_LT(glm::length(r.virtualPosition - f.virtualPosition), 1e-6) << "t " << f.time;
            EXPECT_LE(std::abs(r.quad - previous), 1) << "jumped from quad " << previous << " to " << r.quad;
            previous = r.quad;
            // Count frames where another quad, far along M, also covers the physical point.
            for (int q = 0; q < int(mesh.faceCount()); ++q) {
                glm::dvec2 st;
                if (std::abs(q - r.quad) > 2 && tracker.invertInQuad(q, f.physicalPosition, st)) {
                    ++overlapping;
                    break;
                }
            }
        }
        EXPECT_GT(overlapping, 30u);  // the walk really crosses the overlap (>= 1.2 m of it)
    }
}

// The editor's preview walk: with the identity folding the virtual pose is the physical one; under a rigid folding
// a step moves the virtual position by the step turned back, and the heading turns with the folding.
TEST(PreviewWalk, IdentityFoldingWalksTheSamePathInBothSpaces) {
    const NavMesh m = lShape();
    std::vector<glm::dvec2> v;
    for (size_t i = 0; i < m.vertexCount(); ++i) v.push_back(m.vertex(int(i)));
    const BezierMap map(m.quadMesh(), v, midpoints(m, v));
    PreviewWalk walk(m.quadMesh(), map, 0);
    EXPECT_NEAR(glm::length(walk.pose().physical - glm::dvec2(0.5, 0.5)), 0.0, 1e-12);
    ASSERT_TRUE(walk.place({0.5, 0.5}, 180.0));  // facing +Z, up the column
    for (int i = 0; i < 5; ++i) ASSERT_TRUE(walk.step(0.5, 0.0, 0.0)) << i;
    EXPECT_NEAR(glm::length(walk.pose().physical - glm::dvec2(0.5, 3.0)), 0.0, 1e-9);
    EXPECT_NEAR(glm::length(walk.pose().virtualPosition - walk.pose().physical), 0.0, 1e-9);
    EXPECT_NEAR(std::remainder(walk.pose().virtualYawDegrees - 180.0, 360.0), 0.0, 1e-9);
    EXPECT_EQ(walk.pose().quad, 2);
    // Facing +Z, right is -X: off the column's left side, so refused.
    EXPECT_FALSE(walk.step(0.0, 1.0, 0.0));
    EXPECT_NEAR(glm::length(walk.pose().physical - glm::dvec2(0.5, 3.0)), 0.0, 1e-12);
    // Turned to face +X (180 + 90 = -90 degrees), 5 m would leave the row: refused, but the turn is kept.
    EXPECT_FALSE(walk.step(5.0, 0.0, 90.0));
    EXPECT_NEAR(std::remainder(walk.pose().physicalYawDegrees + 90.0, 360.0), 0.0, 1e-9);
    EXPECT_NEAR(glm::length(walk.pose().physical - glm::dvec2(0.5, 3.0)), 0.0, 1e-12);
    ASSERT_TRUE(walk.step(0.5, 0.0, 0.0));
    EXPECT_NEAR(glm::length(walk.pose().physical - glm::dvec2(1.0, 3.0)), 0.0, 1e-9);
    // The walking direction: the last step (+X) outweighs the column's (+Z), and the refused step counts for nothing
    // (the lag correction may carry it past +X by up to 2 degrees after a sharp turn: walking_direction.h).
    const glm::dvec2 direction = walk.pose().walking.weighted();
    EXPECT_GT(direction.x, 0.0);
    EXPECT_LT(std::abs(std::atan2(direction.y, direction.x)) * 180.0 / M_PI, 10.0);
    // A jump back to the column's foot is found afresh, and starts the walking direction again.
    walk.forgetSteps();
    EXPECT_EQ(walk.pose().walking.confidence(), 0.0);
    ASSERT_TRUE(walk.place({0.5, 0.5}, 180.0));
    EXPECT_EQ(walk.pose().quad, 0);
    // The jump is not a step: the direction starts along where the visitor faces (+Z at yaw 180), not toward the jump.
    const glm::dvec2 restarted = walk.pose().walking.weighted();
    EXPECT_NEAR(std::atan2(restarted.y, restarted.x), M_PI / 2, 1e-9);
}

TEST(PreviewWalk, UnderARigidFoldingTheVirtualStepIsThePhysicalOneTurnedBack) {
    const NavMesh m = lShape();
    const BezierMap map = rigidFolding(m);
    PreviewWalk walk(m.quadMesh(), map, 0);
    EXPECT_NEAR(glm::length(walk.pose().virtualPosition - glm::dvec2(0.5, 0.5)), 0.0, 1e-7);
    const double virtualYaw = 180.0;  // up the column in M
    // rigid() turns (x, z) from +x toward +z: clockwise seen from above, so the physical yaw is 40.1 degrees less.
    ASSERT_TRUE(walk.place(rigid({0.5, 0.5}), virtualYaw - glm::degrees(0.7)));
    EXPECT_NEAR(std::remainder(walk.pose().virtualYawDegrees - virtualYaw, 360.0), 0.0, 1e-6);
    ASSERT_TRUE(walk.step(2.0, 0.0, 0.0));
    EXPECT_NEAR(glm::length(walk.pose().virtualPosition - glm::dvec2(0.5, 2.5)), 0.0, 1e-6);
    EXPECT_EQ(walk.pose().quad, 2);
}
