// Sensitivity S_i (Step 2): Embree cube faces against GL renders of the same faces, then S_i's properties, and
// its cost on a shared scene.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "foldvr/core/fold/sensitivity.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/camera.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/render/layer_renderer.h"
#include "foldvr/render/scene_gpu.h"
#include "foldvr/render/scene_renderer.h"
#include "foldvr/runtime/errors.h"
#include "test_support.h"

using namespace foldvr;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void addQuad(Scene& scene, glm::vec3 centre, glm::vec3 halfU, glm::vec3 halfV) {
    const std::uint32_t base = std::uint32_t(scene.vertices.size());
    const glm::vec3 corner[4] = {centre - halfU - halfV, centre + halfU - halfV, centre + halfU + halfV, centre - halfU + halfV};
    for (int i = 0; i < 4; ++i) scene.vertices.push_back({corner[i], glm::normalize(glm::cross(halfU, halfV)), {0, 0}});
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) scene.indices.push_back(base + i);
}

// A closed box room x in [0, 6], y in [0, 3], z in [0, 4] m, one draw range. Triangles: floor 0-1, ceiling 2-3,
// wall x = 0 4-5, wall x = 6 6-7, wall z = 0 8-9, wall z = 4 10-11.
Scene boxRoom() {
    Scene scene;
    addQuad(scene, {3, 0, 2}, {3, 0, 0}, {0, 0, 2});
    addQuad(scene, {3, 3, 2}, {3, 0, 0}, {0, 0, 2});
    addQuad(scene, {0, 1.5f, 2}, {0, 0, 2}, {0, 1.5f, 0});
    addQuad(scene, {6, 1.5f, 2}, {0, 0, 2}, {0, 1.5f, 0});
    addQuad(scene, {3, 1.5f, 0}, {3, 0, 0}, {0, 1.5f, 0});
    addQuad(scene, {3, 1.5f, 4}, {3, 0, 0}, {0, 1.5f, 0});
    scene.materials.push_back(SceneMaterial{});
    scene.ranges.push_back(DrawRange{0, std::uint32_t(scene.indices.size()), 0, false});
    return scene;
}

// One float per atlas texel: valueOf(triangle) on used texels, 0 on empty ones.
template <class F> std::vector<float> layerByTriangle(const Atlas& atlas, F valueOf) {
    std::vector<float> layer(atlas.texelTriangle.size(), 0.0f);
    for (size_t i = 0; i < layer.size(); ++i)
        if (atlas.texelTriangle[i] >= 0) layer[i] = float(valueOf(atlas.texelTriangle[i]));
    return layer;
}

class SensitivityTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { gl_ = createHeadlessContext(); }
    static void TearDownTestSuite() { gl_.reset(); }
    static std::unique_ptr<GlContext> gl_;

    void SetUp() override {
        scene_ = boxRoom();
        atlas_ = buildAtlas(scene_, AtlasOptions{}, log_);
    }
    RecordingContext log_;
    Scene scene_;
    Atlas atlas_;
};
std::unique_ptr<GlContext> SensitivityTest::gl_;

constexpr int kResolution = 64;  // FoldParameters::sensitivityResolution's default
constexpr double kNear = 0.05, kFar = 1000.0;  // metres, cubeMapFaces' usual planes (SensitivityOptions' defaults)

}  // namespace

// Every face of two eyes, f with nearest filtering and linear depth, against LayerRenderer and SceneRenderer.
// Both sample the same texel at the same pixel centre, so f only differs where a pixel centre lies within
// round-off of a triangle edge (the room's edges, each wall's diagonal, each with distinct f per triangle) or of
// a texel border; depth is continuous across those edges and matches everywhere.
TEST_F(SensitivityTest, CubeFacesMatchGlRenders) {
    const std::vector<float> f = layerByTriangle(atlas_, [](int t) { return 0.1 + 0.05 * t; });
    const SceneRayCaster caster(scene_);
    const LayerRenderer layerRenderer(scene_, atlas_, f, LayerFilter::Nearest);
    const SceneGpu gpu(scene_);
    const SceneRenderer sceneRenderer;
    RenderTarget target(kResolution, kResolution);
    size_t pixels = 0, valueMismatches = 0, depthMismatches = 0, coverageMismatches = 0;
    for (glm::dvec3 eye : {glm::dvec3(1.7, 1.6, 1.3), glm::dvec3(4.9, 0.7, 3.2)}) {
        const auto views = cubeMapFaces(eye, kNear, kFar);
        for (int face = 0; face < 6; ++face) {
            ImageFloat value, depth;
            caster.castCubeFace(eye, face, kResolution, atlas_, f, value, depth, kNear, kFar);
            const LayerFrame glValue = layerRenderer.render(views[size_t(face)], kResolution, kResolution);
            const RenderedFrame glDepth = sceneRenderer.render(gpu, views[size_t(face)], target);
            for (int y = 0; y < kResolution; ++y)
                for (int x = 0; x < kResolution; ++x) {
                    ++pixels;
                    // A closed room: every ray hits a wall, in both renderers.
                    if (depth.at(x, y) <= 0.0f || glValue.coverage.at(x, y) < 0.5f) ++coverageMismatches;
                    if (std::abs(value.at(x, y) - glValue.value.at(x, y)) > 1e-3f) ++valueMismatches;
                    if (std::abs(depth.at(x, y) - glDepth.depth.at(x, y)) > 1e-3f * glDepth.depth.at(x, y))
                        ++depthMismatches;
                }
        }
    }
    std::printf("[ sensitivity ] %zu pixels: f differs at %zu, depth at %zu\n", pixels, valueMismatches, depthMismatches);
    EXPECT_EQ(coverageMismatches, 0u);
    EXPECT_LE(double(valueMismatches), 0.01 * double(pixels));
    EXPECT_EQ(depthMismatches, 0u);
}

// Single rays and every packet width see the same hits: same f (but at texel borders), depth to round-off.
TEST_F(SensitivityTest, PacketWidthsAgree) {
    const std::vector<float> f = layerByTriangle(atlas_, [](int t) { return 0.1 + 0.05 * t; });
    const SceneRayCaster single(scene_, 1);
    const glm::dvec3 eye(1.7, 1.6, 1.3);
    for (int width : {4, 8, 16}) {
        const SceneRayCaster packets(scene_, width);
        EXPECT_EQ(packets.packetWidth(), width);
        for (int face = 0; face < 6; ++face) {
            ImageFloat v1, d1, v2, d2;
            single.castCubeFace(eye, face, 37, atlas_, f, v1, d1);  // 37: tiles overhang the face's edges
            packets.castCubeFace(eye, face, 37, atlas_, f, v2, d2);
            // Packet and single-ray kernels may round u, v differently: a pixel at a texel border may flip.
            size_t valueMismatches = 0;
            for (size_t i = 0; i < v1.pixels.size(); ++i) {
                if (v1.pixels[i] != v2.pixels[i]) ++valueMismatches;
                EXPECT_NEAR(d1.pixels[i], d2.pixels[i], 1e-5f * d1.pixels[i]) << width << " " << face << " " << i;
            }
            EXPECT_LE(double(valueMismatches), 0.01 * double(v1.pixels.size())) << width << " " << face;
        }
    }
    EXPECT_GE(SceneRayCaster(scene_).packetWidth(), 1);
}

// Mirror-image eyes 1 m from the x = 0 wall and 1 m from the x = 6 wall see the same depths; only the x = 0 wall
// has high f. The eye beside it sees it over a whole face and at glancing angles in four more, the other only
// as a small patch of its -X face, so its S is smaller although that patch is 5 m away.
TEST_F(SensitivityTest, LargerNearAHighFeatureWall) {
    const std::vector<float> f = layerByTriangle(atlas_, [](int t) { return t == 4 || t == 5 ? 1.0 : 0.05; });
    const std::vector<glm::dvec3> eyes{{1.0, 1.6, 2.0}, {5.0, 1.6, 2.0}};
    const std::vector<double> s = computeSensitivity(scene_, atlas_, f, eyes, SensitivityOptions{}, log_);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_GT(s[0], 1.5 * s[1]) << s[0] << " vs " << s[1];

    // Uniform f: the two eyes are mirror images, so S is the same (to the pixel grid's symmetry).
    const std::vector<float> uniform = layerByTriangle(atlas_, [](int) { return 1.0; });
    const std::vector<double> u = computeSensitivity(scene_, atlas_, uniform, eyes, SensitivityOptions{}, log_);
    EXPECT_NEAR(u[0], u[1], 1e-3 * u[0]);
}

// S = mean of f x depth: f = 0 gives exactly 0, f = 1 the mean depth of the cube, f = 2 twice that.
TEST_F(SensitivityTest, ZeroFeaturesGiveZeroAndScaleLinearly) {
    const std::vector<glm::dvec3> eyes{{1.7, 1.6, 1.3}, {3.0, 1.5, 2.0}};
    const std::vector<double> zero =
        computeSensitivity(scene_, atlas_, std::vector<float>(atlas_.texelTriangle.size(), 0.0f), eyes, {}, log_);
    EXPECT_EQ(zero, std::vector<double>(2, 0.0));

    const auto ones = computeSensitivity(scene_, atlas_, layerByTriangle(atlas_, [](int) { return 1.0; }), eyes, {}, log_);
    const auto twos = computeSensitivity(scene_, atlas_, layerByTriangle(atlas_, [](int) { return 2.0; }), eyes, {}, log_);
    // At the room's centre the nearest wall is 1.5 m away and the farthest corner sqrt(3^2 + 2^2 + 1.5^2) m.
    EXPECT_GT(ones[1], 1.5);
    EXPECT_LT(ones[1], 3.91);
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(twos[i], 2.0 * ones[i], 1e-9 * ones[i]);

    // An eye outside a scene of nothing sees nothing.
    const SceneRayCaster empty{Scene{}};
    const auto none = computeSensitivity(empty, atlas_, std::vector<float>(atlas_.texelTriangle.size(), 1.0f), eyes, {}, log_);
    EXPECT_EQ(none, std::vector<double>(2, 0.0));
}

// The same inputs give bit-identical S, whatever the threads did; one eye alone gives what it gave among many.
TEST_F(SensitivityTest, Deterministic) {
    const std::vector<float> f = layerByTriangle(atlas_, [](int t) { return 0.1 + 0.07 * t; });
    std::vector<glm::dvec3> eyes;
    for (int i = 0; i < 40; ++i) eyes.push_back({0.3 + 0.14 * i, 0.4 + 0.05 * i, 0.2 + 0.09 * i});
    const SceneRayCaster caster(scene_);
    const auto a = computeSensitivity(caster, atlas_, f, eyes, {}, log_);
    const auto b = computeSensitivity(caster, atlas_, f, eyes, {}, log_);
    EXPECT_EQ(a, b);
    const auto alone = computeSensitivity(caster, atlas_, f, {eyes[17]}, {}, log_);
    EXPECT_EQ(alone[0], a[17]);
}

TEST_F(SensitivityTest, CancelsAndRejectsBadOptions) {
    const std::vector<float> f(atlas_.texelTriangle.size(), 1.0f);
    SensitivityOptions bad;
    bad.resolution = 4;
    EXPECT_THROW(computeSensitivity(scene_, atlas_, f, {{1, 1, 1}}, bad, log_), InputError);
    RecordingContext cancelled;
    cancelled.requestCancel();
    EXPECT_THROW(computeSensitivity(scene_, atlas_, f, {{1, 1, 1}, {2, 1, 1}}, {}, cancelled), Cancelled);
}

// Cost on the gallery (393k triangles): one mass per interior edge of its navigation mesh (3108), as Step 2
// places them, f = 1 everywhere, R = 64. Measured on the 2-core development container (AMD EPYC, AVX-512), idle:
// BVH 0.15 s, S for all masses 1.7-1.9 s (~42 Mrays/s with packets of 16; 12.6 single rays, 22 of 4, 33 of 8),
// 3-7 s while other builds share the cores. The GL alternative (an f pass and a depth pass per face, read back)
// on Mesa llvmpipe: ~22 ms a face, i.e. ~420 s for the same masses, over 200 times slower. A GPU driver would be
// faster per face but still pays a draw of every triangle and a read-back per face (not measured here).
TEST_F(SensitivityTest, TimingOnTheGallery) {
    const auto folder = test::sharedScenePath("underworks_gallery");
    if (folder.empty()) GTEST_SKIP() << "shared scenes not present";
    const Scene gallery = loadGltf((folder / "scene.gltf").string(), log_);
    const NavMesh navmesh = NavMesh::load((folder / "navmesh.obj").string());
    auto start = Clock::now();
    const Atlas atlas = buildAtlas(gallery, AtlasOptions{}, log_);
    std::printf("[ sensitivity ] atlas %.2f s\n", secondsSince(start));
    const std::vector<float> f(atlas.texelTriangle.size(), 1.0f);
    std::vector<glm::dvec3> eyes;
    constexpr double kEyeHeight = 1.6;  // metres, BakeParameters::eyeHeight's default
    for (const InteriorEdge& e : navmesh.interiorEdges()) {
        const glm::dvec2 mid = 0.5 * (navmesh.vertex(e.v0) + navmesh.vertex(e.v1));
        eyes.push_back({mid.x, navmesh.floorHeight() + kEyeHeight, mid.y});
    }

    start = Clock::now();
    const SceneRayCaster caster(gallery);
    const double build = secondsSince(start);
    start = Clock::now();
    const std::vector<double> s = computeSensitivity(caster, atlas, f, eyes, SensitivityOptions{}, log_);
    const double cast = secondsSince(start);
    std::printf("[ sensitivity ] Embree (packets of %d): BVH %.2f s, %zu masses x 6 x %d^2 in %.2f s (%.1f Mrays/s)\n",
                caster.packetWidth(), build, eyes.size(), kResolution, cast,
                double(eyes.size()) * 6 * kResolution * kResolution / cast / 1e6);
    for (double v : s) EXPECT_TRUE(std::isfinite(v) && v >= 0.0);

    // Every packet width on every tenth mass, for the record.
    std::vector<glm::dvec3> some;
    for (size_t i = 0; i < eyes.size(); i += 10) some.push_back(eyes[i]);
    for (int width : {1, 4, 8, 16}) {
        const SceneRayCaster other(gallery, width);
        start = Clock::now();
        computeSensitivity(other, atlas, f, some, SensitivityOptions{}, log_);
        std::printf("[ sensitivity ]   packets of %2d: %.1f Mrays/s\n", width,
                    double(some.size()) * 6 * kResolution * kResolution / secondsSince(start) / 1e6);
    }

    // The GL alternative: per face an f render (LayerRenderer) plus a depth render (SceneRenderer), read back.
    constexpr int kGlEyes = 4;
    const LayerRenderer layerRenderer(gallery, atlas, f, LayerFilter::Nearest);
    const SceneGpu gpu(gallery);
    const SceneRenderer sceneRenderer;
    RenderTarget target(kResolution, kResolution);
    start = Clock::now();
    for (int i = 0; i < kGlEyes; ++i)
        for (const ViewTransform& view : cubeMapFaces(eyes[size_t(i) * eyes.size() / kGlEyes], kNear, kFar)) {
            layerRenderer.render(view, kResolution, kResolution);
            sceneRenderer.render(gpu, view, target);
        }
    const double perFace = secondsSince(start) / (6.0 * kGlEyes);
    std::printf("[ sensitivity ] GL (%s): %.1f ms a face -> %.1f s for %zu masses\n", GlContext::describeCurrent().c_str(),
                perFace * 1e3, perFace * 6.0 * double(eyes.size()), eyes.size());
}
