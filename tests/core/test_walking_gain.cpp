// Gain per walked metre on known maps, and the middle walk of known meshes.
#include <gtest/gtest.h>

#include <algorithm>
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

// A strip kinked at x = 5 (every point beyond turned about the middle of that edge): the middle walk's image turns
// there within one quad edge, so a kink past the crease threshold is one crease of the walk and one below it none.
TEST(WalkingGain, AKinkPastTheCreaseThresholdIsOneCrease) {
    const NavMesh m = halfMetreStrip(10.0);
    const std::vector<glm::dvec2> route = middleWalk(m);
    glm::dvec2 lo, hi;
    m.bounds(lo, hi);
    const glm::dvec2 pivot(5.0, 0.5 * (lo.y + hi.y));
    const auto kinked = [&](double degrees) {
        const double a = degrees * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
        return mapOf(m, [=](glm::dvec2 p) {
            if (p.x <= pivot.x + 1e-9) return p;
            const glm::dvec2 d = p - pivot;
            return pivot + glm::dvec2(c * d.x - s * d.y, s * d.x + c * d.y);
        });
    };
    const WalkGain straight = measureWalkGain(mapOf(m, [](glm::dvec2 p) { return p; }), route, EvaluationParameters{});
    EXPECT_EQ(straight.creasesPer100m, 0.0);
    const WalkGain sharp = measureWalkGain(kinked(2.0 * kCreaseDegrees), route, EvaluationParameters{});
    EXPECT_NEAR(sharp.creasesPer100m, 100.0 / sharp.virtualLength, 1e-9);
    const WalkGain mild = measureWalkGain(kinked(0.5 * kCreaseDegrees), route, EvaluationParameters{});
    EXPECT_EQ(mild.creasesPer100m, 0.0);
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

TEST(WalkingGain, TheMiddleWalkOfADiagonalStripIsStraightNotTheSkeletonsStaircase) {
    // A strip 1 m wide and 10 m long at 25 degrees to the raster: its thinned skeleton is a staircase of 45-degree
    // steps; a visitor keeping to the middle walks it straight.
    const double angle = 25.0 * M_PI / 180.0;
    const glm::dvec2 along(std::cos(angle), std::sin(angle)), across(-along.y, along.x);
    test::MeshBuilder b;
    const auto vertex = [&](glm::dvec2 p) { return b.vertex(p.x, p.y); };
    for (int i = 0; i < 20; ++i) {
        const glm::dvec2 s0 = 0.5 * i * along, s1 = 0.5 * (i + 1) * along;
        b.raw.faces.push_back({vertex(s0 - 0.5 * across), vertex(s0 + 0.5 * across), vertex(s1 + 0.5 * across), vertex(s1 - 0.5 * across)});
    }
    const NavMesh m = b.build("diagonal strip");
    const std::vector<glm::dvec2> route = middleWalk(m);
    ASSERT_GT(route.size(), 10u);
    double length = 0.0, largestTurn = 0.0;
    glm::dvec2 previous(0.0);
    for (size_t i = 1; i < route.size(); ++i) {
        const glm::dvec2 step = route[i] - route[i - 1];
        length += glm::length(step);
        const double atStart = glm::dot(route[i], along);
        if (glm::length(step) < 1e-9 || atStart < 1.5 || atStart > 8.5) continue;  // the ends' spurs aside
        if (previous != glm::dvec2(0.0))
            largestTurn = std::max(largestTurn, std::acos(std::clamp(glm::dot(glm::normalize(step), glm::normalize(previous)), -1.0, 1.0)));
        previous = step;
    }
    EXPECT_LT(largestTurn * 180.0 / M_PI, 10.0) << "the route turns as the pixels' staircase does";
    EXPECT_LT(length, 1.03 * glm::length(route.back() - route.front())) << "the staircase is 8 % longer than the strip";
    for (const glm::dvec2& p : route) EXPECT_NEAR(glm::dot(p, across), 0.0, 0.2) << "in the strip's middle";
}

TEST(WalkingGain, TheMiddleWalkGoesToTheEndOfADeadEndBeforeTurningBack) {
    // A strip along x with two arms 4 m up z: at least one is walked to its end and back before the walk goes on.
    test::MeshBuilder b;
    for (int i = 0; i < 20; ++i) b.box(0.5 * i, 0, 0.5 * (i + 1), 0.5), b.box(0.5 * i, 0.5, 0.5 * (i + 1), 1.0);
    for (const double x : {2.5, 6.5})
        for (int j = 2; j < 10; ++j) b.box(x, 0.5 * j, x + 0.5, 0.5 * (j + 1)), b.box(x + 0.5, 0.5 * j, x + 1.0, 0.5 * (j + 1));
    const NavMesh m = b.build("two arms");
    for (const double x : {3.0, 7.0}) {
        double skeletonEnd = 0.0, walkedTo = 0.0;
        for (const glm::dvec2& p : skeletonWalk(m))
            if (std::abs(p.x - x) < 0.5) skeletonEnd = std::max(skeletonEnd, p.y);
        for (const glm::dvec2& p : middleWalk(m))
            if (std::abs(p.x - x) < 0.5) walkedTo = std::max(walkedTo, p.y);
        ASSERT_GT(skeletonEnd, 3.5) << "arm at x = " << x;
        EXPECT_NEAR(walkedTo, skeletonEnd, 0.05) << "the walk turns back before the end of the arm at x = " << x;
    }
}

}  // namespace
}  // namespace foldvr
