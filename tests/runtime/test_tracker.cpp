// Tracking that never jumps: a physical step moves the virtual position continuously, by at most the step times the
// map's largest local gain plus 5 cm, and off the edge of M' the user is held on their own layer.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/geodesic_quads.h"
#include "foldvr/runtime/tracker.h"
#include "package_builders.h"

namespace foldvr {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A corridor of `length` 1 m quads (x in [0, length], z in [0, 1]) wound around the origin: the centreline z = 0.5
// on the circle of `radius`, x measured along it. Past 2 pi the layers lie exactly on top of each other.
struct WoundCorridor {
    QuadMesh mesh;
    std::vector<glm::dvec2> folded, midpoints;
    double radius;
    glm::dvec2 wind(glm::dvec2 p) const {
        const double a = p.x / radius, r = radius + (p.y - 0.5);
        return {r * std::cos(a), r * std::sin(a)};
    }
    WoundCorridor(int length, double r) : mesh(test::gridQuadMesh(length, 1)), radius(r) {
        test::Folded f = test::foldedBy(mesh, [this](glm::dvec2 p) { return wind(p); });
        folded = std::move(f.vertices), midpoints = std::move(f.midpoints);
    }
};

TEST(Tracker, AWalkAroundACorridorWoundPastTwoPiStaysOnItsLayerAndNeverJumps) {
    const WoundCorridor c(30, 3.0);  // 30 m wound around a 3 m circle: 1.6 turns
    const BezierMap map(c.mesh, c.folded, c.midpoints);
    Tracker tracker(c.mesh, map, 0);
    // The largest virtual / physical gain of this map: at the inner edge, radius / (radius - 0.5).
    const double maxGain = c.radius / (c.radius - 0.5);
    glm::dvec2 previousVirtual = tracker.update(c.wind({0.5, 0.5})).virtualPosition;
    glm::dvec2 previousPhysical = c.wind({0.5, 0.5});
    // Along the centreline at 4 cm a step to 1.5 turns, swaying across the corridor, then 3 m past its end.
    const double end = 30.0 + 3.0;
    int steps = 0;
    for (double s = 0.54; s <= end; s += 0.04, ++steps) {
        const double sway = 0.5 + 0.3 * std::sin(s);
        // Past the end along the winding's tangent: over the first layer physically, off the user's own.
        const double a = 30.0 / c.radius;
        const glm::dvec2 physical = s <= 30.0 ? c.wind({s, sway}) : c.wind({30.0, sway}) + (s - 30.0) * glm::dvec2(-std::sin(a), std::cos(a));
        const Tracker::Result r = tracker.update(physical);
        const double physicalStep = glm::length(physical - previousPhysical);
        ASSERT_LE(glm::length(r.virtualPosition - previousVirtual), physicalStep * maxGain + 0.05) << "at s = " << s;
        if (s < 29.9) {
            ASSERT_TRUE(r.onMesh);
            // Its own layer: the virtual position is where it walked, not the layer beneath (2 pi r = 18.85 m back).
            EXPECT_NEAR(r.virtualPosition.x, s, 0.01) << "at s = " << s;  // the patches approximate the circle
        }
        if (s > 30.5) {
            EXPECT_FALSE(r.onMesh);
            EXPECT_GT(r.virtualPosition.x, 28.0);  // held at the end of its layer, not matched elsewhere on M
        }
        previousVirtual = r.virtualPosition;
        previousPhysical = physical;
    }
    EXPECT_GT(steps, 800);
}

TEST(Tracker, OnlyTheFirstUpdateSearchesAllOfTheMesh) {
    // The first update has no previous position: it finds the user anywhere on M. After that a point on another
    // layer of M' is not jumped to: the user walks there through their own layer or is held at its edge.
    const WoundCorridor c(30, 3.0);
    const BezierMap map(c.mesh, c.folded, c.midpoints);
    Tracker tracker(c.mesh, map, 0);
    const Tracker::Result placed = tracker.update(c.wind({25.5, 0.5}));  // over layer 1's x = 6.65 and layer 2's 25.5
    ASSERT_TRUE(placed.onMesh);
    EXPECT_NEAR(placed.virtualPosition.x, 6.65, 0.01);  // the start quad's nearest match: layer 1, found by the search
    tracker.reset(25);
    EXPECT_NEAR(tracker.update(c.wind({25.5, 0.5})).virtualPosition.x, 25.5, 0.01);  // the start quad decides
    // A step of 0.3 m along the layer stays on it.
    EXPECT_NEAR(tracker.update(c.wind({25.8, 0.5})).virtualPosition.x, 25.8, 0.01);
}

TEST(Tracker, AUserCuttingAnInnerCornerOffMIsHeldOnM) {
    // An L of 1 m quads, unfolded: a row x in [0, 3], z in [0, 1], and a column above its last quad up to z = 3. The
    // inner corner is (2, 1); a straight physical walk across it leaves M', where the closest patch switches from
    // the row's top edge to the column's side, and the catch-up between them must not cut the corner either.
    const QuadMesh grid = test::gridQuadMesh(3, 3);
    std::vector<std::array<int, 4>> quads;
    for (size_t f = 0; f < grid.quadCount(); ++f) {
        const glm::dvec2 c = quadCentroid(grid.corners(int(f)));
        if (c.y < 1.0 || c.x > 2.0) quads.push_back(grid.quads()[f]);
    }
    std::vector<InteriorEdge> edges;
    for (size_t f = 0; f < quads.size(); ++f)
        for (size_t g = f + 1; g < quads.size(); ++g)
            for (int k = 0; k < 4; ++k)
                for (int l = 0; l < 4; ++l)
                    if (quads[f][size_t(k)] == quads[g][size_t((l + 1) % 4)] && quads[f][size_t((k + 1) % 4)] == quads[g][size_t(l)])
                        edges.push_back({quads[f][size_t(k)], quads[f][size_t((k + 1) % 4)], int(f), int(g)});
    const QuadMesh mesh(grid.vertices(), quads, edges, 0.0, "L");
    const test::Folded f = test::foldedBy(mesh, [](glm::dvec2 p) { return p; });
    const BezierMap map(mesh, f.vertices, f.midpoints);
    Tracker tracker(mesh, map, 0);
    const auto onM = [&](glm::dvec2 p) {
        for (size_t q = 0; q < mesh.quadCount(); ++q) {
            const std::array<glm::dvec2, 4> c = mesh.corners(int(q));
            const glm::dvec2 lo = glm::min(glm::min(c[0], c[1]), glm::min(c[2], c[3]));
            const glm::dvec2 hi = glm::max(glm::max(c[0], c[1]), glm::max(c[2], c[3]));
            if (p.x >= lo.x - 1e-9 && p.y >= lo.y - 1e-9 && p.x <= hi.x + 1e-9 && p.y <= hi.y + 1e-9) return true;
        }
        return false;
    };
    int off = 0;
    for (double t = 0.0; t <= 1.0; t += 0.005) {
        const glm::dvec2 physical = glm::dvec2(0.5, 0.5) + t * glm::dvec2(2.3, 2.3);  // through the notch at (1.5, 1.5)
        const Tracker::Result r = tracker.update(physical);
        off += r.onMesh ? 0 : 1;
        EXPECT_TRUE(onM(r.virtualPosition)) << "at t = " << t << ": (" << r.virtualPosition.x << ", " << r.virtualPosition.y << ")";
    }
    EXPECT_GT(off, 20);  // the walk did leave M'
}

TEST(Fog, DistancesAlongMeshAndTheBandFadeBeforeTheRadius) {
    const QuadMesh mesh = test::gridQuadMesh(20, 1);
    const std::vector<double> d = geodesicVertexDistances(mesh, 0, {0.5, 0.5}, 10.0);
    // Vertex (5, 0): the graph path over the quads' edges and diagonals.
    EXPECT_NEAR(d[5], std::sqrt(0.5) + 4.0, 1e-9);  // to corner (1, 0), then along the edge
    EXPECT_TRUE(std::isinf(d[15]));
    const FogBand band = fogBand(mesh, 8.0, 2.0);
    EXPECT_NEAR(band.end, 8.0 - std::sqrt(2.0), 1e-9);  // one quad diagonal inside the radius
    EXPECT_NEAR(band.start, band.end - 2.0, 1e-9);
    EXPECT_EQ(fogFactor(band.start - 0.1, band), 0.0);
    EXPECT_EQ(fogFactor(band.end, band), 1.0);
    EXPECT_NEAR(fogFactor(0.5 * (band.start + band.end), band), 0.5, 1e-12);
    EXPECT_EQ(fogFactor(100.0, fogBand(mesh, 8.0, 0.0)), 0.0);  // fog off
}

}  // namespace
}  // namespace foldvr
