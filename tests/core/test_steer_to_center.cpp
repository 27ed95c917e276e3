// The Steer-to-Center baseline: stays inside P, needs no reset in a room larger than the walk, and turns
// by the documented gains.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "foldvr/core/evaluation/steer_to_center.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "mesh_builders.h"
#include "test_support.h"

namespace foldvr {
namespace {

PhysicalSpace room(glm::dvec2 centre, double width, double depth, double rotation = 0.0) {
    PhysicalSpace p;
    p.centre = centre;
    p.width = width;
    p.depth = depth;
    p.rotationDegrees = rotation;
    return p;
}

TEST(SteerToCenter, WalkerNeverLeavesTheRoomByMoreThanTheBuffer) {
    const auto obj = test::sharedScenePath("underworks_warehouse") / "navmesh.obj";
    if (!std::filesystem::exists(obj)) GTEST_SKIP() << "shared scenes not present";
    const NavMesh mesh = NavMesh::load(obj.string());
    const std::vector<glm::dvec2> path = coveringPath(mesh);
    for (const double rotation : {0.0, 25.0}) {
        const PhysicalSpace space = room({0, 0}, 4, 4, rotation);
        const SteerToCenterParameters parameters;
        const SteerToCenterResult r = simulateSteerToCenter(path, space, parameters);
        EXPECT_GT(r.virtualDistance, 100.0);
        EXPECT_GT(r.resetsAt.size(), 0u);  // a 25 m warehouse walked in a 4 m room
        EXPECT_LE(r.maxOutside, parameters.resetBuffer);
        for (const glm::dvec2& p : r.physical) ASSERT_LE(space.distanceOutside(p), parameters.resetBuffer);
        EXPECT_LE(r.curvatureMax, 1.0 / parameters.curvatureRadius + 1e-12);
        EXPECT_GE(r.rotationGainMean, std::abs(parameters.minRotationGain));
        EXPECT_LE(r.rotationGainMax, parameters.maxRotationGain);
        std::printf("  rotation %.0f deg: %.1f m walked, %zu resets (%.1f per 100 m)\n", rotation, r.virtualDistance,
                    r.resetsAt.size(), r.resetsPer100m);
    }
}

TEST(SteerToCenter, RoomLargerThanTheWholeWalkNeedsNoReset) {
    const NavMesh mesh = test::lCorridor();  // 7 m x 6 m
    const std::vector<glm::dvec2> path = coveringPath(mesh);
    glm::dvec2 lo, hi;
    mesh.bounds(lo, hi);
    // The walker starts at P's centre, so the room holds the walk from there in any direction, bends included.
    const double reach = 2.0 * glm::length(hi - lo);
    const SteerToCenterResult r = simulateSteerToCenter(path, room({0, 0}, 2 * reach, 2 * reach));
    EXPECT_EQ(r.resetsAt.size(), 0u);
    EXPECT_EQ(r.maxOutside, 0.0);
    EXPECT_GT(r.virtualDistance, 10.0);
}

TEST(SteerToCenter, TurnTowardTheCentreUsesTheMinimumRotationGain) {
    // From the centre 1 m along +x, then a left turn of 90 degrees and 1 m on. With no curvature (a huge radius)
    // the centre lies straight behind at the turn, which counts as "toward" (left); the physical turn is then
    // 90 / (1 + g_min) = 112.5 degrees.
    SteerToCenterParameters parameters;
    parameters.curvatureRadius = 1e12;
    const std::vector<glm::dvec2> path{{0, 0}, {1, 0}, {1, 1}};
    const SteerToCenterResult r = simulateSteerToCenter(path, room({0, 0}, 20, 20), parameters);
    const double turn = M_PI / 2 / (1.0 + parameters.minRotationGain);
    const glm::dvec2 expected = glm::dvec2(1, 0) + glm::dvec2(std::cos(turn), std::sin(turn));
    EXPECT_NEAR(r.physical.back().x, expected.x, 1e-9);
    EXPECT_NEAR(r.physical.back().y, expected.y, 1e-9);
    EXPECT_DOUBLE_EQ(r.rotationGainMax, std::abs(parameters.minRotationGain));
    EXPECT_NEAR(r.virtualDistance, 2.0, 1e-12);
    EXPECT_EQ(r.translationGain, 1.0);
}

TEST(SteerToCenter, CurvatureBendsAStraightWalkTowardTheCentre) {
    // Walking 6 m straight away from the centre: the centre stays behind, so the physical heading turns by the
    // full 1 / r per metre and the walker ends on a circular arc of radius r: 2 r sin(L / 2r) from the start.
    const std::vector<glm::dvec2> path{{0, 0}, {6, 0}};
    PhysicalSpace space = room({0, 0}, 40, 40);
    space.centre = {0, 0};
    SteerToCenterParameters parameters;
    const SteerToCenterResult straight = [&] {
        SteerToCenterParameters none = parameters;
        none.curvatureRadius = 1e12;
        return simulateSteerToCenter(path, space, none);
    }();
    const SteerToCenterResult bent = simulateSteerToCenter(path, space, parameters);
    EXPECT_NEAR(glm::length(straight.physical.back() - space.centre), 6.0, 1e-9);
    const double r = parameters.curvatureRadius;
    EXPECT_NEAR(glm::length(bent.physical.back() - space.centre), 2 * r * std::sin(6.0 / (2 * r)), 0.01);
    EXPECT_NEAR(bent.curvatureMax, 1.0 / parameters.curvatureRadius, 1e-12);
}

}  // namespace
}  // namespace foldvr
