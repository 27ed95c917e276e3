// The visitor metrics on frames whose answer is known: identical frames, a known missing region, a known far
// layer drawn in, a face culled by the draw radius, another triangle of the surface shown.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "foldvr/core/metrics/visitor_metrics.h"
#include "foldvr/core/scene/scene.h"

namespace foldvr {
namespace {

constexpr int kW = 40, kH = 30;

// A frame of width x height whose every pixel shows face `id` (0: nothing) at `depth` metres, in a grey of `grey`.
RenderedView uniformFrameOfSize(int width, int height, std::uint32_t id, float depth, std::uint8_t grey = 128) {
    RenderedView v{ImageRGBA8(width, height), ImageFloat(width, height, id ? depth : 0.0f),
                   std::vector<std::uint32_t>(size_t(width) * size_t(height), id)};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = v.colour.at(x, y);
            // A gradient, so SSIM has structure to compare.
            p[0] = p[1] = p[2] = std::uint8_t(id ? (grey + 3 * x) % 256 : 0);
            p[3] = id ? 255 : 0;
        }
    return v;
}
RenderedView uniformFrame(std::uint32_t id, float depth, std::uint8_t grey = 128) { return uniformFrameOfSize(kW, kH, id, depth, grey); }

// The fog's grey: 0.05 (13 of 255), a level no pixel of uniformFrame takes.
constexpr double kFog = 0.05;

// Copies of the redirected scene's triangles: face ids 1 and 2 are two copies of triangle 7, id 3 is triangle 9.
const std::vector<std::uint32_t> kSources = {7, 7, 9};

void clearColumns(RenderedView& v, int x0, int x1) {
    for (int y = 0; y < kH; ++y)
        for (int x = x0; x < x1; ++x) {
            v.faceIds[size_t(y) * kW + size_t(x)] = 0;
            v.depth.at(x, y) = 0.0f;
            v.colour.at(x, y)[3] = 0;
        }
}

TEST(VisitorMetrics, IdenticalFramesScoreNothingAndSsimOne) {
    const RenderedView conventional = uniformFrame(1, 3.0f), drawn = uniformFrame(1, 3.0f), redirected = uniformFrame(1, 3.0f);
    const VisitorFrameScore s = scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog);
    EXPECT_EQ(s.holes, 0.0);
    EXPECT_EQ(s.ghosts, 0.0);
    EXPECT_EQ(s.cutOff, 0.0);
    EXPECT_EQ(s.faded, 0.0);
    EXPECT_EQ(s.displaced, 0.0);
    EXPECT_NEAR(s.ssim, 1.0, 1e-9);
}

TEST(VisitorMetrics, AShownFaceFarFromWhereTheConventionalFrameShowsItIsDisplaced) {
    // The conventional and drawn frames show triangle 9 (id 3) in columns 0-9 and triangle 7 (id 1) in the rest.
    RenderedView conventional = uniformFrame(1, 3.0f), drawn = uniformFrame(1, 3.0f);
    for (RenderedView* v : {&conventional, &drawn})
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < 10; ++x) v->faceIds[size_t(y) * kW + size_t(x)] = 3;
    const int margin = int(std::lround(kDisplacedFraction * kH));  // 10 pixels of a 30-pixel-high frame
    ASSERT_LT(10 + margin, kW);
    // The redirected frame shows triangle 9 in columns 0-9 and again in columns 10 + margin .. 39: the first
    // `margin` columns beside where it belongs are a shift the visitor takes for the bend, the rest are thrown.
    RenderedView redirected = drawn;
    for (int y = 0; y < kH; ++y)
        for (int x = 10; x < kW; ++x) redirected.faceIds[size_t(y) * kW + size_t(x)] = 3;
    const VisitorFrameScore s = scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog);
    EXPECT_DOUBLE_EQ(s.displaced, double(kW - 10 - margin) / kW);
    EXPECT_EQ(s.ghosts, 0.0);
    EXPECT_EQ(s.holes, 0.0);
    // A face the conventional frame does not show, in front of what it shows, stays a ghost, never displaced.
    for (RenderedView* v : {&conventional, &drawn})
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < 10; ++x) v->faceIds[size_t(y) * kW + size_t(x)] = 1;
    for (float& depth : redirected.depth.pixels) depth = 2.0f;
    const VisitorFrameScore g = scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog);
    EXPECT_EQ(g.displaced, 0.0);
    EXPECT_GT(g.ghosts, 0.5);
}

TEST(VisitorMetrics, AMissingRegionOfTheRedirectedFrameIsAHole) {
    const RenderedView conventional = uniformFrame(1, 3.0f), drawn = uniformFrame(1, 3.0f);
    RenderedView redirected = uniformFrame(1, 3.0f);
    clearColumns(redirected, 0, 10);  // a quarter of the frame shows nothing
    const VisitorFrameScore s = scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog);
    EXPECT_DOUBLE_EQ(s.holes, 0.25);
    EXPECT_EQ(s.ghosts, 0.0);
    EXPECT_EQ(s.cutOff, 0.0);
    EXPECT_LT(s.ssim, 0.95);
}

TEST(VisitorMetrics, AFarLayerDrawnInIsAGhostButAnotherCopyOfAVisibleFaceIsNot) {
    const RenderedView conventional = uniformFrame(1, 3.0f), drawn = uniformFrame(1, 3.0f);
    RenderedView redirected = uniformFrame(2, 3.0f);  // the other copy of triangle 7: the same face
    EXPECT_EQ(scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog).ghosts, 0.0);
    for (int y = 0; y < kH; ++y)
        for (int x = 30; x < kW; ++x) {
            redirected.faceIds[size_t(y) * kW + size_t(x)] = 3;  // triangle 9, seen nowhere, a metre nearer
            redirected.depth.at(x, y) = 2.0f;
        }
    EXPECT_DOUBLE_EQ(scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog).ghosts, 0.25);
}

TEST(VisitorMetrics, AFaceTheGuardBandShowsJustBeyondTheEdgeIsNoGhost) {
    // The conventional and drawn renders extend the frame by the guard band: triangle 7 (id 1) at 3 m, and beyond
    // the frame's right edge triangle 9 (id 3), a metre nearer. The redirected frame, turned, shows triangle 9 in
    // its last ten columns: the scene beyond the edge, turned into view.
    const int guard = visitorGuardPixels(kH);
    ASSERT_EQ(guard, 10);
    const int width = kW + 2 * guard, height = kH + 2 * guard;
    RenderedView conventional = uniformFrameOfSize(width, height, 1, 3.0f), drawn = uniformFrameOfSize(width, height, 1, 3.0f);
    const auto showBeyondTheEdge = [&](int firstColumn) {
        for (RenderedView* v : {&conventional, &drawn})
            for (int y = 0; y < height; ++y)
                for (int x = firstColumn; x < width; ++x) {
                    v->faceIds[size_t(y) * size_t(width) + size_t(x)] = 3;
                    v->depth.at(x, y) = 2.0f;
                }
    };
    showBeyondTheEdge(guard + kW);
    RenderedView redirected = uniformFrame(1, 3.0f);
    for (int y = 0; y < kH; ++y)
        for (int x = 30; x < kW; ++x) {
            redirected.faceIds[size_t(y) * kW + size_t(x)] = 3;
            redirected.depth.at(x, y) = 2.0f;
        }
    const VisitorFrameScore s = scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog, nullptr, guard);
    EXPECT_EQ(s.ghosts, 0.0);
    EXPECT_EQ(s.displaced, 0.0);
    EXPECT_EQ(s.holes, 0.0);
    EXPECT_EQ(s.cutOff, 0.0);
    // Without the band the same frame's triangle 9 is seen nowhere: a ghost.
    const VisitorFrameScore unguarded =
        scoreVisitorFrame(withoutGuard(conventional, guard), withoutGuard(drawn, guard), redirected, kSources, kFog);
    EXPECT_DOUBLE_EQ(unguarded.ghosts, 0.25);
    // The marks agree with the score, pixel for pixel.
    const std::vector<std::uint8_t> marks = visitorPixelMarks(conventional, drawn, redirected, kSources, kFog, nullptr, guard);
    EXPECT_EQ(std::count(marks.begin(), marks.end(), std::uint8_t(0)), kW * kH);
    // Where the band shows triangle 9 only in its outer half, the first five columns of it in the frame lie farther
    // than the margin from it: thrown across the view.
    conventional = uniformFrameOfSize(width, height, 1, 3.0f), drawn = uniformFrameOfSize(width, height, 1, 3.0f);
    showBeyondTheEdge(guard + kW + 5);
    const VisitorFrameScore far = scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog, nullptr, guard);
    EXPECT_DOUBLE_EQ(far.displaced, 5.0 / kW);
    EXPECT_EQ(far.ghosts, 0.0);
}

TEST(VisitorMetrics, TheFrameInsideTheGuardBandIsTheRenderWithoutIt) {
    RenderedView guarded = uniformFrameOfSize(kW + 4, kH + 4, 1, 3.0f);
    guarded.faceIds[size_t(2) * size_t(kW + 4) + 2] = 3;  // the inner frame's first pixel
    guarded.depth.at(2, 2) = 2.0f;
    const RenderedView inner = withoutGuard(guarded, 2);
    ASSERT_EQ(inner.depth.width, kW);
    ASSERT_EQ(inner.depth.height, kH);
    EXPECT_EQ(inner.faceIds[0], 3u);
    EXPECT_EQ(inner.depth.at(0, 0), 2.0f);
    EXPECT_EQ(inner.faceIds[1], 1u);
    EXPECT_EQ(inner.colour.at(1, 0)[0], guarded.colour.at(3, 2)[0]);
    EXPECT_THROW(withoutGuard(guarded, kH), std::exception);
}

// A scene of ten triangles, each with vertices of its own; where `touching`, triangle 9 has a corner at the
// position of one of triangle 7's (another vertex: a seam repeats vertices, the surface goes on).
Scene tenTriangles(bool touching) {
    Scene scene;
    for (std::uint32_t t = 0; t < 10; ++t)
        for (int k = 0; k < 3; ++k) {
            SceneVertex v;
            v.position = glm::vec3(float(t), float(k), 0.0f);
            scene.indices.push_back(std::uint32_t(scene.vertices.size()));
            scene.vertices.push_back(v);
        }
    if (touching) scene.vertices[3 * 9 + 1].position = scene.vertices[3 * 7 + 2].position;
    return scene;
}

TEST(VisitorMetrics, ATriangleSeenNowhereButTouchingAShownOneIsNoGhostUnlessThrownFarFromIt) {
    // The redirected frame shows triangle 9, seen nowhere and a metre nearer than what the conventional frame shows
    // (triangle 7): the sub-pixel triangles of a statue, the sample that catches them moved by a slight turn.
    const RenderedView conventional = uniformFrame(1, 3.0f), drawn = uniformFrame(1, 3.0f);
    RenderedView redirected = uniformFrame(1, 3.0f);
    for (int y = 0; y < kH; ++y)
        for (int x = 30; x < kW; ++x) {
            redirected.faceIds[size_t(y) * kW + size_t(x)] = 3;
            redirected.depth.at(x, y) = 2.0f;
        }
    const Scene touching = tenTriangles(true), apart = tenTriangles(false);
    EXPECT_DOUBLE_EQ(scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog).ghosts, 0.25) << "without the scene";
    EXPECT_DOUBLE_EQ(scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog, &apart).ghosts, 0.25);
    const VisitorFrameScore s = scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog, &touching);
    EXPECT_EQ(s.ghosts, 0.0);
    EXPECT_EQ(s.displaced, 0.0);
    // Where the conventional frame shows triangle 7 in columns 0-4 only (and nothing beside it), triangle 9 drawn in
    // columns 30-39 lies farther than the margin from it: displaced, as a shown face would be.
    RenderedView narrow = conventional, narrowDrawn = drawn, thrown = redirected;
    clearColumns(narrow, 5, kW);
    clearColumns(narrowDrawn, 5, kW);
    clearColumns(thrown, 5, 30);
    const VisitorFrameScore t = scoreVisitorFrame(narrow, narrowDrawn, thrown, kSources, kFog, &touching);
    EXPECT_EQ(t.ghosts, 0.0);
    EXPECT_DOUBLE_EQ(t.displaced, 0.25);
}

TEST(VisitorMetrics, ATriangleSeenNowhereButOnTheSurfaceShownThereIsNoGhost) {
    // A dense mesh: the redirected frame shows triangle 9 where the conventional frame shows triangle 7 at the same
    // depth (the sub-pixel triangles of one statue trading places under a slight turn), and a pixel beside it.
    const RenderedView conventional = uniformFrame(1, 3.0f), drawn = uniformFrame(1, 3.0f);
    RenderedView redirected = uniformFrame(1, 3.0f);
    for (int y = 0; y < kH; ++y)
        for (int x = 30; x < kW; ++x) redirected.faceIds[size_t(y) * kW + size_t(x)] = 3;
    EXPECT_EQ(scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog).ghosts, 0.0);
    // Ten centimetres in front of it is another surface: a ghost again.
    for (int y = 0; y < kH; ++y)
        for (int x = 30; x < kW; ++x) redirected.depth.at(x, y) = 2.9f;
    EXPECT_DOUBLE_EQ(scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog).ghosts, 0.25);
}

TEST(VisitorMetrics, AFaceTheRadiusCullsIsCutOffNotAHole) {
    // The conventional frame sees a wall at 3 m over the left half; the drawn faces do not include it (behind it,
    // at 9 m, lies a drawn face), and the redirected frame shows nothing there.
    RenderedView conventional = uniformFrame(1, 3.0f);
    RenderedView drawn = uniformFrame(1, 3.0f), redirected = uniformFrame(1, 3.0f);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < 20; ++x) drawn.depth.at(x, y) = 9.0f;
    clearColumns(redirected, 0, 20);
    const VisitorFrameScore s = scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog);
    EXPECT_DOUBLE_EQ(s.cutOff, 0.5);
    EXPECT_EQ(s.holes, 0.0);
}

void fadeColumns(RenderedView& v, int x0, int x1, std::uint8_t fog) {
    for (int y = 0; y < kH; ++y)
        for (int x = x0; x < x1; ++x) {
            std::uint8_t* p = v.colour.at(x, y);
            p[0] = p[1] = p[2] = fog;
        }
}

TEST(VisitorMetrics, FogOnFogIsNeitherAHoleNorAGhost) {
    const std::uint8_t fog = std::uint8_t(std::lround(kFog * 255.0));
    const RenderedView conventional = uniformFrame(1, 3.0f);
    // The drawn frame has faded its left half all the way to fog; the redirected frame shows nothing there.
    RenderedView drawn = uniformFrame(1, 3.0f), redirected = uniformFrame(1, 3.0f);
    fadeColumns(drawn, 0, 20, fog);
    clearColumns(redirected, 0, 20);
    const VisitorFrameScore fogOnFog = scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog);
    EXPECT_EQ(fogOnFog.holes, 0.0);
    // Within the radius, but fog to the visitor: the fog's cost, counted apart.
    EXPECT_DOUBLE_EQ(fogOnFog.faded, 0.5);
    EXPECT_EQ(fogOnFog.cutOff, 0.0);
    // Where the drawn frame still shows the face, the same empty pixels are holes.
    clearColumns(redirected, 0, 30);
    EXPECT_DOUBLE_EQ(scoreVisitorFrame(conventional, drawn, redirected, kSources, kFog).holes, 0.25);
    // A far layer drawn in but faded to fog is not a ghost; unfaded, it is.
    RenderedView far = uniformFrame(3, 5.0f);
    fadeColumns(far, 0, 40, std::uint8_t(fog + 2));  // within 3 levels of the fog
    EXPECT_EQ(scoreVisitorFrame(conventional, uniformFrame(1, 3.0f), far, kSources, kFog).ghosts, 0.0);
    fadeColumns(far, 0, 10, std::uint8_t(fog + 20));
    EXPECT_DOUBLE_EQ(scoreVisitorFrame(conventional, uniformFrame(1, 3.0f), far, kSources, kFog).ghosts, 0.25);
}

TEST(VisitorMetrics, SummaryAndGoal) {
    std::vector<VisitorFrameScore> frames(10);
    for (size_t i = 0; i < frames.size(); ++i) frames[i].holes = i == 9 ? 0.2 : 0.0;
    const VisitorSummary s = summariseVisitorFrames(frames, {0.9, 0.8});
    EXPECT_EQ(s.holes.median, 0.0);
    EXPECT_DOUBLE_EQ(s.holes.worst, 0.2);
    EXPECT_NEAR(s.holes.p90, 0.02, 1e-12);  // interpolated between the 9th and 10th frames
    EXPECT_NEAR(s.ssimHeadMotionMedian, 0.85, 1e-12);
    const std::vector<std::string> misses = visitorGoalMisses(s);
    ASSERT_EQ(misses.size(), 2u);  // the 90th percentile (2 %) and the worst frame (20 %)
    EXPECT_NE(misses[1].find("worst"), std::string::npos);
    frames[9].holes = 0.0;
    EXPECT_TRUE(visitorGoalMisses(summariseVisitorFrames(frames, {})).empty());
    // Three stray pixels of 320 x 240 in every frame miss the median's goal of 0, and say by how much.
    for (VisitorFrameScore& f : frames) f.holes = 3.0 / (320.0 * 240.0);
    const std::vector<std::string> stray = visitorGoalMisses(summariseVisitorFrames(frames, {}));
    ASSERT_EQ(stray.size(), 1u);
    EXPECT_NE(stray[0].find("0.0039 %"), std::string::npos) << stray[0];
}

}  // namespace
}  // namespace foldvr
