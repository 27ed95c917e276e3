// validateNavMesh: each file under tests/data/navmesh/invalid breaks exactly one rule (two where geometry forces
// it), every file under valid/ passes, and so do the real scene meshes.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <random>
#include <set>
#include <string>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/runtime/errors.h"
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

NavMeshReport validateFile(const std::string& relative, const NavMeshLimits& limits = {}) {
    return validateNavMesh(readObj(test::dataPath("navmesh/" + relative).string()), limits);
}

void expectProblems(const std::string& relative, const std::set<P>& expected, const NavMeshLimits& limits = {}) {
    const NavMeshReport report = validateFile(relative, limits);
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
        EXPECT_NO_THROW(NavMesh::load((folder / "navmesh.obj").string())) << scene;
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
// Pinch vertices occur in real rasterised floor plans, so they are only a problem when asked for.
TEST(NavMeshValidate, NonManifoldVertex) {
    NavMeshLimits strict;
    strict.allowPinchVertices = false;
    expectProblems("invalid/bowtie_vertex.obj", {P::NonManifoldVertex}, strict);
    EXPECT_TRUE(validateFile("invalid/bowtie_vertex.obj").ok());
}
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

    NavMeshLimits strict;
    strict.allowPinchVertices = false;
    const NavMeshReport bowtie = validateFile("invalid/bowtie_vertex.obj", strict);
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

TEST(NavMeshValidate, AbsurdlyLargeCoordinateCountsAsNonFinite) {
    // Areas and centroids of such quads overflow to infinity, so they are refused with the non-finite ones.
    RawPolygonMesh mesh = unitCells(1, 1);
    mesh.vertices[3].z = -1e300;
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

TEST(NavMeshValidate, RandomGarbageNeverCrashes) {
    // Random indices (some out of range), random face sizes, NaN and huge coordinates: validation must answer,
    // and whatever it accepts must build and answer queries.
    std::mt19937 random(12345);
    const auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(random); };
    const double specials[] = {NAN, INFINITY, -INFINITY, 1e308, -1e308, 5e8, 1e-300};
    int accepted = 0;
    for (int round = 0; round < 3000; ++round) {
        // A 2 x 2 grid of cells, some of its cells as faces, and random extras.
        RawPolygonMesh mesh = unitCells(2, 2);
        std::vector<std::vector<int>> cells = mesh.faces;
        mesh.faces.clear();
        for (int v = 0; v < uniform(0, 4); ++v) mesh.vertices.emplace_back(uniform(0, 2), 0, uniform(0, 2));
        for (glm::dvec3& p : mesh.vertices) {
            if (uniform(0, 60) == 0) p.y = 1.0;
            if (uniform(0, 60) == 0) p[uniform(0, 2)] = specials[uniform(0, 6)];
        }
        const int vertices = int(mesh.vertices.size());
        for (int f = uniform(0, 4); f > 0; --f) {
            if (uniform(0, 2) > 0) {
                mesh.faces.push_back(cells[size_t(uniform(0, 3))]);
                continue;
            }
            std::vector<int> face(size_t(uniform(0, 5) == 0 ? uniform(0, 6) : 4));
            for (int& v : face) v = uniform(0, 20) == 0 ? uniform(-3, vertices + 3) : uniform(0, vertices - 1);
            mesh.faces.push_back(face);
        }
        NavMeshReport report;
        ASSERT_NO_THROW(report = validateNavMesh(mesh));
        if (!report.ok()) {
            EXPECT_THROW(NavMesh::fromRaw(mesh, "random.obj"), InputError);
            continue;
        }
        ++accepted;
        const NavMesh navMesh = NavMesh::fromRaw(mesh, "random.obj");
        for (int f = 0; f < int(navMesh.faceCount()); ++f) EXPECT_EQ(navMesh.locate(navMesh.faceCentroid(f)), f);
        navMesh.interiorEdges();
        navMesh.boundaryVertices();
    }
    EXPECT_GT(accepted, 100);
}

TEST(NavMeshObj, RandomTextNeverCrashes) {
    std::mt19937 random(777);
    const std::string alphabet = "vf 0123456789-+./#\nnaie\t";
    for (int round = 0; round < 500; ++round) {
        std::string text;
        const int length = std::uniform_int_distribution<int>(0, 200)(random);
        for (int i = 0; i < length; ++i) text += alphabet[std::uniform_int_distribution<size_t>(0, alphabet.size() - 1)(random)];
        try {
            validateNavMesh(parseObj(text, "random.obj"));
        } catch (const InputError& error) {
            EXPECT_NE(std::string(error.what()).find("random.obj: line "), std::string::npos) << error.what();
        }
    }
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
