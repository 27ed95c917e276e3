// RedirectedRenderer + shaders/redirect.vert against hand-built data (no dependency on buildRedirectedScene or
// the CPU redirectVertex): identity and rigid foldings must reproduce SceneRenderer's frames, the captured vertex
// positions must match a local evaluation of redirection.h's formula, and visibleQuads must filter batches.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <cmath>
#include <functional>
#include <random>

#include <glm/glm.hpp>

#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/render/redirected_renderer.h"
#include "foldvr/render/scene_renderer.h"
#include "foldvr/runtime/bezier_map.h"
#include "mesh_builders.h"
#include "scene_builders.h"

using namespace foldvr;

namespace {

using foldvr::test::addQuad;

using TopViewMap = std::function<glm::dvec2(glm::dvec2)>;


// A 4 x 4 m room: grey floor, red back wall (textured), green and blue side walls. Range 1 is the red wall.
Scene makeRoom() {
    Scene scene;
    SceneImage image;  // 2x2 checker, so texture binding per range is exercised
    image.width = image.height = 2;
    image.rgba = {255, 255, 255, 255, 128, 128, 128, 255, 128, 128, 128, 255, 255, 255, 255, 255};
    scene.images.push_back(image);
    addQuad(scene, {0, 0, 0}, {2, 0, 0}, {0, 0, 2}, {0.5f, 0.5f, 0.5f, 1});
    addQuad(scene, {0, 1.5f, -2}, {2, 0, 0}, {0, 1.5f, 0}, {1, 0, 0, 1}, 0);
    addQuad(scene, {-2, 1.5f, 0}, {0, 0, 2}, {0, 1.5f, 0}, {0, 1, 0, 1});
    addQuad(scene, {2, 1.5f, 0}, {0, 0, 2}, {0, 1.5f, 0}, {0, 0, 1, 1});
    return scene;
}

// The scene's triangles, unindexed, with p' = map(x, z); one batch per range, home quad from `homeQuadOf`.
RedirectedScene redirectScene(const Scene& scene, const TopViewMap& map,
                              const std::function<int(int)>& homeQuadOf = [](int) { return 0; }) {
    RedirectedScene r;
    for (int ri = 0; ri < int(scene.ranges.size()); ++ri) {
        const DrawRange& range = scene.ranges[ri];
        RedirectedBatch batch;
        batch.firstVertex = std::uint32_t(r.vertices.size());
        batch.vertexCount = range.indexCount;
        batch.range = ri;
        batch.homeQuad = homeQuadOf(ri);
        for (std::uint32_t k = 0; k < range.indexCount; ++k) {
            const SceneVertex& v = scene.vertices[scene.indices[range.firstIndex + k]];
            r.vertices.push_back({v.position, glm::vec2(map({v.position.x, v.position.z})), v.uv});
        }
        r.batches.push_back(batch);
    }
    return r;
}

// A TB of w x h texels whose local maxima sit at `offset` from the texel centres, mapped by `map` with Jacobian
// `jacobian` (column-major, constant: the maps used here are affine).
FeatureBuffer makeFeatureBuffer(glm::dvec2 origin, double texelSize, int w, int h, float density, const TopViewMap& map,
                                glm::vec4 jacobian,
                                const std::function<glm::dvec2(int, int)>& offset = [](int, int) { return glm::dvec2(0); }) {
    FeatureBuffer tb;
    tb.origin = origin;
    tb.texelSize = texelSize;
    tb.width = w;
    tb.height = h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::dvec2 pMax = origin + (glm::dvec2(x, y) + 0.5) * texelSize + offset(x, y);
            tb.density.push_back(density);
            tb.localMax.push_back(glm::vec2(pMax));
            tb.localMaxMapped.push_back(glm::vec2(map(pMax)));
            tb.jacobian.push_back(jacobian);
        }
    return tb;
}

// Every vertex's p'_max and J, from TB's texel at the vertex: TB's are taken with the one global `map` the scene
// was built with (identity: p_max and the identity; rigid: its image and the rotation; the warp and its
// Jacobian), which is every copy's home-region map here.
void attachLocalMaxima(RedirectedScene& r) {
    const FeatureBuffer& tb = r.featureBuffer;
    if (tb.width <= 0 || tb.height <= 0) return;
    for (RedirectedVertex& v : r.vertices) {
        const size_t t = tb.texelAt({v.position.x, v.position.z});
        v.localMaxMapped = tb.localMaxMapped[t];
        v.jacobian = tb.jacobian[t];
    }
}

// redirection.h's vertex program, written out independently in double precision.
glm::dvec3 referenceRedirect(const RedirectedVertex& v, const FeatureBuffer& tb, const RenderParameters& parameters) {
    const glm::dvec2 p(v.position.x, v.position.z), mapped(v.mapped);
    glm::dvec2 result = mapped;
    if (parameters.refinement) {
        const glm::dvec2 cell = glm::floor((p - tb.origin) / tb.texelSize);
        // Outside TB there is no feature information: the global p' (FeatureBuffer::covers).
        if (cell.x < 0 || cell.y < 0 || cell.x >= tb.width || cell.y >= tb.height) return {mapped.x, v.position.y, mapped.y};
        const int tx = std::clamp(int(cell.x), 0, tb.width - 1), ty = std::clamp(int(cell.y), 0, tb.height - 1);
        const size_t i = size_t(ty) * tb.width + tx;
        const double density = tb.density[i];
        const glm::dvec2 pMax(tb.localMax[i]), pMaxMapped(v.localMaxMapped);  // p'_max and J: the copy's own
        const glm::vec4 j = v.jacobian;
        const glm::dmat2 J(j.x, j.y, j.z, j.w);
        const double len = glm::length(p - pMax);
        if (density > 0.0 && len > 1e-6) {
            const glm::dvec2 q = pMax + parameters.epsilon * (p - pMax) / len;
            const glm::dvec2 qMapped = pMaxMapped + J * (q - pMax);
            const glm::dvec2 a = q - pMax, b = qMapped - pMaxMapped;
            if (glm::length(b) < 1e-12) return {mapped.x, v.position.y, mapped.y};  // singular J: no direction
            const double angle = std::atan2(b.y, b.x) - std::atan2(a.y, a.x);
            const glm::dmat2 R(std::cos(angle), std::sin(angle), -std::sin(angle), std::cos(angle));
            glm::dvec2 pr = pMaxMapped + R * (p - pMax);
            if (glm::length(pMaxMapped - pr) / glm::length(pMaxMapped - mapped) > parameters.sMax)
                pr = (mapped - pMaxMapped) * parameters.sMax + pMaxMapped;
            result = mapped + density * (pr - mapped);
        }
    }
    return {result.x, v.position.y, result.y};
}

// Pixels differing by more than 1 unit in a colour channel or 1e-4 relative in linear depth.
int countDifferentPixels(const RenderedFrame& a, const RenderedFrame& b) {
    int different = 0;
    for (int y = 0; y < a.colour.height; ++y)
        for (int x = 0; x < a.colour.width; ++x) {
            bool same = true;
            for (int c = 0; c < 4; ++c) same = same && std::abs(int(a.colour.at(x, y)[c]) - int(b.colour.at(x, y)[c])) <= 1;
            const float da = a.depth.at(x, y), db = b.depth.at(x, y);
            same = same && std::abs(da - db) <= 1e-4f * std::max(std::abs(da), std::abs(db));
            different += same ? 0 : 1;
        }
    return different;
}

int drawnPixels(const RenderedFrame& frame) {
    int drawn = 0;
    for (int y = 0; y < frame.colour.height; ++y)
        for (int x = 0; x < frame.colour.width; ++x) drawn += frame.colour.at(x, y)[3] ? 1 : 0;
    return drawn;
}

PerspectiveCamera roomCamera() {
    PerspectiveCamera camera;
    camera.eye = {0.3, 1.5, 1.2};
    camera.yawDegrees = 20;
    camera.pitchDegrees = -15;
    camera.fovYDegrees = 90;
    return camera;
}

class RedirectedRendererTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { context_ = createHeadlessContext(); }
    static void TearDownTestSuite() { context_.reset(); }
    static std::unique_ptr<GlContext> context_;
};
std::unique_ptr<GlContext> RedirectedRendererTest::context_;

}  // namespace

TEST_F(RedirectedRendererTest, IdentityFoldingReproducesTheSceneRenderer) {
    const Scene scene = makeRoom();
    const SceneGpu gpu(scene);
    const TopViewMap identity = [](glm::dvec2 p) { return p; };
    RedirectedScene redirected = redirectScene(scene, identity);
    redirected.featureBuffer = makeFeatureBuffer({-2, -2}, 0.5, 8, 8, 0.5f, identity, {1, 0, 0, 1});
    attachLocalMaxima(redirected);
    const RedirectedRenderer renderer(gpu, redirected);
    EXPECT_EQ(renderer.vertexCount(), 24u);

    const ViewTransform view = roomCamera().transform(1.0);
    const RenderedFrame expected = SceneRenderer().render(gpu, view, 96, 96);
    ASSERT_GT(drawnPixels(expected), 96 * 96 / 2);
    for (bool refinement : {false, true}) {
        RenderParameters parameters;
        parameters.refinement = refinement;
        const RenderedFrame frame = renderer.render(view, {}, parameters, 96, 96);
        EXPECT_EQ(countDifferentPixels(frame, expected), 0) << "refinement " << refinement;
    }
}

TEST_F(RedirectedRendererTest, RigidFoldingIsTheSceneSeenFromTheMovedCamera) {
    const Scene scene = makeRoom();
    const SceneGpu gpu(scene);
    const double angle = 0.6, c = std::cos(angle), s = std::sin(angle);
    const glm::dvec2 shift(1.5, -0.75);
    const TopViewMap rigid = [=](glm::dvec2 p) { return glm::dvec2(c * p.x - s * p.y, s * p.x + c * p.y) + shift; };
    RedirectedScene redirected = redirectScene(scene, rigid);
    redirected.featureBuffer = makeFeatureBuffer({-2, -2}, 0.5, 8, 8, 0.8f, rigid,
                                                 glm::vec4(float(c), float(s), float(-s), float(c)),
                                                 [](int x, int y) { return glm::dvec2(0.1 * std::sin(x + 3.0 * y), 0.1 * std::cos(x)); });
    attachLocalMaxima(redirected);
    const RedirectedRenderer renderer(gpu, redirected);

    // The world moves by the rigid map M (top view (x, z), y kept); a camera moved with it sees the same frame.
    glm::dmat4 M(1.0);
    M[0] = {c, 0, s, 0};
    M[2] = {-s, 0, c, 0};
    M[3] = {shift.x, 0, shift.y, 1};
    const ViewTransform virtualView = roomCamera().transform(1.0);
    const ViewTransform physicalView{virtualView.view * glm::inverse(M), virtualView.projection};
    const RenderedFrame expected = SceneRenderer().render(gpu, virtualView, 96, 96);
    for (bool refinement : {false, true}) {
        RenderParameters parameters;
        parameters.refinement = refinement;
        const RenderedFrame frame = renderer.render(physicalView, {}, parameters, 96, 96);
        // Float rounding of the rotated positions may move a triangle edge across a pixel centre: a few pixels.
        EXPECT_LE(countDifferentPixels(frame, expected), 96 * 96 / 500) << "refinement " << refinement;
    }
}

TEST_F(RedirectedRendererTest, CapturedPositionsMatchTheFormulaForANonRigidWarp) {
    const Scene scene = makeRoom();
    const SceneGpu gpu(scene);
    const TopViewMap warp = [](glm::dvec2 p) { return glm::dvec2(p.x + 0.1 * p.y, p.y); };
    RedirectedScene redirected;
    std::mt19937 random(7);
    std::uniform_real_distribution<float> coordinate(-2.6f, 2.6f), height(0.0f, 3.0f);
    for (int i = 0; i < 300; ++i) {
        const glm::vec3 position(coordinate(random), height(random), coordinate(random));
        redirected.vertices.push_back({position, glm::vec2(warp({position.x, position.z})), {0, 0}});
    }
    // The origin is off the vertices' round numbers so that no vertex sits on a texel boundary by construction.
    redirected.featureBuffer = makeFeatureBuffer({-2.03, -1.97}, 0.5, 9, 9, 0.7f, warp, {1, 0, 0.1f, 1},
                                                 [](int x, int y) { return glm::dvec2(0.12 * std::sin(x + 2.0 * y), 0.09 * std::cos(3.0 * x - y)); });
    FeatureBuffer& tb = redirected.featureBuffer;
    for (size_t i = 0; i < tb.density.size(); i += 5) tb.density[i] = 0.0f;  // the "no feature" branch
    for (size_t i = 3; i < tb.jacobian.size(); i += 11) tb.jacobian[i] = glm::vec4(0.0f);  // singular J
    // One vertex exactly at its texel's local maximum: no direction, p' is kept.
    redirected.vertices[0].position = {tb.localMax[40].x, 1.0f, tb.localMax[40].y};
    redirected.vertices[0].mapped = tb.localMaxMapped[40];
    attachLocalMaxima(redirected);  // after TB's edits: the singular J reach the vertices over those texels
    redirected.batches.push_back({0, std::uint32_t(redirected.vertices.size()), 0, 0});
    const RedirectedRenderer renderer(gpu, redirected);

    for (double sMax : {1.5, 1.0}) {
        for (bool refinement : {true, false}) {
            RenderParameters parameters;
            parameters.sMax = sMax;
            parameters.refinement = refinement;
            const std::vector<glm::vec3> captured = renderer.capturePositions(parameters);
            ASSERT_EQ(captured.size(), redirected.vertices.size());
            double moved = 0.0;
            int clamped = 0;  // vertices where Eq. 6 limits p_r (sMax = 1 must hit some, or that branch is untested)
            for (size_t i = 0; i < captured.size(); ++i) {
                const RedirectedVertex& v = redirected.vertices[i];
                const glm::dvec3 expected = referenceRedirect(v, tb, parameters);
                EXPECT_NEAR(captured[i].x, expected.x, 1e-4) << "vertex " << i << " sMax " << sMax;
                EXPECT_NEAR(captured[i].y, expected.y, 1e-4) << "vertex " << i;
                EXPECT_NEAR(captured[i].z, expected.z, 1e-4) << "vertex " << i << " sMax " << sMax;
                // ... and core's CPU twin of the shader (redirection.h), which the editor's tracking relies on.
                const glm::vec3 cpu = redirectVertex(v, tb, parameters);
                EXPECT_NEAR(glm::length(captured[i] - cpu), 0.0f, 1e-4f) << "vertex " << i << " sMax " << sMax;
                moved = std::max(moved, glm::length(glm::dvec2(expected.x, expected.z) - glm::dvec2(v.mapped)));
                RenderParameters unlimited = parameters;
                unlimited.sMax = 1e9;
                clamped += glm::length(referenceRedirect(v, tb, unlimited) - expected) > 1e-6 ? 1 : 0;
            }
            if (refinement && sMax == 1.0) {
                EXPECT_GT(clamped, 10);
            }
            // The refinement must actually move vertices here, or the comparison above proves little.
            if (refinement) {
                EXPECT_GT(moved, 0.01);
            } else {
                EXPECT_EQ(moved, 0.0);
            }
        }
    }
}

TEST_F(RedirectedRendererTest, APerFrameWindowOfTheFeatureBufferRefinesTheVerticesInsideIt) {
    // The per-frame TB is a window of the whole-scene one on the same grid (featureBufferAround): uploaded with
    // setFeatureBuffer, the vertices over it move exactly as with the whole buffer, and the others keep p'.
    const Scene scene = makeRoom();
    const SceneGpu gpu(scene);
    const TopViewMap warp = [](glm::dvec2 p) { return glm::dvec2(p.x + 0.1 * p.y, p.y - 0.05 * p.x); };
    RedirectedScene redirected;
    std::mt19937 random(11);
    std::uniform_real_distribution<float> coordinate(-2.6f, 2.6f), height(0.0f, 3.0f);
    for (int i = 0; i < 300; ++i) {
        const glm::vec3 position(coordinate(random), height(random), coordinate(random));
        redirected.vertices.push_back({position, glm::vec2(warp({position.x, position.z})), {0, 0}});
    }
    redirected.featureBuffer = makeFeatureBuffer({-2.03, -1.97}, 0.5, 9, 9, 0.8f, warp, {1, -0.05f, 0.1f, 1},
                                                 [](int x, int y) { return glm::dvec2(0.1 * std::sin(x + y), 0.1 * std::cos(x - 2.0 * y)); });
    attachLocalMaxima(redirected);
    redirected.batches.push_back({0, std::uint32_t(redirected.vertices.size()), 0, 0});
    RedirectedRenderer renderer(gpu, redirected);
    const FeatureBuffer& whole = redirected.featureBuffer;
    // Texels [2, 6] x [3, 7] of the whole buffer.
    FeatureBuffer window;
    window.origin = whole.origin;
    window.texelSize = whole.texelSize;
    window.offset = {2, 3};
    window.width = 5;
    window.height = 5;
    for (int y = 3; y <= 7; ++y)
        for (int x = 2; x <= 6; ++x) {
            window.density.push_back(whole.density[size_t(y * whole.width + x)]);
            window.localMax.push_back(whole.localMax[size_t(y * whole.width + x)]);
        }
    renderer.setFeatureBuffer(window);
    const RenderParameters parameters;
    const std::vector<glm::vec3> captured = renderer.capturePositions(parameters);
    size_t inside = 0, outside = 0;
    for (size_t i = 0; i < captured.size(); ++i) {
        const RedirectedVertex& v = redirected.vertices[i];
        const bool covered = window.covers({v.position.x, v.position.z});
        const glm::dvec3 expected = covered ? referenceRedirect(v, whole, parameters)
                                            : glm::dvec3(v.mapped.x, v.position.y, v.mapped.y);
        EXPECT_NEAR(glm::length(glm::dvec3(captured[i]) - expected), 0.0, 1e-4) << "vertex " << i << (covered ? " inside" : " outside");
        EXPECT_NEAR(glm::length(captured[i] - redirectVertex(v, window, parameters)), 0.0f, 1e-4f) << "vertex " << i;
        (covered ? inside : outside) += 1;
    }
    EXPECT_GT(inside, 50u);
    EXPECT_GT(outside, 50u);
    // Back to the whole buffer (another size: the texture is replaced).
    renderer.setFeatureBuffer(whole);
    const std::vector<glm::vec3> again = renderer.capturePositions(parameters);
    for (size_t i = 0; i < again.size(); ++i)
        EXPECT_NEAR(glm::length(glm::dvec3(again[i]) - referenceRedirect(redirected.vertices[i], whole, parameters)), 0.0, 1e-4);
}

TEST_F(RedirectedRendererTest, ABentFloorIsDrawnWithoutCracksAlongTheQuadBorders) {
    // buildRedirectedScene end to end: a 4 x 3 m floor of two triangles over a grid of unit quads, bent by a smooth
    // non-affine folding, drawn from above in physical space. Along every interior edge of M (where quads and the
    // tessellation's cuts meet) the image of the floor must be drawn: a crack would show the background there.
    const NavMesh m = foldvr::test::grid(4, 3);
    const auto bend = [](glm::dvec2 p) { return glm::dvec2(p.x + 0.25 * std::sin(1.3 * p.y), p.y + 0.08 * p.x * p.x); };
    std::vector<glm::dvec2> vertices, masses;
    for (size_t v = 0; v < m.vertexCount(); ++v) vertices.push_back(bend(m.vertex(int(v))));
    for (const InteriorEdge& e : m.interiorEdges()) masses.push_back(bend(0.5 * (m.vertex(e.v0) + m.vertex(e.v1))));
    const BezierMap map(m.quadMesh(), vertices, masses);
    Scene scene;
    addQuad(scene, {2, 0, 1.5f}, {2, 0, 0}, {0, 0, 1.5f}, {0.5f, 0.5f, 0.5f, 1.0f});
    RecordingContext context;
    const Atlas atlas = buildAtlas(scene, AtlasOptions{}, context);
    FeatureMap features;
    features.f.assign(atlas.texelTriangle.size(), 0.0f);
    features.g = features.f;
    for (size_t t = 0; t < features.f.size(); ++t)
        if (atlas.texelTriangle[t] >= 0) {
            const glm::vec3 p = atlas.texelPosition(scene, t);
            features.f[t] = 0.35f + 0.3f * std::sin(3.0f * p.x) * std::cos(2.0f * p.z);
        }
    const RedirectedScene redirected = buildRedirectedScene(scene, m, map, atlas, features, RenderParameters{}, context);
    const SceneGpu gpu(scene);
    RedirectedRenderer renderer(gpu, redirected);
    // The shader and the CPU reference agree on every vertex of this whole (built, tessellated) scene, with the
    // whole-scene TB and with a per-frame window of it.
    FeatureBuffer window;
    featureBufferAround(redirected.featureBuffer, {1.0, 1.0}, 1.5, RenderParameters{}, window);
    for (const FeatureBuffer* tb : {static_cast<const FeatureBuffer*>(&window), &redirected.featureBuffer}) {
        renderer.setFeatureBuffer(*tb);
        const std::vector<glm::vec3> captured = renderer.capturePositions(RenderParameters{});
        ASSERT_EQ(captured.size(), redirected.vertices.size());
        for (size_t i = 0; i < captured.size(); ++i)
            ASSERT_LT(glm::length(captured[i] - redirectVertex(redirected.vertices[i], *tb, RenderParameters{})), 1e-4f) << i;
    }
    TopViewCamera camera;
    camera.centre = {2.3, 2.0};
    camera.size = {6.0, 6.0};
    const int size = 384;  // 1.6 cm pixels
    for (const bool refinement : {false, true}) {
        RenderParameters parameters;
        parameters.refinement = refinement;
        const RenderedFrame frame = renderer.render(camera.transform(), {}, parameters, size, size);
        size_t samples = 0, holes = 0;
        for (const InteriorEdge& e : m.interiorEdges())
            for (int k = 2; k <= 18; ++k) {  // 0.1 m and more from M's border
                const glm::dvec2 physical = map.map(glm::mix(m.vertex(e.v0), m.vertex(e.v1), k / 20.0));
                const glm::dvec2 pixel = (physical - (camera.centre - 0.5 * camera.size)) / camera.size * double(size);
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int x = int(pixel.x) + dx, y = int(pixel.y) + dy;  // +z toward the bottom: row = z
                        ASSERT_TRUE(x >= 0 && y >= 0 && x < size && y < size);
                        ++samples;
                        holes += frame.colour.at(x, y)[3] == 0;
                    }
            }
        EXPECT_EQ(holes, 0u) << "of " << samples << " pixels along quad borders, refinement " << refinement;
        // The pixel lookup is the right one: 0.3 m beyond M's border (no floor there) the background shows.
        for (const glm::dvec2 outside : {glm::dvec2(-0.3, 1.5), glm::dvec2(4.3, 1.5), glm::dvec2(2.0, -0.3), glm::dvec2(2.0, 3.3)}) {
            const glm::dvec2 pixel = (map.map(outside) - (camera.centre - 0.5 * camera.size)) / camera.size * double(size);
            EXPECT_EQ(frame.colour.at(int(pixel.x), int(pixel.y))[3], 0) << outside.x << ", " << outside.y;
        }
    }
}

TEST_F(RedirectedRendererTest, VisibleQuadsFilterTheBatches) {
    const Scene scene = makeRoom();
    const SceneGpu gpu(scene);
    const TopViewMap identity = [](glm::dvec2 p) { return p; };
    // The red back wall (range 1) belongs to quad 1, everything else to quad 0.
    RedirectedScene redirected = redirectScene(scene, identity, [](int range) { return range == 1 ? 1 : 0; });
    redirected.featureBuffer = makeFeatureBuffer({-2, -2}, 0.5, 8, 8, 0.5f, identity, {1, 0, 0, 1});
    attachLocalMaxima(redirected);
    const RedirectedRenderer renderer(gpu, redirected);
    PerspectiveCamera camera;  // looking along -Z at the back wall's centre
    camera.eye = {0, 1.5, 1.0};
    const RenderParameters parameters;
    const auto centre = [&](const std::vector<int>& quads) {
        const RenderedFrame frame = renderer.render(camera.transform(1.0), quads, parameters, 32, 32);
        const std::uint8_t* p = frame.colour.at(16, 16);
        return glm::ivec4(p[0], p[1], p[2], p[3]);
    };
    EXPECT_GT(centre({}).x, 100);  // empty: every batch
    EXPECT_EQ(centre({}).y, 0);
    EXPECT_GT(centre({0, 1}).x, 100);
    EXPECT_GT(centre({1}).x, 100);
    EXPECT_EQ(centre({0}).w, 0);  // the wall is gone and nothing lies behind it
    EXPECT_EQ(centre({2}).w, 0);
}

TEST_F(RedirectedRendererTest, EachFrameDrawsTheCopyOfTheHomeNearestTheUserAlongM) {
    // M: a row of four 1 m quads. The red back wall has two copies: one homed in quad 0 where it stands, one homed
    // in quad 3 and moved 10 m aside (out of view). Each frame draws one of them (docs/method.md "Homes chosen per
    // frame").
    test::MeshBuilder row;
    for (int i = 0; i < 4; ++i) row.box(i, 0, i + 1, 1);
    const NavMesh m = row.build("row");
    const Scene scene = makeRoom();
    const SceneGpu gpu(scene);
    const TopViewMap identity = [](glm::dvec2 p) { return p; };
    RedirectedScene redirected = redirectScene(scene, identity);
    const RedirectedBatch wall = redirected.batches[1];
    RedirectedBatch aside = wall;
    aside.firstVertex = std::uint32_t(redirected.vertices.size());
    aside.homeQuad = 3;
    for (std::uint32_t i = 0; i < wall.vertexCount; ++i) {
        RedirectedVertex v = redirected.vertices[wall.firstVertex + i];
        v.mapped.x += 10.0f;
        redirected.vertices.push_back(v);
    }
    redirected.batches.push_back(aside);
    HomeChoices& choices = redirected.homeChoices;
    for (std::uint32_t t = 0; t < wall.vertexCount / 3; ++t) {
        choices.copy.insert(choices.copy.end(), {wall.firstVertex / 3 + t, aside.firstVertex / 3 + t});
        choices.home.insert(choices.home.end(), {0, 3});
        choices.offMesh.insert(choices.offMesh.end(), {0.0f, 0.0f});
        choices.start.push_back(std::uint32_t(choices.copy.size()));
    }
    redirected.featureBuffer = makeFeatureBuffer({-2, -2}, 0.5, 8, 8, 0.5f, identity, {1, 0, 0, 1});
    attachLocalMaxima(redirected);
    RedirectedRenderer renderer(gpu, redirected);
    PerspectiveCamera camera;  // looking along -Z at the back wall's centre
    camera.eye = {0, 1.5, 1.0};
    RenderParameters parameters;
    parameters.homesPerFrame = true;
    const auto centreFrom = [&](glm::dvec2 user) {
        const std::vector<int> quads = renderer.placeUser(m.quadMesh(), m.locate(user), user, parameters, FogBand{});
        const RenderedFrame frame = renderer.render(camera.transform(1.0), quads, parameters, 32, 32);
        const std::uint8_t* p = frame.colour.at(16, 16);
        return glm::ivec4(p[0], p[1], p[2], p[3]);
    };
    EXPECT_GT(centreFrom({0.5, 0.5}).x, 100);  // in quad 0: the copy where the wall stands
    // Only the chosen copies are submitted: every triangle of the room once, none of the wall's second copies.
    EXPECT_EQ(renderer.lastDrawnTriangles(), redirected.vertices.size() / 3 - wall.vertexCount / 3);
    EXPECT_EQ(centreFrom({3.5, 0.5}).w, 0);    // in quad 3: the copy 10 m aside, and nothing behind the wall
    EXPECT_GT(centreFrom({0.5, 0.5}).x, 100);  // and back
    // The paper's homes: the group's first copy, wherever the user is.
    parameters.homesPerFrame = false;
    EXPECT_GT(centreFrom({3.5, 0.5}).x, 100);
    parameters.homesPerFrame = true;
    // Without a choice every copy is drawn (the one where the wall stands among them).
    RedirectedScene unchosen = redirected;
    unchosen.homeChoices = HomeChoices{};
    RedirectedRenderer both(gpu, unchosen);
    both.placeUser(m.quadMesh(), 3, {3.5, 0.5}, parameters, FogBand{});
    EXPECT_GT(both.render(camera.transform(1.0), {}, parameters, 32, 32).colour.at(16, 16)[0], 100);
}

TEST_F(RedirectedRendererTest, RestoresTheGlState) {
    const Scene scene = makeRoom();
    const SceneGpu gpu(scene);
    const TopViewMap identity = [](glm::dvec2 p) { return p; };
    RedirectedScene redirected = redirectScene(scene, identity);  // empty TB: refinement is a no-op
    const RedirectedRenderer renderer(gpu, redirected);
    glViewport(1, 2, 3, 4);
    renderer.render(roomCamera().transform(1.0), {}, RenderParameters{}, 16, 16);
    renderer.capturePositions(RenderParameters{});
    GLint viewport[4], framebuffer = -1, program = -1, feedback = -1, unit1 = -1;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    glGetIntegerv(GL_TRANSFORM_FEEDBACK_BINDING, &feedback);
    glGetIntegeri_v(GL_TEXTURE_BINDING_2D_ARRAY, 1, &unit1);
    EXPECT_EQ(viewport[0], 1);
    EXPECT_EQ(viewport[3], 4);
    EXPECT_EQ(framebuffer, 0);
    EXPECT_EQ(program, 0);
    EXPECT_EQ(feedback, 0);
    EXPECT_EQ(unit1, 0);
    EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
    EXPECT_FALSE(glIsEnabled(GL_RASTERIZER_DISCARD));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}
