// Step 2 behaviour the paper describes, on small meshes with known answers (docs/pipeline.md "Step 2").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>

#include <glm/geometric.hpp>

#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/project/context.h"
#include "mesh_builders.h"

using namespace foldvr;

namespace {

FoldParameters defaults() { return FoldParameters{}; }

PhysicalSpace square(double side, glm::dvec2 centre) {
    PhysicalSpace s;
    s.width = s.depth = side;
    s.centre = centre;
    return s;
}

// Sum of |angle change| of the pairs centred on `mass`, and over all other pairs.
std::pair<double, double> angleAtAndElsewhere(const MassSpringSystem& s, const std::vector<double>& change, int mass) {
    double at = 0.0, elsewhere = 0.0;
    for (size_t p = 0; p < s.pairs.size(); ++p) (s.pairs[p].centre == mass ? at : elsewhere) += change[p];
    return {at, elsewhere};
}

}  // namespace

TEST(FoldBehaviour, AStraightCorridorLongerThanTheDiagonalEndsInsidePWithoutCrumpling) {
    // 12 unit quads in a row: 11 masses on a 11 m polyline, P is 3 x 3 m (diagonal 4.24 m).
    const NavMesh mesh = test::grid(12, 1);
    const MassSpringSystem system = buildMassSpringSystem(mesh);
    RecordingContext context;
    const FoldReport report = foldNavMesh(system, square(3.0, {6.0, 0.5}), defaults(), context);
    ASSERT_TRUE(report.fitted) << report.problem;
    const PhysicalSpace p = square(3.0, {6.0, 0.5});
    for (const glm::dvec2& m : report.positions) EXPECT_TRUE(p.contains(m, -FoldSolver::kInsideMargin));
    for (double a : report.pairAngleChange) EXPECT_LE(a, 90.0);
    const auto& r = report.springLengthRatio;
    const double mean = std::accumulate(r.begin(), r.end(), 0.0) / double(r.size());
    std::printf("straight corridor into 3 x 3 m: spring length ratio mean %.3f, min %.3f, max %.3f\n", mean,
                *std::min_element(r.begin(), r.end()), *std::max_element(r.begin(), r.end()));
}

TEST(FoldBehaviour, ASymmetricMeshWithEqualLevelsFoldsSymmetrically) {
    // A U of unit cells, mirror-symmetric about x = 3.5, folded into a 4 x 4 m space centred on that axis: each mass
    // and its mirror image must turn by the same amount.
    std::vector<std::pair<int, int>> cells;
    for (int r = 0; r < 6; ++r) cells.push_back({0, r}), cells.push_back({6, r});
    for (int c = 1; c < 6; ++c) cells.push_back({c, 0});
    const NavMesh mesh = test::cellMesh(cells);
    const MassSpringSystem system = buildMassSpringSystem(mesh);
    RecordingContext context;
    const FoldReport report = foldNavMesh(system, square(4.0, system.meshBoundsCentre), defaults(), context);
    ASSERT_TRUE(report.fitted) << report.problem;
    const int n = int(system.massCount());
    std::vector<double> perMass(static_cast<size_t>(n), 0.0);
    for (size_t p = 0; p < system.pairs.size(); ++p) perMass[size_t(system.pairs[p].centre)] += report.pairAngleChange[p];
    const double largest = *std::max_element(perMass.begin(), perMass.end());
    EXPECT_GT(largest, 1.0) << "the U must bend for the test to mean something";
    for (int i = 0; i < n; ++i) {
        const glm::dvec2 mirror(7.0 - system.rest[size_t(i)].x, system.rest[size_t(i)].y);
        int j = -1;
        for (int k = 0; k < n; ++k)
            if (glm::length(system.rest[size_t(k)] - mirror) < 1e-9) j = k;
        ASSERT_GE(j, 0) << "every mass has a mirror image";
        EXPECT_NEAR(perMass[size_t(i)], perMass[size_t(j)], 1e-3 * largest) << "mass " << i << " and its mirror " << j;
    }
}

TEST(FoldBehaviour, RaisingTheLevelOfOneMassLowersItsAngleChangeAndRaisesItElsewhere) {
    // Fig. 6 in miniature: the same corridor folded twice, the second time with level 3 at one central mass.
    const NavMesh mesh = test::lCorridor();
    MassSpringSystem system = buildMassSpringSystem(mesh);
    const PhysicalSpace space = square(4.0, system.meshBoundsCentre);
    RecordingContext context;
    const FoldReport flat = foldNavMesh(system, space, defaults(), context);
    ASSERT_TRUE(flat.fitted) << flat.problem;
    // The mass that bends most without guidance.
    int chosen = 0;
    double most = -1.0;
    for (int m = 0; m < int(system.massCount()); ++m) {
        const double a = angleAtAndElsewhere(system, flat.pairAngleChange, m).first;
        if (a > most) most = a, chosen = m;
    }
    system.levels.assign(system.massCount(), 0);
    system.levels[size_t(chosen)] = 3;
    FoldParameters p = defaults();
    p.sensitivityExponent = 2.0;  // 2^(3 x 2) = 64 times stiffer there
    const FoldReport guided = foldNavMesh(system, space, p, context);
    ASSERT_TRUE(guided.fitted) << guided.problem;
    const auto [flatAt, flatElsewhere] = angleAtAndElsewhere(system, flat.pairAngleChange, chosen);
    const auto [guidedAt, guidedElsewhere] = angleAtAndElsewhere(system, guided.pairAngleChange, chosen);
    EXPECT_LT(guidedAt, 0.5 * flatAt) << "at the sensitive mass";
    EXPECT_GT(guidedElsewhere, flatElsewhere) << "the bending moves elsewhere";
}
