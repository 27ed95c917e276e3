// NavMesh and its OBJ files: round trips, parse errors, topology queries, point location and areas.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/runtime/errors.h"
#include "test_support.h"

namespace foldvr {
namespace {

std::string dataFile(const std::string& relative) { return test::dataPath("navmesh/" + relative).string(); }

NavMesh loadData(const std::string& relative) { return NavMesh::load(dataFile(relative)); }

void expectSameMesh(const RawPolygonMesh& a, const RawPolygonMesh& b) {
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (size_t v = 0; v < a.vertices.size(); ++v) {
        // Bitwise equality (also for -0.0): the text must round-trip every double.
        EXPECT_EQ(std::signbit(a.vertices[v].x), std::signbit(b.vertices[v].x)) << v;
        EXPECT_EQ(a.vertices[v], b.vertices[v]) << "vertex " << v;
    }
    EXPECT_EQ(a.faces, b.faces);
}

// A cell's edge from corner k to corner k+1, as the file lists it.
bool traverses(const NavMesh& mesh, int face, int from, int to) {
    const std::array<int, 4> vs = mesh.faceVertices(face);
    for (int k = 0; k < 4; ++k)
        if (vs[k] == from && vs[(k + 1) % 4] == to) return true;
    return false;
}

TEST(NavMeshObj, RoundTripKeepsOrderAndValuesExactly) {
    RawPolygonMesh mesh;
    mesh.vertices = {{0.1, -7.5, 1e-17}, {-0.0, 123456.789012345678, 2.0 / 3.0}, {1e300, 5e-324, -3.25}, {4, 0, 4}};
    mesh.faces = {{3, 0, 2, 1}, {1, 2, 0}, {0, 1, 2, 3}};  // not a valid navigation mesh: the file layer keeps anything
    const auto path = (test::scratchDir() / "round_trip.obj").string();
    writeObj(path, mesh);
    expectSameMesh(readObj(path), mesh);
}

TEST(NavMeshObj, RoundTripOfARealFile) {
    const RawPolygonMesh original = readObj(dataFile("valid/L_shape.obj"));
    const auto path = (test::scratchDir() / "L_shape.obj").string();
    writeObj(path, original);
    expectSameMesh(readObj(path), original);
    const std::string text = test::readFile(path);
    EXPECT_EQ(text.rfind("# ", 0), 0u);  // a comment header first
    EXPECT_NE(text.find("\nf 1 2 3 4\n"), std::string::npos);
}

TEST(NavMeshObj, ReadsSlashFormsNegativeIndicesAndSkipsOtherStatements) {
    const std::string text =
        "# comment\nmtllib floor.mtl\no floor\ng walkable\ns off\nusemtl concrete\n"
        "v 0 0 0\nv 0 0 1\r\nv 1 0 1 # trailing comment\nv +1 0 0 1.0\n"
        "vt 0 0\nvn 0 1 0\n"
        "f 1/1/1 2/1/1 3//1 4/1\n"
        "f -4 -3 -2 -1\n";
    const RawPolygonMesh mesh = parseObj(text, "forms.obj");
    ASSERT_EQ(mesh.vertices.size(), 4u);
    EXPECT_EQ(mesh.vertices[3], glm::dvec3(1, 0, 0));
    ASSERT_EQ(mesh.faces.size(), 2u);
    EXPECT_EQ(mesh.faces[0], (std::vector<int>{0, 1, 2, 3}));
    EXPECT_EQ(mesh.faces[1], (std::vector<int>{0, 1, 2, 3}));
}

TEST(NavMeshObj, NonFiniteCoordinatesParse) {
    const RawPolygonMesh mesh = parseObj("v nan 0 inf\nv -inf 1 2\n", "nan.obj");
    ASSERT_EQ(mesh.vertices.size(), 2u);
    EXPECT_TRUE(std::isnan(mesh.vertices[0].x));
    EXPECT_TRUE(std::isinf(mesh.vertices[0].z));
    EXPECT_TRUE(std::isinf(mesh.vertices[1].x));
}

void expectParseError(const std::string& text, const std::string& line, const std::string& detail) {
    try {
        parseObj(text, "broken.obj");
        ADD_FAILURE() << "no error for:\n" << text;
    } catch (const InputError& error) {
        EXPECT_EQ(error.file(), "broken.obj");
        const std::string what = error.what();
        EXPECT_NE(what.find("broken.obj"), std::string::npos) << what;
        EXPECT_NE(what.find("line " + line + ":"), std::string::npos) << what;
        EXPECT_NE(what.find(detail), std::string::npos) << what;
    }
}

TEST(NavMeshObj, ParseErrorsNameFileAndLine) {
    expectParseError("v 0 0 0\nv 1 2 x\n", "2", "'x'");
    expectParseError("v 0 0 0\n\n# c\nv 1 2\n", "4", "three coordinates");
    expectParseError("v 0 0 0\nf 1 2 three\n", "2", "'three'");
    expectParseError("v 0 0 0\nf 1 0 1\n", "2", "index 0");
    expectParseError("v 0 0 0\nf 1 99999999999 1\n", "2", "out of range");
    expectParseError("v 1e999 0 0\n", "1", "malformed");
    expectParseError("v 0 0 0\nbogus 1 2\n", "2", "'bogus'");
    expectParseError("v 0 0 0\nv 1.5.2 0 0\n", "2", "'1.5.2'");
}

TEST(NavMeshObj, MissingFileIsAnInputError) {
    const std::string path = (test::scratchDir() / "absent.obj").string();
    try {
        readObj(path);
        FAIL() << "no error";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("absent.obj"), std::string::npos);
    }
}

TEST(NavMesh, FromRawThrowsInputErrorNamingFileAndProblem) {
    const RawPolygonMesh raw = readObj(dataFile("invalid/nonconvex.obj"));
    try {
        NavMesh::fromRaw(raw, "rooms/nonconvex.obj");
        FAIL() << "no error";
    } catch (const InputError& error) {
        const std::string what = error.what();
        EXPECT_EQ(error.file(), "rooms/nonconvex.obj");
        EXPECT_NE(what.find("rooms/nonconvex.obj"), std::string::npos) << what;
        EXPECT_NE(what.find("face 2 is not convex"), std::string::npos) << what;
    }
    EXPECT_THROW(NavMesh::load(dataFile("invalid/overlap.obj")), InputError);
}

TEST(NavMesh, KeepsFileOrderAndCounterClockwiseFaces) {
    const RawPolygonMesh raw = readObj(dataFile("valid/L_shape.obj"));
    const NavMesh mesh = NavMesh::fromRaw(raw, "L_shape.obj");
    ASSERT_EQ(mesh.vertexCount(), raw.vertices.size());
    ASSERT_EQ(mesh.faceCount(), raw.faces.size());
    for (size_t v = 0; v < raw.vertices.size(); ++v)
        EXPECT_EQ(mesh.vertex(int(v)), glm::dvec2(raw.vertices[v].x, raw.vertices[v].z));
    for (size_t f = 0; f < raw.faces.size(); ++f) {
        const std::array<int, 4> vs = mesh.faceVertices(int(f));
        EXPECT_EQ(std::vector<int>(vs.begin(), vs.end()), raw.faces[f]);
        EXPECT_GT(mesh.faceArea(int(f)), 0.0);
    }
    expectSameMesh(mesh.toRaw(), raw);  // the file is flat at y = 0
}

TEST(NavMesh, SaveAndLoadRoundTrip) {
    const NavMesh mesh = loadData("valid/wide_room.obj");
    const auto path = (test::scratchDir() / "saved.obj").string();
    mesh.save(path);
    const NavMesh again = NavMesh::load(path);
    expectSameMesh(again.toRaw(), mesh.toRaw());
}

TEST(NavMesh, FloorHeightFlattensToTheMean) {
    RawPolygonMesh raw = readObj(dataFile("valid/corridor_1wide.obj"));
    for (auto& v : raw.vertices) v.y = -7.5;
    raw.vertices[0].y = -7.496;  // within the tolerance
    const NavMesh mesh = NavMesh::fromRaw(raw, "corridor");
    EXPECT_NEAR(mesh.floorHeight(), -7.5 + 0.004 / double(raw.vertices.size()), 1e-12);
    for (const auto& v : mesh.toRaw().vertices) EXPECT_EQ(v.y, mesh.floorHeight());
}

TEST(NavMesh, InteriorEdgesOfA2x3Grid) {
    const NavMesh mesh = loadData("valid/grid_2x3.obj");
    ASSERT_EQ(mesh.faceCount(), 6u);
    const std::vector<InteriorEdge> edges = mesh.interiorEdges();
    EXPECT_EQ(edges.size(), 7u);
    for (size_t i = 0; i < edges.size(); ++i) {
        const InteriorEdge& e = edges[i];
        EXPECT_LT(e.face0, e.face1);
        EXPECT_TRUE(traverses(mesh, e.face0, e.v0, e.v1));
        EXPECT_TRUE(traverses(mesh, e.face1, e.v1, e.v0));  // consistent orientation
        if (i > 0) {
            EXPECT_LE(edges[i - 1].face0, e.face0);  // ordered by face0
        }
    }
    EXPECT_EQ(mesh.interiorEdges().size(), 7u);
}

TEST(NavMesh, InteriorEdgesOfACorridor) {
    const NavMesh mesh = loadData("valid/corridor_1wide.obj");
    const std::vector<InteriorEdge> edges = mesh.interiorEdges();
    ASSERT_EQ(edges.size(), 4u);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(edges[i].face0, i);
        EXPECT_EQ(edges[i].face1, i + 1);
        // The shared edge of cells i and i+1 lies at x = i + 1.
        EXPECT_EQ(mesh.vertex(edges[i].v0).x, i + 1.0);
        EXPECT_EQ(mesh.vertex(edges[i].v1).x, i + 1.0);
    }
    EXPECT_EQ(mesh.boundaryVertices().size(), mesh.vertexCount());  // one cell wide: everything is on the rim
}

TEST(NavMesh, FaceNeighboursAndBoundary) {
    // grid_2x3: faces are row by row, two per row; face 2 is (column 0, row 1).
    const NavMesh mesh = loadData("valid/grid_2x3.obj");
    EXPECT_EQ(mesh.faceNeighbours(0), (std::vector<int>{1, 2}));
    EXPECT_EQ(mesh.faceNeighbours(2), (std::vector<int>{0, 3, 4}));
    EXPECT_EQ(mesh.faceNeighbours(5), (std::vector<int>{3, 4}));
    // 3 x 4 vertices, of which the two at (1, 1) and (1, 2) are inside.
    const std::vector<int> boundary = mesh.boundaryVertices();
    EXPECT_EQ(boundary.size(), 10u);
    EXPECT_TRUE(std::is_sorted(boundary.begin(), boundary.end()));
    for (int v : boundary) EXPECT_FALSE(mesh.vertex(v) == glm::dvec2(1, 1) || mesh.vertex(v) == glm::dvec2(1, 2));
    EXPECT_THROW(mesh.faceNeighbours(6), InternalError);
}

TEST(NavMesh, LocatesPoints) {
    const NavMesh mesh = loadData("valid/grid_2x3.obj");
    EXPECT_EQ(mesh.locate({0.5, 0.5}), 0);
    EXPECT_EQ(mesh.locate({1.5, 2.5}), 5);
    EXPECT_EQ(mesh.locate({1.25, 1.75}), 3);
    EXPECT_EQ(mesh.locate({-0.01, 0.5}), -1);
    EXPECT_EQ(mesh.locate({2.5, 0.5}), -1);
    EXPECT_EQ(mesh.locate({0.5, 3.0001}), -1);
    EXPECT_EQ(mesh.locate({NAN, 0.5}), -1);
    // On a shared edge: the lower face index; at a vertex shared by four faces: the lowest of them.
    EXPECT_EQ(mesh.locate({1.0, 0.5}), 0);
    EXPECT_EQ(mesh.locate({0.5, 1.0}), 0);
    EXPECT_EQ(mesh.locate({1.5, 2.0}), 3);
    EXPECT_EQ(mesh.locate({1.0, 2.0}), 2);
    // On the outer rim: still inside the closed face.
    EXPECT_EQ(mesh.locate({0.0, 0.0}), 0);
    EXPECT_EQ(mesh.locate({2.0, 3.0}), 5);
}

TEST(NavMesh, LocatesInAnLShape) {
    // L_shape: four cells along x, then three more up along z at x in [0, 1]; the notch has no face.
    const NavMesh mesh = loadData("valid/L_shape.obj");
    EXPECT_EQ(mesh.locate({3.5, 0.5}), 3);
    EXPECT_EQ(mesh.locate({0.5, 3.5}), 6);
    EXPECT_EQ(mesh.locate({2.5, 2.5}), -1);
    for (int f = 0; f < int(mesh.faceCount()); ++f) EXPECT_EQ(mesh.locate(mesh.faceCentroid(f)), f);
}

TEST(NavMesh, AreasCentroidAndBounds) {
    const NavMesh room = loadData("valid/wide_room.obj");
    EXPECT_EQ(room.faceCount(), 48u);
    EXPECT_DOUBLE_EQ(room.walkableArea(), 48 * 0.25);
    EXPECT_DOUBLE_EQ(room.faceArea(0), 0.25);
    EXPECT_EQ(room.faceCentroid(0), glm::dvec2(0.25, 0.25));
    glm::dvec2 lo, hi;
    room.bounds(lo, hi);
    EXPECT_EQ(lo, glm::dvec2(0, 0));
    EXPECT_EQ(hi, glm::dvec2(4, 3));
}

TEST(NavMesh, CentroidOfATrapezoid) {
    RawPolygonMesh raw;
    raw.vertices = {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {3, 0, 0}};  // counter-clockwise seen from +Y
    raw.faces = {{0, 1, 2, 3}};
    const NavMesh mesh = NavMesh::fromRaw(raw, "trapezoid");
    EXPECT_DOUBLE_EQ(mesh.faceArea(0), 2.0);
    const glm::dvec2 c = mesh.faceCentroid(0);
    EXPECT_NEAR(c.x, 13.0 / 12.0, 1e-12);  // the unit square at (1/2, 1/2) and the triangle at (5/3, 1/3), equal areas
    EXPECT_NEAR(c.y, 5.0 / 12.0, 1e-12);
}

TEST(NavMesh, PinchVertexIsAllowedAndLocatedToTheLowerFace) {
    // bowtie_vertex.obj: faces 1 and 7 meet only at vertex 3, (1, 1).
    const NavMesh mesh = loadData("invalid/bowtie_vertex.obj");
    EXPECT_EQ(mesh.locate({1.0, 1.0}), 0);
    EXPECT_EQ(mesh.locate({1.5, 1.5}), 6);
    EXPECT_EQ(mesh.locate({0.5, 1.5}), -1);
    const std::vector<int> boundary = mesh.boundaryVertices();
    EXPECT_EQ(std::count(boundary.begin(), boundary.end(), 2), 1);
    EXPECT_EQ(mesh.faceNeighbours(0), (std::vector<int>{1}));
    EXPECT_EQ(mesh.faceNeighbours(6), (std::vector<int>{5}));
}

TEST(NavMesh, BuildsFromFacesInAnyOrder) {
    // OpenMesh must accept a valid mesh whatever order the file lists its faces in (its handles follow file order).
    RawPolygonMesh raw = readObj(dataFile("valid/wide_room.obj"));
    for (size_t i = 0; i < raw.faces.size(); ++i) std::swap(raw.faces[i], raw.faces[(i * 29 + 7) % raw.faces.size()]);
    const NavMesh mesh = NavMesh::fromRaw(raw, "shuffled");
    EXPECT_EQ(mesh.interiorEdges().size(), size_t(7 * 6 + 8 * 5));
    for (int f = 0; f < int(mesh.faceCount()); ++f) EXPECT_EQ(mesh.locate(mesh.faceCentroid(f)), f);
}

TEST(NavMesh, CopiesAndMoves) {
    NavMesh original = loadData("valid/corridor_1wide.obj");
    NavMesh copy = original;
    NavMesh moved = std::move(original);
    EXPECT_EQ(copy.faceCount(), 5u);
    EXPECT_EQ(moved.faceCount(), 5u);
    EXPECT_EQ(copy.locate({2.5, 0.5}), 2);
    copy = loadData("valid/grid_2x3.obj");
    EXPECT_EQ(copy.faceCount(), 6u);
    EXPECT_EQ(moved.interiorEdges().size(), 4u);
}

TEST(NavMesh, UnderworksWarehouse) {
    const auto folder = test::sharedScenePath("underworks_warehouse");
    if (folder.empty()) GTEST_SKIP() << "shared scenes absent";
    const std::string path = (folder / "navmesh.obj").string();
    const NavMeshReport report = validateNavMesh(readObj(path));
    EXPECT_TRUE(report.ok()) << report.summary();
    const NavMesh mesh = NavMesh::load(path);
    EXPECT_EQ(mesh.faceCount(), 1690u);
    EXPECT_DOUBLE_EQ(mesh.walkableArea(), 422.5);
    EXPECT_DOUBLE_EQ(mesh.floorHeight(), -7.5);
    for (int f = 0; f < int(mesh.faceCount()); ++f) ASSERT_EQ(mesh.locate(mesh.faceCentroid(f)), f);
    EXPECT_FALSE(mesh.interiorEdges().empty());
}

}  // namespace
}  // namespace foldvr
