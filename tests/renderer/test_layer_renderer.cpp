// LayerRenderer: a baked layer shown on the scene through the atlas, raw values read back at known pixels.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include "foldvr/core/project/context.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/render/layer_renderer.h"
#include "scene_builders.h"

using namespace foldvr;

namespace {

using foldvr::test::addQuad;


class LayerRendererTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { context_ = createHeadlessContext(); }
    static void TearDownTestSuite() { context_.reset(); }
    static std::unique_ptr<GlContext> context_;

    // Quad A (triangles 0, 1) left of the view axis, quad B (triangles 2, 3) right of it, both 2 m square, 5 m
    // ahead of a camera at the origin looking along -Z with a 90 degree field of view. Layer: 0.25 on A's texels,
    // 0.75 on B's, 0 on empty texels.
    void SetUp() override {
        addQuad(scene_, {-1.5f, 0, -5}, {1, 0, 0}, {0, 1, 0});
        addQuad(scene_, {1.5f, 0, -5}, {1, 0, 0}, {0, 1, 0});
        RecordingContext log;
        AtlasOptions options;
        options.texelsPerMetre = 8.0;
        atlas_ = buildAtlas(scene_, options, log);
        layer_.assign(atlas_.texelTriangle.size(), 0.0f);
        for (size_t i = 0; i < layer_.size(); ++i) {
            const int t = atlas_.texelTriangle[i];
            if (t >= 0) layer_[i] = t < 2 ? 0.25f : 0.75f;
        }
        camera_.fovYDegrees = 90;
    }

    Scene scene_;
    Atlas atlas_;
    std::vector<float> layer_;
    PerspectiveCamera camera_;
};
std::unique_ptr<GlContext> LayerRendererTest::context_;

// At 5 m a 90 degree view spans +-5 m over 64 pixels: x = -1.5 m -> column 22.4, x = 1.5 m -> column 41.6.
constexpr int kSize = 64, kColumnA = 22, kColumnB = 41, kRow = 32;

}  // namespace

TEST_F(LayerRendererTest, NearestFilteringReadsTheRawLayerValueOfEachQuad) {
    const LayerRenderer renderer(scene_, atlas_, layer_, LayerFilter::Nearest);
    const LayerFrame frame = renderer.render(camera_.transform(1.0), kSize, kSize);
    EXPECT_NEAR(frame.value.at(kColumnA, kRow), 0.25f, 1e-3);
    EXPECT_NEAR(frame.value.at(kColumnB, kRow), 0.75f, 1e-3);
    EXPECT_EQ(frame.coverage.at(kColumnA, kRow), 1.0f);
    EXPECT_EQ(frame.coverage.at(kColumnB, kRow), 1.0f);
    // Between the quads (x = 0) and in the corners nothing is drawn.
    for (auto [x, y] : {std::pair{32, 32}, std::pair{2, 2}, std::pair{61, 61}, std::pair{kColumnA, 5}}) {
        EXPECT_EQ(frame.value.at(x, y), 0.0f) << x << "," << y;
        EXPECT_EQ(frame.coverage.at(x, y), 0.0f) << x << "," << y;
    }
    // Every covered pixel shows one of the two values (nearest never mixes; dilation keeps charts apart).
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            if (frame.coverage.at(x, y) > 0.5f) {
                const float v = frame.value.at(x, y);
                EXPECT_TRUE(std::abs(v - 0.25f) < 1e-3f || std::abs(v - 0.75f) < 1e-3f) << v << " at " << x << "," << y;
                EXPECT_NEAR(v, x < 32 ? 0.25f : 0.75f, 1e-3) << x << "," << y;
            }
}

TEST_F(LayerRendererTest, LinearFilteringStaysWithinEachQuadsValue) {
    const LayerRenderer renderer(scene_, atlas_, layer_, LayerFilter::Linear);
    const LayerFrame frame = renderer.render(camera_.transform(1.0), kSize, kSize);
    EXPECT_NEAR(frame.value.at(kColumnA, kRow), 0.25f, 0.02);
    EXPECT_NEAR(frame.value.at(kColumnB, kRow), 0.75f, 0.02);
    EXPECT_EQ(frame.value.at(32, 32), 0.0f);
}

TEST_F(LayerRendererTest, RowZeroIsTheTopAndStateIsRestored) {
    // Move quad A up: it then covers rows above the centre only.
    for (int i = 0; i < 4; ++i) scene_.vertices[i].position.y += 3.0f;
    const LayerRenderer renderer(scene_, atlas_, layer_, LayerFilter::Nearest);
    GLint framebuffer = 0, viewport[4] = {};
    glViewport(1, 2, 3, 4);
    const LayerFrame frame = renderer.render(camera_.transform(1.0), kSize, kSize);
    // y = 3 m at 5 m -> row 32 - 19.2 = 12.8.
    EXPECT_NEAR(frame.value.at(kColumnA, 13), 0.25f, 1e-3);
    EXPECT_EQ(frame.coverage.at(kColumnA, 51), 0.0f);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(framebuffer, 0);
    EXPECT_EQ(viewport[0], 1);
    EXPECT_EQ(viewport[3], 4);
    EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
}
