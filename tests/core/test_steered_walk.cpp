#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/redirection/steered_walk.h"
#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/rigid_view.h"
#include "foldvr/runtime/tracker.h"
#include "mesh_builders.h"

using namespace foldvr;

namespace {

constexpr double kSpeed = 1.2, kFrameRate = 30.0;

// M mapped by `motion`: vertices and interior-edge midpoints moved alike.
template <class Motion>
BezierMap foldedBy(const NavMesh& m, Motion motion) {
    std::vector<glm::dvec2> v, mid;
    for (size_t i = 0; i < m.vertexCount(); ++i) v.push_back(motion(m.vertex(int(i))));
    for (const InteriorEdge& e : m.interiorEdges()) mid.push_back(motion(0.5 * (m.vertex(e.v0) + m.vertex(e.v1))));
    return BezierMap(m.quadMesh(), v, mid);
}

glm::dvec2 identity(glm::dvec2 p) { return p; }
glm::dvec2 turnedAndMoved(glm::dvec2 p) {
    const double c = std::cos(0.7), s = std::sin(0.7);
    return {c * p.x - s * p.y + 10.0, s * p.x + c * p.y - 3.0};
}

ViewYawFunction rigidViewOf(const RigidView& view) {
    return [&view](int quad, glm::dvec2 position, double physicalYaw, const WalkingDirection& walking) {
        return view.viewYawDegrees(quad, position, physicalYaw, walking);
    };
}

double routeLength(const std::vector<glm::dvec2>& route) {
    double length = 0.0;
    for (size_t i = 1; i < route.size(); ++i) length += glm::length(route[i] - route[i - 1]);
    return length;
}

// Along test::lCorridor's middle: 7 m along x, a corner, 5 m along z.
const std::vector<glm::dvec2> kCornerRoute = {{0.3, 0.5}, {6.5, 0.5}, {6.5, 5.7}};

}  // namespace

TEST(SteeredWalk, OnTheIdentityFoldingTheVisitorWalksTheRouteAtGainOne) {
    const NavMesh m = test::lCorridor();
    const BezierMap map = foldedBy(m, identity);
    const RigidView view(m.quadMesh(), map);
    const auto frames = steerAlong(m, map, kCornerRoute, kSpeed, kFrameRate, rigidViewOf(view));
    ASSERT_FALSE(frames.empty());
    for (const WalkFrame& f : frames) EXPECT_NEAR(glm::length(f.physicalPosition - f.virtualPosition), 0.0, 1e-6);
    const SteeredWalkSummary s = summariseSteeredWalk(frames, kCornerRoute, EvaluationParameters{});
    EXPECT_TRUE(s.reachedEnd);
    EXPECT_DOUBLE_EQ(s.insideFraction, 1.0);
    EXPECT_NEAR(s.gainMedian, 1.0, 1e-6);
    EXPECT_LT(s.offRouteMedian, 0.01);
    // Pure pursuit cuts the corner by less than the look-ahead: a 90-degree corner, chord at 0.6 m.
    EXPECT_LT(s.offRouteMax, 0.3);
    EXPECT_GT(s.offRouteMax, 0.02);
    // At walking speed, slowed only around the corner.
    const double walkingFrames = routeLength(kCornerRoute) / kSpeed * kFrameRate;
    EXPECT_LT(double(frames.size()), 1.15 * walkingFrames);
    EXPECT_GT(double(frames.size()), 0.9 * walkingFrames);
}

TEST(SteeredWalk, ARigidFoldingIsWalkedAsTheIdentityIs) {
    const NavMesh m = test::lCorridor();
    const BezierMap straight = foldedBy(m, identity), moved = foldedBy(m, turnedAndMoved);
    const RigidView straightView(m.quadMesh(), straight), movedView(m.quadMesh(), moved);
    const auto expected = steerAlong(m, straight, kCornerRoute, kSpeed, kFrameRate, rigidViewOf(straightView));
    const auto frames = steerAlong(m, moved, kCornerRoute, kSpeed, kFrameRate, rigidViewOf(movedView));
    ASSERT_EQ(frames.size(), expected.size());
    for (size_t i = 0; i < frames.size(); ++i) {
        EXPECT_NEAR(glm::length(frames[i].virtualPosition - expected[i].virtualPosition), 0.0, 1e-6) << "frame " << i;
        EXPECT_NEAR(glm::length(frames[i].physicalPosition - turnedAndMoved(frames[i].virtualPosition)), 0.0, 1e-6) << "frame " << i;
        EXPECT_NEAR(std::remainder(frames[i].virtualYawDegrees - expected[i].virtualYawDegrees, 360.0), 0.0, 1e-4) << "frame " << i;
    }
}

TEST(SteeredWalk, AtADeadEndTheVisitorTurnsBackInsteadOfCirclingIt) {
    const NavMesh m = test::lCorridor();
    const BezierMap map = foldedBy(m, turnedAndMoved);
    const RigidView view(m.quadMesh(), map);
    const std::vector<glm::dvec2> route = {{0.3, 0.5}, {5.7, 0.5}, {0.3, 0.5}};
    const auto frames = steerAlong(m, map, route, kSpeed, kFrameRate, rigidViewOf(view));
    const SteeredWalkSummary s = summariseSteeredWalk(frames, route, EvaluationParameters{});
    EXPECT_TRUE(s.reachedEnd);
    // The walk there and back, and a turn on the spot of half a turn at 180 deg/s (one second).
    const double expectedFrames = routeLength(route) / kSpeed * kFrameRate + kFrameRate;
    EXPECT_LT(double(frames.size()), 1.2 * expectedFrames);
    // It turns back before the end, by about the look-ahead, not at the end.
    double farthest = 0.0;
    for (const WalkFrame& f : frames) farthest = std::max(farthest, f.virtualPosition.x);
    EXPECT_GT(farthest, 5.7 - 0.6 - 0.1);
    EXPECT_LT(farthest, 5.7);
}

TEST(SteeredWalk, AVisitorWhoCutsACornerOffMIsHeldOnTheirLayerAndWalksOn) {
    // Along the corridor's inner side: the chord to the point ahead crosses the corner outside M.
    const NavMesh m = test::lCorridor();
    const BezierMap map = foldedBy(m, turnedAndMoved);
    const RigidView view(m.quadMesh(), map);
    const std::vector<glm::dvec2> route = {{0.3, 0.9}, {6.1, 0.9}, {6.1, 5.7}};
    const auto frames = steerAlong(m, map, route, kSpeed, kFrameRate, rigidViewOf(view));
    const SteeredWalkSummary s = summariseSteeredWalk(frames, route, EvaluationParameters{});
    EXPECT_TRUE(s.reachedEnd);
    EXPECT_LT(double(frames.size()), 1.2 * routeLength(route) / kSpeed * kFrameRate);
    for (const WalkFrame& f : frames) EXPECT_GE(m.locate(f.virtualPosition), 0) << "the virtual pose stays on M: " << f.virtualPosition.x << " " << f.virtualPosition.y;
}

TEST(SteeredWalk, AVisitorHeldOffMWalksBackInsteadOfIntoTheVoid) {
    // A route that runs on past the corridor's end (x = 7): the point ahead stays ahead while the tracker holds the
    // visitor at the end of M', so walking on would never bring it closer.
    const NavMesh m = test::lCorridor();
    const BezierMap map = foldedBy(m, turnedAndMoved);
    const RigidView view(m.quadMesh(), map);
    const std::vector<glm::dvec2> route = {{0.3, 0.5}, {30.0, 0.5}};
    const auto frames = steerAlong(m, map, route, kSpeed, kFrameRate, rigidViewOf(view));
    const SteeredWalkSummary s = summariseSteeredWalk(frames, route, EvaluationParameters{});
    EXPECT_FALSE(s.reachedEnd);
    double farthest = 0.0;  // from where the scene holds them, in the room
    for (const WalkFrame& f : frames) farthest = std::max(farthest, glm::length(f.physicalPosition - turnedAndMoved(f.virtualPosition)));
    EXPECT_LT(farthest, 0.5);
    // Lost there, no farther along the route for 20 s, the walk ends: the corridor's 6.7 m, then 20 s (not four
    // times the route's 25 s).
    EXPECT_LT(frames.back().time, 6.7 / kSpeed + 20.0 + 2.0);
    EXPECT_GT(frames.back().time, 20.0);
}

TEST(SteeredWalk, WithTheMappedRenderingTheVisitorSteersByTheRoom) {
    const NavMesh m = test::lCorridor();
    const BezierMap map = foldedBy(m, turnedAndMoved);
    const auto frames = steerAlong(m, map, kCornerRoute, kSpeed, kFrameRate, ViewYawFunction{});
    const SteeredWalkSummary s = summariseSteeredWalk(frames, kCornerRoute, EvaluationParameters{});
    EXPECT_TRUE(s.reachedEnd);
    EXPECT_LT(s.offRouteMax, 0.3);
}

TEST(SteeredWalk, TheSummaryGivesEachRoomMetreItsGain) {
    // Two metres of the room walked as 2 m of the scene each (gain 2), then one as 1 m (gain 1).
    std::vector<WalkFrame> frames;
    const auto add = [&](double physicalX, double virtualX) {
        WalkFrame f;
        f.physicalPosition = {physicalX, 0.0};
        f.virtualPosition = {virtualX, 0.0};
        frames.push_back(f);
    };
    for (int i = 0; i <= 20; ++i) add(0.1 * i, 0.2 * i);
    for (int i = 1; i <= 10; ++i) add(2.0 + 0.1 * i, 4.0 + 0.1 * i);
    const std::vector<glm::dvec2> route = {{0.0, 0.0}, {5.0, 0.0}};
    const SteeredWalkSummary s = summariseSteeredWalk(frames, route, EvaluationParameters{});
    EXPECT_NEAR(s.physicalLength, 3.0, 1e-9);
    EXPECT_NEAR(s.virtualLength, 5.0, 1e-9);
    EXPECT_NEAR(s.insideFraction, 1.0 / 3.0, 1e-9);
    EXPECT_NEAR(s.gainMedian, 2.0, 1e-9);
    EXPECT_TRUE(s.reachedEnd);
    EXPECT_NEAR(s.offRouteMax, 0.0, 1e-12);
}

TEST(SteeredWalk, AFramesVirtualYawIsWhereTheVisitorMovesAtItsPoseWhateverTheFrameRate) {
    // A corridor 12 m long and 1.5 m wide (quads of 0.125 m) wound onto a circle of radius 2 m in the room: walking its
    // middle, the visitor turns in the room by 28.6 degrees per metre, about a degree per frame at 30 Hz.
    const NavMesh m = test::grid(96, 12, 0.125);
    const auto wound = [](glm::dvec2 p) {
        const double radius = 2.0, a = p.x / radius, r = radius - (p.y - 0.75);
        return glm::dvec2(r * std::sin(a), radius - r * std::cos(a));
    };
    const BezierMap map = foldedBy(m, wound);
    const RigidView view(m.quadMesh(), map);
    const std::vector<glm::dvec2> route = {{0.5, 0.75}, {11.5, 0.75}};
    std::vector<double> crabMedian, chordMedian;
    for (const double rate : {30.0, 90.0}) {
        const auto frames = steerAlong(m, map, route, kSpeed, rate, rigidViewOf(view));
        ASSERT_GT(frames.size(), 100u);
        std::vector<double> crab, chord;
        for (size_t i = frames.size() / 10; i < frames.size(); ++i) {  // once the walking direction is remembered
            const WalkFrame& f = frames[i];
            // The heading the visitor walks on along, pulled back through the map at the frame's pose.
            EXPECT_NEAR(std::remainder(f.virtualYawDegrees - virtualYawDegrees(map, f.virtualPosition, f.physicalYawDegrees), 360.0), 0.0, 1e-9);
            const double seen = view.viewYawDegrees(f.quad, f.virtualPosition, f.physicalYawDegrees, f.walking);
            crab.push_back(std::abs(std::remainder(seen - f.virtualYawDegrees, 360.0)));
            chord.push_back(std::abs(std::remainder(seen - yawOf(f.virtualPosition - frames[i - 1].virtualPosition), 360.0)));
        }
        std::nth_element(crab.begin(), crab.begin() + long(crab.size() / 2), crab.end());
        std::nth_element(chord.begin(), chord.begin() + long(chord.size() / 2), chord.end());
        crabMedian.push_back(crab[crab.size() / 2]);
        chordMedian.push_back(chord[chord.size() / 2]);
    }
    // The crab is the view's, not the frame rate's: the same at 30 and 90 Hz, and under the last step's chord at 30 Hz.
    EXPECT_NEAR(crabMedian[0], crabMedian[1], 0.15);
    EXPECT_LT(crabMedian[0], chordMedian[0]);
}
