// Navigation-mesh editing (navmesh_edit.h): each command's effect, exact undo, redo, live validation and snapping.
#include <gtest/gtest.h>

#include <random>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/navmesh/navmesh_edit.h"
#include "test_support.h"

namespace foldvr {
namespace {

using glm::dvec2;

bool sameMesh(const RawPolygonMesh& a, const RawPolygonMesh& b) { return a.vertices == b.vertices && a.faces == b.faces; }

// A 2 x 1 strip of unit quads at floor height 1: x in [0, 2], z in [0, 1].
RawPolygonMesh strip() {
    NavMeshDocument doc(RawPolygonMesh{{{0, 1, 0}}, {}});  // one vertex only to set the floor height
    doc.execute(addRectangle({0, 0}, {1, 1}));
    doc.execute(addRectangle({1, 0}, {2, 1}));
    return doc.mesh();
}

NavMeshDocument stripDocument() { return NavMeshDocument(strip()); }

// Runs the command, checks `effect` on the result, then that undo restores the exact mesh and redo the edit.
template <class Check>
void expectUndoable(NavMeshDocument& doc, std::unique_ptr<EditCommand> command, Check effect) {
    const RawPolygonMesh before = doc.mesh();
    doc.execute(std::move(command));
    const RawPolygonMesh after = doc.mesh();
    effect(after);
    ASSERT_TRUE(doc.undo());
    EXPECT_TRUE(sameMesh(doc.mesh(), before));
    ASSERT_TRUE(doc.redo());
    EXPECT_TRUE(sameMesh(doc.mesh(), after));
    ASSERT_TRUE(doc.undo());
}

TEST(NavMeshEdit, AddQuadReordersClockwiseCornersAndValidates) {
    NavMeshDocument doc;
    // Clockwise seen from +Y (x right, z down the screen): (0,0) (1,0) (1,1) (0,1).
    expectUndoable(doc, addQuad({dvec2(0, 0), dvec2(1, 0), dvec2(1, 1), dvec2(0, 1)}), [](const RawPolygonMesh& m) {
        ASSERT_EQ(m.faces.size(), 1u);
        ASSERT_EQ(m.vertices.size(), 4u);
        EXPECT_TRUE(validateNavMesh(m).ok()) << validateNavMesh(m).summary();
        EXPECT_EQ(m.vertices[size_t(m.faces[0][0])], glm::dvec3(0, 0, 1));  // the input reversed
        EXPECT_EQ(m.vertices[size_t(m.faces[0][1])], glm::dvec3(1, 0, 1));
    });
    // Counter-clockwise input is kept as given.
    doc.execute(addQuad({dvec2(0, 0), dvec2(0, 1), dvec2(1, 1), dvec2(1, 0)}));
    EXPECT_EQ(doc.mesh().faces[0], (std::vector<int>{0, 1, 2, 3}));
    EXPECT_EQ(doc.mesh().vertices[1], glm::dvec3(0, 0, 1));
    EXPECT_TRUE(doc.report().ok());
}

TEST(NavMeshEdit, AddRectangleSharesVerticesWithTheMeshAndKeepsTheFloorHeight) {
    NavMeshDocument doc = stripDocument();
    EXPECT_DOUBLE_EQ(doc.floorHeight(), 1.0);
    EXPECT_EQ(doc.mesh().faces.size(), 2u);
    EXPECT_EQ(doc.mesh().vertices.size(), 6u);  // the seed vertex (0,1,0) is reused, the middle edge is shared
    EXPECT_TRUE(doc.report().ok()) << doc.report().summary();
    for (const glm::dvec3& v : doc.mesh().vertices) EXPECT_EQ(v.y, 1.0);
    EXPECT_THROW(doc.execute(addRectangle({3, 3}, {3, 5})), EditError);  // no area
}

TEST(NavMeshEdit, ExtrudingABoundaryEdgeAddsAQuadOutside) {
    NavMeshDocument doc = stripDocument();
    const RawPolygonMesh m0 = doc.mesh();
    // The right edge of the strip, x = 2: find its vertices.
    int a = -1, b = -1;
    for (size_t v = 0; v < m0.vertices.size(); ++v)
        if (m0.vertices[v].x == 2) (a < 0 ? a : b) = int(v);
    expectUndoable(doc, extrudeEdge(a, b, {1.5, 0}), [](const RawPolygonMesh& m) {
        EXPECT_EQ(m.faces.size(), 3u);
        EXPECT_EQ(m.vertices.size(), 8u);
        EXPECT_TRUE(validateNavMesh(m).ok()) << validateNavMesh(m).summary();
    });
    EXPECT_THROW(doc.execute(extrudeEdge(a, b, {-0.5, 0})), EditError);  // inward
    // The shared middle edge is not on the boundary.
    int c = -1, d = -1;
    for (size_t v = 0; v < m0.vertices.size(); ++v)
        if (m0.vertices[v].x == 1) (c < 0 ? c : d) = int(v);
    EXPECT_THROW(doc.execute(extrudeEdge(c, d, {0, 1})), EditError);
    EXPECT_TRUE(sameMesh(doc.mesh(), m0));  // refused commands change nothing, not even the redo stack
    EXPECT_TRUE(doc.history().canRedo());
}

TEST(NavMeshEdit, ACorridorDrawnByExtrusionsIsValid) {
    NavMeshDocument doc;
    doc.execute(addRectangle({0, 0}, {1, 1}));
    // Extrude the last quad's right edge (x = max) ten times, then turn and go down (+z) five times.
    const auto edgeAt = [&](auto pick) {
        const RawPolygonMesh& m = doc.mesh();
        const std::vector<int>& face = m.faces.back();
        for (size_t i = 0; i < 4; ++i) {
            const int v0 = face[i], v1 = face[(i + 1) % 4];
            if (pick(m.vertices[size_t(v0)], m.vertices[size_t(v1)])) return std::pair(v0, v1);
        }
        return std::pair(-1, -1);
    };
    for (int i = 0; i < 10; ++i) {
        const auto [v0, v1] = edgeAt([&](glm::dvec3 p, glm::dvec3 q) { return p.x == i + 1 && q.x == i + 1; });
        doc.execute(extrudeEdge(v0, v1, {1, 0}));
    }
    for (int i = 0; i < 5; ++i) {
        const auto [v0, v1] = edgeAt([&](glm::dvec3 p, glm::dvec3 q) { return p.z == i + 1 && q.z == i + 1; });
        doc.execute(extrudeEdge(v0, v1, {0, 1}));
    }
    EXPECT_EQ(doc.mesh().faces.size(), 16u);
    EXPECT_EQ(doc.mesh().vertices.size(), 34u);
    EXPECT_TRUE(doc.report().ok()) << doc.report().summary();
    const NavMesh navmesh = NavMesh::fromRaw(doc.mesh(), "corridor");
    EXPECT_DOUBLE_EQ(navmesh.walkableArea(), 16.0);
}

TEST(NavMeshEdit, AnOverlappingQuadIsReportedLive) {
    NavMeshDocument doc = stripDocument();
    doc.execute(addRectangle({0.5, 0.5}, {1.5, 1.5}));
    EXPECT_TRUE(doc.report().has(NavMeshProblem::Overlap)) << doc.report().summary();
    doc.undo();
    EXPECT_TRUE(doc.report().ok());
}

TEST(NavMeshEdit, MoveVerticesMovesInTheTopViewOnly) {
    NavMeshDocument doc = stripDocument();
    expectUndoable(doc, moveVertices({1, 1, 2}, {0.25, -0.5}), [&](const RawPolygonMesh& m) {
        EXPECT_EQ(m.vertices[1], strip().vertices[1] + glm::dvec3(0.25, 0, -0.5));  // listed twice, moved once
        EXPECT_EQ(m.vertices[2], strip().vertices[2] + glm::dvec3(0.25, 0, -0.5));
        EXPECT_EQ(m.vertices[3], strip().vertices[3]);
    });
    EXPECT_THROW(doc.execute(moveVertices({99}, {1, 0})), EditError);
}

TEST(NavMeshEdit, RotateAndScaleTurnAndStretchAboutTheCentreInTheTopViewOnly) {
    NavMeshDocument doc = stripDocument();
    const glm::dvec2 c = doc.vertex(0);
    const glm::dvec3 before1 = strip().vertices[1], before2 = strip().vertices[2];
    // A quarter turn counter-clockwise seen from +Y takes +X to -Z (x, z) -> (z, -x) about the centre.
    expectUndoable(doc, rotateVertices({1, 2}, c, 1.5707963267948966), [&](const RawPolygonMesh& m) {
        for (const auto& [v, was] : {std::pair{1, before1}, std::pair{2, before2}}) {
            const glm::dvec2 d(was.x - c.x, was.z - c.y);
            EXPECT_NEAR(m.vertices[size_t(v)].x, c.x + d.y, 1e-12);
            EXPECT_NEAR(m.vertices[size_t(v)].z, c.y - d.x, 1e-12);
            EXPECT_EQ(m.vertices[size_t(v)].y, was.y);
        }
        EXPECT_EQ(m.vertices[3], strip().vertices[3]);
    });
    expectUndoable(doc, scaleVertices({1, 1, 2}, c, 2.0), [&](const RawPolygonMesh& m) {
        EXPECT_NEAR(m.vertices[1].x, c.x + 2.0 * (before1.x - c.x), 1e-12);  // listed twice, scaled once
        EXPECT_NEAR(m.vertices[1].z, c.y + 2.0 * (before1.z - c.y), 1e-12);
        EXPECT_EQ(m.vertices[1].y, before1.y);
    });
    EXPECT_THROW(doc.execute(scaleVertices({1}, c, 0.0)), EditError);
    EXPECT_THROW(doc.execute(rotateVertices({99}, c, 1.0)), EditError);
}

TEST(NavMeshEdit, DeleteFacesDropsOnlyTheirNowUnusedVertices) {
    NavMeshDocument doc = stripDocument();
    const RawPolygonMesh m0 = doc.mesh();
    expectUndoable(doc, deleteFaces({1}), [&](const RawPolygonMesh& m) {
        ASSERT_EQ(m.faces.size(), 1u);
        EXPECT_EQ(m.faces[0], m0.faces[0]);  // face 0 used vertices 0..3, which keep their numbers
        EXPECT_EQ(m.vertices.size(), 4u);
        EXPECT_TRUE(std::equal(m.vertices.begin(), m.vertices.end(), m0.vertices.begin()));
    });
    expectUndoable(doc, deleteFaces({0}), [&](const RawPolygonMesh& m) {
        ASSERT_EQ(m.faces.size(), 1u);
        EXPECT_EQ(m.vertices.size(), 4u);
        // Same corners as before, renumbered.
        for (size_t i = 0; i < 4; ++i)
            EXPECT_EQ(m.vertices[size_t(m.faces[0][i])], m0.vertices[size_t(m0.faces[1][i])]);
        EXPECT_TRUE(validateNavMesh(m).ok());
    });
    expectUndoable(doc, deleteFaces({0, 1}), [](const RawPolygonMesh& m) {
        EXPECT_TRUE(m.faces.empty());
        EXPECT_TRUE(m.vertices.empty());
    });
    EXPECT_THROW(doc.execute(deleteFaces({2})), EditError);
}

TEST(NavMeshEdit, SplitQuadCutsThroughTheStripWithoutTJunctions) {
    NavMeshDocument doc = stripDocument();
    // A cut through face 0's edges along z (x = 0 and x = 1) crosses the shared edge and splits both quads; one
    // through its edges along x stays in face 0.
    const RawPolygonMesh m0 = doc.mesh();
    int alongX = -1, alongZ = -1;
    for (int i = 0; i < 4; ++i) {
        const glm::dvec3 p = m0.vertices[size_t(m0.faces[0][size_t(i)])], q = m0.vertices[size_t(m0.faces[0][size_t((i + 1) % 4)])];
        (p.z == q.z ? alongX : alongZ) = i;
    }
    expectUndoable(doc, splitQuad(0, alongZ), [](const RawPolygonMesh& m) {
        EXPECT_EQ(m.faces.size(), 4u);          // both quads of the strip are cut
        EXPECT_EQ(m.vertices.size(), 6u + 3u);  // three midpoints, the middle one shared
        EXPECT_TRUE(validateNavMesh(m).ok()) << validateNavMesh(m).summary();
    });
    expectUndoable(doc, splitQuad(0, alongX), [](const RawPolygonMesh& m) {
        EXPECT_EQ(m.faces.size(), 3u);          // the cut meets the boundary on both sides: only face 0
        EXPECT_EQ(m.vertices.size(), 6u + 2u);
        EXPECT_TRUE(validateNavMesh(m).ok()) << validateNavMesh(m).summary();
        EXPECT_NEAR(NavMesh::fromRaw(m, "split").walkableArea(), 2.0, 1e-12);
    });
    EXPECT_THROW(doc.execute(splitQuad(0, 4)), EditError);
}

TEST(NavMeshEdit, WeldMergesTwoVerticesAndRefusesToCollapseAFace) {
    NavMeshDocument doc;
    doc.execute(addRectangle({0, 0}, {1, 1}));
    doc.execute(addRectangle({1.001, 0}, {2, 1}));  // a small gap: not connected
    EXPECT_TRUE(doc.report().has(NavMeshProblem::Disconnected));
    const RawPolygonMesh m0 = doc.mesh();
    const auto at = [&](dvec2 p) {
        for (size_t v = 0; v < m0.vertices.size(); ++v)
            if (m0.vertices[v].x == p.x && m0.vertices[v].z == p.y) return int(v);
        return -1;
    };
    doc.execute(weldVertices(at({1, 0}), at({1.001, 0})));
    const int removed = at({1.001, 1});
    const int kept = at({1, 1}) < removed ? at({1, 1}) : at({1, 1}) - 1;  // renumbered past the first weld
    const RawPolygonMesh before = doc.mesh();
    doc.execute(weldVertices(kept, removed - 1));
    EXPECT_EQ(doc.mesh().vertices.size(), 6u);
    EXPECT_TRUE(doc.report().ok()) << doc.report().summary();
    ASSERT_TRUE(doc.undo());
    EXPECT_TRUE(sameMesh(doc.mesh(), before));
    ASSERT_TRUE(doc.undo());
    EXPECT_TRUE(sameMesh(doc.mesh(), m0));
    EXPECT_THROW(doc.execute(weldVertices(0, 1)), EditError);  // both corners of face 1
}

TEST(NavMeshEdit, SnapPrefersNearbyVerticesThenTheGrid) {
    const RawPolygonMesh m = strip();
    SnapSettings s;
    s.gridSize = 0.5;
    s.vertexRadius = 0.2;
    SnapResult r = snapPoint(m, {0.9, 0.1}, s);
    EXPECT_EQ(r.point, dvec2(1, 0));
    EXPECT_GE(r.vertex, 0);
    r = snapPoint(m, {0.7, 0.4}, s);  // no vertex within 0.2: the grid
    EXPECT_EQ(r.point, dvec2(0.5, 0.5));
    EXPECT_EQ(r.vertex, -1);
    r = snapPoint(m, {0.9, 0.1}, s, {r.vertex, snapPoint(m, {1, 0}, s).vertex});  // dragging that vertex itself
    EXPECT_EQ(r.point, dvec2(1, 0));
    EXPECT_EQ(r.vertex, -1);
    s.gridSize = 0.25;
    s.toVertices = false;
    EXPECT_EQ(snapPoint(m, {0.9, 0.1}, s).point, dvec2(1, 0));
    EXPECT_EQ(snapPoint(m, {0.6, 0.3}, s).point, dvec2(0.5, 0.25));
    s.toGrid = false;
    EXPECT_EQ(snapPoint(m, {0.6, 0.3}, s).point, dvec2(0.6, 0.3));
}

TEST(NavMeshEdit, DirtyFollowsUndoBackToTheSavedStateAndSaveIsReadBack) {
    const std::string path = (test::scratchDir() / "edited.obj").string();
    NavMeshDocument doc = stripDocument();
    doc.save(path);
    EXPECT_FALSE(doc.dirty());
    doc.execute(addRectangle({2, 0}, {3, 1}));
    EXPECT_TRUE(doc.dirty());
    doc.undo();
    EXPECT_FALSE(doc.dirty());
    doc.redo();
    EXPECT_TRUE(doc.dirty());
    doc.save();
    EXPECT_FALSE(doc.dirty());
    const NavMeshDocument reread = NavMeshDocument::load(path);
    EXPECT_TRUE(sameMesh(reread.mesh(), doc.mesh()));
    EXPECT_FALSE(reread.dirty());
}

// The undo history's promise (docs/editor.md): a long sequence of random edits undone in full gives the original file back byte for byte.
TEST(NavMeshEdit, HundredRandomEditsUndoneGiveTheOriginalFileBack) {
    const auto folder = test::scratchDir();  // each call empties it, so once
    const std::string original = (folder / "original.obj").string();
    const std::string restored = (folder / "restored.obj").string();
    NavMeshDocument doc = stripDocument();
    doc.save(original);
    const std::string originalBytes = test::readFile(original);
    std::mt19937 random(7);
    int applied = 0;
    for (int i = 0; i < 100; ++i) {
        const RawPolygonMesh& m = doc.mesh();
        const int nv = int(m.vertices.size()), nf = int(m.faces.size());
        const auto pick = [&](int n) { return n > 0 ? int(random() % unsigned(n)) : 0; };
        const dvec2 p(pick(12) * 0.5, pick(12) * 0.5);
        try {
            switch (random() % 8) {
            case 0: doc.execute(addRectangle(p, p + dvec2(0.5 + pick(3) * 0.5, 0.5))); break;
            case 1: if (nf) { const auto& f = m.faces[size_t(pick(nf))]; const int k = pick(4);
                        doc.execute(extrudeEdge(f[size_t(k)], f[size_t((k + 1) % 4)], {0.5, 0.5})); } break;
            case 2: doc.execute(moveVertices({pick(nv), pick(nv)}, {0.1, -0.2})); break;
            case 3: if (nf > 1) doc.execute(deleteFaces({pick(nf)})); break;
            case 4: if (nf) doc.execute(splitQuad(pick(nf), pick(4))); break;
            case 5: doc.execute(weldVertices(pick(nv), pick(nv))); break;
            case 6: doc.execute(rotateVertices({pick(nv), pick(nv)}, p, 0.3 * (pick(5) - 2))); break;
            case 7: doc.execute(scaleVertices({pick(nv), pick(nv), pick(nv)}, p, 0.5 + 0.25 * pick(4))); break;
            }
        } catch (const EditError&) {
            continue;  // refused edits are part of the test: they must not leave a trace
        }
        applied = int(doc.history().undoCount());
    }
    EXPECT_GT(applied, 30);
    while (doc.undo()) {}
    EXPECT_FALSE(doc.dirty());
    doc.save(restored);
    EXPECT_EQ(test::readFile(restored), originalBytes);
}

}  // namespace
}  // namespace foldvr

namespace foldvr {
namespace {

TEST(NavMeshEdit, ReplacingTheWholeMeshIsOneUndoableStep) {
    NavMeshDocument doc = stripDocument();
    const RawPolygonMesh before = doc.mesh();
    RawPolygonMesh generated;
    generated.vertices = {{0, 0, 0}, {0, 0, 2}, {2, 0, 2}, {2, 0, 0}};
    generated.faces = {{0, 1, 2, 3}};
    doc.execute(replaceMesh(generated, "Generate from floor"));
    EXPECT_EQ(doc.mesh().faces, generated.faces);
    EXPECT_TRUE(doc.report().ok()) << doc.report().summary();
    EXPECT_EQ(doc.history().undoName(), "Generate from floor");
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.mesh().vertices, before.vertices);
    EXPECT_EQ(doc.mesh().faces, before.faces);
    EXPECT_FALSE(doc.dirty());
}

}  // namespace
}  // namespace foldvr
