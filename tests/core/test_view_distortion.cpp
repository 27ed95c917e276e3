// delta_v (view_distortion.h): 2D Sorkine known answers, and delta_v = 1 on the identity folding along a walk.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/metrics/view_distortion.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/bezier_map.h"
#include "mesh_builders.h"

namespace foldvr {
namespace {

void triangle(Scene& s, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    for (const glm::vec3& p : {a, b, c}) {
        s.indices.push_back(std::uint32_t(s.vertices.size()));
        s.vertices.push_back({p, glm::vec3(0, 1, 0), glm::vec2(p.x, p.z)});
    }
}
void quad(Scene& s, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    triangle(s, a, b, c);
    triangle(s, a, c, d);
}

// A 6 x 1 m corridor: floor cells of 0.5 m and walls 2 m high cut into 0.5 m panels, and an end wall.
Scene corridorScene() {
    Scene s;
    for (float x = 0; x < 6.0f - 1e-4f; x += 0.5f)
        for (float z = 0; z < 1.0f - 1e-4f; z += 0.5f) quad(s, {x, 0, z}, {x, 0, z + 0.5f}, {x + 0.5f, 0, z + 0.5f}, {x + 0.5f, 0, z});
    for (float x = 0; x < 6.0f - 1e-4f; x += 0.5f)
        for (float y = 0; y < 2.0f - 1e-4f; y += 0.5f) {
            quad(s, {x, y, 0}, {x, y + 0.5f, 0}, {x + 0.5f, y + 0.5f, 0}, {x + 0.5f, y, 0});
            quad(s, {x, y, 1}, {x + 0.5f, y, 1}, {x + 0.5f, y + 0.5f, 1}, {x, y + 0.5f, 1});
        }
    quad(s, {6, 0, 0}, {6, 2, 0}, {6, 2, 1}, {6, 0, 1});
    s.ranges = {{0, std::uint32_t(s.indices.size()), -1, true}};
    return s;
}

NavMesh corridorMesh() {
    test::MeshBuilder b;
    for (int i = 0; i < 6; ++i) b.box(i, 0, i + 1, 1);
    return b.build("corridor");
}

BezierMap warped(const NavMesh& m, glm::dvec2 (*warp)(glm::dvec2)) {
    std::vector<glm::dvec2> vertices, midpoints;
    for (size_t v = 0; v < m.vertexCount(); ++v) vertices.push_back(warp(m.vertex(int(v))));
    for (const InteriorEdge& e : m.interiorEdges()) midpoints.push_back(warp(0.5 * (m.vertex(e.v0) + m.vertex(e.v1))));
    return BezierMap(m.quadMesh(), vertices, midpoints);
}

glm::dvec2 identity(glm::dvec2 p) { return p; }
glm::dvec2 rigid(glm::dvec2 p) {  // 30 degrees about the origin, then shifted
    const double c = std::cos(0.5235987755982988), n = std::sin(0.5235987755982988);
    return glm::dvec2(c * p.x - n * p.y + 2.0, n * p.x + c * p.y - 1.0);
}
glm::dvec2 bend(glm::dvec2 p) { return {p.x, p.y + 0.15 * p.x * p.x}; }
glm::dvec2 halve(glm::dvec2 p) { return 0.5 * p; }  // the corridor at half size, heights kept

struct Fixture {
    Scene scene = corridorScene();
    NavMesh navmesh = corridorMesh();
    RecordingContext context;
    Atlas atlas = buildAtlas(scene, AtlasOptions{}, context);
    FeatureMap features;
    Fixture() {
        features.f.assign(atlas.texelTriangle.size(), 0.0f);
        features.g.assign(atlas.texelTriangle.size(), 0.0f);
        for (size_t t = 0; t < features.f.size(); ++t)
            if (atlas.texelTriangle[t] >= 0) {
                const glm::vec3 p = atlas.texelPosition(scene, t);
                features.f[t] = 0.35f + 0.3f * std::sin(3.0f * p.x) * std::cos(2.0f * p.y);
            }
    }
    ViewDistortionSummary walk(const BezierMap& map) {
        const RedirectedScene rs = buildRedirectedScene(scene, navmesh, map, atlas, features, RenderParameters{}, context);
        const ViewDistortionMeter meter(scene, atlas, features.f, navmesh, rs, RenderParameters{}, 1.6);
        std::vector<WalkFrame> frames = walkPath(navmesh, map, {{0.5, 0.5}, {5.0, 0.5}}, 1.2, 2.0);
        return meter.measure(frames);
    }
};

TEST(ViewDistortion, TwoDimensionalKnownAnswers) {
    const glm::dvec2 a(0, 0), b(3, 0), c(1, 2);
    EXPECT_NEAR(sorkineDistortion2d(a, b, c, a, b, c), 1.0, 1e-12);
    EXPECT_NEAR(sorkineDistortion2d(a, b, c, 2.0 * a, 2.0 * b, 2.0 * c), 2.0, 1e-12);
    EXPECT_NEAR(sorkineDistortion2d(a, b, c, 0.5 * a, 0.5 * b, 0.5 * c), 2.0, 1e-12);
    auto shear = [](glm::dvec2 p) { return glm::dvec2(p.x + p.y, p.y); };
    EXPECT_NEAR(sorkineDistortion2d(a, b, c, shear(a), shear(b), shear(c)), (1.0 + std::sqrt(5.0)) / 2.0, 1e-12);
    EXPECT_NEAR(stretchDistortion2d(a, b, c, 2.0 * a, 2.0 * b, 2.0 * c), 1.0, 1e-12);  // a change of size only
    EXPECT_NEAR(stretchDistortion2d(a, b, c, shear(a), shear(b), shear(c)), (3.0 + std::sqrt(5.0)) / 2.0, 1e-12);  // phi^2
}

TEST(ViewDistortion, IdentityFoldingGivesOne) {
    Fixture fx;
    const ViewDistortionSummary s = fx.walk(warped(fx.navmesh, identity));
    ASSERT_GT(s.frames, 3u);
    for (const FrameViewDistortion& f : s.perFrame) EXPECT_GT(f.triangles, 10u);
    EXPECT_NEAR(s.refinedAverage, 1.0, 1e-4);
    EXPECT_NEAR(s.globalAverage, 1.0, 1e-4);
    EXPECT_NEAR(s.refinedMaximum, 1.0, 1e-4);
    EXPECT_NEAR(s.refinedMedian, 1.0, 1e-4);
    EXPECT_NEAR(s.globalMedian, 1.0, 1e-4);
    EXPECT_NEAR(s.refinedStretchMedian, 1.0, 1e-4);
    EXPECT_NEAR(s.globalStretchMedian, 1.0, 1e-4);
    EXPECT_GT(s.oneRegionFraction, 0.0);
    EXPECT_NEAR(s.refinedStretchMedianOneRegion, 1.0, 1e-4);
}

TEST(ViewDistortion, TheRefinementUndoesStretchInsideOneRegion) {
    // The global map halves every top-view length and keeps heights: seen from the (halved) physical pose, lateral
    // image extents stay and vertical ones double, so every triangle is stretched 2:1. Inside one refinement region
    // the vertices are scaled back toward their virtual size about p'_max (Eq. 6, by up to S_max = 1.5), which widens
    // what the global map narrowed, so the shape comes closer to the conventional frame's (the paper's Fig. 8).
    Fixture fx;
    const ViewDistortionSummary s = fx.walk(warped(fx.navmesh, halve));
    ASSERT_GT(s.frames, 3u);
    EXPECT_GT(s.oneRegionFraction, 0.05);
    EXPECT_LT(s.oneRegionFraction, 1.0);
    EXPECT_NEAR(s.globalStretchMedianOneRegion, 2.0, 0.05);
    EXPECT_NEAR(s.globalStretchMedian, 2.0, 0.05);
    std::printf("stretch inside one region: %.3f global, %.3f refined (%.0f %% of the triangles); all triangles: %.3f, %.3f\n",
                s.globalStretchMedianOneRegion, s.refinedStretchMedianOneRegion, 100.0 * s.oneRegionFraction, s.globalStretchMedian,
                s.refinedStretchMedian);
    EXPECT_LT(s.refinedStretchMedianOneRegion, s.globalStretchMedianOneRegion - 0.05);
}

TEST(ViewDistortion, RigidFoldingGivesOne) {
    // The scene and the camera move together (the physical heading turns with the path), so every frame is the same.
    Fixture fx;
    const ViewDistortionSummary s = fx.walk(warped(fx.navmesh, rigid));
    ASSERT_GT(s.frames, 3u);
    EXPECT_NEAR(s.refinedAverage, 1.0, 1e-3);
    EXPECT_NEAR(s.globalAverage, 1.0, 1e-3);
    EXPECT_NEAR(s.refinedStretchMedian, 1.0, 1e-3);
}

TEST(ViewDistortion, ABentFoldingDistortsTheView) {
    Fixture fx;
    const ViewDistortionSummary s = fx.walk(warped(fx.navmesh, bend));
    ASSERT_GT(s.frames, 3u);
    EXPECT_GT(s.globalAverage, 1.01);
    EXPECT_GT(s.refinedAverage, 1.0);
    // Every score is at least 1, so is every median; no median exceeds its frame's worst triangle, which the
    // frame's average does not exceed either when the scores are all equal (here they are not).
    for (const FrameViewDistortion& f : s.perFrame) {
        if (!f.triangles) continue;
        EXPECT_GE(f.globalMedian, 1.0);
        EXPECT_GE(f.refinedMedian, 1.0);
        EXPECT_GE(f.globalStretchMedian, 1.0);
    }
    EXPECT_GT(s.globalMedian, 1.0);
    EXPECT_GT(s.globalStretchMedian, 1.0);
}

TEST(ViewDistortion, SeesTheFloorAheadButNotBehindTheEndWall) {
    Fixture fx;
    const BezierMap map = warped(fx.navmesh, identity);
    const RedirectedScene rs = buildRedirectedScene(fx.scene, fx.navmesh, map, fx.atlas, fx.features, RenderParameters{}, fx.context);
    const ViewDistortionMeter meter(fx.scene, fx.atlas, fx.features.f, fx.navmesh, rs, RenderParameters{}, 1.6);
    WalkFrame f;
    f.virtualPosition = f.physicalPosition = {3.0, 0.5};
    f.virtualYawDegrees = f.physicalYawDegrees = -90.0;  // looking along +x, toward the end wall
    f.quad = 3;
    bool endWall = false, floorBehind = false;
    for (const int c : meter.visibleCopies(f)) {
        const glm::vec3 p = rs.vertices[3 * size_t(c)].position;
        endWall |= p.x == 6.0f && rs.vertices[3 * size_t(c) + 1].position.x == 6.0f;
        floorBehind |= p.y == 0.0f && rs.vertices[3 * size_t(c) + 1].position.y == 0.0f && p.x < 1.0f;
    }
    EXPECT_TRUE(endWall);
    EXPECT_FALSE(floorBehind);
}

}  // namespace
}  // namespace foldvr
