// Step 2 mass-spring system: construction, levels (Eq. 2), forces (Eq. 3-5), the solver and the stiffness driver.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <numeric>
#include <optional>
#include <set>
#include <utility>

#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/project/context.h"
#include "foldvr/runtime/errors.h"
#include "mesh_builders.h"
#include "test_support.h"

namespace foldvr {
namespace {

using test::cellMesh;
using test::grid;
using test::lCorridor;

double length(glm::dvec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }
double dot(glm::dvec2 a, glm::dvec2 b) { return a.x * b.x + a.y * b.y; }

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

FoldReport fold(const MassSpringSystem& system, const PhysicalSpace& space, const FoldParameters& params = {}) {
    RecordingContext context;
    return foldNavMesh(system, space, params, context);
}

TEST(MassSpringBuild, GridOfTwoByThreeQuadsHasKnownSizes) {
    const NavMesh mesh = grid(3, 2);
    const MassSpringSystem s = buildMassSpringSystem(mesh);
    // 4 edges between columns + 3 between rows; corner quads hold 1 spring, middle quads 3; degrees 3,3,3,3,2,4,2.
    EXPECT_EQ(s.massCount(), 7u);
    EXPECT_EQ(s.springs.size(), 10u);
    EXPECT_EQ(s.pairs.size(), 20u);
    EXPECT_EQ(s.levels, std::vector<int>(7, 0));
    EXPECT_EQ(s.meshBoundsCentre, glm::dvec2(1.5, 1.0));
    for (size_t i = 0; i < s.massCount(); ++i)
        EXPECT_EQ(s.rest[i], 0.5 * (mesh.vertex(s.edges[i].v0) + mesh.vertex(s.edges[i].v1)));
    std::multiset<double> lengths(s.restLength.begin(), s.restLength.end());
    EXPECT_EQ(lengths.count(1.0), 2u);  // across the two middle quads, between their column edges
    for (double l : s.restLength) EXPECT_TRUE(l == 1.0 || std::abs(l - std::sqrt(0.5)) < 1e-15) << l;
    for (const auto& sp : s.springs) EXPECT_LT(sp[0], sp[1]);
    EXPECT_TRUE(std::is_sorted(s.springs.begin(), s.springs.end()));
}

TEST(MassSpringBuild, CorridorIsAStraightChain) {
    const MassSpringSystem s = buildMassSpringSystem(grid(6, 1));
    EXPECT_EQ(s.massCount(), 5u);
    EXPECT_EQ(s.springs.size(), 4u);
    ASSERT_EQ(s.pairs.size(), 3u);
    for (const auto& p : s.pairs) EXPECT_NEAR(std::abs(p.restAngle), M_PI, 1e-15);
    for (double l : s.restLength) EXPECT_DOUBLE_EQ(l, 1.0);
}

TEST(MassSpringBuild, WideRoomMassesHaveUpToSixSprings) {
    const MassSpringSystem s = buildMassSpringSystem(grid(6, 6));
    EXPECT_EQ(s.massCount(), 60u);  // 5 x 6 edges each way
    // Interior quads (4 x 4) hold 6 springs, edge quads (4 per side) 3, corner quads 1.
    EXPECT_EQ(s.springs.size(), 16u * 6 + 16u * 3 + 4u * 1);
    std::vector<int> degree(s.massCount(), 0);
    for (const auto& sp : s.springs) ++degree[size_t(sp[0])], ++degree[size_t(sp[1])];
    EXPECT_EQ(*std::max_element(degree.begin(), degree.end()), 6);
    size_t pairs = 0;
    for (int d : degree) pairs += size_t(d * (d - 1) / 2);
    EXPECT_EQ(s.pairs.size(), pairs);
}

TEST(MassSpringLevels, FollowEquationTwo) {
    const std::vector<double> S{-3, -1, -0.5, 0.5, 1, 3};  // mu = 0, sigma = sqrt(20.5 / 6) ~ 1.85
    EXPECT_EQ(sensitivityLevels(S), (std::vector<int>{0, 1, 1, 2, 2, 3}));
    EXPECT_EQ(sensitivityLevels({2, 2, 2}), (std::vector<int>{0, 0, 0}));  // all equal: no guidance
    EXPECT_EQ(sensitivityLevels({1, 3}), (std::vector<int>{1, 2}));        // mu +- sigma exactly: the level above
    EXPECT_TRUE(sensitivityLevels({}).empty());
    EXPECT_THROW(sensitivityLevels({1, NAN}), InternalError);
}

TEST(MassSpringForces, BentPairForcesArePerpendicularBalancedAndRestoring) {
    const glm::dvec2 c(0.2, -0.1), a = c + glm::dvec2(-1.0, 0.0);
    const double bend = 0.3;  // radians away from straight
    const glm::dvec2 b = c + 2.0 * glm::dvec2(std::cos(bend), std::sin(bend));
    const double weight = 2.0 * std::pow(2.0, 3.0), scale2 = 1.0 * 2.0;
    const PairForces f = deformationResistance(c, a, b, M_PI, weight, scale2);
    EXPECT_NEAR(std::abs(f.dtheta), bend, 1e-12);
    EXPECT_NEAR(dot(f.onA, a - c), 0.0, 1e-12);
    EXPECT_NEAR(dot(f.onB, b - c), 0.0, 1e-12);
    const glm::dvec2 sum = f.onA + f.onB + f.onCentre;
    EXPECT_NEAR(sum.x, 0.0, 1e-12);
    EXPECT_NEAR(sum.y, 0.0, 1e-12);
    // Magnitude: weight * lengthScale2 * |dtheta| / spring length.
    EXPECT_NEAR(length(f.onA), weight * scale2 * std::abs(f.dtheta) / 1.0, 1e-12);
    EXPECT_NEAR(length(f.onB), weight * scale2 * std::abs(f.dtheta) / 2.0, 1e-12);
    // Moving along the forces turns the angle back toward its rest value.
    const double eps = 1e-4;
    const PairForces g = deformationResistance(c + eps * f.onCentre, a + eps * f.onA, b + eps * f.onB, M_PI, weight, scale2);
    EXPECT_LT(std::abs(g.dtheta), std::abs(f.dtheta));
    // The forces are the negative gradient of the energy (central differences).
    const double h = 1e-6;
    const glm::dvec2 dx(h, 0.0), dz(0.0, h);
    const double fdx = -(deformationResistance(c, a + dx, b, M_PI, weight, scale2).energy -
                         deformationResistance(c, a - dx, b, M_PI, weight, scale2).energy) / (2 * h);
    const double fdz = -(deformationResistance(c, a, b + dz, M_PI, weight, scale2).energy -
                         deformationResistance(c, a, b - dz, M_PI, weight, scale2).energy) / (2 * h);
    EXPECT_NEAR(fdx, f.onA.x, 1e-6);
    EXPECT_NEAR(fdz, f.onB.y, 1e-6);
}

TEST(MassSpringForces, UnbentPairHasNoForce) {
    const PairForces f = deformationResistance({0, 0}, {-1, 0}, {1, 0}, M_PI, 1.0, 1.0);
    EXPECT_EQ(f.dtheta, 0.0);
    EXPECT_EQ(f.onA, glm::dvec2(0.0));
    EXPECT_EQ(f.energy, 0.0);
}

TEST(FoldSolver, CorridorThatFitsStaysUnchanged) {
    const MassSpringSystem s = buildMassSpringSystem(grid(3, 1));
    PhysicalSpace space;
    space.centre = {10.0, -5.0};
    FoldSolver solver(s, space, FoldParameters{}, 1.0);
    EXPECT_TRUE(solver.converged());
    EXPECT_EQ(solver.iterations(), 0u);
    const FoldReport r = fold(s, space);
    EXPECT_TRUE(r.fitted) << r.problem;
    EXPECT_EQ(r.iterations, 0u);
    EXPECT_EQ(r.totalAngleChange, 0.0);
    for (size_t i = 0; i < s.massCount(); ++i) EXPECT_EQ(r.positions[i], s.rest[i] + space.centre - s.meshBoundsCentre);
    for (double ratio : r.springLengthRatio) EXPECT_DOUBLE_EQ(ratio, 1.0);
}

TEST(FoldSolver, LCorridorOfTwelveMetresFitsFourByFour) {
    const MassSpringSystem s = buildMassSpringSystem(lCorridor());
    const PhysicalSpace space;  // 4 m x 4 m at the origin
    FoldSolver solver(s, space, FoldParameters{}, 1.0);
    EXPECT_FALSE(solver.converged());
    while (!solver.finished()) solver.step();
    EXPECT_TRUE(solver.converged()) << solver.problem();
    EXPECT_LT(solver.iterations(), 500u);
    for (const glm::dvec2& p : solver.positions()) EXPECT_TRUE(space.contains(p, -FoldSolver::kInsideMargin));
    EXPECT_LT(solver.maxForce(), FoldParameters{}.tolerance);
}

// The energy is k times that of k = 1 and the minimiser's steps do not depend on k, so the paper's stiffness set has
// nothing to choose from; the damped dynamics, with unit masses, take a path that does depend on k.
TEST(FoldSolver, TheMinimiserGivesTheSameFoldingForEveryStiffness) {
    const MassSpringSystem s = buildMassSpringSystem(lCorridor());
    const PhysicalSpace space;
    const auto run = [&](double k, std::optional<FoldDynamics> dynamics) {
        FoldSolver solver(s, space, FoldParameters{}, k, dynamics);
        while (!solver.finished()) solver.step();
        EXPECT_TRUE(solver.converged()) << solver.problem();
        return solver.positions();
    };
    const auto largestMove = [](const std::vector<glm::dvec2>& a, const std::vector<glm::dvec2>& b) {
        double d = 0.0;
        for (size_t i = 0; i < a.size(); ++i) d = std::max(d, length(a[i] - b[i]));
        return d;
    };
    const std::vector<glm::dvec2> unit = run(1.0, std::nullopt);
    for (double k : {0.5, 2.0, 4.0}) EXPECT_LT(largestMove(run(k, std::nullopt), unit), 1e-9) << "k " << k;
    EXPECT_GT(largestMove(run(0.5, FoldDynamics{}), run(4.0, FoldDynamics{})), 1e-6);
}

// Containment is hard: the minimiser's result has every mass inside P, not within the penalty's centimetre (the
// dynamics stop there).
TEST(FoldSolver, TheMinimiserEndsWithEveryMassInsideP) {
    const MassSpringSystem s = buildMassSpringSystem(grid(8, 8));
    PhysicalSpace space;
    space.rotationDegrees = 20.0;
    FoldSolver solver(s, space, FoldParameters{}, 1.0);
    while (!solver.finished()) solver.step();
    ASSERT_TRUE(solver.converged()) << solver.problem();
    // Zero up to the round-off of P's rotation (a rotated rectangle's own corners are 1e-16 m off it).
    for (const glm::dvec2& p : solver.positions()) EXPECT_LT(space.distanceOutside(p), 1e-12);
}

// A warm start (the tune loop's) from the equilibrium of a fold into a narrower room, moved into the wider one: its
// contained steps never carry a mass more than kInsideMargin out of P along its axes, and it ends at the minimum a
// fold from M into the wider room reaches, every mass inside P.
TEST(FoldSolver, AWarmStartInAWiderRoomReachesTheFoldFromM) {
    const MassSpringSystem s = buildMassSpringSystem(grid(8, 8));
    PhysicalSpace narrow;
    narrow.rotationDegrees = 20.0;
    PhysicalSpace wide = narrow;
    wide.width = 4.4;
    const auto solve = [&](FoldSolver& solver, bool watchContainment) {
        while (!solver.finished()) {
            solver.step();
            if (watchContainment)
                for (const glm::dvec2& p : solver.positions()) {
                    const glm::dvec2 l = wide.toLocal(p);
                    ASSERT_LE(std::abs(l.x), wide.width / 2 + FoldSolver::kInsideMargin + 1e-12);
                    ASSERT_LE(std::abs(l.y), wide.depth / 2 + FoldSolver::kInsideMargin + 1e-12);
                }
        }
        ASSERT_TRUE(solver.converged()) << solver.problem();
    };
    FoldSolver first(s, narrow, FoldParameters{}, 1.0);
    solve(first, false);
    std::vector<glm::dvec2> start = first.equilibriumPositions();
    for (glm::dvec2& p : start) p = wide.fromLocal(narrow.toLocal(p) * glm::dvec2(wide.width / narrow.width, 1.0));
    FoldSolver warm(s, wide, FoldParameters{}, 1.0, std::nullopt, start, first.boundaryGain());
    solve(warm, true);
    FoldSolver cold(s, wide, FoldParameters{}, 1.0);
    solve(cold, false);
    double largestDifference = 0.0;
    for (size_t i = 0; i < s.massCount(); ++i) {
        EXPECT_LT(wide.distanceOutside(warm.positions()[i]), 1e-12);
        largestDifference = std::max(largestDifference, length(warm.positions()[i] - cold.positions()[i]));
    }
    // The two may end at different boundary gains, whose equilibria differ by the penalty's overshoot (< 1 cm).
    EXPECT_LT(largestDifference, FoldSolver::kInsideMargin);
    EXPECT_LT(warm.iterations(), cold.iterations());
    // From its own equilibrium, a warm start has nothing left to do.
    FoldSolver again(s, wide, FoldParameters{}, 1.0, std::nullopt, warm.equilibriumPositions(), warm.boundaryGain());
    EXPECT_TRUE(again.converged());
    EXPECT_EQ(again.iterations(), 0u);
}

TEST(FoldSolver, WideRoomFitsAndStaysInsideP) {
    const MassSpringSystem s = buildMassSpringSystem(grid(6, 6));
    PhysicalSpace space;
    space.rotationDegrees = 30.0;
    const FoldReport r = fold(s, space);
    EXPECT_TRUE(r.fitted) << r.problem;
    for (const glm::dvec2& p : r.positions) EXPECT_TRUE(space.contains(p, -FoldSolver::kInsideMargin));
}

TEST(FoldSolver, HighSensitivityBendsLess) {
    MassSpringSystem s = buildMassSpringSystem(lCorridor());
    FoldParameters params;
    params.sensitivityExponent = 1.0;
    const PhysicalSpace space;
    const FoldReport plain = fold(s, space, params);
    s.levels.assign(s.massCount(), 3);
    const FoldReport guided = fold(s, space, params);
    ASSERT_TRUE(plain.fitted && guided.fitted) << plain.problem << guided.problem;
    EXPECT_LT(mean(guided.pairAngleChange), mean(plain.pairAngleChange));
}

TEST(FoldSolver, HighSensitivityRegionBendsLessThanTheRest) {
    // The same L corridor, with the masses of the long arm's far half at level 3: they bend less than the rest.
    MassSpringSystem s = buildMassSpringSystem(lCorridor());
    for (size_t i = 0; i < s.massCount(); ++i) s.levels[i] = s.rest[i].x < 3.5 ? 3 : 0;
    const FoldReport r = fold(s, PhysicalSpace{});
    ASSERT_TRUE(r.fitted) << r.problem;
    double high = 0, low = 0;
    int nh = 0, nl = 0;
    for (size_t p = 0; p < s.pairs.size(); ++p)
        (s.levels[size_t(s.pairs[p].centre)] == 3 ? (high += r.pairAngleChange[p], ++nh) : (low += r.pairAngleChange[p], ++nl));
    ASSERT_GT(nh, 0);
    ASSERT_GT(nl, 0);
    std::cout << "level 3 mean " << high / nh << " deg, level 0 mean " << low / nl << " deg\n";
    EXPECT_LT(high / nh, low / nl);
}

TEST(FoldDriver, TooSmallSpaceIsReportedNotFitted) {
    const MassSpringSystem s = buildMassSpringSystem(grid(12, 1));
    PhysicalSpace space;
    space.width = space.depth = 0.3;
    const FoldReport r = fold(s, space);
    EXPECT_FALSE(r.fitted);
    EXPECT_NE(r.problem.find("outside P"), std::string::npos) << r.problem;
    EXPECT_NE(r.problem.find("by up to"), std::string::npos) << r.problem;
}

TEST(FoldDriver, IterationLimitEndsTheRun) {
    const MassSpringSystem s = buildMassSpringSystem(lCorridor());
    FoldParameters params;
    params.maxIterations = 3;
    const FoldReport r = fold(s, PhysicalSpace{}, params);
    EXPECT_FALSE(r.fitted);
    EXPECT_LE(r.iterations, 3u);
    EXPECT_NE(r.problem.find("iteration limit"), std::string::npos) << r.problem;
}

TEST(FoldDriver, SameInputsGiveIdenticalResults) {
    MassSpringSystem s = buildMassSpringSystem(grid(6, 6));
    for (size_t i = 0; i < s.massCount(); ++i) s.levels[i] = int(i % 4);
    const FoldReport a = fold(s, PhysicalSpace{}), b = fold(s, PhysicalSpace{});
    EXPECT_EQ(a.positions, b.positions);  // bitwise
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.stiffness, b.stiffness);
    EXPECT_EQ(a.totalAngleChange, b.totalAngleChange);
}

TEST(FoldDriver, CancellationStopsTheFold) {
    const MassSpringSystem s = buildMassSpringSystem(lCorridor());
    RecordingContext context;
    context.requestCancel();
    EXPECT_THROW(foldNavMesh(s, PhysicalSpace{}, FoldParameters{}, context), Cancelled);
}

// One stiffness value (~15 s here) keeps the suite short; the whole default set took 87 s on the shared 2-core box.
TEST(FoldDriver, WarehouseFitsFourByFour) {
    const auto scene = test::sharedScenePath("underworks_warehouse");
    if (scene.empty()) GTEST_SKIP() << "shared scenes absent";
    const NavMesh mesh = NavMesh::load((scene / "navmesh.obj").string());
    const MassSpringSystem s = buildMassSpringSystem(mesh);
    const auto start = std::chrono::steady_clock::now();
    RecordingContext context;
    const FoldReport r = foldNavMesh(s, PhysicalSpace{}, FoldParameters{}, context);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto& d = r.pairAngleChange;
    const auto& l = r.springLengthRatio;
    const double crumpled = double(std::count_if(d.begin(), d.end(), [](double x) { return x > 90.0; })) / double(d.size());
    std::cout << context.infos << "warehouse: " << s.massCount() << " masses, " << s.springs.size() << " springs, "
              << s.pairs.size() << " pairs; " << seconds << " s; fitted " << r.fitted << " k " << r.stiffness << " after "
              << r.iterations << " iterations; angle change mean " << mean(d) << " max "
              << *std::max_element(d.begin(), d.end()) << " deg; crumpled " << 100 * crumpled
              << " %; spring ratio mean " << mean(l) << " min " << *std::min_element(l.begin(), l.end()) << " max "
              << *std::max_element(l.begin(), l.end()) << "\n" << r.problem << "\n";
    EXPECT_TRUE(r.fitted) << r.problem;
    EXPECT_LT(seconds, 120.0);  // a hang guard, not the performance target (see the report of this module)
}

}  // namespace
}  // namespace foldvr
