// Step 1 end to end on small scenes with known answers, rendered headless with the real renderer.
#include <gtest/gtest.h>

#include <algorithm>

#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/features/feature_terms.h"
#include "foldvr/core/features/viewpoints.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/render/scene_view_source.h"
#include "foldvr/runtime/errors.h"
#include "test_support.h"

using namespace foldvr;

namespace {

// A 4 x 4 m floor navigation mesh of four 2 m quads around the origin, counter-clockwise seen from +Y.
NavMesh floorNavMesh() {
    RawPolygonMesh raw;
    for (int z = 0; z <= 2; ++z)
        for (int x = 0; x <= 2; ++x) raw.vertices.push_back({-2.0 + 2.0 * x, 0.0, -2.0 + 2.0 * z});
    for (int z = 0; z < 2; ++z)
        for (int x = 0; x < 2; ++x) {
            const int a = z * 3 + x;
            raw.faces.push_back({a, a + 3, a + 4, a + 1});
        }
    return NavMesh::fromRaw(raw, "floor");
}

// Appends a textured or plain rectangle (two triangles); returns the index of its first triangle.
size_t addRectangle(Scene& scene, glm::vec3 centre, glm::vec3 halfU, glm::vec3 halfV, int material) {
    const std::uint32_t base = std::uint32_t(scene.vertices.size());
    const glm::vec3 n = glm::normalize(glm::cross(halfU, halfV));
    const glm::vec2 uv[4] = {{0, 4}, {4, 4}, {4, 0}, {0, 0}};
    const glm::vec3 corner[4] = {centre - halfU - halfV, centre + halfU - halfV, centre + halfU + halfV, centre - halfU + halfV};
    for (int i = 0; i < 4; ++i) scene.vertices.push_back({corner[i], n, uv[i]});
    const size_t firstTriangle = scene.indices.size() / 3;
    DrawRange r{std::uint32_t(scene.indices.size()), 6, material, true};
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) scene.indices.push_back(base + i);
    scene.ranges.push_back(r);
    return firstTriangle;
}

// Material 0: plain grey. Material 1: a black-and-white checkerboard (8 x 8 texels, repeated by the UVs).
Scene sceneWithMaterials() {
    Scene s;
    SceneImage checker;
    checker.width = checker.height = 8;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const std::uint8_t v = ((x / 2 + y / 2) % 2) ? 255 : 0;
            checker.rgba.insert(checker.rgba.end(), {v, v, v, 255});
        }
    s.images.push_back(checker);
    SceneMaterial grey;
    grey.baseColorFactor = {0.5f, 0.5f, 0.5f, 1.0f};
    SceneMaterial checkered;
    checkered.baseColorTexture = 0;
    s.materials = {grey, checkered};
    return s;
}

float maxFOverTriangles(const Atlas& atlas, const FeatureMap& map, size_t firstTriangle, size_t count) {
    float best = 0.0f;
    for (size_t t = 0; t < map.f.size(); ++t) {
        const int tri = atlas.texelTriangle[t];
        if (tri >= int(firstTriangle) && tri < int(firstTriangle + count)) best = std::max(best, map.f[t]);
    }
    return best;
}

class FeatureBakeTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { context_ = createHeadlessContext(); }
    static void TearDownTestSuite() { context_.reset(); }
    static std::unique_ptr<GlContext> context_;

    // With `terms`: resumes from them (FeatureBaker's resumeFrom) and returns the new terms there; `rendered`
    // receives the viewpoints the bake rendered.
    FeatureMap bake(const Scene& scene, const NavMesh& navmesh, BakeParameters p, Atlas* atlasOut = nullptr,
                    FeatureTerms* terms = nullptr, size_t* rendered = nullptr) {
        p.viewResolution = 128;
        RecordingContext log;
        const SceneGpu gpu(scene);
        const SceneRenderer renderer;
        SceneViewSource source(gpu, renderer);
        FeatureBaker baker(scene, navmesh, p, log, terms);
        if (rendered) *rendered = baker.viewpointsToBake();
        while (!baker.finished()) baker.step(source);
        if (atlasOut) *atlasOut = baker.atlas();
        FeatureMap map = baker.finish();
        if (terms) *terms = baker.terms();
        return map;
    }
};
std::unique_ptr<GlContext> FeatureBakeTest::context_;

}  // namespace

TEST_F(FeatureBakeTest, PlainWallScoresLowCheckerboardWallHigh) {
    Scene scene = sceneWithMaterials();
    const size_t plain = addRectangle(scene, {0, 1.5f, -4}, {2, 0, 0}, {0, 1.5f, 0}, 0);     // in front, grey
    const size_t checker = addRectangle(scene, {0, 1.5f, 4}, {-2, 0, 0}, {0, 1.5f, 0}, 1);   // behind, checkered
    BakeParameters p;
    p.detailWeight = 0.0;  // look at the image layers alone: both walls are flat
    Atlas atlas;
    const FeatureMap map = bake(scene, floorNavMesh(), p, &atlas);
    // Means over the inner part of each wall (0.5 m from its border): the plain wall's only structure is its
    // outline, and the dilation of thin lines plus the 5x5 blur spread that over the outer two texels or so.
    auto innerMean = [&](size_t firstTriangle, glm::vec3 centre) {
        double sum = 0.0;
        size_t n = 0;
        for (size_t t = 0; t < map.f.size(); ++t) {
            const int tri = atlas.texelTriangle[t];
            if (tri < int(firstTriangle) || tri >= int(firstTriangle + 2)) continue;
            const glm::vec3 p = atlas.texelPosition(scene, t) - centre;
            if (std::abs(p.x) > 1.5f || std::abs(p.y) > 1.0f) continue;
            sum += map.f[t];
            ++n;
        }
        EXPECT_GT(n, 100u);
        return n ? float(sum / double(n)) : 0.0f;
    };
    const float plainF = innerMean(plain, {0, 1.5f, -4});
    const float checkerF = innerMean(checker, {0, 1.5f, 4});
    EXPECT_LT(plainF, 0.02f);
    EXPECT_GT(checkerF, 0.3f) << "plain " << plainF << " checker " << checkerF;
}

TEST_F(FeatureBakeTest, AnOccludedTexelStaysZeroUntilTheOccluderMoves) {
    Scene scene = sceneWithMaterials();
    const size_t hidden = addRectangle(scene, {0, 1.5f, -6}, {1, 0, 0}, {0, 1, 0}, 1);  // checkered target
    // An occluder box around the target: five walls of grey, open nowhere toward the viewpoints.
    Scene withBox = scene;
    addRectangle(withBox, {0, 1.5f, -4.5f}, {2.5f, 0, 0}, {0, 2.5f, 0}, 0);
    addRectangle(withBox, {0, 1.5f, -7.5f}, {2.5f, 0, 0}, {0, 2.5f, 0}, 0);
    addRectangle(withBox, {-2.5f, 1.5f, -6}, {0, 0, 1.5f}, {0, 2.5f, 0}, 0);
    addRectangle(withBox, {2.5f, 1.5f, -6}, {0, 0, 1.5f}, {0, 2.5f, 0}, 0);
    addRectangle(withBox, {0, 4.0f, -6}, {2.5f, 0, 0}, {0, 0, 1.5f}, 0);
    addRectangle(withBox, {0, -1.0f, -6}, {2.5f, 0, 0}, {0, 0, 1.5f}, 0);
    const NavMesh navmesh = floorNavMesh();
    BakeParameters p;
    Atlas atlas;
    const FeatureMap occluded = bake(withBox, navmesh, p, &atlas);
    EXPECT_EQ(maxFOverTriangles(atlas, occluded, hidden, 2), 0.0f);
    const FeatureMap open = bake(scene, navmesh, p, &atlas);
    EXPECT_GT(maxFOverTriangles(atlas, open, hidden, 2), 0.3f);
}

TEST_F(FeatureBakeTest, BakingTwiceIsIdenticalAndTheStoredMapReloadsExactly) {
    Scene scene = sceneWithMaterials();
    addRectangle(scene, {0, 1.5f, -4}, {2, 0, 0}, {0, 1.5f, 0}, 1);
    addRectangle(scene, {-4, 1.5f, 0}, {0, 0, 2}, {0, 1.5f, 0}, 0);
    const NavMesh navmesh = floorNavMesh();
    Atlas atlas;
    const FeatureMap a = bake(scene, navmesh, BakeParameters{}, &atlas);
    const FeatureMap b = bake(scene, navmesh, BakeParameters{});
    EXPECT_EQ(a.f, b.f);
    EXPECT_EQ(a.g, b.g);
    const std::string path = (test::scratchDir() / "feature_map.bin").string();
    saveFeatureMap(path, atlas, a);
    const FeatureMapFile file = loadFeatureMap(path);
    EXPECT_TRUE(matchesAtlas(file, atlas));
    EXPECT_EQ(file.map.f, a.f);
    EXPECT_EQ(file.map.g, a.g);
}

TEST_F(FeatureBakeTest, CorruptOrTruncatedFeatureMapsAreRefused) {
    Scene scene = sceneWithMaterials();
    addRectangle(scene, {0, 1.5f, -4}, {2, 0, 0}, {0, 1.5f, 0}, 1);
    Atlas atlas;
    const FeatureMap map = bake(scene, floorNavMesh(), BakeParameters{}, &atlas);
    const auto dir = test::scratchDir();
    const std::string path = (dir / "feature_map.bin").string();
    saveFeatureMap(path, atlas, map);
    const std::string bytes = test::readFile(path);
    for (size_t length : {size_t(0), size_t(7), size_t(30), bytes.size() / 2, bytes.size() - 1}) {
        test::writeFile(dir / "t.bin", bytes.substr(0, length));
        EXPECT_THROW(loadFeatureMap((dir / "t.bin").string()), InputError) << length;
    }
    std::string flipped = bytes;
    flipped[bytes.size() / 2] ^= 0x40;
    test::writeFile(dir / "c.bin", flipped);
    EXPECT_THROW(loadFeatureMap((dir / "c.bin").string()), InputError);
}

namespace {

// The left half of floorNavMesh (x in [-2, 0]): its viewpoint grid starts where the whole floor's does, so its
// viewpoints are a subset of the floor's.
NavMesh leftHalfNavMesh() {
    RawPolygonMesh raw;
    for (int z = 0; z <= 2; ++z)
        for (int x = 0; x <= 1; ++x) raw.vertices.push_back({-2.0 + 2.0 * x, 0.0, -2.0 + 2.0 * z});
    for (int z = 0; z < 2; ++z) raw.faces.push_back({z * 2, z * 2 + 2, z * 2 + 3, z * 2 + 1});
    return NavMesh::fromRaw(raw, "left half");
}

Scene twoWalls() {
    Scene scene = sceneWithMaterials();
    addRectangle(scene, {0, 1.5f, -4}, {2, 0, 0}, {0, 1.5f, 0}, 1);
    addRectangle(scene, {-4, 1.5f, 0}, {0, 0, 2}, {0, 1.5f, 0}, 0);
    addRectangle(scene, {4, 1.5f, 1}, {0, 0, -2}, {0, 1.5f, 0}, 1);
    return scene;
}

float largestDifference(const std::vector<float>& a, const std::vector<float>& b) {
    EXPECT_EQ(a.size(), b.size());
    float d = 0.0f;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) d = std::max(d, std::abs(a[i] - b[i]));
    return d;
}

}  // namespace

TEST_F(FeatureBakeTest, AWeightChangeRecombinedFromTheKeptTermsGivesTheMapOfANewBake) {
    const Scene scene = twoWalls();
    const NavMesh navmesh = floorNavMesh();
    FeatureTerms terms;
    Atlas atlas;
    const FeatureMap before = bake(scene, navmesh, BakeParameters{}, &atlas, &terms);
    BakeParameters tuned;
    tuned.salienceWeight = 2.5, tuned.salienceOffset = 0.05, tuned.edgeWeight = 0.1, tuned.lineWeight = 3.0, tuned.cornerWeight = 1.7, tuned.detailWeight = 0.9, tuned.blurSigma = 2.0;
    const FeatureMap rebaked = bake(scene, navmesh, tuned);
    ASSERT_GT(largestDifference(before.f, rebaked.f), 0.1f) << "the weights must change f for this to test anything";
    // The recombination renders nothing: a baker resuming from terms with every viewpoint has none left to bake.
    size_t rendered = 99;
    FeatureTerms kept = terms;
    const FeatureMap recombined = bake(scene, navmesh, tuned, nullptr, &kept, &rendered);
    EXPECT_EQ(rendered, 0u);
    EXPECT_LE(largestDifference(recombined.f, rebaked.f), 1e-4f);
    EXPECT_EQ(recombined.g, rebaked.g);
}

TEST_F(FeatureBakeTest, AMeshEditThatAddsViewpointsBakesOnlyThoseAndOneThatRemovesSomeBakesAll) {
    const Scene scene = twoWalls();
    const NavMesh half = leftHalfNavMesh(), whole = floorNavMesh();
    const size_t halfViews = sampleViewpoints(half, 1.0, 1.6).size(), wholeViews = sampleViewpoints(whole, 1.0, 1.6).size();
    ASSERT_LT(halfViews, wholeViews);
    FeatureTerms terms;
    bake(scene, half, BakeParameters{}, nullptr, &terms);
    EXPECT_EQ(terms.viewpoints.size(), halfViews);
    size_t rendered = 0;
    const FeatureMap grown = bake(scene, whole, BakeParameters{}, nullptr, &terms, &rendered);
    EXPECT_EQ(rendered, wholeViews - halfViews);
    EXPECT_EQ(grown.f, bake(scene, whole, BakeParameters{}).f);
    // Back to the half: the terms hold viewpoints the half does not have, so every viewpoint is baked again.
    bake(scene, half, BakeParameters{}, nullptr, &terms, &rendered);
    EXPECT_EQ(rendered, halfViews);
    EXPECT_EQ(terms.viewpoints.size(), halfViews);
}

TEST_F(FeatureBakeTest, TheKeptTermsReloadExactlyAndCorruptOrTruncatedOnesAreRefused) {
    FeatureTerms terms;
    Atlas atlas;
    bake(twoWalls(), floorNavMesh(), BakeParameters{}, &atlas, &terms);
    terms.layerFingerprint = "0123456789abcdef";
    const auto dir = test::scratchDir();
    const std::string path = (dir / "feature_terms.bin").string();
    saveFeatureTerms(path, terms);
    const FeatureTerms back = loadFeatureTerms(path);
    EXPECT_TRUE(back.matchesAtlas(atlas));
    EXPECT_EQ(back.layerFingerprint, terms.layerFingerprint);
    EXPECT_EQ(back.viewpoints, terms.viewpoints);
    EXPECT_EQ(back.seen, terms.seen);
    const std::vector<float> g(terms.seen.size(), 0.25f);
    EXPECT_EQ(combineFeatureTerms(back, g, BakeParameters{}), combineFeatureTerms(terms, g, BakeParameters{}));
    const std::string bytes = test::readFile(path);
    for (size_t length : {size_t(0), size_t(7), size_t(40), bytes.size() / 2, bytes.size() - 1}) {
        test::writeFile(dir / "t.bin", bytes.substr(0, length));
        EXPECT_THROW(loadFeatureTerms((dir / "t.bin").string()), InputError) << length;
    }
    std::string flipped = bytes;
    flipped[bytes.size() / 2] ^= 0x40;
    test::writeFile(dir / "c.bin", flipped);
    EXPECT_THROW(loadFeatureTerms((dir / "c.bin").string()), InputError);
}
