// Path networks from the walkable floor: the middle of a hall, loops around a pillar, spurs pruned by the width.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/navmesh/navmesh_autogen.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/runtime/errors.h"
#include "mesh_checks.h"
#include "scene_builders.h"
#include "test_support.h"

namespace foldvr {
namespace {

using test::addQuad;

void addBox(Scene& s, glm::vec3 lo, glm::vec3 hi) {
    const glm::vec3 c = 0.5f * (lo + hi), h = 0.5f * (hi - lo);
    addQuad(s, c + glm::vec3(0, h.y, 0), {h.x, 0, 0}, {0, 0, -h.z});
    addQuad(s, c - glm::vec3(0, h.y, 0), {h.x, 0, 0}, {0, 0, h.z});
    addQuad(s, c + glm::vec3(h.x, 0, 0), {0, 0, -h.z}, {0, h.y, 0});
    addQuad(s, c - glm::vec3(h.x, 0, 0), {0, 0, h.z}, {0, h.y, 0});
    addQuad(s, c + glm::vec3(0, 0, h.z), {h.x, 0, 0}, {0, h.y, 0});
    addQuad(s, c - glm::vec3(0, 0, h.z), {-h.x, 0, 0}, {0, h.y, 0});
}

// A hall from (0, 0) to (w, d) in the top view: floor, ceiling at 3 m, walls of 0.2 m inside the outline.
Scene hall(float w, float d) {
    Scene s;
    addQuad(s, {w / 2, 0, d / 2}, {w / 2, 0, 0}, {0, 0, -d / 2});
    addQuad(s, {w / 2, 3, d / 2}, {w / 2, 0, 0}, {0, 0, d / 2});
    addBox(s, {0, 0, 0}, {w, 3, 0.2f});
    addBox(s, {0, 0, d - 0.2f}, {w, 3, d});
    addBox(s, {0, 0, 0}, {0.2f, 3, d});
    addBox(s, {w - 0.2f, 0, 0}, {w, 3, d});
    return s;
}

GeneratedPathNetwork paths(const Scene& scene, double width, double cell, bool followPaths = true, double room = 0.0) {
    RecordingContext context;
    NavMeshGenerationParameters p;
    p.cellSize = cell;
    PathNetworkParameters network;
    network.width = width;
    network.followPaths = followPaths;
    network.roomShorterSide = room;
    return generatePathNetwork(scene, p, network, "hall.gltf", context);
}

// A floor and a ceiling (3 m up) of `length` x `width` centred at `centre`, running along `direction` (top view).
void addCorridor(Scene& s, glm::vec2 centre, glm::vec2 direction, float length, float width) {
    const glm::vec3 along = glm::vec3(direction.x, 0, direction.y) * (0.5f * length);
    const glm::vec3 across = glm::vec3(direction.y, 0, -direction.x) * (0.5f * width);
    addQuad(s, {centre.x, 0, centre.y}, along, across);
    addQuad(s, {centre.x, 3, centre.y}, across, along);
}

// The fraction of quads with an edge within 10 degrees of `direction`.
double alignedFraction(const NavMesh& mesh, glm::dvec2 direction) {
    size_t aligned = 0;
    for (size_t f = 0; f < mesh.faceCount(); ++f) {
        const auto q = mesh.faceVertices(int(f));
        bool any = false;
        for (size_t k = 0; k < 4; ++k) {
            const glm::dvec2 e = glm::normalize(mesh.vertex(q[(k + 1) % 4]) - mesh.vertex(q[k]));
            any |= std::abs(glm::dot(e, direction)) > std::cos(10.0 * M_PI / 180.0);
        }
        aligned += any;
    }
    return double(aligned) / double(mesh.faceCount());
}

TEST(NavMeshPaths, AHallGivesAPathAlongItsMiddleNotTheWholeFloor) {
    const Scene scene = hall(24, 6);
    const GeneratedPathNetwork g = paths(scene, 1.5, 0.5);
    const NavMesh mesh = NavMesh::fromRaw(g.navmesh.mesh, "generated");  // valid or throws
    // Along the hall's middle third every quad is near its centre line z = 3: within half the width and a cell.
    size_t middle = 0;
    for (size_t f = 0; f < mesh.faceCount(); ++f) {
        const glm::dvec2 c = mesh.faceCentroid(int(f));
        if (c.x < 8 || c.x > 16) continue;
        ++middle;
        EXPECT_LE(std::abs(c.y - 3.0), 0.75 + 0.5) << "quad at " << c.x << ", " << c.y;
    }
    // 8 m of a 1.5 m path is 12 m^2: 48 quads of 0.25 m^2, give or take a row of the grid.
    EXPECT_NEAR(double(middle) * 0.25, 12.0, 4.0);
    EXPECT_LT(mesh.walkableArea(), 0.5 * g.floorArea);
    EXPECT_GT(g.skeletonLength, 24.0 - 6.0 - 1.0);  // the middle line, at least
}

TEST(NavMeshPaths, APillarGivesALoopAroundIt) {
    Scene scene = hall(12, 12);
    addBox(scene, {4, 0, 4}, {8, 3, 8});  // a 4 x 4 m pillar in the middle: the floor is a ring 3.8 m wide
    const GeneratedPathNetwork g = paths(scene, 1.5, 0.5);
    const NavMesh mesh = NavMesh::fromRaw(g.navmesh.mesh, "generated");
    bool west = false, east = false, north = false, south = false;
    for (size_t f = 0; f < mesh.faceCount(); ++f) {
        const glm::dvec2 c = mesh.faceCentroid(int(f));
        EXPECT_FALSE(c.x > 4 && c.x < 8 && c.y > 4 && c.y < 8) << "a quad inside the pillar at " << c.x << ", " << c.y;
        west |= c.x < 4 && c.y > 5 && c.y < 7;
        east |= c.x > 8 && c.y > 5 && c.y < 7;
        north |= c.y < 4 && c.x > 5 && c.x < 7;
        south |= c.y > 8 && c.x > 5 && c.x < 7;
    }
    EXPECT_TRUE(west && east && north && south) << "the loop is broken";
    // A ring's boundary: the outer and the inner outline, each about the loop's length.
    EXPECT_GT(mesh.boundaryLength(), 2.0 * 4 * 4.0);
}

TEST(NavMeshPaths, ASpurShorterThanTheWidthIsPruned) {
    // A 2.6 m wide corridor (z from 0.2 to 2.8) with a 1.2 m x 1.2 m niche in its side wall, halfway along.
    Scene withNiche = hall(20, 4.2f);
    addBox(withNiche, {0, 0, 3 - 0.2f}, {9.4f, 3, 4.2f});
    addBox(withNiche, {10.6f, 0, 3 - 0.2f}, {20, 3, 4.2f});
    const auto reachesNiche = [](const GeneratedPathNetwork& g) {
        const NavMesh mesh = NavMesh::fromRaw(g.navmesh.mesh, "generated");
        for (size_t f = 0; f < mesh.faceCount(); ++f)
            if (mesh.faceCentroid(int(f)).y > 3.0) return true;
        return false;
    };
    // The niche's spur runs from the corridor's middle (z = 1.5) to about 0.6 m short of the niche's end (z = 4):
    // about 1.9 m. A quad centred beyond z = 3 stands in the niche (its mouth is at z = 2.8), more than half a 3 m
    // width from the corridor's middle.
    const GeneratedPathNetwork wide = paths(withNiche, 3.0, 0.5);
    const GeneratedPathNetwork narrow = paths(withNiche, 1.0, 0.5);
    EXPECT_GT(wide.spursPruned, 0u);
    EXPECT_FALSE(reachesNiche(wide)) << "a 1.9 m spur is shorter than a 3 m width";
    EXPECT_TRUE(reachesNiche(narrow)) << "a 1.9 m spur is longer than a 1 m width";
}

TEST(NavMeshPaths, TheQuadsFollowADiagonalPathWhereGridQuadsMakeAStaircase) {
    Scene scene;
    const glm::vec2 diagonal = glm::normalize(glm::vec2(1, 1));
    addCorridor(scene, {10, 10}, diagonal, 18, 3);
    const GeneratedPathNetwork followed = paths(scene, 1.5, 0.75), grid = paths(scene, 1.5, 0.75, false);
    ASSERT_TRUE(followed.followsPaths) << followed.gridReason;
    EXPECT_FALSE(grid.followsPaths);
    const NavMesh along = NavMesh::fromRaw(followed.navmesh.mesh, "followed"), staircase = NavMesh::fromRaw(grid.navmesh.mesh, "grid");
    EXPECT_GT(alignedFraction(along, diagonal), 0.8);
    EXPECT_LT(alignedFraction(staircase, diagonal), 0.05);
    // Two quads across 1.5 m, each about 0.75 m long: the strip's area is the path's, about 1.5 m x its length
    // (the skeleton's, less what the ends' pruning took).
    EXPECT_NEAR(along.walkableArea(), 1.5 * followed.skeletonLength, 0.2 * 1.5 * followed.skeletonLength);
}

TEST(NavMeshPaths, WhereTwoPathsRunCloserThanTheWidthOneGoesAndTheQuadsStillFollowThePaths) {
    // The spirit3 gallery's end room: the floor's skeleton runs around the room and, beside it, a branch between
    // two obstacles dips within 0.7 m of the ring, so 1.5 m strips along both overlap (grid quads before).
    const auto folder = test::sharedScenePath("spirit3_gallery");
    if (folder.empty()) GTEST_SKIP() << "shared scenes absent";
    RecordingContext context;
    GltfLoadOptions load;
    load.loadImages = false;
    const Scene scene = loadGltf((folder / "scene.gltf").string(), context, load);
    const GeneratedPathNetwork followed = paths(scene, 1.5, 0.75, true, 4.0), grid = paths(scene, 1.5, 0.75, false, 4.0);
    ASSERT_TRUE(followed.followsPaths) << followed.gridReason;
    const NavMesh mesh = NavMesh::fromRaw(followed.navmesh.mesh, "spirit3 gallery paths");  // valid: no overlap
    EXPECT_EQ(test::facesReachableFromFirst(mesh), mesh.faceCount()) << "not one piece";
    test::expectNoTJunction(mesh);
    // One of the two crowded paths went; the rest is the network the grid quads cover, along its paths.
    const NavMesh staircase = NavMesh::fromRaw(grid.navmesh.mesh, "grid");
    EXPECT_GT(mesh.walkableArea(), 0.6 * staircase.walkableArea());
    EXPECT_LT(mesh.walkableArea(), staircase.walkableArea());
}

TEST(NavMeshPaths, AJunctionIsAFanOfQuadsSharingTheStripsVerticesWithoutTJunctions) {
    Scene scene;
    addCorridor(scene, {10, 2}, {1, 0}, 20, 3);   // z from 0.5 to 3.5
    addCorridor(scene, {10, 8}, {0, 1}, 9, 3);    // a side corridor from z = 3.5 to 12.5, x from 8.5 to 11.5
    const GeneratedPathNetwork g = paths(scene, 1.5, 0.75);
    ASSERT_TRUE(g.followsPaths) << g.gridReason;
    const NavMesh mesh = NavMesh::fromRaw(g.navmesh.mesh, "junction");
    EXPECT_EQ(test::facesReachableFromFirst(mesh), mesh.faceCount()) << "not one piece";
    test::expectNoTJunction(mesh);
    // The side corridor's strip reaches the junction: quads stand in both corridors and where they meet.
    bool side = false, main = false, meet = false;
    for (size_t f = 0; f < mesh.faceCount(); ++f) {
        const glm::dvec2 c = mesh.faceCentroid(int(f));
        side |= c.y > 7;
        main |= c.x < 4 || c.x > 16;
        meet |= std::abs(c.x - 10) < 1 && std::abs(c.y - 2.5) < 1.5;
    }
    EXPECT_TRUE(side && main && meet);
}

TEST(NavMeshPaths, APointOnAnObstacleOrOffTheFloorIsNotStoodOn) {
    Scene scene = hall(12, 12);
    addBox(scene, {4, 0, 4}, {8, 3, 8});  // a pillar
    addBox(scene, {1, 0, 9}, {2, 0.8f, 10});  // a crate, 0.8 m high
    const std::vector<char> stands = standsOnFloor(scene, {{2, 2}, {6, 6}, {1.5, 9.5}, {20, 20}, {10, 10}}, 0.0, {});
    ASSERT_EQ(stands.size(), 5u);
    EXPECT_TRUE(stands[0]);   // the floor
    EXPECT_FALSE(stands[1]);  // inside the pillar
    EXPECT_FALSE(stands[2]);  // on the crate: 0.8 m above the floor, more than a step
    EXPECT_FALSE(stands[3]);  // outside the hall
    EXPECT_TRUE(stands[4]);
    EXPECT_FALSE(standsOnFloor(scene, {{2, 2}}, 1.0, {})[0]);  // a floor a metre lower than asked for
}

TEST(NavMeshPaths, QuadsWiderThanHalfThePathAreRefusedNamingTheScene) {
    const Scene scene = hall(10, 4);
    try {
        paths(scene, 1.5, 1.0);
        FAIL() << "1 m quads on a 1.5 m path";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("hall.gltf"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("two quads across"), std::string::npos) << e.what();
    }
    EXPECT_THROW(paths(scene, 0.1, 0.05), InputError);  // narrower than a person
}

TEST(NavMeshPaths, SplittingInFourKeepsTheCornersSharesEachEdgesMidpointAndTheArea) {
    // Two unit quads side by side: 6 corners, 7 edges, 2 faces.
    RawPolygonMesh strip;
    strip.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 0, -1}, {1, 0, -1}, {0, 0, -1}};
    strip.faces = {{0, 1, 4, 5}, {1, 2, 3, 4}};
    const RawPolygonMesh split = quadsSplitInFour(strip);
    ASSERT_EQ(split.faces.size(), 8u);
    EXPECT_EQ(split.vertices.size(), 6u + 7u + 2u) << "the shared edge's midpoint is one vertex";
    for (size_t v = 0; v < strip.vertices.size(); ++v) EXPECT_EQ(split.vertices[v], strip.vertices[v]);
    const NavMesh before = NavMesh::fromRaw(strip, "strip"), after = NavMesh::fromRaw(split, "split");
    EXPECT_NEAR(after.walkableArea(), before.walkableArea(), 1e-12);
    test::expectNoTJunction(after);
    for (size_t f = 0; f < after.faceCount(); ++f) EXPECT_NEAR(after.faceArea(int(f)), 0.25, 1e-12);
}

TEST(NavMeshPaths, QuadsAreSplitUntilTheRoomsTightestTurnSpansFourPerQuarterTurn) {
    // 1.5 m paths in a 4 m room turn at a centre-line radius of 1.25 m: a quarter turn is 1.96 m, four quads of 0.49 m.
    EXPECT_NEAR(pathQuadLengthLimit(1.5, 4.0), 0.5 * M_PI * 1.25 / 4.0, 1e-12);
    EXPECT_TRUE(std::isinf(pathQuadLengthLimit(1.5, 0.0)));   // no room given: no split
    EXPECT_NEAR(pathQuadLengthLimit(3.0, 4.0), 0.5 * M_PI * 1.5 / 4.0, 1e-12);  // never under half the width
    Scene scene;
    addCorridor(scene, {10, 2}, {1, 0}, 20, 3);
    const GeneratedPathNetwork asked = paths(scene, 1.5, 0.75), room = paths(scene, 1.5, 0.75, true, 4.0),
                               large = paths(scene, 1.5, 0.75, true, 12.0);
    ASSERT_TRUE(asked.followsPaths && room.followsPaths) << room.gridReason;
    EXPECT_EQ(asked.splits, 0);
    EXPECT_EQ(large.splits, 0) << "a 12 m room turns 1.5 m paths at 5.25 m: 0.75 m quads are short enough";
    EXPECT_EQ(room.splits, 1);
    EXPECT_DOUBLE_EQ(room.quadLength, 0.375);
    EXPECT_EQ(room.navmesh.mesh.faces.size(), 4 * asked.navmesh.mesh.faces.size());
    const NavMesh a = NavMesh::fromRaw(asked.navmesh.mesh, "asked"), r = NavMesh::fromRaw(room.navmesh.mesh, "room");
    EXPECT_NEAR(r.walkableArea(), a.walkableArea(), 1e-9);
    EXPECT_NE(describePathQuads(room).find("4 across"), std::string::npos) << describePathQuads(room);
    EXPECT_NE(describePathQuads(room).find("split in four"), std::string::npos) << describePathQuads(room);
}

}  // namespace
}  // namespace foldvr

