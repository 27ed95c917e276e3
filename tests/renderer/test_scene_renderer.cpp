// Headless rendering on whatever EGL offers (Mesa llvmpipe here): known scenes, pixels and depths at known places.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include "foldvr/render/gl_context.h"
#include "foldvr/render/scene_renderer.h"
#include "scene_builders.h"

using namespace foldvr;

namespace {

using foldvr::test::addQuad;


class SceneRendererTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { context_ = createHeadlessContext(); }
    static void TearDownTestSuite() { context_.reset(); }
    static std::unique_ptr<GlContext> context_;
};
std::unique_ptr<GlContext> SceneRendererTest::context_;

void expectColour(const ImageRGBA8& image, int x, int y, int r, int g, int b, int tolerance = 2) {
    const std::uint8_t* p = image.at(x, y);
    EXPECT_NEAR(p[0], r, tolerance) << "at " << x << "," << y;
    EXPECT_NEAR(p[1], g, tolerance) << "at " << x << "," << y;
    EXPECT_NEAR(p[2], b, tolerance) << "at " << x << "," << y;
}

}  // namespace

TEST_F(SceneRendererTest, ContextIsOpenGL45Core) {
    EXPECT_GE(epoxy_gl_version(), 45) << GlContext::describeCurrent();
}

TEST_F(SceneRendererTest, PerspectiveColourAndLinearDepthAtKnownPixels) {
    Scene scene;
    addQuad(scene, {0, 0, -5}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0, 1});      // red, 2 m wide, 5 m ahead
    addQuad(scene, {0, 0, -10}, {20, 0, 0}, {0, 20, 0}, {0, 1, 0, 1});   // green wall behind it
    addQuad(scene, {-3, 0, -10.001f}, {0.1f, 0, 0}, {0, 0.1f, 0}, {0, 0, 1, 1});  // hidden behind the wall
    const SceneGpu gpu(scene);
    const SceneRenderer renderer;
    PerspectiveCamera camera;  // at the origin, yaw 0: looking along -Z
    camera.fovYDegrees = 90;
    const RenderedFrame frame = renderer.render(gpu, camera.transform(1.0), 64, 64);

    expectColour(frame.colour, 32, 32, 255, 0, 0);
    EXPECT_NEAR(frame.depth.at(32, 32), 5.0f, 1e-3);
    expectColour(frame.colour, 3, 3, 0, 255, 0);
    EXPECT_NEAR(frame.depth.at(3, 3), 10.0f, 1e-3);
    // The red quad spans +-1 m at 5 m: +-0.2 of the half-width, i.e. pixels 32 +- 6.4.
    expectColour(frame.colour, 32 + 8, 32, 0, 255, 0);
    expectColour(frame.colour, 32 + 5, 32, 255, 0, 0);
    // The blue quad behind the wall does not show: at x = -3 m, 10 m: pixel 32 - 9.6.
    expectColour(frame.colour, 22, 32, 0, 255, 0);
}

TEST_F(SceneRendererTest, RowZeroIsTheTopOfTheImage) {
    Scene scene;
    addQuad(scene, {0, 2, -5}, {5, 0, 0}, {0, 1, 0}, {1, 1, 1, 1});  // above the view axis
    const SceneGpu gpu(scene);
    const SceneRenderer renderer;
    PerspectiveCamera camera;
    const RenderedFrame frame = renderer.render(gpu, camera.transform(1.0), 32, 32);
    EXPECT_GT(frame.colour.at(16, 8)[0], 200);  // upper half: white
    EXPECT_EQ(frame.colour.at(16, 24)[3], 0);   // lower half: nothing drawn
    EXPECT_EQ(frame.depth.at(16, 24), 0.0f);
}

TEST_F(SceneRendererTest, SamplesTheBaseColourTextureWithGltfUvOrientation) {
    Scene scene;
    SceneImage image;  // 2x2: top row red | blue, bottom row green | white
    image.width = image.height = 2;
    image.rgba = {255, 0, 0, 255, 0, 0, 255, 255, 0, 255, 0, 255, 255, 255, 255, 255};
    scene.images.push_back(image);
    addQuad(scene, {0, 0, -2}, {2, 0, 0}, {0, 2, 0}, {1, 1, 1, 1}, 0);
    const SceneGpu gpu(scene);
    const SceneRenderer renderer;
    PerspectiveCamera camera;
    const RenderedFrame frame = renderer.render(gpu, camera.transform(1.0), 64, 64);
    // uv (0,0) is the image's first (top) row, at the quad's top-left corner.
    // Pixels 15 and 47 sample within 0.008 of the texel centres (uv 0.25, 0.75): exact bilinear mixing is 4/255;
    // llvmpipe rounds filter weights coarsely (8/255 seen), so allow 12.
    expectColour(frame.colour, 15, 15, 255, 0, 0, 12);
    expectColour(frame.colour, 47, 15, 0, 0, 255, 12);
    expectColour(frame.colour, 15, 47, 0, 255, 0, 12);
    expectColour(frame.colour, 47, 47, 255, 255, 255, 12);
}

TEST_F(SceneRendererTest, TopViewSeesTheFloorPlanWithPlusZDown) {
    Scene scene;
    addQuad(scene, {2, 0, 2}, {1, 0, 0}, {0, 0, 1}, {1, 0, 0, 1});  // on the floor at x, z = 2, 2
    const SceneGpu gpu(scene);
    const SceneRenderer renderer;
    TopViewCamera top;
    top.centre = {0, 0};
    top.size = {8, 8};
    top.lowY = -1;
    top.highY = 3;
    const RenderedFrame frame = renderer.render(gpu, top.transform(), 64, 64);
    // x = 2 -> column 48, z = 2 -> row 48 (+z toward the bottom); depth = 3 m below the camera.
    expectColour(frame.colour, 48, 48, 255, 0, 0);
    EXPECT_NEAR(frame.depth.at(48, 48), 3.0f, 1e-3);
    EXPECT_EQ(frame.colour.at(16, 16)[3], 0);
}

TEST_F(SceneRendererTest, CubeMapFacesSeeTheirSide) {
    Scene scene;
    const glm::vec4 colours[6] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 0, 1}, {0, 1, 1, 1}, {1, 0, 1, 1}};
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; ++f) {
        const glm::vec3 a = axes[f];
        const glm::vec3 u = std::abs(a.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        addQuad(scene, a * 3.0f, u, glm::cross(a, u), colours[f]);
    }
    const SceneGpu gpu(scene);
    const SceneRenderer renderer;
    const auto faces = renderer.renderCube(gpu, {0, 0, 0}, 32);
    for (int f = 0; f < 6; ++f) {
        expectColour(faces[f].colour, 16, 16, int(colours[f].x * 255), int(colours[f].y * 255), int(colours[f].z * 255));
        EXPECT_NEAR(faces[f].depth.at(16, 16), 3.0f, 1e-3) << "face " << f;
    }
}

TEST_F(SceneRendererTest, RestoresTheViewportAndFramebuffer) {
    Scene scene;
    addQuad(scene, {0, 0, -5}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0, 1});
    const SceneGpu gpu(scene);
    const SceneRenderer renderer;
    glViewport(1, 2, 3, 4);
    PerspectiveCamera camera;
    renderer.render(gpu, camera.transform(1.0), 16, 16);
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(viewport[0], 1);
    EXPECT_EQ(viewport[3], 4);
    GLint framebuffer = -1;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
    EXPECT_EQ(framebuffer, 0);
    EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
}

// The coarse draw the editor uses while its camera moves: each cluster's largest triangles, covering at least
// kCoarseArea of its surface, and not the small ones.
TEST_F(SceneRendererTest, TheCoarseDrawKeepsTheLargeTrianglesAndDropsTheSmallDetail) {
    Scene scene;
    const auto vertex = [&](glm::vec3 p) {
        scene.vertices.push_back({p, glm::vec3(0, 0, 1), glm::vec2(0)});
        return std::uint32_t(scene.vertices.size() - 1);
    };
    // One draw range, one 4 m cell: a 2 x 2 m wall (4 m^2 in two triangles) and 100 slivers of 0.005 m^2 beside it.
    for (const glm::vec3& p : {glm::vec3(0.1f, 0.1f, -3), glm::vec3(2.1f, 0.1f, -3), glm::vec3(2.1f, 2.1f, -3), glm::vec3(0.1f, 2.1f, -3)})
        vertex(p);
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) scene.indices.push_back(i);
    for (int t = 0; t < 100; ++t) {
        const float x = 2.5f + 0.01f * float(t % 10), y = 0.2f + 0.3f * float(t / 10);
        for (const glm::vec3& p : {glm::vec3(x, y, -3), glm::vec3(x + 0.1f, y, -3), glm::vec3(x, y + 0.1f, -3)})
            scene.indices.push_back(vertex(p));
    }
    DrawRange range;
    range.indexCount = std::uint32_t(scene.indices.size());
    scene.ranges.push_back(range);
    scene.materials.push_back(SceneMaterial{});
    const SceneGpu gpu(scene);
    ASSERT_EQ(gpu.clusters().size(), 1u);
    // 90 % of 4.5 m^2 is 4.05: the two wall triangles (4) and ten slivers (0.05).
    EXPECT_EQ(gpu.clusters()[0].indexCount, 306u);
    EXPECT_EQ(gpu.clusters()[0].coarseIndexCount[0], 36u);
    // 60 % of it is 2.7: the two wall triangles alone.
    EXPECT_EQ(gpu.clusters()[0].coarseIndexCount[1], 6u);
    const SceneRenderer renderer;
    PerspectiveCamera camera;
    camera.eye = {1.5, 1.2, 0};
    camera.fovYDegrees = 90;
    renderer.render(gpu, camera.transform(1.0), 32, 32);
    EXPECT_EQ(renderer.lastDrawnTriangles(), 102u);
    RenderTarget target(32, 32);
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer());
    glViewport(0, 0, 32, 32);
    target.clear();
    renderer.draw(gpu, camera.transform(1.0), SceneRenderer::Detail::Coarse);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    EXPECT_EQ(renderer.lastDrawnTriangles(), 12u);
    renderer.draw(gpu, camera.transform(1.0), SceneRenderer::Detail::Coarser);
    EXPECT_EQ(renderer.lastDrawnTriangles(), 2u);
    // The wall is there: the pixel straight ahead of (1.1, 1.1) sees it.
    const RenderedFrame coarse = target.read();
    size_t wall = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) wall += coarse.depth.at(x, y) > 2.9f && coarse.depth.at(x, y) < 3.1f;
    EXPECT_GT(wall, 100u);
}
