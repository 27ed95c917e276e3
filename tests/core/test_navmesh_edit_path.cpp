// The Path tool's command: a strip of quads along a drawn polyline, joined to the mesh at its ends.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <glm/geometric.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/navmesh/navmesh_autogen.h"
#include "foldvr/core/navmesh/navmesh_edit.h"
#include "mesh_checks.h"

namespace foldvr {
namespace {

// How many vertices the faces from `firstFace` on share with the faces before it.
size_t verticesSharedFrom(const RawPolygonMesh& mesh, size_t firstFace) {
    std::set<int> before, after;
    for (size_t f = 0; f < mesh.faces.size(); ++f)
        for (const int v : mesh.faces[f]) (f < firstFace ? before : after).insert(v);
    size_t shared = 0;
    for (const int v : after) shared += before.count(v);
    return shared;
}

TEST(NavMeshEditPath, APolylineBecomesAStripTwoQuadsAcrossThatFollowsIt) {
    NavMeshDocument doc;
    // An L: 6 m east, then 4 m south.
    doc.execute(addPath({{0, 0}, {6, 0}, {6, 4}}, 1.5, 0.75));
    const NavMesh mesh = NavMesh::fromRaw(doc.mesh(), "drawn");  // valid or throws
    // 10 m of path 1.5 m wide, less the corner's overlap: about 15 m^2.
    EXPECT_NEAR(mesh.walkableArea(), 1.5 * 10.0, 1.5);
    // Every vertex within half the width (and a little, at the corner) of the polyline.
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        const glm::dvec2 p = mesh.vertex(int(v));
        const double toFirst = p.x <= 6 ? std::abs(p.y) : glm::length(p - glm::dvec2(6, 0));
        const double toSecond = p.y >= 0 ? std::abs(p.x - 6) : glm::length(p - glm::dvec2(6, 0));
        EXPECT_LE(std::min(toFirst, toSecond), 0.75 * std::sqrt(2.0) + 1e-6) << "vertex at " << p.x << ", " << p.y;
    }
    test::expectNoTJunction(mesh);
    EXPECT_EQ(doc.history().undoName(), "Add path");
    ASSERT_TRUE(doc.undo());
    EXPECT_TRUE(doc.mesh().faces.empty());
}

TEST(NavMeshEditPath, APathDrawnFromTheEndOfAnotherSharesItsEndVertices) {
    NavMeshDocument doc;
    doc.execute(addPath({{0, 0}, {5, 0}}, 1.5, 0.75));
    const size_t firstFaces = doc.mesh().faces.size();
    // Starting 20 cm from the first path's end, going on north-east.
    doc.execute(addPath({{5.2, 0.1}, {8, -3}}, 1.5, 0.75));
    const NavMesh mesh = NavMesh::fromRaw(doc.mesh(), "joined");
    EXPECT_EQ(test::facesReachableFromFirst(mesh), mesh.faceCount()) << "not one piece";
    test::expectNoTJunction(mesh);
    // The second strip uses the first one's three end vertices, and no other of its vertices.
    EXPECT_EQ(verticesSharedFrom(doc.mesh(), firstFaces), 3u);
}

TEST(NavMeshEditPath, APathSplitForTheRoomIsFourAcrossAndJoinsASplitPathEdgeToEdge) {
    // 1.5 m paths in a 4 m room: quads of 0.75 m are split once (as a generated network is), to 0.375 m.
    const int splits = pathSplitsForRoom(0.75, 1.5, 4.0);
    ASSERT_EQ(splits, 1);
    EXPECT_EQ(pathSplitsForRoom(0.75, 1.5, 0.0), 0);
    EXPECT_EQ(pathSplitsForRoom(0.75, 1.5, 12.0), 0);
    NavMeshDocument twoAcross, doc;
    twoAcross.execute(addPath({{0, 0}, {5, 0}}, 1.5, 0.75));
    doc.execute(addPath({{0, 0}, {5, 0}}, 1.5, 0.75, splits));
    ASSERT_EQ(doc.mesh().faces.size(), 4 * twoAcross.mesh().faces.size());
    const NavMesh first = NavMesh::fromRaw(doc.mesh(), "split");
    EXPECT_NEAR(first.walkableArea(), NavMesh::fromRaw(twoAcross.mesh(), "two across").walkableArea(), 1e-9);
    // Five vertices across the end at x = 5, a quarter of the width apart.
    size_t atEnd = 0;
    for (size_t v = 0; v < first.vertexCount(); ++v) atEnd += std::abs(first.vertex(int(v)).x - 5.0) < 1e-9;
    EXPECT_EQ(atEnd, 5u);
    const size_t firstFaces = doc.mesh().faces.size();
    doc.execute(addPath({{5.2, 0.1}, {8, -3}}, 1.5, 0.75, splits));
    const NavMesh mesh = NavMesh::fromRaw(doc.mesh(), "joined");
    EXPECT_EQ(test::facesReachableFromFirst(mesh), mesh.faceCount()) << "not one piece";
    test::expectNoTJunction(mesh);
    EXPECT_EQ(verticesSharedFrom(doc.mesh(), firstFaces), 5u) << "the new strip's end is not the old one's five end vertices";
}

TEST(NavMeshEditPath, AnEndIsNotJoinedToABoundaryRunFarNarrowerThanThePath) {
    // A split strip 1.5 m wide, then a 3 m wide path drawn from its end: four of its 0.375 m boundary edges span
    // 1.5 m, half the new path's width, so the end is not joined (its quads would be squeezed to half their width);
    // the new strip then lies over the old one and is refused.
    NavMeshDocument doc;
    doc.execute(addPath({{0, 0}, {5, 0}}, 1.5, 0.75, 1));
    const size_t faces = doc.mesh().faces.size();
    EXPECT_THROW(doc.execute(addPath({{5.0, 0.0}, {9, 0}}, 3.0, 1.5, 0)), EditError);
    EXPECT_EQ(doc.mesh().faces.size(), faces);
}

TEST(NavMeshEditPath, APathOverTheMeshIsRefusedAndTheMeshKept) {
    NavMeshDocument doc;
    doc.execute(addPath({{0, 0}, {6, 0}}, 1.5, 0.75));
    const RawPolygonMesh before = doc.mesh();
    // Across the middle of the first path.
    EXPECT_THROW(doc.execute(addPath({{3, -4}, {3, 4}}, 1.5, 0.75)), EditError);
    EXPECT_EQ(doc.mesh().faces.size(), before.faces.size());
    EXPECT_EQ(doc.mesh().vertices.size(), before.vertices.size());
    EXPECT_THROW(doc.execute(addPath({{0, 0}}, 1.5, 0.75)), EditError);
    EXPECT_THROW(doc.execute(addPath({{0, 5}, {4, 5}}, 0.1, 0.05)), EditError);   // narrower than a person
    EXPECT_THROW(doc.execute(addPath({{0, 5}, {4, 5}}, 1.5, 1.0)), EditError);    // quads wider than half the path
    EXPECT_THROW(doc.execute(addPath({{0, 5}, {4, 5}}, 1.5, 0.75, 5)), EditError);  // 64 across
    EXPECT_THROW(doc.execute(addPath({{0, 5}, {4, 5}}, 1.5, 0.75, -1)), EditError);
    // A U-turn whose nodes are 0.5 m apart cannot be rounded wide enough for 1.5 m.
    try {
        doc.execute(addPath({{0, 5}, {4, 5}, {4, 5.5}, {0, 5.5}}, 1.5, 0.75));
        FAIL() << "a turn tighter than the path is wide";
    } catch (const EditError& e) {
        EXPECT_NE(std::string(e.what()).find("too tight"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace foldvr
