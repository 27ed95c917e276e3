// Navigation-mesh generation from the walkable floor: the walkable area of a known room, head room, slopes.
#include <gtest/gtest.h>

#include <cmath>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/navmesh/navmesh_autogen.h"
#include "foldvr/core/project/context.h"
#include "foldvr/runtime/errors.h"
#include "scene_builders.h"

namespace foldvr {
namespace {

using test::addQuad;

// An axis-aligned box from lo to hi: its six faces.
void addBox(Scene& s, glm::vec3 lo, glm::vec3 hi) {
    const glm::vec3 c = 0.5f * (lo + hi), h = 0.5f * (hi - lo);
    addQuad(s, c + glm::vec3(0, h.y, 0), {h.x, 0, 0}, {0, 0, -h.z});  // top, facing +Y
    addQuad(s, c - glm::vec3(0, h.y, 0), {h.x, 0, 0}, {0, 0, h.z});   // bottom
    addQuad(s, c + glm::vec3(h.x, 0, 0), {0, 0, -h.z}, {0, h.y, 0});
    addQuad(s, c - glm::vec3(h.x, 0, 0), {0, 0, h.z}, {0, h.y, 0});
    addQuad(s, c + glm::vec3(0, 0, h.z), {h.x, 0, 0}, {0, h.y, 0});
    addQuad(s, c - glm::vec3(0, 0, h.z), {-h.x, 0, 0}, {0, h.y, 0});
}

// A 10 m x 8 m room (floor at y = 0, ceiling at 3 m, 0.2 m walls) with a 1 m x 2 m crate of 0.8 m in it, at
// coordinates off the generator's grid. Walkable area: 9.6 x 7.6 - 2 = 70.96 m^2.
Scene room() {
    Scene s;
    addQuad(s, {5, 0, 4}, {5, 0, 0}, {0, 0, -4});  // floor, facing +Y
    addQuad(s, {5, 3, 4}, {5, 0, 0}, {0, 0, 4});   // ceiling, facing -Y
    addBox(s, {0, 0, 0}, {10, 3, 0.2f});
    addBox(s, {0, 0, 7.8f}, {10, 3, 8});
    addBox(s, {0, 0, 0}, {0.2f, 3, 8});
    addBox(s, {9.8f, 0, 0}, {10, 3, 8});
    addBox(s, {4.13f, 0, 3.07f}, {5.13f, 0.8f, 5.07f});
    return s;
}

TEST(NavMeshAutogen, KnownRoomGivesItsWalkableAreaWithinFivePercent) {
    RecordingContext context;
    NavMeshGenerationParameters p;
    p.cellSize = 0.25;
    const GeneratedNavMesh g = generateNavMesh(room(), p, "room", context);
    EXPECT_NEAR(g.floorHeight, 0.0, 1e-9);
    const NavMesh mesh = NavMesh::fromRaw(g.mesh, "generated");  // valid: validates or throws
    const double truth = 9.6 * 7.6 - 2.0;
    EXPECT_NEAR(mesh.walkableArea(), truth, 0.05 * truth);
    // Nothing under the crate (0.8 m of head room) or on it (not at the floor height).
    for (size_t f = 0; f < mesh.faceCount(); ++f) {
        const glm::dvec2 c = mesh.faceCentroid(int(f));
        EXPECT_FALSE(c.x > 4.3 && c.x < 4.95 && c.y > 3.25 && c.y < 4.9) << "cell at " << c.x << ", " << c.y;
    }
    std::printf("  walkable area %.2f m^2 (truth %.2f), %zu quads\n", mesh.walkableArea(), truth, mesh.faceCount());
}

TEST(NavMeshAutogen, LowCeilingOrSteepFloorIsNotWalkable) {
    RecordingContext context;
    Scene low;
    addQuad(low, {2, 0, 2}, {2, 0, 0}, {0, 0, -2});
    addQuad(low, {2, 1.5f, 2}, {2, 0, 0}, {0, 0, 2});  // a 1.5 m ceiling: under the 2 m head clearance
    EXPECT_THROW(generateNavMesh(low, {}, "low", context), InputError);
    Scene ramp;  // a 40 degree slope only
    const float rise = std::tan(40.0f * float(M_PI) / 180.0f) * 2.0f;
    addQuad(ramp, {2, rise, 2}, {0, 0, -2}, {2, rise, 0});
    try {
        generateNavMesh(ramp, {}, "ramp.gltf", context);
        FAIL() << "a 40 degree ramp is steeper than the 30 degree default";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("ramp.gltf"), std::string::npos) << e.what();
    }
}

TEST(NavMeshAutogen, KeepsTheLargestConnectedPiece) {
    Scene s;
    addQuad(s, {3, 0, 2}, {3, 0, 0}, {0, 0, -2});   // 6 x 4 m
    addQuad(s, {10, 0, 2}, {1, 0, 0}, {0, 0, -1});  // a 2 x 2 m island 3 m away
    RecordingContext context;
    const GeneratedNavMesh g = generateNavMesh(s, {}, "islands", context);
    EXPECT_EQ(g.walkableCells, 24u + 4u);
    EXPECT_EQ(g.keptCells, 24u);
    EXPECT_NEAR(NavMesh::fromRaw(g.mesh, "generated").walkableArea(), 24.0, 1e-9);
}

TEST(NavMeshAutogen, BadParametersNameTheSource) {
    RecordingContext context;
    NavMeshGenerationParameters p;
    p.cellSize = 0.0;
    try {
        generateNavMesh(room(), p, "scene.gltf", context);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("scene.gltf: cell size"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace foldvr
