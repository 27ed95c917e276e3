#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "foldvr/bezier_map.h"
#include "foldvr/navmesh.h"
#include "foldvr/walkthrough.h"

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
    const BezierMap map(m, v, midpoints(m, v));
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
    std::vector<glm::dvec2> v;
    for (size_t i = 0; i < m.vertexCount(); ++i) v.push_back(rigid(m.vertex(int(i))));
    std::vector<glm::dvec2> mid;
    for (const InteriorEdge& e : m.interiorEdges()) mid.push_back(rigid(0.5 * (m.vertex(e.v0) + m.vertex(e.v1))));
    const BezierMap map(m, v, mid);
    const auto frames = walkPath(m, map, coveringPath(m), 1.2, 30.0);
    Tracker tracker(m, map, frames.front().quad);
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

TEST(Walkthrough, TrackingFollowsThePreviousQuadWhereFoldsOverlap) {
    // Fold the L's row back onto its column: quads 4..6 map onto the column's quads (M' overlaps itself).
    const NavMesh m = lShape();
    std::vector<glm::dvec2> v;
    for (size_t i = 0; i < m.vertexCount(); ++i) {
        const glm::dvec2 p = m.vertex(int(i));
        // Reflect x > 1 across x = 1 onto [−2, 1]: the row lies over empty space left of the column, then on it.
        v.push_back(p.x > 1.0 ? glm::dvec2(2.0 - p.x, p.y) : p);
    }
    const BezierMap map(m, v, midpoints(m, v));
    Tracker tracker(m, map, 4);  // in the row's first quad (x in [1, 2])
    const Tracker::Result r = tracker.update({0.5, 3.5});  // physically over column quad 3 and row quad 4
    EXPECT_EQ(r.quad, 4);  // the previous quad wins
    tracker.reset(3);
    EXPECT_EQ(tracker.update({0.5, 3.5}).quad, 3);
}
