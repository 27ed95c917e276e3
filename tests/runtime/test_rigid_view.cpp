// The rigid view's rotation: the folding's rotation around the user, exact for rigid foldings and continuous where
// the folding kinks at quad edges (docs/method.md "The rigid view").
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/rigid_view.h"
#include "foldvr/runtime/tracker.h"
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
            EXPECT_EQ(view.rotationRadians(map.nearestQuad(p), p), 0.0);
            EXPECT_NEAR(wrapDegrees(view.viewYawDegrees(map.nearestQuad(p), p, yaw) - yaw), 0.0, 1e-9);
        }
}

TEST(RigidView, ARigidFoldingTurnsTheViewByItsRotationEverywhere) {
    const test::RigidMotion motion{0.7, glm::dvec2(3.0, -1.0)};
    const QuadMesh mesh = test::gridQuadMesh(5, 4);
    const test::Folded folded = test::foldedBy(mesh, motion);
    const BezierMap map(mesh, folded.vertices, folded.midpoints);
    const RigidView view(mesh, map);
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

}  // namespace
}  // namespace foldvr
