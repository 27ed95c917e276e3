// Gain per walked metre on known maps, and the middle walk of known meshes.
#include <gtest/gtest.h>

#include <cmath>

#include "foldvr/core/metrics/walking_gain.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/runtime/bezier_map.h"
#include "mesh_builders.h"

namespace foldvr {
namespace {

using test::halfMetreStrip;

BezierMap mapOf(const NavMesh& m, const std::function<glm::dvec2(glm::dvec2)>& f) {
    std::vector<glm::dvec2> vertices, masses;
    for (size_t v = 0; v < m.vertexCount(); ++v) vertices.push_back(f(m.vertex(int(v))));
    for (const InteriorEdge& e : m.interiorEdges()) masses.push_back(f(0.5 * (m.vertex(e.v0) + m.vertex(e.v1))));
    return BezierMap(m.quadMesh(), vertices, masses);
}

TEST(WalkingGain, TheIdentityHasGainOneAndAShrinkByHalfHasGainTwo) {
    const NavMesh m = halfMetreStrip(10.0);
    const std::vector<glm::dvec2> route = middleWalk(m);
    const WalkGain same = measureWalkGain(mapOf(m, [](glm::dvec2 p) { return p; }), route, EvaluationParameters{});
    EXPECT_NEAR(same.median, 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(same.insideFraction, 1.0);
    EXPECT_NEAR(same.physicalLength, same.virtualLength, 1e-9);
    const WalkGain half = measureWalkGain(mapOf(m, [](glm::dvec2 p) { return 0.5 * p; }), route, EvaluationParameters{});
    EXPECT_NEAR(half.median, 2.0, 1e-9);
    EXPECT_NEAR(half.p10, 2.0, 1e-9);
    EXPECT_EQ(half.insideFraction, 0.0);
}

TEST(WalkingGain, HalfTheRouteShrunkIsHalfInside) {
    // x in [0, 5] kept, beyond it compressed to a half along x: gains 1 then 2.
    const NavMesh m = halfMetreStrip(10.0);
    const BezierMap map = mapOf(m, [](glm::dvec2 p) { return p.x <= 5.0 ? p : glm::dvec2(5.0 + 0.5 * (p.x - 5.0), p.y); });
    std::vector<glm::dvec2> route;
    for (int i = 0; i <= 100; ++i) route.push_back({0.1 * i, 0.5});
    const WalkGain g = measureWalkGain(map, route, EvaluationParameters{});
    EXPECT_NEAR(g.virtualLength, 10.0, 1e-9);
    EXPECT_NEAR(g.physicalLength, 7.5, 1e-6);
    EXPECT_NEAR(g.insideFraction, 0.5, 1e-9);
    EXPECT_NEAR(g.p10, 1.0, 1e-6);
    EXPECT_NEAR(g.p90, 2.0, 1e-6);
}

TEST(WalkingGain, TheMiddleWalkOfAStripRunsAlongItsMiddleOnce) {
    const NavMesh m = halfMetreStrip(10.0);
    const std::vector<glm::dvec2> route = middleWalk(m);
    ASSERT_GT(route.size(), 10u);
    double length = 0.0;
    for (size_t i = 1; i < route.size(); ++i) length += glm::length(route[i] - route[i - 1]);
    for (const glm::dvec2& p : route) EXPECT_NEAR(p.y, 0.5, 0.2) << "at x = " << p.x;  // within a pixel or so
    // One way along the strip (its spurs at the ends are shorter than its 1 m width): not there and back.
    EXPECT_GT(length, 8.0);
    EXPECT_LT(length, 11.0);
}

TEST(WalkingGain, TheMiddleWalkOfAnLVisitsBothArms) {
    test::MeshBuilder b;
    for (int i = 0; i < 12; ++i) b.box(0.5 * i, 0, 0.5 * (i + 1), 0.5), b.box(0.5 * i, 0.5, 0.5 * (i + 1), 1.0);
    for (int j = 2; j < 12; ++j) b.box(5.0, 0.5 * j, 5.5, 0.5 * (j + 1)), b.box(5.5, 0.5 * j, 6.0, 0.5 * (j + 1));
    const NavMesh m = b.build("L");
    const std::vector<glm::dvec2> route = middleWalk(m);
    bool farX = false, farZ = false;
    for (const glm::dvec2& p : route) farX |= p.x < 1.0, farZ |= p.y > 5.0;
    EXPECT_TRUE(farX && farZ);
}

}  // namespace
}  // namespace foldvr
