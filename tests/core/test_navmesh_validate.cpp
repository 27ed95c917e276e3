// validateNavMesh: each file under tests/data/navmesh/invalid breaks exactly one rule (two where geometry forces
// it), every file under valid/ passes, and so do the real scene meshes.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <set>
#include <string>

#include "foldvr/navmesh.h"
#include "test_support.h"

namespace foldvr {
namespace {

using P = NavMeshProblem;

std::set<P> problemsOf(const NavMeshReport& report) {
    std::set<P> problems;
    for (const NavMeshIssue& issue : report.issues) problems.insert(issue.problem);
    return problems;
}

std::string describe(const NavMeshReport& report) {
    std::string text;
    for (const NavMeshIssue& issue : report.issues) text += std::string("  [") + toString(issue.problem) + "] " + issue.message + "\n";
    return text;
}

NavMeshReport validateFile(const std::string& relative) {
    return validateNavMesh(readObj(test::dataPath("navmesh/" + relative).string()));
}

void expectProblems(const std::string& relative, const std::set<P>& expected) {
    const NavMeshReport report = validateFile(relative);
    EXPECT_EQ(problemsOf(report), expected) << relative << ":\n" << describe(report);
    for (const NavMeshIssue& issue : report.issues) EXPECT_EQ(issue.message.find('\n'), std::string::npos);
}

RawPolygonMesh unitCells(int columns, int rows) {
    RawPolygonMesh mesh;
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i <= columns; ++i) mesh.vertices.emplace_back(i, 0.0, j);
    const auto at = [&](int i, int j) { return j * (columns + 1) + i; };
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) mesh.faces.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
    return mesh;
}

TEST(NavMeshValidate, ValidGroupReportsOk) {
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(test::dataPath("navmesh/valid"))) {
        if (entry.path().extension() != ".obj") continue;
        ++files;
        const NavMeshReport report = validateNavMesh(readObj(entry.path().string()));
        EXPECT_TRUE(report.ok()) << entry.path() << ":\n" << describe(report);
        EXPECT_EQ(report.summary(), "ok");
    }
    EXPECT_GE(files, 4);
}

TEST(NavMeshValidate, SharedScenesAreValidAndCounterClockwise) {
    for (const char* scene : {"underworks_warehouse", "underworks_gallery", "spirit3_corridors", "spirit3_gallery"}) {
        const auto folder = test::sharedScenePath(scene);
        if (folder.empty()) GTEST_SKIP() << "shared scenes absent";
        const NavMeshReport report = validateNavMesh(readObj((folder / "navmesh.obj").string()));
        EXPECT_TRUE(report.ok()) << scene << ":\n" << describe(report);
    }
}

TEST(NavMeshValidate, Empty) {
    EXPECT_EQ(problemsOf(validateNavMesh(parseObj("# nothing\nv 0 0 0\n", "empty.obj"))), std::set<P>{P::Empty});
}

TEST(NavMeshValidate, NotQuad) { expectProblems("invalid/triangle.obj", {P::NotQuad}); }
TEST(NavMeshValidate, WrongOrientation) { expectProblems("invalid/clockwise.obj", {P::WrongOrientation}); }
TEST(NavMeshValidate, NonConvex) { expectProblems("invalid/nonconvex.obj", {P::NonConvex}); }
TEST(NavMeshValidate, Degenerate) { expectProblems("invalid/degenerate.obj", {P::Degenerate}); }
TEST(NavMeshValidate, Overlap) { expectProblems("invalid/overlap.obj", {P::Overlap}); }
TEST(NavMeshValidate, NonManifoldVertex) { expectProblems("invalid/bowtie_vertex.obj", {P::NonManifoldVertex}); }
TEST(NavMeshValidate, Disconnected) { expectProblems("invalid/disconnected.obj", {P::Disconnected}); }
TEST(NavMeshValidate, NotFlat) { expectProblems("invalid/not_flat.obj", {P::NotFlat}); }
TEST(NavMeshValidate, NonFinite) { expectProblems("invalid/nan.obj", {P::NonFinite}); }
TEST(NavMeshValidate, BadIndex) { expectProblems("invalid/bad_index.obj", {P::BadIndex}); }

// In a flat mesh two non-degenerate faces can only share an edge in the same direction if one of them is
// clockwise (otherwise they would lie on the same side and overlap), so the two problems come together.
TEST(NavMeshValidate, InconsistentOrientation) {
    expectProblems("invalid/inconsistent.obj", {P::InconsistentOrientation, P::WrongOrientation});
}

// A third face on an edge lies on the same side as one of the other two, so it overlaps that one.
TEST(NavMeshValidate, NonManifoldEdge) { expectProblems("invalid/nonmanifold_edge.obj", {P::NonManifoldEdge, P::Overlap}); }

TEST(NavMeshValidate, MessagesUseOneBasedNumbers) {
    const NavMeshReport nonConvex = validateFile("invalid/nonconvex.obj");
    ASSERT_EQ(nonConvex.issues.size(), 1u);
    EXPECT_EQ(nonConvex.issues[0].message, "face 2 is not convex");
    EXPECT_EQ(nonConvex.issues[0].face, 1);
    EXPECT_EQ(nonConvex.summary(), "face 2 is not convex");

    const NavMeshReport overlap = validateFile("invalid/overlap.obj");
    ASSERT_EQ(overlap.issues.size(), 1u);
    EXPECT_EQ(overlap.issues[0].message, "faces 1 and 4 overlap in the top view");
    EXPECT_EQ(overlap.issues[0].face, 0);
    EXPECT_EQ(overlap.issues[0].otherFace, 3);

    const NavMeshReport bowtie = validateFile("invalid/bowtie_vertex.obj");
    ASSERT_EQ(bowtie.issues.size(), 1u);
    EXPECT_EQ(bowtie.issues[0].vertex, 2);  // (1, 1) is the third vertex of the file
    EXPECT_NE(bowtie.issues[0].message.find("vertex 3"), std::string::npos) << bowtie.issues[0].message;
}

TEST(NavMeshValidate, BadIndexCoversRepeatsAndNegativeIndices) {
    RawPolygonMesh mesh = unitCells(2, 1);
    mesh.faces[1] = {1, 4, 4, 2};
    EXPECT_EQ(problemsOf(validateNavMesh(mesh)), (std::set<P>{P::BadIndex}));
    mesh.faces[1] = {1, 4, 5, -1};
    EXPECT_EQ(problemsOf(validateNavMesh(mesh)), (std::set<P>{P::BadIndex}));
}

TEST(NavMeshValidate, PentagonIsNotQuad) {
    RawPolygonMesh mesh = unitCells(1, 1);
    mesh.vertices.emplace_back(0.5, 0.0, -0.5);
    mesh.faces[0] = {0, 1, 3, 2, 4};  // still counter-clockwise and convex
    const NavMeshReport report = validateNavMesh(mesh);
    EXPECT_EQ(problemsOf(report), std::set<P>{P::NotQuad}) << describe(report);
}

TEST(NavMeshValidate, ZeroAreaQuadIsDegenerate) {
    RawPolygonMesh mesh;
    mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};  // all on one line
    mesh.faces = {{0, 1, 2, 3}};
    EXPECT_EQ(problemsOf(validateNavMesh(mesh)), std::set<P>{P::Degenerate});
}

TEST(NavMeshValidate, CollinearCornerIsNotStrictlyConvex) {
    RawPolygonMesh mesh;
    mesh.vertices = {{0, 0, 0}, {0, 0, 1}, {0.5, 0, 1}, {1, 0, 1}};  // the corner at (0.5, 1) is straight
    mesh.faces = {{0, 1, 2, 3}};
    EXPECT_EQ(problemsOf(validateNavMesh(mesh)), std::set<P>{P::NonConvex});
}

TEST(NavMeshValidate, InfiniteCoordinateIsNonFinite) {
    RawPolygonMesh mesh = unitCells(1, 1);
    mesh.vertices[3].x = std::numeric_limits<double>::infinity();
    EXPECT_EQ(problemsOf(validateNavMesh(mesh)), std::set<P>{P::NonFinite});
}

TEST(NavMeshValidate, FlatnessToleranceIsHonoured) {
    RawPolygonMesh mesh = unitCells(2, 2);
    mesh.vertices[4].y = 0.005;
    EXPECT_TRUE(validateNavMesh(mesh).ok());
    mesh.vertices[4].y = 0.02;
    EXPECT_EQ(problemsOf(validateNavMesh(mesh)), std::set<P>{P::NotFlat});
    NavMeshLimits loose;
    loose.flatnessTolerance = 0.05;
    EXPECT_TRUE(validateNavMesh(mesh, loose).ok());
}

TEST(NavMeshValidate, TouchingFacesDoNotOverlap) {
    // Two cells with separate vertices meeting along half an edge (a T-junction): they touch, they do not overlap.
    RawPolygonMesh mesh;
    mesh.vertices = {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}, {1, 0, 0.5}, {1, 0, 1.5}, {2, 0, 1.5}, {2, 0, 0.5}};
    mesh.faces = {{0, 1, 2, 3}, {4, 5, 6, 7}};
    const NavMeshReport report = validateNavMesh(mesh);
    EXPECT_EQ(problemsOf(report), std::set<P>{P::Disconnected}) << describe(report);
}

TEST(NavMeshValidate, NearlyTouchingFacesOverlapExactly) {
    // The second cell reaches 1e-15 m into the first: exact predicates see it.
    RawPolygonMesh mesh;
    const double x = 1.0 - 1e-15;
    mesh.vertices = {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}, {x, 0, 0.25}, {x, 0, 0.75}, {2, 0, 0.75}, {2, 0, 0.25}};
    mesh.faces = {{0, 1, 2, 3}, {4, 5, 6, 7}};
    EXPECT_TRUE(validateNavMesh(mesh).has(P::Overlap));
}

TEST(NavMeshValidate, IssuesPerProblemAreCapped) {
    // 2000 separate cells: 1999 disconnected pieces, but the report stays small.
    RawPolygonMesh mesh;
    for (int i = 0; i < 2000; ++i) {
        const int v = int(mesh.vertices.size());
        const double x = 2.0 * i;
        mesh.vertices.insert(mesh.vertices.end(), {{x, 0, 0}, {x, 0, 1}, {x + 1, 0, 1}, {x + 1, 0, 0}});
        mesh.faces.push_back({v, v + 1, v + 2, v + 3});
    }
    const NavMeshReport report = validateNavMesh(mesh);
    EXPECT_EQ(problemsOf(report), std::set<P>{P::Disconnected});
    EXPECT_LE(report.issues.size(), 101u);
    EXPECT_NE(report.summary().find("more problems"), std::string::npos);
}

TEST(NavMeshValidate, ManyIdenticalFacesStopTheOverlapSearch) {
    // Every pair overlaps: without a stop this would be 50 million pairs.
    RawPolygonMesh mesh = unitCells(1, 1);
    for (int i = 0; i < 10000; ++i) mesh.faces.push_back(mesh.faces[0]);
    const NavMeshReport report = validateNavMesh(mesh);
    EXPECT_TRUE(report.has(P::Overlap));
    EXPECT_LE(report.issues.size(), 1000u);
}

TEST(NavMeshReport, SummaryCountsTheRest) {
    NavMeshReport report;
    EXPECT_EQ(report.summary(), "ok");
    report.issues.push_back({P::NonConvex, 0, -1, -1, "face 1 is not convex"});
    EXPECT_EQ(report.summary(), "face 1 is not convex");
    report.issues.push_back({P::Overlap, 0, 1, -1, "faces 1 and 2 overlap in the top view"});
    report.issues.push_back({P::Overlap, 0, 2, -1, "faces 1 and 3 overlap in the top view"});
    EXPECT_EQ(report.summary(), "face 1 is not convex (and 2 more problems)");
    EXPECT_TRUE(report.has(P::Overlap));
    EXPECT_FALSE(report.has(P::Empty));
}

}  // namespace
}  // namespace foldvr
