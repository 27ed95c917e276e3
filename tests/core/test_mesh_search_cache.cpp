// The searches beyond M shared by the foldings of one M (mesh_search_cache.h): every folding gets exactly its own
// mapFrom, whether the point's blend was found on it or on another folding, from several threads at once; a
// folding of another M is refused.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/redirection/mesh_search_cache.h"
#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/errors.h"
#include "mesh_builders.h"

namespace foldvr {
namespace {

BezierMap foldedBy(const NavMesh& m, glm::dvec2 (*warp)(glm::dvec2)) {
    std::vector<glm::dvec2> vertices(m.vertexCount()), midpoints;
    for (size_t v = 0; v < vertices.size(); ++v) vertices[v] = warp(m.vertex(int(v)));
    for (const auto& e : m.interiorEdges()) midpoints.push_back(warp((m.vertex(e.v0) + m.vertex(e.v1)) * 0.5));
    return BezierMap(m.quadMesh(), vertices, midpoints);
}

glm::dvec2 turned(glm::dvec2 p) { return {0.6 * p.x - 0.8 * p.y + 3.0, 0.8 * p.x + 0.6 * p.y}; }
glm::dvec2 sheared(glm::dvec2 p) { return {p.x + 0.05 * p.y * p.y, p.y - 0.1 * p.x}; }

std::vector<glm::dvec2> points() {
    std::vector<glm::dvec2> out;
    for (double x = -1.1; x <= 3.5; x += 0.29)
        for (double z = -1.2; z <= 12.3; z += 0.41) out.emplace_back(x, z);
    return out;
}

void expectSameMap(MeshSearchCache& cache, const BezierMap& map, int home) {
    for (const glm::dvec2 p : points()) {
        int nearest = -1;
        const glm::dvec2 cached = cache.mapFrom(map, home, p, nearest), direct = map.mapFrom(home, p);
        ASSERT_TRUE(cached.x == direct.x && cached.y == direct.y) << p.x << " " << p.y;
        ASSERT_EQ(nearest, map.mapFromQuad(home, p));
    }
}

}  // namespace

TEST(MeshSearchCache, EveryFoldingOfOneMGetsItsOwnMapExactly) {
    const NavMesh m = test::thinWallCorridors();
    const BezierMap first = foldedBy(m, turned), second = foldedBy(m, sheared);
    MeshSearchCache cache;
    for (const int home : {0, int(m.faceCount()) - 1}) {
        expectSameMap(cache, first, home);   // blends found
        expectSameMap(cache, second, home);  // and reused
        expectSameMap(cache, first, home);
    }
    // Several threads at once, on both foldings.
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] { expectSameMap(cache, t % 2 ? first : second, t); });
    for (auto& t : threads) t.join();
}

TEST(MeshSearchCache, AFoldingOfAnotherMeshIsRefused) {
    const NavMesh m = test::thinWallCorridors();
    MeshSearchCache cache;
    const BezierMap map = foldedBy(m, turned);
    cache.mapFrom(map, 0, {-0.5, 2.0});
    test::MeshBuilder b;
    b.box(0, 0, 1, 1);
    const NavMesh other = b.build("one quad");
    const BezierMap elsewhere = foldedBy(other, turned);
    EXPECT_THROW(cache.mapFrom(elsewhere, 0, {-0.5, 2.0}), InternalError);
}

}  // namespace foldvr

namespace foldvr {

// The pieces are made once for the foldings of one M and one scene's settings, again for other settings, and a
// folding of another M is refused.
TEST(MeshSearchCache, ThePiecesAreMadeOncePerSceneAndSettings) {
    const NavMesh m = test::thinWallCorridors();
    const BezierMap first = foldedBy(m, turned), second = foldedBy(m, sheared);
    const Scene scene;
    MeshSearchCache cache;
    int made = 0;
    const auto make = [&] {
        ++made;
        PiecesOnM pieces;
        pieces.fixedHomes.resize(size_t(made));  // tells the makings apart
        return pieces;
    };
    const PiecesOnM& a = cache.pieces(first, scene, 0.5, 8.0, make);
    const PiecesOnM& b = cache.pieces(second, scene, 0.5, 8.0, make);
    EXPECT_EQ(&a, &b);
    EXPECT_EQ(made, 1);
    EXPECT_EQ(cache.pieces(second, scene, 0.5, 0.0, make).fixedHomes.size(), 2u);  // homes sought nowhere: made anew
    EXPECT_EQ(made, 2);
    test::MeshBuilder builder;
    builder.box(0, 0, 1, 1);
    const NavMesh other = builder.build("one quad");
    EXPECT_THROW(cache.pieces(foldedBy(other, turned), scene, 0.5, 0.0, make), InternalError);
}

}  // namespace foldvr
