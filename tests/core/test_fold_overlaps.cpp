// Overlaps of M' in P and R*: none for the identity, a strip wound past one turn overlaps itself one turn along.
#include <gtest/gtest.h>

#include <cmath>

#include "foldvr/core/fold/fold_overlaps.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "mesh_builders.h"

namespace foldvr {
namespace {

using test::halfMetreStrip;

std::vector<glm::dvec2> folded(const NavMesh& m, glm::dvec2 (*f)(glm::dvec2)) {
    std::vector<glm::dvec2> out;
    for (size_t v = 0; v < m.vertexCount(); ++v) out.push_back(f(m.vertex(int(v))));
    return out;
}

constexpr double kRadius = 2.0;  // of the circle the strip's centreline z = 0.5 is wound onto

// Isometric along the centreline: x is arc length, z - 0.5 the distance inward; orientation kept.
glm::dvec2 wound(glm::dvec2 p) {
    const double a = p.x / kRadius, rho = kRadius - (p.y - 0.5);
    return {rho * std::sin(a), kRadius - rho * std::cos(a)};
}

TEST(FoldOverlaps, TheIdentityOverlapsNowhere) {
    const NavMesh m = halfMetreStrip(10.0);
    const FoldOverlaps o = measureFoldOverlaps(m, folded(m, [](glm::dvec2 p) { return p; }), 8.0);
    EXPECT_EQ(o.overlappingPairs, 0u);
    EXPECT_TRUE(std::isinf(o.safeRadius));
    EXPECT_EQ(o.nearOverlaps, 0u);
}

TEST(FoldOverlaps, AStripWoundPastOneTurnOverlapsOneTurnAlong) {
    // 20 m on a circle of 12.57 m: the quads at arc length s and s + 12.57 lie on each other, so R* is one turn
    // (to a quad, centroid to centroid), and no pair is near at R = 8 m while some are at R = 13 m.
    const NavMesh m = halfMetreStrip(20.0);
    const std::vector<glm::dvec2> p = folded(m, wound);
    const double turn = 2.0 * M_PI * kRadius;
    const FoldOverlaps at8 = measureFoldOverlaps(m, p, 8.0);
    EXPECT_GT(at8.overlappingPairs, 20u);
    EXPECT_NEAR(at8.safeRadius, turn, 0.75);
    EXPECT_EQ(at8.nearOverlaps, 0u);
    const FoldOverlaps at13 = measureFoldOverlaps(m, p, 13.0);
    EXPECT_GT(at13.nearOverlaps, 0u);
    EXPECT_EQ(at13.near.size(), at13.nearOverlaps);
    for (const auto& [a, b] : at13.near) EXPECT_LT(a, b);
}

}  // namespace
}  // namespace foldvr
