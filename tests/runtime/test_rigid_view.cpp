// The rigid view's rotation: the folding's rotation around the user, exact for rigid foldings and continuous where
// the folding kinks at quad edges (docs/method.md "The rigid view").
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/rigid_view.h"
#include "foldvr/runtime/tracker.h"
#include "foldvr/runtime/walking_direction.h"
#include "package_builders.h"

namespace foldvr {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrapDegrees(double a) { return std::remainder(a, 360.0); }

TEST(RigidView, TheIdentityFoldingLooksWhereTheHeadLooks) {
    const QuadMesh mesh = test::gridQuadMesh(5, 4);
    const test::Folded folded = test::foldedBy(mesh, [](glm::dvec2 p) { return p; });
    const BezierMap map(mesh, folded.vertices, folded.midpoints);
    const RigidView view(mesh, map);
    for (const glm::dvec2 p : {glm::dvec2(0.2, 0.3), glm::dvec2(2.5, 2.5), glm::dvec2(4.9, 3.99)})
        for (double yaw : {-170.0, -30.0, 0.0, 45.0, 120.0}) {
            EXPECT_NEAR(view.rotationRadians(map.nearestQuad(p), p), 0.0, 1e-12);
            EXPECT_NEAR(wrapDegrees(view.viewYawDegrees(map.nearestQuad(p), p, yaw) - yaw), 0.0, 1e-9);
        }
}

// A 5 x 4 grid of unit quads folded by one rigid motion.
struct RigidlyFolded {
    test::RigidMotion motion{0.7, glm::dvec2(3.0, -1.0)};
    QuadMesh mesh = test::gridQuadMesh(5, 4);
    test::Folded folded = test::foldedBy(mesh, motion);
    BezierMap map{mesh, folded.vertices, folded.midpoints};
    RigidView view{mesh, map};
};

TEST(RigidView, ARigidFoldingTurnsTheViewByItsRotationEverywhere) {
    const RigidlyFolded rigid;
    const test::RigidMotion& motion = rigid.motion;
    const BezierMap& map = rigid.map;
    const RigidView& view = rigid.view;
    for (const glm::dvec2 p : {glm::dvec2(0.1, 0.1), glm::dvec2(2.5, 1.7), glm::dvec2(4.5, 3.5)}) {
        const int quad = map.nearestQuad(p);
        EXPECT_NEAR(view.rotationRadians(quad, p), 0.7, 1e-9);
        // A head turned by the motion's angle (counter-clockwise in (x, z) is clockwise seen from above: yaw falls)
        // looks along the virtual heading it had before.
        const double virtualYaw = 30.0, physicalYaw = yawOf(motion(headingOf(virtualYaw)) - motion(glm::dvec2(0.0)));
        EXPECT_NEAR(wrapDegrees(view.viewYawDegrees(quad, p, physicalYaw) - virtualYaw), 0.0, 1e-9);
    }
}

TEST(RigidView, AQuadFarLargerThanTheMedianStillTurnsTheView) {
    // A row of 1 m quads with one 6 m long among them: inside it no vertex lies within the median diagonal.
    std::vector<glm::dvec2> vertices;
    for (double x : {0.0, 1.0, 2.0, 3.0, 9.0, 10.0, 11.0, 12.0}) vertices.emplace_back(x, 0.0), vertices.emplace_back(x, 1.0);
    std::vector<std::array<int, 4>> quads;
    std::vector<InteriorEdge> edges;
    for (int i = 0; i < 7; ++i) quads.push_back({2 * i, 2 * i + 1, 2 * i + 3, 2 * i + 2});
    for (int i = 1; i < 7; ++i) edges.push_back({2 * i + 1, 2 * i, i - 1, i});
    const QuadMesh mesh(vertices, quads, edges, 0.0, "test row");
    const test::RigidMotion motion{0.7, glm::dvec2(1.0, 2.0)};
    const test::Folded folded = test::foldedBy(mesh, motion);
    const BezierMap map(mesh, folded.vertices, folded.midpoints);
    const RigidView view(mesh, map);
    for (double x = 0.5; x < 12.0; x += 0.25) EXPECT_NEAR(view.rotationRadians(map.nearestQuad({x, 0.5}), {x, 0.5}), 0.7, 1e-9) << "at x = " << x;
}

TEST(RigidView, ACorridorBentAtEveryQuadEdgeTurnsTheViewContinuously) {
    // A 1 m wide corridor of 1 m quads wound around a circle of 2 m: each quad is rigidly a trapezoid, and the
    // folding kinks by 1 / 2 rad (28.6 degrees) at every quad edge, where the map's Jacobian jumps.
    const double radius = 2.0;
    const QuadMesh mesh = test::gridQuadMesh(10, 1);
    const test::Folded folded = test::foldedBy(mesh, [&](glm::dvec2 p) {
        const double a = p.x / radius, r = radius - (p.y - 0.5);  // z = 0 outside: no mirror image
        return glm::dvec2(r * std::cos(a), r * std::sin(a));
    });
    const BezierMap map(mesh, folded.vertices, folded.midpoints);
    const RigidView view(mesh, map);
    double previous = view.rotationRadians(map.nearestQuad({2.0, 0.5}), {2.0, 0.5}), largestStep = 0.0, largestJacobianStep = 0.0;
    double previousJacobian = virtualYawDegrees(map, {2.0, 0.5}, 0.0);
    for (double x = 2.02; x <= 8.0; x += 0.02) {
        const glm::dvec2 p(x, 0.5);
        const double angle = view.rotationRadians(map.nearestQuad(p), p);
        largestStep = std::max(largestStep, std::abs(std::remainder(angle - previous, 2 * kPi)));
        // Along the circle the folding turns by x / radius (the tangent's angle, plus a quarter turn), within 5
        // degrees: the weights sample the kinked arc at its vertices, a sixth of a kink.
        EXPECT_NEAR(std::remainder(angle - (x / radius + kPi / 2), 2 * kPi), 0.0, 0.09) << "at x = " << x;
        const double jacobian = virtualYawDegrees(map, p, 0.0);
        largestJacobianStep = std::max(largestJacobianStep, std::abs(wrapDegrees(jacobian - previousJacobian)));
        previous = angle, previousJacobian = jacobian;
    }
    // 2 cm of a turn of 1 / 2 rad per metre is 0.01 rad; the Jacobian's own yaw jumps at the edges.
    EXPECT_LT(largestStep, 0.02);
    EXPECT_GT(largestJacobianStep, 5.0);
}

// A 12 x 2 strip along x sheared across its walk: (x, y) -> (x, y + 0.6 x).
struct ShearedStrip {
    QuadMesh mesh = test::gridQuadMesh(12, 2);
    test::Folded folded = test::foldedBy(mesh, [](glm::dvec2 p) { return glm::dvec2(p.x, p.y + 0.6 * p.x); });
    BezierMap map{mesh, folded.vertices, folded.midpoints};
    RigidView view{mesh, map};
};

// The sheared strip (above). A visitor walking along the strip moves along
// (1, 0.6) in the room; Procrustes' rotation (about 16.7 degrees) leaves the view turned off that by the shear,
// while the rotation along the walking direction (atan 0.6, 31.0 degrees) looks where the visitor walks.
TEST(RigidView, AVisitorWalkingASheardStripLooksWhereTheyWalk) {
    const ShearedStrip strip;
    const BezierMap& map = strip.map;
    const RigidView& view = strip.view;
    const glm::dvec2 physicalWalk = glm::normalize(glm::dvec2(1.0, 0.6));
    WalkingDirection walking;
    for (int k = 0; k < 100; ++k) walking.moved({0.02, 0.0}, 0.02 * glm::dvec2(1.0, 0.6));  // virtual +x
    ASSERT_DOUBLE_EQ(walking.confidence(), 1.0);
    for (double x = 3.0; x <= 9.0; x += 0.5) {
        const glm::dvec2 p(x, 1.0);
        const int quad = map.nearestQuad(p);
        const double physicalYaw = yawOf(physicalWalk);
        // The view along the virtual walking direction (+x, yaw -90 in camera.h's convention).
        EXPECT_NEAR(wrapDegrees(view.viewYawDegrees(quad, p, physicalYaw, walking) - yawOf({1.0, 0.0})), 0.0, 0.5) << "at x = " << x;
        EXPECT_GT(std::abs(wrapDegrees(view.viewYawDegrees(quad, p, physicalYaw) - yawOf({1.0, 0.0}))), 10.0) << "at x = " << x;
        // The head's turns still reach the view one for one.
        EXPECT_NEAR(wrapDegrees(view.viewYawDegrees(quad, p, physicalYaw + 40.0, walking) - view.viewYawDegrees(quad, p, physicalYaw, walking)),
                    40.0, 1e-9);
    }
}

// A 1 m wide corridor of 0.25 m quads, squeezed across to half its width and straight for 3 m, then wound at
// radius 1.5 m (38 degrees per metre): the visitor walks its middle, straight on in the scene, while in the room
// their walk starts turning at x = 3. Across a squeeze, a direction that lags the room's turn by e is pulled back
// to one that lags by 2e, so a memory of the room's steps turns the view off the corridor by its whole lag (5.9
// degrees at worst here, with the lag correction). The walking direction is remembered in the scene, where the walk
// does not turn, so the view looks along the corridor through the bend (2.6 degrees at worst: the fit's own error
// where the bend begins).
TEST(RigidView, AVisitorWalkingStraightThroughABendOfTheFoldingLooksAlongTheirWay) {
    const double quad = 0.25, bendAt = 3.0, radius = 1.5, squeeze = 0.5;
    const QuadMesh grid = test::gridQuadMesh(32, 4);
    std::vector<glm::dvec2> vertices;
    for (const glm::dvec2& v : grid.vertices()) vertices.push_back(quad * v);
    const QuadMesh mesh(vertices, grid.quads(), grid.interiorEdges(), 0.0, "bent corridor");
    const test::Folded folded = test::foldedBy(mesh, [&](glm::dvec2 p) {
        const double offset = squeeze * (p.y - 0.5);  // to the left of the walk
        if (p.x <= bendAt) return glm::dvec2(p.x, offset);
        const double a = (p.x - bendAt) / radius;
        return glm::dvec2(bendAt + (radius - offset) * std::sin(a), radius - (radius - offset) * std::cos(a));
    });
    const BezierMap map(mesh, folded.vertices, folded.midpoints);
    const RigidView view(mesh, map);
    WalkingDirection walking;
    glm::dvec2 previous(0.5, 0.5), previousPhysical = map.map(previous);
    double worstCrab = 0.0, worstDirection = 0.0;
    for (double x = 0.52; x <= 7.5; x += 0.02) {
        const glm::dvec2 p(x, 0.5), physical = map.map(p);
        walking.moved(p - previous, physical - previousPhysical);
        const double headYaw = yawOf(physical - previousPhysical);  // the head looks where the body walks
        if (x >= 1.0) {
            worstCrab = std::max(worstCrab, std::abs(wrapDegrees(view.viewYawDegrees(map.nearestQuad(p), p, headYaw, walking) - yawOf({1.0, 0.0}))));
            worstDirection = std::max(worstDirection, std::abs(std::atan2(walking.weighted().y, walking.weighted().x)));
        }
        previous = p, previousPhysical = physical;
    }
    EXPECT_LT(worstDirection, 1e-9) << "the room's walk turns by 150 degrees, the scene's not at all";
    EXPECT_LT(worstCrab, 3.0);
}

// A dead end on the sheared strip: the visitor walks 2 m along +x, turns back on the spot and walks 2 m back, the
// head along their physical walk. The sum of their steps passes through 0 some 0.2 m after the turn, where the view
// fell back to Procrustes' rotation (16.7 against 31 degrees: a crab of 14); the line they walk is the same both
// ways, and so is the rotation from v to A v, so the view looks along the strip throughout.
TEST(RigidView, AVisitorTurningBackAtADeadEndLooksAlongTheirWayBack) {
    const ShearedStrip strip;
    const BezierMap& map = strip.map;
    const RigidView& view = strip.view;
    WalkingDirection walking;
    const double step = 0.02;
    glm::dvec2 p(6.0, 1.0);
    double worstCrab = 0.0;
    for (int k = 0; k < 200; ++k) {
        const double way = k < 100 ? 1.0 : -1.0;
        const glm::dvec2 next = p + glm::dvec2(way * step, 0.0);
        const glm::dvec2 physicalStep = map.map(next) - map.map(p);
        walking.moved(next - p, physicalStep);
        p = next;
        const double crab = wrapDegrees(view.viewYawDegrees(map.nearestQuad(p), p, yawOf(physicalStep), walking) - yawOf({way, 0.0}));
        if (k < 20) continue;  // the first 0.4 m: the memory fills
        worstCrab = std::max(worstCrab, std::abs(crab));
        EXPECT_DOUBLE_EQ(walking.confidence(), 1.0) << "at step " << k;
    }
    EXPECT_LT(worstCrab, 0.5);
}

// Before the first step the visitor is taken to walk where they face: on the sheared strip, a visitor standing at
// the start and facing along it (physically along (1, 0.6)) sees it ahead as if they had walked, not turned by
// Procrustes' rotation; turning the head while standing still turns the view one for one.
TEST(RigidView, AVisitorWhoHasNotWalkedYetLooksAlongWhereTheyFace) {
    const ShearedStrip strip;
    const BezierMap& map = strip.map;
    const RigidView& view = strip.view;
    const glm::dvec2 p(3.0, 1.0);
    const int quad = map.nearestQuad(p);
    const double physicalYaw = yawOf({1.0, 0.6});
    WalkingDirection standing;
    ASSERT_EQ(standing.confidence(), 0.0);
    standing.faced(headingOf(virtualYawDegrees(map, p, physicalYaw)));
    EXPECT_DOUBLE_EQ(standing.confidence(), 1.0);
    EXPECT_NEAR(wrapDegrees(view.viewYawDegrees(quad, p, physicalYaw, standing) - yawOf({1.0, 0.0})), 0.0, 0.5);
    EXPECT_GT(std::abs(wrapDegrees(view.viewYawDegrees(quad, p, physicalYaw) - yawOf({1.0, 0.0}))), 10.0);
    // Facing elsewhere later changes nothing: the head's turns reach the view one for one.
    const double before = view.viewYawDegrees(quad, p, physicalYaw, standing);
    standing.faced(headingOf(virtualYawDegrees(map, p, physicalYaw + 70.0)));
    EXPECT_NEAR(wrapDegrees(view.viewYawDegrees(quad, p, physicalYaw + 70.0, standing) - before), 70.0, 1e-9);
    // A jump starts the memory again, and it starts along where the visitor faces then.
    standing.moved({1.0, 0.0}, {1.0, 0.0});
    EXPECT_EQ(standing.confidence(), 0.0);
    standing.faced({0.0, 2.0});
    EXPECT_NEAR(std::atan2(standing.weighted().y, standing.weighted().x), kPi / 2, 1e-12);
}

TEST(RigidView, TheWalkingDirectionChangesNothingOnARigidFoldingAndBlendsInFromTheFirstStep) {
    const RigidlyFolded rigid;
    const BezierMap& map = rigid.map;
    const RigidView& view = rigid.view;
    const glm::dvec2 p(2.5, 1.7);
    const int quad = map.nearestQuad(p);
    WalkingDirection walking;
    EXPECT_EQ(walking.confidence(), 0.0);
    for (const glm::dvec2 step : {glm::dvec2(0.01, 0.0), glm::dvec2(0.0, 0.05), glm::dvec2(-0.3, 0.2), glm::dvec2(0.5, 0.5)}) {
        walking.moved(step, test::RigidMotion{0.7, glm::dvec2(0.0)}(step));
        EXPECT_NEAR(wrapDegrees(view.viewYawDegrees(quad, p, 20.0, walking) - view.viewYawDegrees(quad, p, 20.0)), 0.0, 1e-9);
    }
    // The sheared strip: the first centimetre turns the view by a small part of the shear only (continuous start).
    const ShearedStrip sheared;
    const BezierMap& shearedMap = sheared.map;
    const RigidView& shearedView = sheared.view;
    WalkingDirection started;
    started.moved({0.01, 0.0}, {0.01, 0.006});
    const glm::dvec2 at(6.0, 1.0);
    const double still = shearedView.viewYawDegrees(shearedMap.nearestQuad(at), at, 0.0);
    EXPECT_LT(std::abs(wrapDegrees(shearedView.viewYawDegrees(shearedMap.nearestQuad(at), at, 0.0, started) - still)), 2.0);
}

TEST(WalkingDirection, FollowsTheLastStepsAndKeepsItsDirectionStandingStill) {
    WalkingDirection walking;
    for (int k = 0; k < 50; ++k) walking.moved({0.02, 0.0}, {0.02, 0.0});  // a metre east
    EXPECT_NEAR(walking.weighted().y, 0.0, 1e-12);
    EXPECT_NEAR(glm::length(walking.weighted()), WalkingDirection::kMemoryMetres, 0.1 * WalkingDirection::kMemoryMetres);
    for (int k = 0; k < 2; ++k) walking.moved({0.0, 0.02}, {0.0, 0.02});  // a turn north
    EXPECT_GT(walking.weighted().x, 0.0) << "the old direction is not forgotten at once";
    for (int k = 0; k < 13; ++k) walking.moved({0.0, 0.02}, {0.0, 0.02});  // one memory north in all
    const glm::dvec2 after = walking.weighted();
    EXPECT_NEAR(std::atan2(after.y, after.x), M_PI / 2, 5.0 * M_PI / 180.0) << "a memory's length after the turn, it walks north";
    walking.moved({0.0, 0.0}, {0.0, 0.0});
    walking.moved({std::nan(""), 0.0}, {0.01, 0.0});
    walking.moved({0.01, 0.0}, {std::nan(""), 0.0});
    EXPECT_EQ(walking.weighted(), after) << "standing still (or a broken pose) keeps the direction";
    walking.reset();
    EXPECT_EQ(walking.confidence(), 0.0);
}

// A step where the virtual and the physical steps agree (an unfolded map): what WalkingDirection does with distances.
void walkUnfolded(WalkingDirection& walking, glm::dvec2 step) { walking.moved(step, step); }

// The angle of the walking direction from the heading `a` (radians), in degrees.
double degreesFrom(const WalkingDirection& walking, double a) {
    const glm::dvec2 d = walking.weighted();
    return std::remainder(std::atan2(d.y, d.x) - a, 2.0 * M_PI) * 180.0 / M_PI;
}

TEST(WalkingDirection, OnASteadyTurnItLagsFarLessThanItsMemoryAndTheHeadsSwayTurnsItByAFewDegrees) {
    // A circle walked at 80 degrees per metre in 2 cm steps: a memory of 0.3 m alone lags by about 0.3 m x 80 deg/m
    // (24 degrees); the correction by the short memory takes most of it off.
    const double turn = 80.0 * M_PI / 180.0, step = 0.02;
    WalkingDirection arc;
    double heading = 0.0, lag = 0.0;
    int counted = 0;
    for (int k = 0; k < 1000; ++k) {
        walkUnfolded(arc, step * glm::dvec2(std::cos(heading + 0.5 * turn * step), std::sin(heading + 0.5 * turn * step)));
        heading += turn * step;
        if (k >= 500) lag += degreesFrom(arc, heading), ++counted;
    }
    EXPECT_LT(std::abs(lag / counted), 10.0);
    EXPECT_GT(std::abs(lag / counted), 2.0) << "the sharp-turn fade keeps part of the lag";
    // Straight ahead with the head swaying 2 cm to either side once a stride (1.4 m): the direction stays within
    // 7 degrees of the walk's (the memory alone: 3).
    WalkingDirection sway;
    double worst = 0.0;
    glm::dvec2 previous(0.0);
    for (int k = 1; k < 1000; ++k) {
        const glm::dvec2 p(step * k, 0.02 * std::sin(2.0 * M_PI * step * k / 1.4));
        walkUnfolded(sway, p - previous);
        previous = p;
        if (k >= 100) worst = std::max(worst, std::abs(degreesFrom(sway, 0.0)));
    }
    EXPECT_LT(worst, 7.0);
    EXPECT_GT(worst, 1.0);
    // A sharp corner (90 degrees at once), then straight on: while the memories differ by more than
    // kSharpTurnDegrees the direction is the short memory's, which lags least: 0.1 m after the corner it is within
    // 30 degrees of the new heading (the long memory alone: 60), and the correction carries it past the new heading
    // by under 5 degrees.
    WalkingDirection corner;
    for (int k = 0; k < 100; ++k) walkUnfolded(corner, {step, 0.0});
    double overshoot = 0.0;
    for (int k = 0; k < 100; ++k) {
        walkUnfolded(corner, {0.0, step});
        overshoot = std::max(overshoot, degreesFrom(corner, M_PI / 2));
        if (k == 4) EXPECT_GT(degreesFrom(corner, M_PI / 2), -30.0) << "0.1 m after the corner";
    }
    EXPECT_LT(overshoot, 5.0);
    EXPECT_NEAR(degreesFrom(corner, M_PI / 2), 0.0, 0.1);
}

TEST(WalkingDirection, TurningBackKeepsTheLineWalkedAndSharpTurnsBackStayBetweenTheTwoLines) {
    // A metre east, then back west: the sum of the steps passes through 0, the line walked stays east-west.
    WalkingDirection back;
    for (int k = 0; k < 50; ++k) walkUnfolded(back, {0.02, 0.0});
    for (int k = 0; k < 50; ++k) {
        walkUnfolded(back, {-0.02, 0.0});
        EXPECT_DOUBLE_EQ(back.confidence(), 1.0) << "at step " << k;
        EXPECT_NEAR(back.weighted().y, 0.0, 1e-12) << "at step " << k;
    }
    EXPECT_LT(back.weighted().x, 0.0) << "it points the way walked now";
    // A turn back by 150 degrees: the direction stays within the 30 degrees between the two lines walked (as
    // lines), where the sum of the steps alone swings through the directions across them, 75 degrees from both.
    const double turned = 150.0 * M_PI / 180.0;
    WalkingDirection sharp;
    for (int k = 0; k < 50; ++k) walkUnfolded(sharp, {0.02, 0.0});
    double worst = 0.0;
    for (int k = 0; k < 100; ++k) {
        walkUnfolded(sharp, 0.02 * glm::dvec2(std::cos(turned), std::sin(turned)));
        const double fromEast = std::abs(std::remainder(degreesFrom(sharp, 0.0), 180.0));
        const double fromNew = std::abs(std::remainder(degreesFrom(sharp, turned), 180.0));
        worst = std::max(worst, fromEast + fromNew - 30.0);  // 30 exactly between the two lines, more outside
    }
    EXPECT_LT(worst, 1e-6) << "as a line, between the line walked before and the one walked now";
    EXPECT_NEAR(degreesFrom(sharp, turned), 0.0, 0.1);
}

TEST(WalkingDirection, AHeadThatStandsStillAndJittersKeepsItsDirection) {
    WalkingDirection walking;
    for (int k = 0; k < 50; ++k) walkUnfolded(walking, {0.02, 0.0});  // a metre east, then standing
    const glm::dvec2 walked = walking.weighted();
    // A minute at 90 Hz of tracking jitter: steps of half a millimetre in every direction, summing to nothing.
    for (int k = 0; k < 5400; ++k) {
        const double a = 2.399963 * k;  // the golden angle: directions spread evenly, no drift
        walkUnfolded(walking, 0.0005 * glm::dvec2(std::cos(a), std::sin(a)));
    }
    EXPECT_NEAR(glm::length(walking.weighted() - walked), 0.0, 0.05 * glm::length(walked));
    EXPECT_DOUBLE_EQ(walking.confidence(), 1.0);
    // A step of walking, in pieces smaller than the jitter band, is counted once it adds up.
    for (int k = 0; k < 40; ++k) walkUnfolded(walking, {0.0, 0.005});
    EXPECT_GT(walking.weighted().y, 0.1);
    // A jump of a metre (tracking lost and found) is no step: the direction starts again.
    walkUnfolded(walking, {1.0, 0.0});
    EXPECT_EQ(walking.confidence(), 0.0);
}

}  // namespace
}  // namespace foldvr
