// The Path tool's command: a strip of quads along a drawn polyline, joined to the mesh at its ends.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <glm/geometric.hpp>

#include "foldvr/navmesh.h"
#include "foldvr/navmesh_edit.h"

namespace foldvr {
namespace {

glm::dvec2 top(const glm::dvec3& p) { return {p.x, p.z}; }

// No vertex lies inside an edge it does not end: the mesh is conforming (no T-junction).
void expectNoTJunction(const RawPolygonMesh& mesh) {
    for (size_t f = 0; f < mesh.faces.size(); ++f)
        for (size_t k = 0; k < 4; ++k) {
            const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 4];
            const glm::dvec2 pa = top(mesh.vertices[size_t(a)]), d = top(mesh.vertices[size_t(b)]) - pa;
            for (size_t v = 0; v < mesh.vertices.size(); ++v) {
                if (int(v) == a || int(v) == b) continue;
                const glm::dvec2 p = top(mesh.vertices[v]);
                const double u = glm::dot(p - pa, d) / glm::dot(d, d);
                if (u <= 0.01 || u >= 0.99) continue;
                EXPECT_GT(glm::length(p - (pa + u * d)), 1e-3) << "vertex " << v << " inside an edge of face " << f;
            }
        }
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
    expectNoTJunction(doc.mesh());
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
    // One piece: every face reachable from the first through shared edges.
    std::vector<char> seen(mesh.faceCount(), 0);
    std::vector<int> stack{0};
    seen[0] = 1;
    size_t reached = 1;
    while (!stack.empty()) {
        const int f = stack.back();
        stack.pop_back();
        for (const int n : mesh.faceNeighbours(f))
            if (!seen[size_t(n)]) seen[size_t(n)] = 1, ++reached, stack.push_back(n);
    }
    EXPECT_EQ(reached, mesh.faceCount());
    expectNoTJunction(doc.mesh());
    // The second strip uses the first one's three end vertices, and no other of its vertices.
    std::set<int> first, second;
    for (size_t f = 0; f < doc.mesh().faces.size(); ++f)
        for (const int v : doc.mesh().faces[f]) (f < firstFaces ? first : second).insert(v);
    size_t shared = 0;
    for (const int v : second) shared += first.count(v);
    EXPECT_EQ(shared, 3u);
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
