// Step 3 (redirection.h): the global step's face copies and batches, the feature buffer TB, the CPU vertex program
// (identity and rigid foldings are reproduced exactly, density 0 keeps the global map, the Eq. 6 clamp) and the
// geodesic radius of the quads drawn around the user.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include <glm/geometric.hpp>

#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/metrics/distortion_metrics.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/bezier_map.h"
#include "mesh_builders.h"
#include "test_support.h"

namespace foldvr {
namespace {

using test::MeshBuilder;
using test::lShape;

using Warp = std::function<glm::dvec2(glm::dvec2)>;

// Navigation mesh from axis-aligned boxes [x0,x1] x [z0,z1], sharing vertices with equal coordinates.
NavMesh strip() {  // three unit cells along x: [0, 3] x [0, 1]
    MeshBuilder b;
    for (int i = 0; i < 3; ++i) b.box(i, 0, i + 1, 1);
    return b.build("strip");
}

NavMesh corridors() { return test::thinWallCorridors(); }

BezierMap warpedMap(const NavMesh& m, const Warp& warp) {
    std::vector<glm::dvec2> vertices(m.vertexCount()), midpoints;
    for (size_t v = 0; v < vertices.size(); ++v) vertices[v] = warp(m.vertex(int(v)));
    for (const InteriorEdge& e : m.interiorEdges()) midpoints.push_back(warp(0.5 * (m.vertex(e.v0) + m.vertex(e.v1))));
    return BezierMap(m.quadMesh(), vertices, midpoints);
}

// Rotation by 30 degrees and a translation: a rigid folding.
glm::dvec2 rigid(glm::dvec2 p) {
    const double c = std::cos(0.5235987755982988), s = std::sin(0.5235987755982988);
    return glm::dvec2(c * p.x - s * p.y, s * p.x + c * p.y) + glm::dvec2(2.0, -1.0);
}

// Loose triangles (three vertices each), one range.
struct SceneBuilder {
    Scene scene;
    void triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
        for (const glm::vec3& p : {a, b, c}) {
            scene.indices.push_back(std::uint32_t(scene.vertices.size()));
            scene.vertices.push_back({p, glm::vec3(0, 1, 0), glm::vec2(p.x, p.z)});
        }
    }
    void quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
        triangle(a, b, c);
        triangle(a, c, d);
    }
    // A floor [x0,x1] x [z0,z1] at y = 0 cut into cells of `step` metres.
    void floor(float x0, float z0, float x1, float z1, float step) {
        for (float x = x0; x < x1 - 1e-4f; x += step)
            for (float z = z0; z < z1 - 1e-4f; z += step)
                quad({x, 0, z}, {x, 0, z + step}, {x + step, 0, z + step}, {x + step, 0, z});
    }
    Scene done() {
        scene.ranges = {{0, std::uint32_t(scene.indices.size()), -1, true}};
        return scene;
    }
};

// The floor of the strip plus a wall outside M at z = -0.5 (2 m high) and one at x = 3.5.
Scene stripScene() {
    SceneBuilder b;
    b.floor(0, 0, 3, 1, 0.5f);
    b.quad({0, 0, -0.5f}, {0, 2, -0.5f}, {3, 2, -0.5f}, {3, 0, -0.5f});
    b.quad({3.5f, 0, 0}, {3.5f, 2, 0}, {3.5f, 2, 1}, {3.5f, 0, 1});
    return b.done();
}

Atlas atlasOf(const Scene& scene) {
    RecordingContext context;
    return buildAtlas(scene, AtlasOptions{}, context);
}

// f per atlas texel from its world position (0 on empty texels).
FeatureMap featuresOf(const Scene& scene, const Atlas& atlas, const std::function<float(glm::vec3)>& f) {
    FeatureMap map;
    map.f.assign(atlas.texelTriangle.size(), 0.0f);
    map.g.assign(atlas.texelTriangle.size(), 0.0f);
    for (size_t t = 0; t < map.f.size(); ++t)
        if (atlas.texelTriangle[t] >= 0) map.f[t] = f(atlas.texelPosition(scene, t));
    return map;
}

float varyingFeatures(glm::vec3 p) { return 0.35f + 0.3f * std::sin(3.0f * p.x) * std::cos(2.0f * p.z + p.y); }

RedirectedScene build(const Scene& scene, const NavMesh& m, const BezierMap& map, const FeatureMap& features,
                      const Atlas& atlas, const RenderParameters& parameters = {}) {
    RecordingContext context;
    return buildRedirectedScene(scene, m, map, atlas, features, parameters, context);
}

// The strip's scene redirected by the identity folding.
RedirectedScene identityStrip() {
    const NavMesh m = strip();
    const BezierMap map = warpedMap(m, [](glm::dvec2 p) { return p; });
    const Scene scene = stripScene();
    const Atlas atlas = atlasOf(scene);
    return build(scene, m, map, featuresOf(scene, atlas, varyingFeatures), atlas);
}

TEST(Redirect, IdentityFoldingKeepsEveryVertex) {
    const RedirectedScene rs = identityStrip();
    ASSERT_EQ(rs.vertices.size(), 3 * rs.tessellatedTriangles);  // nothing copied on a strip
    EXPECT_EQ(rs.copiedFaces, 0u);
    size_t withDensity = 0;
    for (const bool refinement : {true, false}) {
        RenderParameters parameters;
        parameters.refinement = refinement;
        for (const RedirectedVertex& v : rs.vertices) {
            EXPECT_NEAR(v.mapped.x, v.position.x, 1e-5);
            EXPECT_NEAR(v.mapped.y, v.position.z, 1e-5);
            const glm::vec3 r = redirectVertex(v, rs.featureBuffer, parameters);
            EXPECT_NEAR(r.x, v.position.x, 1e-5);
            EXPECT_NEAR(r.y, v.position.y, 0.0);
            EXPECT_NEAR(r.z, v.position.z, 1e-5);
            if (refinement && rs.featureBuffer.density[rs.featureBuffer.texelAt({v.position.x, v.position.z})] > 0)
                ++withDensity;
        }
    }
    EXPECT_GT(withDensity, rs.vertices.size() / 2);  // the refinement really ran
}

TEST(Redirect, EveryVertexKnowsItsDistanceOffItsHomeQuad) {
    // The fog adds it to the distance along M: 0 on the floor of M, the walls 0.5 m beside and beyond the strip at
    // their distance from their own home quad (unit cell [h, h + 1] x [0, 1]).
    const RedirectedScene rs = identityStrip();
    size_t beside = 0;
    for (const RedirectedBatch& batch : rs.batches)
        for (std::uint32_t i = batch.firstVertex; i < batch.firstVertex + batch.vertexCount; ++i) {
            const RedirectedVertex& v = rs.vertices[i];
            const double h = batch.homeQuad;
            const double dx = std::max({h - v.position.x, 0.0, v.position.x - (h + 1)});
            const double dz = std::max({0.0 - v.position.z, 0.0, v.position.z - 1.0});
            EXPECT_NEAR(v.offMesh, std::hypot(dx, dz), 1e-5) << "vertex at " << v.position.x << ", " << v.position.z;
            EXPECT_GE(v.homeST.x, 0.0f);
            EXPECT_LE(v.homeST.y, 1.0f);
            beside += v.offMesh >= 0.5f - 1e-5f;
        }
    EXPECT_GT(beside, 0u);
}

TEST(Redirect, RigidFoldingGivesTheRigidMotion) {
    const NavMesh m = strip();
    const BezierMap map = warpedMap(m, rigid);
    const Scene scene = stripScene();
    const Atlas atlas = atlasOf(scene);
    const RedirectedScene rs = build(scene, m, map, featuresOf(scene, atlas, varyingFeatures), atlas);
    for (const bool refinement : {true, false}) {
        RenderParameters parameters;
        parameters.refinement = refinement;
        for (const RedirectedVertex& v : rs.vertices) {
            const glm::dvec2 expected = rigid({v.position.x, v.position.z});
            EXPECT_NEAR(v.mapped.x, expected.x, 1e-4);
            EXPECT_NEAR(v.mapped.y, expected.y, 1e-4);
            const glm::vec3 r = redirectVertex(v, rs.featureBuffer, parameters);
            EXPECT_NEAR(r.x, expected.x, 1e-4);
            EXPECT_NEAR(r.z, expected.y, 1e-4);
            EXPECT_EQ(r.y, v.position.y);
        }
    }
}

TEST(Redirect, ZeroDensityKeepsTheGlobalMap) {
    const NavMesh m = strip();
    // A bend: not rigid, so the refinement would move vertices if the density allowed it.
    const BezierMap map = warpedMap(m, [](glm::dvec2 p) { return glm::dvec2(p.x, p.y + 0.2 * p.x * p.x); });
    const Scene scene = stripScene();
    const Atlas atlas = atlasOf(scene);
    RenderParameters parameters;  // rMin = 0.1
    const RedirectedScene rs = build(scene, m, map, featuresOf(scene, atlas, [](glm::vec3) { return 0.05f; }), atlas);
    for (const float d : rs.featureBuffer.density) ASSERT_EQ(d, 0.0f);
    for (const RedirectedVertex& v : rs.vertices) {
        const glm::vec3 r = redirectVertex(v, rs.featureBuffer, parameters);
        EXPECT_EQ(r.x, v.mapped.x);
        EXPECT_EQ(r.z, v.mapped.y);
    }
}

// One texel covering everything: p_max = p'_max = origin, J a rotation by 90 degrees, density 0.5. The vertices
// carry p'_max and J (oneTexelVertex); TB's copies of them are filled alike.
FeatureBuffer oneTexel() {
    FeatureBuffer tb;
    tb.origin = {-50, -50};
    tb.texelSize = 100;
    tb.width = tb.height = 1;
    tb.density = {0.5f};
    tb.localMax = {glm::vec2(0)};
    tb.localMaxMapped = {glm::vec2(0)};
    tb.jacobian = {glm::vec4(0, 1, -1, 0)};  // columns (0, 1) and (-1, 0)
    return tb;
}

RedirectedVertex oneTexelVertex() {
    RedirectedVertex v;
    v.localMaxMapped = glm::vec2(0);
    v.jacobian = glm::vec4(0, 1, -1, 0);  // columns (0, 1) and (-1, 0)
    return v;
}

TEST(Redirect, Eq6ClampsTheScaling) {
    const FeatureBuffer tb = oneTexel();
    RenderParameters parameters;  // sMax = 1.5
    RedirectedVertex v = oneTexelVertex();
    v.position = {4, 0.7f, 0};
    // W(p) = (0, 4); |p'_max - p_r| = 4 > 1.5 |p'_max - p'| = 1.5: p_r = 1.5 p' = (0, 1.5); final = p' + 0.5 (p_r - p').
    v.mapped = {0, 1};
    glm::vec3 r = redirectVertex(v, tb, parameters);
    EXPECT_NEAR(r.x, 0.0, 1e-6);
    EXPECT_NEAR(r.z, 1.25, 1e-6);
    EXPECT_EQ(r.y, 0.7f);
    // Within the limit (4 / 3 < 1.5): p_r = W(p) = (0, 4); final = (0, 3.5).
    v.mapped = {0, 3};
    r = redirectVertex(v, tb, parameters);
    EXPECT_NEAR(r.x, 0.0, 1e-6);
    EXPECT_NEAR(r.z, 3.5, 1e-6);
    // p' == p'_max: any p_r away from p'_max is clamped onto p'_max.
    v.mapped = {0, 0};
    r = redirectVertex(v, tb, parameters);
    EXPECT_NEAR(r.x, 0.0, 1e-6);
    EXPECT_NEAR(r.z, 0.0, 1e-6);
    // At p_max itself the direction is undefined: the global p'.
    v.position = {0, 0, 0};
    v.mapped = {0.25f, 0.5f};
    r = redirectVertex(v, tb, parameters);
    EXPECT_EQ(r.x, 0.25f);
    EXPECT_EQ(r.z, 0.5f);
}

TEST(FeatureBuffer, TexelAtIsNearestAndClamped) {
    FeatureBuffer tb;
    tb.origin = {1, 2};
    tb.texelSize = 0.5;
    tb.width = 4;
    tb.height = 3;
    EXPECT_EQ(tb.texelAt({1.1, 2.1}), 0u);
    EXPECT_EQ(tb.texelAt({2.6, 3.4}), 2u * 4u + 3u);
    EXPECT_EQ(tb.texelAt({-100, -100}), 0u);
    EXPECT_EQ(tb.texelAt({100, 100}), 11u);
    EXPECT_EQ(tb.texelAt({1.75, 1e30}), 2u * 4u + 1u);
}

TEST(FeatureBuffer, LocalMaximumFindsTheHighPatch) {
    const NavMesh m = strip();
    const BezierMap map = warpedMap(m, [](glm::dvec2 p) { return p; });
    SceneBuilder b;
    b.floor(0, 0, 3, 1, 0.25f);
    const Scene scene = b.done();
    const Atlas atlas = atlasOf(scene);
    // One high patch [1.4, 1.6] x [0.4, 0.6]; f = 0.2 elsewhere.
    auto onPatch = [](glm::dvec2 p, double grow) {
        return p.x >= 1.4 - grow && p.x <= 1.6 + grow && p.y >= 0.4 - grow && p.y <= 0.6 + grow;
    };
    const FeatureMap features =
        featuresOf(scene, atlas, [&](glm::vec3 p) { return onPatch({p.x, p.z}, 0.0) ? 1.0f : 0.2f; });
    RenderParameters parameters;  // window 1 m, 20 texels / m
    RedirectedScene rs = build(scene, m, map, features, atlas, parameters);
    RecordingContext context;
    mapLocalMaxima(rs.featureBuffer, map, context);
    const FeatureBuffer& tb = rs.featureBuffer;
    ASSERT_GT(tb.width, 0);
    // The buffer covers M plus the window and 2 m.
    EXPECT_LE(tb.origin.x, -3.0 + 1e-9);
    EXPECT_GE(tb.origin.x + tb.width * tb.texelSize, 6.0 - 1e-9);
    // Slack for the splat (half an atlas texel, 5 cm) and the texel centre (2.5 cm).
    const double slack = 0.1;
    size_t checked = 0;
    for (int y = 0; y < tb.height; ++y)
        for (int x = 0; x < tb.width; ++x) {
            const size_t t = size_t(y) * size_t(tb.width) + size_t(x);
            const glm::dvec2 c = tb.origin + tb.texelSize * glm::dvec2(x + 0.5, y + 0.5);
            const glm::dvec2 pMax(tb.localMax[t]);
            if (std::max(std::abs(c.x - 1.5), std::abs(c.y - 0.5)) <= 0.5 - slack) {
                ++checked;
                EXPECT_TRUE(onPatch(pMax, slack)) << "texel at " << c.x << ", " << c.y;
                EXPECT_NEAR(tb.localMaxMapped[t].x, pMax.x, 1e-5);  // identity map at p_max
                EXPECT_NEAR(tb.jacobian[t].x, 1.0, 1e-5);
                EXPECT_NEAR(tb.jacobian[t].y, 0.0, 1e-5);
            }
            if (std::max(std::abs(c.x - 1.5), std::abs(c.y - 0.5)) > 0.5 + 2 * slack && c.x > 0.1 && c.x < 2.9 &&
                c.y > 0.1 && c.y < 0.9) {
                EXPECT_FALSE(onPatch(pMax, slack));
                EXPECT_NEAR(tb.density[t], 0.2f, 1e-5);  // (0.2 - 0.1) / (0.6 - 0.1)
            }
        }
    EXPECT_GT(checked, 100u);
    EXPECT_FLOAT_EQ(tb.density[tb.texelAt({1.5, 0.5})], 1.0f);
}

// The homes of the paper's map: each face from its nearest quad (and once per side of a thin wall).
RenderParameters fixedHomes() {
    RenderParameters p;
    p.homesPerFrame = false;  // the default; said here, since the tests below depend on it
    return p;
}

// A floor triangle in the left corridor of corridors() and one on top of the thin wall between the corridors.
Scene floorAndThinWall() {
    SceneBuilder b;
    b.triangle({0.2f, 0, 5.2f}, {0.8f, 0, 5.8f}, {0.8f, 0, 5.2f});   // floor of the left corridor
    b.triangle({1.05f, 2, 5}, {1.25f, 2, 5}, {1.15f, 2, 5.2f});       // top of the wall between the corridors
    return b.done();
}

TEST(Redirect, ThinWallFaceIsDrawnOncePerCorridor) {
    const NavMesh m = corridors();
    const BezierMap map = warpedMap(m, [](glm::dvec2 p) { return p; });
    const Scene scene = floorAndThinWall();
    const Atlas atlas = atlasOf(scene);
    const RedirectedScene rs = build(scene, m, map, featuresOf(scene, atlas, varyingFeatures), atlas, fixedHomes());
    EXPECT_EQ(rs.copiedFaces, 1u);
    ASSERT_EQ(rs.vertices.size(), 9u);
    // Batches: ordered by home quad, contiguous, covering every vertex; the two wall copies have different homes
    // in different corridors (left quads have x < 1, right ones x > 1.3).
    std::uint32_t next = 0;
    int lastHome = -1;
    int left = 0, right = 0;
    for (const RedirectedBatch& batch : rs.batches) {
        EXPECT_EQ(batch.firstVertex, next);
        EXPECT_GE(batch.homeQuad, lastHome);
        lastHome = batch.homeQuad;
        next += batch.vertexCount;
        (m.faceCentroid(batch.homeQuad).x < 1.0 ? left : right) += int(batch.vertexCount / 3);
    }
    EXPECT_EQ(next, 9u);
    EXPECT_EQ(left, 2);
    EXPECT_EQ(right, 1);
}

TEST(Redirect, EachCopyTakesTheLocalMaximumInItsOwnHomeRegion) {
    const NavMesh m = corridors();
    // The right corridor moved 0.5 m away (the joining row's middle cell stretched): the two corridors' regions map
    // the thin wall between them differently, so the wall's copies must not share one p'_max.
    const BezierMap map = warpedMap(m, [](glm::dvec2 p) { return p.x > 1.15 ? p + glm::dvec2(0.5, 0) : p; });
    const Scene scene = floorAndThinWall();
    const Atlas atlas = atlasOf(scene);
    const RedirectedScene rs = build(scene, m, map, featuresOf(scene, atlas, varyingFeatures), atlas, fixedHomes());
    ASSERT_EQ(rs.copiedFaces, 1u);
    ASSERT_EQ(rs.vertices.size(), 9u);
    const FeatureBuffer& tb = rs.featureBuffer;
    // Per wall vertex (by its virtual position), p'_max of each copy.
    std::map<std::pair<float, float>, std::vector<glm::dvec2>> wallCopies;
    for (const RedirectedBatch& batch : rs.batches)
        for (std::uint32_t i = batch.firstVertex; i < batch.firstVertex + batch.vertexCount; ++i) {
            const RedirectedVertex& v = rs.vertices[i];
            const glm::dvec2 pMax(tb.localMax[tb.texelAt({v.position.x, v.position.z})]);
            const glm::dvec2 expected(glm::vec2(map.mapFrom(batch.homeQuad, pMax)));  // as stored, in float
            EXPECT_NEAR(v.localMaxMapped.x, expected.x, 1e-9) << "vertex " << i;
            EXPECT_NEAR(v.localMaxMapped.y, expected.y, 1e-9) << "vertex " << i;
            // J: the derivative of the same home's map at p_max.
            const double h = 1e-4;
            const glm::dvec2 dx = (map.mapFrom(batch.homeQuad, pMax + glm::dvec2(h, 0)) -
                                   map.mapFrom(batch.homeQuad, pMax - glm::dvec2(h, 0))) / (2 * h);
            const glm::dvec2 dz = (map.mapFrom(batch.homeQuad, pMax + glm::dvec2(0, h)) -
                                   map.mapFrom(batch.homeQuad, pMax - glm::dvec2(0, h))) / (2 * h);
            EXPECT_NEAR(v.jacobian.x, dx.x, 1e-3) << "vertex " << i;
            EXPECT_NEAR(v.jacobian.y, dx.y, 1e-3) << "vertex " << i;
            EXPECT_NEAR(v.jacobian.z, dz.x, 1e-3) << "vertex " << i;
            EXPECT_NEAR(v.jacobian.w, dz.y, 1e-3) << "vertex " << i;
            if (v.position.y > 1.0f) wallCopies[{v.position.x, v.position.z}].push_back(glm::dvec2(v.localMaxMapped));
        }
    ASSERT_EQ(wallCopies.size(), 3u);
    double spread = 0.0;  // how far the two copies' p'_max lie apart: the split the old shared TB value ignored
    for (const auto& [position, copies] : wallCopies) {
        ASSERT_EQ(copies.size(), 2u);
        spread = std::max(spread, glm::length(copies[0] - copies[1]));
    }
    EXPECT_GT(spread, 0.1);
}

// The drawn copy (index of its first vertex) of every face piece with several homes, for a user at `user`.
std::vector<std::uint32_t> drawnCopies(const RedirectedScene& rs, const NavMesh& m, glm::dvec2 user, double radius) {
    std::vector<std::uint32_t> bits, drawn;
    chooseHomes(rs.homeChoices, homeDistancesAround(m.quadMesh(), m.locate(user), user, radius), rs.vertices.size() / 3, bits);
    for (const std::uint32_t t : rs.homeChoices.copy)
        if (bits[t / 32] & (1u << (t % 32))) drawn.push_back(3 * t);
    return drawn;
}

TEST(Redirect, AFaceBetweenTwoArmsIsDrawnFromTheArmTheUserStandsOn) {
    // The two corridors are the arms of a U (joined at z > 10). The right arm is folded 0.5 m away: its frame maps
    // the left corridor's floor 0.5 m beside where the left arm's frame puts it.
    const NavMesh m = corridors();
    const BezierMap map = warpedMap(m, [](glm::dvec2 p) { return p.x > 1.15 ? p + glm::dvec2(0.5, 0) : p; });
    const Scene scene = floorAndThinWall();
    const Atlas atlas = atlasOf(scene);
    RenderParameters parameters;  // homes per frame, within the draw radius
    parameters.homesPerFrame = true;
    const RedirectedScene rs = build(scene, m, map, featuresOf(scene, atlas, varyingFeatures), atlas, parameters);
    // Both faces lie within the radius of both arms: a copy per arm, one group each; the wall (straight below the
    // joining row's middle quad, 4.9 m off) also gets a copy from there, the floor (below the row's left quad,
    // whose neighbour down the arm is nearer) does not.
    ASSERT_EQ(rs.homeChoices.groups(), 2u);
    ASSERT_EQ(rs.vertices.size(), 15u);
    // The paper's homes lead each group: the floor's nearest quad, the wall's two sides.
    std::vector<std::uint32_t> fixedCounts = rs.homeChoices.fixed;
    std::sort(fixedCounts.begin(), fixedCounts.end());
    EXPECT_EQ(fixedCounts, (std::vector<std::uint32_t>{1, 2}));
    const auto floorCopy = [&](const std::vector<std::uint32_t>& drawn) {
        for (const std::uint32_t first : drawn)
            if (rs.vertices[first].position.y < 1.0f) return rs.vertices[first];
        ADD_FAILURE() << "no floor copy drawn";
        return RedirectedVertex{};
    };
    // In the left arm: drawn from it, where the left arm's map puts it (the identity).
    const std::vector<std::uint32_t> fromLeft = drawnCopies(rs, m, {0.5, 5.5}, parameters.geodesicRadius);
    ASSERT_EQ(fromLeft.size(), 2u);  // one copy of each face
    const RedirectedVertex left = floorCopy(fromLeft);
    EXPECT_NEAR(left.mapped.x, left.position.x, 1e-5);
    // In the right arm, 11 m away along M (beyond the radius): drawn from the right arm, 0.5 m over.
    const std::vector<std::uint32_t> fromRight = drawnCopies(rs, m, {1.8, 5.5}, parameters.geodesicRadius);
    ASSERT_EQ(fromRight.size(), 2u);
    const RedirectedVertex right = floorCopy(fromRight);
    EXPECT_NEAR(right.mapped.x, right.position.x + 0.5, 1e-5);
    EXPECT_NEAR(right.mapped.y, right.position.z, 1e-5);
    // With fixed homes the floor is drawn from the left arm whichever arm the user is in.
    const RedirectedScene fixed = build(scene, m, map, featuresOf(scene, atlas, varyingFeatures), atlas, fixedHomes());
    for (const RedirectedVertex& v : fixed.vertices)
        if (v.position.y < 1.0f) EXPECT_NEAR(v.mapped.x, v.position.x, 1e-5);
}

TEST(Redirect, HomesAreSoughtOnlyWithinTheDrawRadius) {
    // Homes are sought within the draw radius (no fog here) plus half a cell of the home search (a quarter of a
    // 1 m quad's edge limit, 0.35 m). The right arm is 0.7 m from the floor triangle's centroid, 0.55 m from its
    // cell's centre: in reach at 1.5 m, not at 0.1 m, where the floor has one home. The right arm is folded 0.5 m
    // away, so that its frame places the floor elsewhere.
    const NavMesh m = corridors();
    const BezierMap map = warpedMap(m, [](glm::dvec2 p) { return p.x > 1.15 ? p + glm::dvec2(0.5, 0) : p; });
    const Scene scene = floorAndThinWall();
    const Atlas atlas = atlasOf(scene);
    RenderParameters near;
    near.homesPerFrame = true;
    near.fogDistance = 0.0;
    near.geodesicRadius = 1.5;
    RenderParameters tight = near;
    tight.geodesicRadius = 0.1;
    const RedirectedScene wide = build(scene, m, map, featuresOf(scene, atlas, varyingFeatures), atlas, near);
    const RedirectedScene narrow = build(scene, m, map, featuresOf(scene, atlas, varyingFeatures), atlas, tight);
    EXPECT_EQ(wide.vertices.size(), 12u);
    EXPECT_EQ(narrow.vertices.size(), 9u);  // the floor once, the wall once per side as with fixed homes
}

TEST(Redirect, TheIdentityFoldingGivesNoFaceASecondHome) {
    // Every quad's frame is the identity: each home places a face where the nearest does, so no copies are made
    // and the scene is drawn exactly as with fixed homes.
    const NavMesh m = corridors();
    const BezierMap map = warpedMap(m, [](glm::dvec2 p) { return p; });
    const Scene scene = floorAndThinWall();
    const Atlas atlas = atlasOf(scene);
    RenderParameters parameters;
    parameters.homesPerFrame = true;
    const RedirectedScene perFrame = build(scene, m, map, featuresOf(scene, atlas, varyingFeatures), atlas, parameters);
    const RedirectedScene fixed = build(scene, m, map, featuresOf(scene, atlas, varyingFeatures), atlas, fixedHomes());
    EXPECT_EQ(perFrame.homeChoices.groups(), 1u);  // the thin wall's two sides, which fixed homes copy too
    ASSERT_EQ(perFrame.vertices.size(), fixed.vertices.size());
    for (size_t i = 0; i < fixed.vertices.size(); ++i) EXPECT_EQ(perFrame.vertices[i].mapped, fixed.vertices[i].mapped);
}

// --- Tessellation of scene triangles (tessellateForRedirection) ---------------------------------------------------

// Undirected edges (by vertex index) of the triangles in `indices`, with how many triangles use each.
std::map<std::pair<std::uint32_t, std::uint32_t>, int> edgeUses(const std::vector<std::uint32_t>& indices) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (size_t t = 0; t + 3 <= indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = indices[t + size_t(k)], b = indices[t + size_t((k + 1) % 3)];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    return uses;
}

double area3(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    return 0.5 * glm::length(glm::cross(glm::dvec3(b - a), glm::dvec3(c - a)));
}

TEST(Tessellation, CutsLongTopViewEdgesWithoutTJunctions) {
    // A 4 x 4 m floor of two triangles sharing the diagonal (indexed), and a 4 m long, 3 m high wall quad.
    Scene scene;
    for (const glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(0, 0, 4), glm::vec3(4, 0, 4), glm::vec3(4, 0, 0),
                              glm::vec3(0, 0, -1), glm::vec3(0, 3, -1), glm::vec3(4, 3, -1), glm::vec3(4, 0, -1)})
        scene.vertices.push_back({p, glm::vec3(0, 1, 0), glm::vec2(p.x, p.z)});
    scene.indices = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
    scene.ranges = {{0, 6, -1, true}, {6, 6, -1, true}};
    const double maxEdge = 0.5;
    const TessellatedTriangles t = tessellateForRedirection(scene, maxEdge);
    EXPECT_EQ(t.capped, 0u);
    ASSERT_EQ(t.indices.size(), 3 * t.rangeOfTriangle.size());
    double floorArea = 0, wallArea = 0;
    std::vector<std::uint32_t> floorIndices;
    for (size_t i = 0; i < t.rangeOfTriangle.size(); ++i) {
        const SceneVertex* v[3] = {&t.vertices[t.indices[3 * i]], &t.vertices[t.indices[3 * i + 1]], &t.vertices[t.indices[3 * i + 2]]};
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 d = v[(k + 1) % 3]->position - v[k]->position;
            EXPECT_LE(std::hypot(d.x, d.z), maxEdge + 1e-6) << "triangle " << i;
        }
        // The UV is the (x, z) the builder gave: interpolated, not lost.
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(glm::length(v[k]->uv - glm::vec2(v[k]->position.x, v[k]->position.z)), 0.0, 1e-5);
        const double a = area3(v[0]->position, v[1]->position, v[2]->position);
        (t.rangeOfTriangle[i] == 0 ? floorArea : wallArea) += a;
        if (t.rangeOfTriangle[i] == 0) floorIndices.insert(floorIndices.end(), &t.indices[3 * i], &t.indices[3 * i] + 3);
        // Same winding as the source triangle: the floor's normal (counter-clockwise seen from +Y) stays.
        if (t.rangeOfTriangle[i] == 0) {
            EXPECT_GT(glm::cross(v[1]->position - v[0]->position, v[2]->position - v[0]->position).y, 0.0f);
        }
    }
    EXPECT_NEAR(floorArea, 16.0, 1e-4);
    EXPECT_NEAR(wallArea, 12.0, 1e-4);
    // The wall's edges are cut along x only: its pieces span its whole height (vertical extent is never cut).
    EXPECT_GE(wallArea / 12.0, 1.0 - 1e-9);
    // Conforming: inside the floor every edge is used by exactly two triangles (a T-junction would leave an edge
    // used once inside), on its border by one; the border of 16 m is cut into pieces of at most 0.5 m.
    size_t border = 0;
    for (const auto& [edge, uses] : edgeUses(floorIndices)) {
        const glm::vec3 a = t.vertices[edge.first].position, b = t.vertices[edge.second].position;
        const bool onBorder = (a.x == 0 && b.x == 0) || (a.x == 4 && b.x == 4) || (a.z == 0 && b.z == 0) || (a.z == 4 && b.z == 4);
        EXPECT_EQ(uses, onBorder ? 1 : 2) << "edge " << a.x << "," << a.z << " - " << b.x << "," << b.z;
        border += onBorder;
    }
    EXPECT_GE(border, 32u);
    // Small triangles are left alone.
    const TessellatedTriangles same = tessellateForRedirection(scene, 10.0);
    EXPECT_EQ(same.indices, scene.indices);
    EXPECT_EQ(same.vertices.size(), scene.vertices.size());
}

TEST(Tessellation, APieceLimitBoundsHugeTriangles) {
    Scene scene;
    for (const glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(0, 0, 1000), glm::vec3(1000, 0, 0)})
        scene.vertices.push_back({p, glm::vec3(0, 1, 0), glm::vec2(0)});
    scene.indices = {0, 1, 2};
    scene.ranges = {{0, 3, -1, false}};
    const TessellatedTriangles t = tessellateForRedirection(scene, 0.5, 64);
    EXPECT_EQ(t.rangeOfTriangle.size(), 64u);
    EXPECT_EQ(t.capped, 1u);
}

// --- Tracking and walking (docs/method.md "Tracking")
// -----------------------------------------------------------------------------------------

// A smooth, non-affine folding of a 4 x 3 grid of unit quads: a bend plus a shear that varies along the grid.
glm::dvec2 bend(glm::dvec2 p) { return {p.x + 0.25 * std::sin(1.3 * p.y), p.y + 0.08 * p.x * p.x}; }

TEST(Redirect, MappedFloorIsContinuousAcrossEveryInteriorEdgeOfM) {
    const NavMesh m = test::grid(4, 3);
    const BezierMap map = warpedMap(m, bend);
    // (1) The map itself: samples along every interior edge map alike from both of its quads.
    for (const InteriorEdge& e : m.interiorEdges())
        for (int k = 0; k <= 10; ++k) {
            const glm::dvec2 x = glm::mix(m.vertex(e.v0), m.vertex(e.v1), k / 10.0);
            EXPECT_LT(glm::length(map.mapFrom(e.face0, x) - map.mapFrom(e.face1, x)), 1e-9);
        }
    // (2) The redirected scene: a floor of two 4 x 3 m triangles, cut by the tessellation, mapped per face copy
    // with its own home quad. Every copy of a vertex position must land on the same physical point, with and
    // without refinement, so no crack opens along a quad border or a cut.
    SceneBuilder b;
    b.quad({0, 0, 0}, {0, 0, 3}, {4, 0, 3}, {4, 0, 0});
    const Scene scene = b.done();
    const Atlas atlas = atlasOf(scene);
    const RedirectedScene rs = build(scene, m, map, featuresOf(scene, atlas, varyingFeatures), atlas);
    ASSERT_GT(rs.tessellatedTriangles, 2u * 12u);  // cut to about the quad size
    std::set<int> homes;
    for (const RedirectedBatch& batch : rs.batches) homes.insert(batch.homeQuad);
    EXPECT_EQ(homes.size(), m.faceCount());  // every quad draws part of the floor
    for (const bool refinement : {false, true}) {
        RenderParameters parameters;
        parameters.refinement = refinement;
        std::map<std::tuple<float, float, float>, glm::vec3> seen;
        size_t shared = 0;
        for (const RedirectedVertex& v : rs.vertices) {
            const glm::vec3 r = redirectVertex(v, rs.featureBuffer, parameters);
            const auto [it, added] = seen.try_emplace({v.position.x, v.position.y, v.position.z}, r);
            if (added) continue;
            ++shared;
            EXPECT_LT(glm::length(it->second - r), 1e-5f) << "at " << v.position.x << ", " << v.position.z;
        }
        EXPECT_GT(shared, rs.vertices.size() / 2);
        // Without refinement every vertex is the Bezier map of its position.
        if (!refinement)
            for (const auto& [key, r] : seen) {
                const glm::dvec2 expected = map.map({std::get<0>(key), std::get<2>(key)});
                EXPECT_LT(glm::length(glm::dvec2(r.x, r.z) - expected), 1e-5);
            }
    }
}

TEST(Redirect, ALargeFloorTriangleIsDrawnAroundEveryQuad) {
    // Six unit quads in a row under one 6 x 1 m floor quad (two triangles): without cutting, the floor had two home
    // quads and vanished from any view whose geodesic radius missed them.
    const NavMesh m = test::grid(6, 1);
    const BezierMap map = warpedMap(m, rigid);
    SceneBuilder b;
    b.quad({0, 0, 0}, {0, 0, 1}, {6, 0, 1}, {6, 0, 0});
    const Scene scene = b.done();
    const Atlas atlas = atlasOf(scene);
    const RedirectedScene rs = build(scene, m, map, featuresOf(scene, atlas, varyingFeatures), atlas);
    EXPECT_DOUBLE_EQ(rs.maxEdgeLength, 1.0);
    std::vector<double> areaAt(m.faceCount(), 0.0);
    for (const RedirectedBatch& batch : rs.batches)
        for (std::uint32_t i = batch.firstVertex; i < batch.firstVertex + batch.vertexCount; i += 3)
            areaAt[size_t(batch.homeQuad)] += area3(rs.vertices[i].position, rs.vertices[i + 1].position, rs.vertices[i + 2].position);
    double total = 0;
    for (size_t q = 0; q < areaAt.size(); ++q) {
        EXPECT_GT(areaAt[q], 0.5) << "quad " << q;  // about its own square metre
        EXPECT_LT(areaAt[q], 1.5) << "quad " << q;
        total += areaAt[q];
    }
    EXPECT_NEAR(total, 6.0, 1e-4);  // nothing lost, nothing drawn twice
    // Drawing only the user's quad (radius ~0) still shows the floor under the user.
    const std::vector<int> near = quadsWithinGeodesicRadius(m.quadMesh(), 3, {3.5, 0.5}, 0.01);
    ASSERT_EQ(near, (std::vector<int>{3}));
    EXPECT_GT(areaAt[3], 0.5);
}

TEST(Redirect, HighFeatureDensityMovesTowardTheRigidImageAndZeroChangesNothing) {
    // The strip stretched by 1.4 along x (affine, so the global step stretches every triangle by exactly 1.4). A
    // fine "statue" footprint around (1.5, 0.5) carries high f with one peak at its centre; the floor far from it
    // (x > 2.5) carries f = 0.
    const NavMesh m = strip();
    const BezierMap map = warpedMap(m, [](glm::dvec2 p) { return glm::dvec2(1.4 * p.x, p.y); });
    SceneBuilder b;
    b.floor(1.2f, 0.2f, 1.8f, 0.8f, 0.1f);  // the statue's triangles, 0.1 m
    b.floor(2.6f, 0.2f, 2.9f, 0.8f, 0.1f);  // plain floor
    const Scene scene = b.done();
    const Atlas atlas = atlasOf(scene);
    const auto f = [](glm::vec3 p) {
        if (p.x > 2.5f) return 0.0f;
        return 0.7f + 0.3f * std::exp(-20.0f * ((p.x - 1.5f) * (p.x - 1.5f) + (p.z - 0.5f) * (p.z - 0.5f)));
    };
    const RedirectedScene rs = build(scene, m, map, featuresOf(scene, atlas, f), atlas);
    ASSERT_EQ(rs.copiedFaces, 0u);
    RenderParameters on, off;
    off.refinement = false;
    double statueGlobal = 0, statueRefined = 0;
    size_t statueTriangles = 0;
    for (size_t i = 0; i + 3 <= rs.vertices.size(); i += 3) {
        const RedirectedVertex* v = &rs.vertices[i];
        glm::dvec3 a[3], global[3], refined[3];
        for (int k = 0; k < 3; ++k) {
            a[k] = glm::dvec3(v[k].position);
            global[k] = glm::dvec3(redirectVertex(v[k], rs.featureBuffer, off));
            refined[k] = glm::dvec3(redirectVertex(v[k], rs.featureBuffer, on));
        }
        if (v[0].position.x > 2.5f) {
            // f = 0: the refinement changes nothing, bit for bit.
            for (int k = 0; k < 3; ++k) EXPECT_EQ(refined[k], global[k]);
            continue;
        }
        const double dg = sorkineDistortion(a[0], a[1], a[2], global[0], global[1], global[2]);
        const double dr = sorkineDistortion(a[0], a[1], a[2], refined[0], refined[1], refined[2]);
        EXPECT_NEAR(dg, 1.4, 1e-4);
        EXPECT_LE(dr, dg + 1e-6);
        statueGlobal += dg, statueRefined += dr, ++statueTriangles;
        // Every vertex moves toward p_r = W(p), the rigid image about the shared local maximum.
        for (int k = 0; k < 3; ++k) {
            const size_t t = rs.featureBuffer.texelAt({a[k].x, a[k].z});
            const glm::dvec2 pMax(rs.featureBuffer.localMax[t]);
            EXPECT_LT(glm::length(pMax - glm::dvec2(1.5, 0.5)), 0.1);  // the peak, within an atlas texel
            const glm::dvec2 p(a[k].x, a[k].z), pMaxMapped(1.4 * pMax.x, pMax.y);
            const glm::dvec2 g(global[k].x, global[k].z), r(refined[k].x, refined[k].z);
            // W keeps distances to p_max: the refined vertex is closer to that distance than the global one.
            const double rigidDistance = glm::length(p - pMax);
            EXPECT_LE(std::abs(glm::length(r - pMaxMapped) - rigidDistance), std::abs(glm::length(g - pMaxMapped) - rigidDistance) + 1e-5);
        }
    }
    ASSERT_GT(statueTriangles, 50u);
    statueGlobal /= double(statueTriangles), statueRefined /= double(statueTriangles);
    std::printf("statue under a 1.4 stretch: mean Sorkine distortion %.3f global, %.3f refined\n", statueGlobal, statueRefined);
    EXPECT_LT(statueRefined, statueGlobal - 0.1);
}

TEST(Redirect, RefinementStepIsBoundedByTheLocalMap) {
    // Two corridors beside a thin wall, folded apart (the left one bent and stretched, the right one compressed,
    // moved 2 m to the right and turned), with walls along both sides of the thin wall drawn once per corridor, and
    // features everywhere. Each vertex's step is density (p_r - p'), with |p_r - p'_max| <= |p - p_max| (W is rigid)
    // and Eq. 6; so the step is at most density (|p - p_max| + |p'_max - p'|), and |p'_max - p'| stays within (|J| +
    // 1/2) |p - p_max| of the local map (or the vertex keeps p'). p_max lies within the window: |p - p_max| <= (half
    // + 1) texels * sqrt(2).
    const NavMesh m = corridors();
    const auto fold = [](glm::dvec2 p) {
        if (p.x < 1.15) return glm::dvec2(p.x + 0.1 * std::sin(p.y), 1.2 * p.y);  // bent and stretched
        const double c = std::cos(0.4), s = std::sin(0.4);
        const glm::dvec2 d = (p - glm::dvec2(1.3, 10.5)) * glm::dvec2(1.0, 0.8);  // compressed
        return glm::dvec2(3.3, 10.5) + glm::dvec2(c * d.x - s * d.y, s * d.x + c * d.y);
    };
    const BezierMap map = warpedMap(m, fold);
    SceneBuilder b;
    b.floor(0, 0, 1, 10, 0.5f);
    b.floor(1.3f, 0, 2.3f, 10, 0.5f);
    for (const float x : {1.0f, 1.3f}) b.quad({x, 0, 0}, {x, 2.5f, 0}, {x, 2.5f, 10}, {x, 0, 10});
    b.quad({-0.2f, 0, -0.2f}, {-0.2f, 2.5f, -0.2f}, {2.5f, 2.5f, -0.2f}, {2.5f, 0, -0.2f});  // across both
    const Scene scene = b.done();
    const Atlas atlas = atlasOf(scene);
    const RedirectedScene rs = build(scene, m, map, featuresOf(scene, atlas, varyingFeatures), atlas);
    ASSERT_GT(rs.copiedFaces, 0u);
    const RenderParameters parameters;
    const FeatureBuffer& tb = rs.featureBuffer;
    const int half = int(std::floor(0.5 * parameters.localMaxWindow / tb.texelSize));
    const double window = (half + 1) * tb.texelSize * std::sqrt(2.0);
    double largest = 0;
    for (const RedirectedVertex& v : rs.vertices) {
        const glm::dvec2 p(v.position.x, v.position.z);
        const size_t t = tb.texelAt(p);
        const glm::dvec2 pMax(tb.localMax[t]);
        ASSERT_LE(glm::length(p - pMax), window);
        const glm::vec3 r = redirectVertex(v, tb, parameters);
        const double step = glm::length(glm::dvec2(r.x, r.z) - glm::dvec2(v.mapped));
        largest = std::max(largest, step);
        const glm::dmat2 j(v.jacobian.x, v.jacobian.y, v.jacobian.z, v.jacobian.w);
        if (j == glm::dmat2(0.0)) {
            EXPECT_EQ(step, 0.0);
            continue;
        }
        const double jNorm = std::sqrt(glm::dot(j[0], j[0]) + glm::dot(j[1], j[1]));  // Frobenius >= spectral
        EXPECT_LE(glm::length(glm::dvec2(v.localMaxMapped) - glm::dvec2(v.mapped)), (jNorm + 0.5) * glm::length(p - pMax) + 1e-5);
        EXPECT_LE(step, tb.density[t] * (1.5 + jNorm) * glm::length(p - pMax) + 1e-5);
    }
    std::printf("largest refinement step %.3f m (window bound %.3f m), %zu seam vertices\n", largest, window, rs.seamVertices);
}


TEST(FeatureBuffer, PerFrameWindowEqualsTheWholeSceneBuffer) {
    // The per-frame TB around any point is the whole-scene TB's window: same density and p_max on every texel, also
    // where the window is clipped by the buffer's border or lies partly outside it.
    const NavMesh m = test::grid(6, 4);
    const BezierMap map = warpedMap(m, bend);
    SceneBuilder b;
    b.floor(0, 0, 6, 4, 0.5f);
    b.quad({0, 0, -0.5f}, {0, 2, -0.5f}, {6, 2, -0.5f}, {6, 0, -0.5f});
    const Scene scene = b.done();
    const Atlas atlas = atlasOf(scene);
    // Plateaus of equal f too, so ties must break alike.
    const auto f = [](glm::vec3 p) { return std::floor(3.0f * varyingFeatures(p)) / 3.0f; };
    const RedirectedScene rs = build(scene, m, map, featuresOf(scene, atlas, f), atlas);
    const FeatureBuffer& global = rs.featureBuffer;
    ASSERT_EQ(global.topView.size(), size_t(global.width) * size_t(global.height));
    FeatureBuffer window;
    for (const glm::dvec2 centre : {glm::dvec2(3, 2), glm::dvec2(0.3, 3.9), glm::dvec2(-4, 2), glm::dvec2(5.5, 0.2)}) {
        featureBufferAround(global, centre, 1.7, RenderParameters{}, window);
        ASSERT_GT(window.width, 0);
        EXPECT_LE(window.width, int(2 * 1.7 / global.texelSize) + 2);
        size_t checked = 0;
        for (int y = 0; y < window.height; ++y)
            for (int x = 0; x < window.width; ++x) {
                const glm::dvec2 c = window.origin + window.texelSize * (glm::dvec2(window.offset) + glm::dvec2(x + 0.5, y + 0.5));
                const size_t g = global.texelAt(c), w = size_t(y) * size_t(window.width) + size_t(x);
                ASSERT_EQ(window.density[w], global.density[g]);
                ASSERT_EQ(window.localMax[w], global.localMax[g]) << "texel " << x << ", " << y;
                ++checked;
            }
        EXPECT_GT(checked, 100u);
        // Inside the window the vertex program sees the same TB as with the whole buffer.
        for (const RedirectedVertex& v : rs.vertices)
            if (window.covers({v.position.x, v.position.z})) {
                ASSERT_EQ(redirectVertex(v, window, RenderParameters{}), redirectVertex(v, global, RenderParameters{}));
            }
    }
}

TEST(Geodesic, RadiusIsMeasuredAlongTheMesh) {
    const NavMesh m = lShape();
    // From quad 2's centroid (2.5, 0.5): quad 4 at (0.5, 2.5) is 2.83 m away in a straight line but 4 m along M.
    EXPECT_EQ(quadsWithinGeodesicRadius(m.quadMesh(), 2, {2.5, 0.5}, 3.5), (std::vector<int>{0, 1, 2, 3}));
    EXPECT_EQ(quadsWithinGeodesicRadius(m.quadMesh(), 2, {2.5, 0.5}, 4.0), (std::vector<int>{0, 1, 2, 3, 4}));
    // The start offset counts: 0.4 m from the centroid, quad 1 is 1.4 m away.
    EXPECT_EQ(quadsWithinGeodesicRadius(m.quadMesh(), 2, {2.9, 0.5}, 1.3), (std::vector<int>{2}));
    EXPECT_EQ(quadsWithinGeodesicRadius(m.quadMesh(), 2, {2.9, 0.5}, 1.45), (std::vector<int>{1, 2}));
    // The start quad is always included, even beyond the radius.
    EXPECT_EQ(quadsWithinGeodesicRadius(m.quadMesh(), 0, {0.9, 0.9}, 0.01), (std::vector<int>{0}));
    EXPECT_TRUE(quadsWithinGeodesicRadius(m.quadMesh(), 7, {0, 0}, 1.0).empty());  // no such quad
}

// Timing of the whole build on the sample project (its baked feature map and folding); disabled because it takes
// seconds. Run with --gtest_also_run_disabled_tests --gtest_filter='*SampleProject*'.
TEST(Redirect, DISABLED_SampleProjectBuildTime) {
    const auto dir = test::sourcePath("projects/underworks_warehouse");
    const auto data = dir / "warehouse.foldvr.d";
    if (!std::filesystem::exists(data / "fold.json") || !std::filesystem::exists(data / "feature_map.bin"))
        GTEST_SKIP() << "sample project not baked and folded";
    RecordingContext context;
    const Scene scene = loadGltf((dir / "scene.gltf").string(), context);
    const NavMesh m = NavMesh::load((dir / "navmesh.obj").string());
    const RawPolygonMesh folded = readObj((data / "folded_navmesh.obj").string());
    std::vector<glm::dvec2> vertices, midpoints;
    for (const glm::dvec3& v : folded.vertices) vertices.push_back({v.x, v.z});
    const nlohmann::json fold = nlohmann::json::parse(test::readFile(data / "fold.json"));
    // Masses by their edge's endpoints, then in interiorEdges() order.
    std::map<std::pair<int, int>, glm::dvec2> byEdge;
    for (const auto& mass : fold["masses"]) {
        const int a = mass["edge"][0], b = mass["edge"][1];
        byEdge[{std::min(a, b), std::max(a, b)}] = {mass["position"][0], mass["position"][1]};
    }
    for (const InteriorEdge& e : m.interiorEdges()) {
        const auto it = byEdge.find({std::min(e.v0, e.v1), std::max(e.v0, e.v1)});
        ASSERT_NE(it, byEdge.end()) << "no mass on edge " << e.v0 << "-" << e.v1;
        midpoints.push_back(it->second);
    }
    const BezierMap map(m.quadMesh(), vertices, midpoints);
    AtlasOptions options;
    options.texelsPerMetre = 10.0;
    const Atlas atlas = buildAtlas(scene, options, context);
    const FeatureMapFile file = loadFeatureMap((data / "feature_map.bin").string());
    ASSERT_TRUE(matchesAtlas(file, atlas));
    const auto start = std::chrono::steady_clock::now();
    RedirectedScene rs = buildRedirectedScene(scene, m, map, atlas, file.map, RenderParameters{}, context);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    mapLocalMaxima(rs.featureBuffer, map, context);  // TB's own p'_max and J, to compare with the copies' below
    std::printf("buildRedirectedScene: %.3f s, %zu triangles, %zu after tessellation (edges <= %.2f m), %zu drawn, "
                "%zu copied, %zu batches, %zu seam vertices, TB %d x %d\n",
                seconds, scene.triangleCount(), rs.tessellatedTriangles, rs.maxEdgeLength, rs.vertices.size() / 3,
                rs.copiedFaces, rs.batches.size(), rs.seamVertices, rs.featureBuffer.width, rs.featureBuffer.height);
    // Displacement of the refinement over the global map, for a sanity look.
    double largest = 0;
    for (const RedirectedVertex& v : rs.vertices) {
        const glm::vec3 r = redirectVertex(v, rs.featureBuffer, RenderParameters{});
        largest = std::max(largest, double(glm::length(glm::vec2(r.x, r.z) - v.mapped)));
    }
    // Vertices the refinement moves > 0.5 m, with the per-copy p'_max and J (now) and with TB's p'_max and J, the
    // values in p_max's own region (before the fix), which differ from the copy's home region across thin walls.
    size_t far = 0, farWithTb = 0, mismatched = 0, regionMismatch = 0, regionMismatchFar = 0;
    for (const RedirectedVertex& v : rs.vertices) {
        const size_t t = rs.featureBuffer.texelAt({v.position.x, v.position.z});
        const glm::vec3 r = redirectVertex(v, rs.featureBuffer, RenderParameters{});
        if (glm::length(glm::vec2(r.x, r.z) - v.mapped) > 0.5f) ++far;
        RedirectedVertex withTb = v;
        withTb.localMaxMapped = rs.featureBuffer.localMaxMapped[t];
        withTb.jacobian = rs.featureBuffer.jacobian[t];
        const glm::vec3 rTb = redirectVertex(withTb, rs.featureBuffer, RenderParameters{});
        const bool farTb = glm::length(glm::vec2(rTb.x, rTb.z) - v.mapped) > 0.5f;
        farWithTb += farTb;
        if (glm::length(v.localMaxMapped - v.mapped) > 2.0f) ++mismatched;
        const bool differs = glm::length(v.localMaxMapped - rs.featureBuffer.localMaxMapped[t]) > 0.5f;
        regionMismatch += differs;
        regionMismatchFar += differs && farTb;
    }
    std::printf("vertices whose home region maps p_max > 0.5 m from TB's p'_max: %zu (%zu of them moved > 0.5 m "
                "with TB's p'_max)\n", regionMismatch, regionMismatchFar);
    std::printf("largest refinement displacement: %.3f m; %zu vertices moved > 0.5 m (%zu with TB's p'_max and J); "
                "%zu with |p'_max - p'| > 2 m\n", largest, far, farWithTb, mismatched);
}

}  // namespace
}  // namespace foldvr
