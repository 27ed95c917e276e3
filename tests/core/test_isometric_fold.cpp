// The isometric baseline: untouched when M fits, locally injective, monotone energy, a documented stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "foldvr/core/fold/isometric_fold.h"
#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/metrics/distortion_metrics.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/physical_space.h"
#include "mesh_builders.h"
#include "test_support.h"

namespace foldvr {
namespace {

// Signed area of each triangle of the 0-2 split, image over rest: positive means not flipped.
double smallestAreaRatio(const NavMesh& mesh, const std::vector<glm::dvec2>& x) {
    const auto cross = [](glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; };
    double smallest = INFINITY;
    for (size_t f = 0; f < mesh.faceCount(); ++f) {
        const auto q = mesh.faceVertices(int(f));
        for (const auto& t : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
            const auto area = [&](const auto& p) { return cross(p(t[1]) - p(t[0]), p(t[2]) - p(t[0])); };
            const double rest = area([&](int v) { return mesh.vertex(v); });
            const double image = area([&](int v) { return x[size_t(v)]; });
            smallest = std::min(smallest, image / rest);
        }
    }
    return smallest;
}

PhysicalSpace spaceAround(const NavMesh& mesh, double width, double depth) {
    glm::dvec2 lo, hi;
    mesh.bounds(lo, hi);
    PhysicalSpace p;
    p.width = width;
    p.depth = depth;
    p.centre = 0.5 * (lo + hi);
    return p;
}

TEST(IsometricFold, MeshThatFitsIsUntouchedAtTheMinimumOfFourPerTriangle) {
    const NavMesh mesh = test::grid(3, 2);  // 3 m x 2 m inside an 8 m x 8 m room, far from its walls
    RecordingContext context;
    const IsometricFoldResult r = foldIsometric(mesh, spaceAround(mesh, 8, 8), {}, {}, context);
    EXPECT_TRUE(r.converged) << r.problem;
    EXPECT_EQ(r.iterations, 0u);
    EXPECT_DOUBLE_EQ(r.distortionPerArea, 4.0);
    for (size_t v = 0; v < mesh.vertexCount(); ++v) EXPECT_EQ(r.vertices[v], mesh.vertex(int(v))) << "vertex " << v;
}

TEST(IsometricFold, CorridorLongerThanTheRoomEndsInsideWithMonotoneEnergyAndNoFlip) {
    const NavMesh mesh = test::lCorridor();  // 7 m x 6 m, into 3 m x 3 m
    const PhysicalSpace space = spaceAround(mesh, 3, 3);
    RecordingContext context;
    IsometricFoldOptions options;
    const IsometricFoldResult r = foldIsometric(mesh, space, {}, options, context);
    ASSERT_TRUE(r.converged) << r.problem;
    EXPECT_GT(r.iterations, 0u);
    for (const glm::dvec2& p : r.vertices) EXPECT_TRUE(space.contains(p)) << p.x << ", " << p.y;
    for (size_t i = 1; i < r.energyHistory.size(); ++i) EXPECT_LE(r.energyHistory[i], r.energyHistory[i - 1]) << "step " << i;
    // The documented stop: the next Newton step would lower the energy by under tolerance x energy; a 1000x looser
    // tolerance stops no later and no lower.
    EXPECT_LE(r.predictedDecrease, options.tolerance * r.energyHistory.back());
    IsometricFoldOptions loose = options;
    loose.tolerance = options.tolerance * 1000;
    const IsometricFoldResult early = foldIsometric(mesh, space, {}, loose, context);
    ASSERT_TRUE(early.converged);
    EXPECT_LE(early.iterations, r.iterations);
    EXPECT_GE(early.energyHistory.back(), r.energyHistory.back());
    EXPECT_LE(early.predictedDecrease, loose.tolerance * early.energyHistory.back());
    EXPECT_GT(smallestAreaRatio(mesh, r.vertices), 0.0);
    EXPECT_GT(r.distortionPerArea, 4.0);  // it had to shrink
}

TEST(IsometricFold, RotatedRoomHoldsTheMeshToo) {
    const NavMesh mesh = test::grid(6, 2);
    PhysicalSpace space = spaceAround(mesh, 3, 2.5);
    space.rotationDegrees = 30.0;
    RecordingContext context;
    const IsometricFoldResult r = foldIsometric(mesh, space, {}, {}, context);
    ASSERT_TRUE(r.converged) << r.problem;
    for (const glm::dvec2& p : r.vertices) EXPECT_TRUE(space.contains(p));
    EXPECT_GT(smallestAreaRatio(mesh, r.vertices), 0.0);
}

TEST(IsometricFold, HeavierWeightKeepsThoseQuadsCloserToIsometric) {
    // A 1 x 8 corridor into a 3 m room: with the first half weighted 8x, its quads keep more of their size.
    const NavMesh mesh = test::grid(8, 1);
    const PhysicalSpace space = spaceAround(mesh, 3, 3);
    RecordingContext context;
    const IsometricFoldResult plain = foldIsometric(mesh, space, {}, {}, context);
    std::vector<double> weight(2 * mesh.faceCount(), 1.0);
    std::vector<int> heavy;
    for (size_t f = 0; f < mesh.faceCount(); ++f)
        if (mesh.faceCentroid(int(f)).x < 4.0) weight[2 * f] = weight[2 * f + 1] = 8.0, heavy.push_back(int(f));
    const IsometricFoldResult weighted = foldIsometric(mesh, space, weight, {}, context);
    ASSERT_TRUE(plain.converged && weighted.converged);
    const auto heavyDistortion = [&](const std::vector<glm::dvec2>& x) {
        double sum = 0.0;
        for (int f : heavy) {
            const auto q = mesh.faceVertices(f);
            const auto p3 = [&](int v, bool folded) {
                const glm::dvec2 p = folded ? x[size_t(v)] : mesh.vertex(v);
                return glm::dvec3(p.x, 0.0, p.y);
            };
            sum += sorkineDistortion(p3(q[0], false), p3(q[1], false), p3(q[2], false), p3(q[0], true), p3(q[1], true), p3(q[2], true));
        }
        return sum / double(heavy.size());
    };
    EXPECT_LT(heavyDistortion(weighted.vertices), heavyDistortion(plain.vertices));
}

// A corridor 2 quads wide and 24 long (0.5 m quads: 12 m x 1 m) into a 3 m room has to bend and shrink somewhere;
// with the walking term along its length, its middle line keeps more of its length than with SAM's energy alone.
TEST(IsometricFold, TheWalkingTermKeepsTheMiddleLinesSegmentsNearerTheirLength) {
    const NavMesh mesh = test::grid(24, 2, 0.5);
    const PhysicalSpace space = spaceAround(mesh, 3, 3);
    RecordingContext context;
    IsometricFoldOptions walking;
    walking.walkingWeight = 2.0;
    walking.walkingDirection.assign(2 * mesh.faceCount(), glm::dvec2(1.0, 0.0));
    const IsometricFoldResult plain = foldIsometric(mesh, space, {}, {}, context);
    const IsometricFoldResult kept = foldIsometric(mesh, space, {}, walking, context);
    ASSERT_TRUE(plain.converged && kept.converged);
    EXPECT_GT(smallestAreaRatio(mesh, kept.vertices), 0.0);
    // The middle line: the vertices at z = 0.5 (the row between the two rows of quads), in x order.
    std::vector<int> middle;
    for (size_t v = 0; v < mesh.vertexCount(); ++v)
        if (std::abs(mesh.vertex(int(v)).y - 0.5) < 1e-9) middle.push_back(int(v));
    std::sort(middle.begin(), middle.end(), [&](int a, int b) { return mesh.vertex(a).x < mesh.vertex(b).x; });
    ASSERT_EQ(middle.size(), 25u);
    // Per 0.5 m segment of the middle line: how far its folded length is from its own (stretch and shrink do not
    // cancel), the mean and the worst.
    const auto deviation = [&](const std::vector<glm::dvec2>& x, bool worst) {
        double sum = 0.0, most = 0.0;
        for (size_t i = 0; i + 1 < middle.size(); ++i) {
            const double d = std::abs(glm::length(x[size_t(middle[i + 1])] - x[size_t(middle[i])]) / 0.5 - 1.0);
            sum += d;
            most = std::max(most, d);
        }
        return worst ? most : sum / double(middle.size() - 1);
    };
    EXPECT_LT(deviation(kept.vertices, false), deviation(plain.vertices, false))
        << deviation(plain.vertices, false) << " -> " << deviation(kept.vertices, false);
    EXPECT_LT(deviation(kept.vertices, true), deviation(plain.vertices, true))
        << deviation(plain.vertices, true) << " -> " << deviation(kept.vertices, true);
}

// The corridor of the test above folded with the walking term along its length, with the spring pairs of its
// mass-spring system (for the pair limit and the bending term).
struct WalkingCorridor {
    NavMesh mesh = test::grid(24, 2, 0.5);
    PhysicalSpace space = spaceAround(mesh, 3, 3);
    MassSpringSystem system = buildMassSpringSystem(mesh);
    IsometricFoldOptions options;
    WalkingCorridor() {
        options.walkingWeight = 2.0;
        options.walkingDirection.assign(2 * mesh.faceCount(), glm::dvec2(1.0, 0.0));
        options.anglePairs = anglePairsOf(system);
    }
    // Every spring pair's angle change (radians, absolute) at M' = x, as the fold's metrics measure it.
    std::vector<double> pairChanges(const std::vector<glm::dvec2>& x) const {
        std::vector<glm::dvec2> masses;
        for (const InteriorEdge& e : system.edges) masses.push_back(0.5 * (x[size_t(e.v0)] + x[size_t(e.v1)]));
        std::vector<double> changes = pairAngleChanges(system, masses);
        for (double& c : changes) c *= M_PI / 180.0;
        return changes;
    }
};

// Whatever the worst spring pair's angle change of the unlimited folding, a limit below it holds for every pair (the
// barrier is infinite at the limit), and the folding stays unflipped.
TEST(IsometricFold, ThePairLimitKeepsEverySpringPairsAngleChangeUnderIt) {
    WalkingCorridor corridor;
    IsometricFoldOptions& options = corridor.options;
    RecordingContext context;
    const auto worstChange = [&](const std::vector<glm::dvec2>& x) {
        const std::vector<double> changes = corridor.pairChanges(x);
        return *std::max_element(changes.begin(), changes.end());
    };
    const IsometricFoldResult free = foldIsometric(corridor.mesh, corridor.space, {}, options, context);
    ASSERT_TRUE(free.converged) << free.problem;
    const double unlimited = worstChange(free.vertices);
    ASSERT_GT(unlimited, 0.2) << "the corridor must bend for the limit to mean something";
    options.maxAngleChange = 0.75 * unlimited;
    const IsometricFoldResult limited = foldIsometric(corridor.mesh, corridor.space, {}, options, context);
    ASSERT_TRUE(limited.converged) << limited.problem;
    EXPECT_LT(worstChange(limited.vertices), options.maxAngleChange);
    EXPECT_GT(smallestAreaRatio(corridor.mesh, limited.vertices), 0.0);
    for (const glm::dvec2& p : limited.vertices) EXPECT_TRUE(corridor.space.contains(p, 0.0));
}

// Bending resistance weighted per pair (the paper's Eq. 5 in this folding): where the factor is high, the corridor
// bends less than the same folding without the term; the pairs' angle change over that half falls.
TEST(IsometricFold, BendingResistanceBendsLessWhereItsFactorIsHigh) {
    WalkingCorridor corridor;
    IsometricFoldOptions& options = corridor.options;
    RecordingContext context;
    std::vector<bool> sensitive;  // the pairs centred on the corridor's first half
    for (const MassSpringSystem::SpringPair& pair : corridor.system.pairs) {
        sensitive.push_back(corridor.system.rest[size_t(pair.centre)].x < 6.0);
        options.pairBendingFactor.push_back(sensitive.back() ? 8.0 : 1.0);
    }
    const auto meanChange = [&](const std::vector<glm::dvec2>& x) {
        const std::vector<double> changes = corridor.pairChanges(x);
        double sum = 0.0;
        size_t n = 0;
        for (size_t i = 0; i < changes.size(); ++i)
            if (sensitive[i]) sum += changes[i], ++n;
        return sum / double(n);
    };
    const IsometricFoldResult free = foldIsometric(corridor.mesh, corridor.space, {}, options, context);
    options.bendingWeight = 0.3;
    const IsometricFoldResult resisting = foldIsometric(corridor.mesh, corridor.space, {}, options, context);
    ASSERT_TRUE(free.converged && resisting.converged) << free.problem << resisting.problem;
    ASSERT_GT(meanChange(free.vertices), 0.02) << "the corridor must bend over its first half";
    EXPECT_LT(meanChange(resisting.vertices), meanChange(free.vertices))
        << meanChange(free.vertices) << " -> " << meanChange(resisting.vertices);
    EXPECT_GT(smallestAreaRatio(corridor.mesh, resisting.vertices), 0.0);
}

// The crease term (docs/method.md "Creases"): pairs turned beyond the crease angle cost their excess squared, so
// the sharpest turns of the same corridor spread out: less excess in all, a smaller worst turn, nothing flipped.
TEST(IsometricFold, CreaseTermSpreadsTheSharpestTurns) {
    WalkingCorridor corridor;
    IsometricFoldOptions& options = corridor.options;
    RecordingContext context;
    const IsometricFoldResult free = foldIsometric(corridor.mesh, corridor.space, {}, options, context);
    ASSERT_TRUE(free.converged) << free.problem;
    const std::vector<double> freeChanges = corridor.pairChanges(free.vertices);
    const double worst = *std::max_element(freeChanges.begin(), freeChanges.end());
    ASSERT_GT(worst, 0.2) << "the corridor must bend for creases to mean something";
    options.creaseAngle = 0.5 * worst;
    options.creaseWeight = 4.0;
    const auto excess = [&](const std::vector<double>& changes) {
        double sum = 0.0;
        for (const double c : changes) sum += std::pow(std::max(0.0, c - options.creaseAngle), 2.0);
        return sum;
    };
    const IsometricFoldResult spread = foldIsometric(corridor.mesh, corridor.space, {}, options, context);
    ASSERT_TRUE(spread.converged) << spread.problem;
    const std::vector<double> spreadChanges = corridor.pairChanges(spread.vertices);
    EXPECT_LT(excess(spreadChanges), 0.5 * excess(freeChanges)) << excess(freeChanges) << " -> " << excess(spreadChanges);
    EXPECT_LT(*std::max_element(spreadChanges.begin(), spreadChanges.end()), worst);
    EXPECT_GT(smallestAreaRatio(corridor.mesh, spread.vertices), 0.0);
    for (const glm::dvec2& p : spread.vertices) EXPECT_TRUE(corridor.space.contains(p, 0.0));
}

TEST(IsometricFold, FeatureWeightsFollowTheHighestLevelOnEachQuad) {
    const NavMesh mesh = test::grid(3, 1);  // quads 0, 1, 2 in a row; two interior edges
    const std::vector<InteriorEdge> edges = mesh.interiorEdges();
    ASSERT_EQ(edges.size(), 2u);
    std::vector<int> levels(2, 0);
    levels[0] = 3;  // the edge between two of the quads
    const std::vector<double> w = featureTriangleWeights(mesh, levels, 1.0);
    ASSERT_EQ(w.size(), 6u);
    for (size_t f = 0; f < 3; ++f) {
        const bool touches = edges[0].face0 == int(f) || edges[0].face1 == int(f);
        EXPECT_DOUBLE_EQ(w[2 * f], touches ? 8.0 : 1.0) << "quad " << f;
        EXPECT_DOUBLE_EQ(w[2 * f + 1], w[2 * f]);
    }
}

// Every shared navigation mesh (1,300-1,700 quads) into 4 m x 4 m: no triangle flips or degenerates.
TEST(IsometricFold, SharedScenesFoldWithoutAFlippedTriangle) {
    for (const char* name : {"underworks_warehouse", "underworks_gallery", "spirit3_gallery", "spirit3_corridors"}) {
        const auto path = test::sharedScenePath(name) / "navmesh.obj";
        if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared scenes not present: " << path;
        const NavMesh mesh = NavMesh::load(path.string());
        const PhysicalSpace space = spaceAround(mesh, 4, 4);
        RecordingContext context;
        const IsometricFoldResult r = foldIsometric(mesh, space, {}, {}, context);
        EXPECT_TRUE(r.converged) << name << ": " << r.problem;
        EXPECT_GT(smallestAreaRatio(mesh, r.vertices), 0.0) << name;
        for (const glm::dvec2& p : r.vertices) ASSERT_TRUE(space.contains(p)) << name;
        std::printf("  %s: %zu iterations, energy per area %.3f (4 = isometric)\n", name, r.iterations, r.distortionPerArea);
    }
}

}  // namespace
}  // namespace foldvr
