// What the visitor sees, rendered: a 1.5 m corridor with walls, end walls and a side room 1-3 m from M behind a
// door, bent into an arc by an isometric folding of its centreline; the identity and a rigid folding. Holes,
// ghosts and cut-off from the renderer's face ids (visitor_metrics.h) at 50 poses of a walk along it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <string>

#include <glm/glm.hpp>

#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/metrics/visitor_metrics.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/image.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/render/redirected_renderer.h"
#include "foldvr/render/scene_renderer.h"
#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/geodesic_quads.h"
#include "mesh_builders.h"
#include "scene_builders.h"

using namespace foldvr;

namespace {

using foldvr::test::addQuad;
constexpr double kLength = 16.0, kWidth = 1.5, kHeight = 2.5;

// M: 0.5 m quads over x in [0, 16], z in [0, 1.5].
NavMesh corridorMesh() {
    foldvr::test::MeshBuilder b;
    for (int i = 0; i < 32; ++i)
        for (int j = 0; j < 3; ++j) b.box(0.5 * i, 0.5 * j, 0.5 * (i + 1), 0.5 * (j + 1));
    return b.build("bent corridor");
}

// A wall from (x0, z0) to (x1, z1) on the floor, kHeight tall, in its own colour.
void wall(Scene& s, glm::vec2 a, glm::vec2 b, glm::vec4 colour) {
    const glm::vec2 c = 0.5f * (a + b), h = 0.5f * (b - a);
    addQuad(s, {c.x, float(kHeight / 2), c.y}, {h.x, 0, h.y}, {0, float(kHeight / 2), 0}, colour);
}

Scene corridorScene() {
    Scene s;
    addQuad(s, {8, 0, 0.75f}, {8.2f, 0, 0}, {0, 0, 0.85f}, {0.5f, 0.5f, 0.5f, 1});                  // corridor floor
    addQuad(s, {8, 0, 3.05f}, {2.0f, 0, 0}, {0, 0, 1.45f}, {0.4f, 0.35f, 0.3f, 1});                  // side-room floor
    // Ceilings, as indoor scenes have: without them a bend moves the walls' silhouettes against the empty sky, which
    // the pixel-wise hole count would score although nothing tore.
    addQuad(s, {8, float(kHeight), 0.75f}, {8.2f, 0, 0}, {0, 0, 0.85f}, {0.9f, 0.9f, 0.9f, 1});
    addQuad(s, {8, float(kHeight), 3.05f}, {2.0f, 0, 0}, {0, 0, 1.45f}, {0.85f, 0.85f, 0.8f, 1});
    wall(s, {-0.1f, -0.1f}, {16.1f, -0.1f}, {0.8f, 0.2f, 0.2f, 1});                                   // near wall
    wall(s, {-0.1f, 1.6f}, {7.0f, 1.6f}, {0.2f, 0.7f, 0.2f, 1});                                      // far wall, left of the door
    wall(s, {9.0f, 1.6f}, {16.1f, 1.6f}, {0.2f, 0.6f, 0.3f, 1});                                      // ... right of it
    wall(s, {-0.1f, -0.1f}, {-0.1f, 1.6f}, {0.9f, 0.9f, 0.2f, 1});                                    // end walls
    wall(s, {16.1f, -0.1f}, {16.1f, 1.6f}, {0.2f, 0.9f, 0.9f, 1});
    wall(s, {6.0f, 1.6f}, {6.0f, 4.5f}, {0.3f, 0.3f, 0.9f, 1});                                       // side room, 1-3 m from M
    wall(s, {10.0f, 1.6f}, {10.0f, 4.5f}, {0.6f, 0.3f, 0.9f, 1});
    wall(s, {6.0f, 4.5f}, {10.0f, 4.5f}, {0.9f, 0.5f, 0.1f, 1});
    return s;
}

// The centreline z = 0.75 wound onto a circle of radius 4 m: x is arc length, z - 0.75 the distance inward.
glm::dvec2 bend(glm::dvec2 p) {
    const double r = 4.0, a = p.x / r, rho = r - (p.y - 0.75);
    return {rho * std::sin(a), r - rho * std::cos(a) + 0.75};
}

struct Folding {
    BezierMap map;
    static Folding of(const NavMesh& m, const std::function<glm::dvec2(glm::dvec2)>& f) {
        std::vector<glm::dvec2> vertices, masses;
        for (size_t v = 0; v < m.vertexCount(); ++v) vertices.push_back(f(m.vertex(int(v))));
        for (const InteriorEdge& e : m.interiorEdges()) masses.push_back(f(0.5 * (m.vertex(e.v0) + m.vertex(e.v1))));
        return {BezierMap(m.quadMesh(), vertices, masses)};
    }
};

class VisitorViewTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { context_ = createHeadlessContext(); }
    static void TearDownTestSuite() { context_.reset(); }
    static std::unique_ptr<GlContext> context_;

    // The corridor's scene redirected by `map`, with no features (the global map only where refinement is off).
    static RedirectedScene redirectedCorridor(const Scene& scene, const NavMesh& m, const BezierMap& map,
                                              const RenderParameters& parameters) {
        RecordingContext context;
        const Atlas atlas = buildAtlas(scene, AtlasOptions{}, context);
        FeatureMap features;
        features.f.assign(atlas.texelTriangle.size(), 0.0f);
        features.g = features.f;
        return buildRedirectedScene(scene, m, map, atlas, features, parameters, context);
    }

    // The walk's 50 poses along the centreline, scored as the session scores them.
    std::vector<VisitorFrameScore> walk(const NavMesh& m, const BezierMap& map, const RenderParameters& parameters) {
        const Scene scene = corridorScene();
        const RedirectedScene redirected = redirectedCorridor(scene, m, map, parameters);
        const SceneGpu gpu(scene);
        RedirectedRenderer renderer(gpu, redirected);
        renderer.setOcclusionSlack(float(medianQuadDiagonal(m.quadMesh())));
        const SceneRenderer sceneRenderer;
        const auto frames = walkPath(m, map, {{0.4, 0.75}, {15.6, 0.75}}, 1.2, 30.0);
        std::vector<VisitorFrameScore> scores;
        const FogBand band = fogBand(m.quadMesh(), parameters.geodesicRadius, parameters.fogDistance);
        for (int k = 0; k < 50; ++k) {
            const WalkFrame& f = frames[size_t(k) * (frames.size() - 1) / 49];
            PerspectiveCamera virtualCamera, physicalCamera;
            virtualCamera.eye = {f.virtualPosition.x, 1.6, f.virtualPosition.y};
            // Alternate looking along the corridor and toward the side room's door, so the room is seen.
            const double turn = (k % 2) ? 60.0 : 0.0;
            virtualCamera.yawDegrees = f.virtualYawDegrees + turn;
            physicalCamera.eye = {f.physicalPosition.x, 1.6, f.physicalPosition.y};
            physicalCamera.yawDegrees = f.physicalYawDegrees + turn;
            const std::vector<int> visible = quadsWithinGeodesicRadius(m.quadMesh(), f.quad, f.virtualPosition, parameters.geodesicRadius);
            renderer.setFog(fogCornerDistances(m.quadMesh(), geodesicVertexDistances(m.quadMesh(), f.quad, f.virtualPosition, 16.0), band.end),
                            band, float(parameters.fogGrey));
            const RenderedFrame conventional = sceneRenderer.render(gpu, virtualCamera.transform(4.0 / 3.0), 160, 120);
            renderer.setUnmapped(true);
            const RenderedFrame drawn = renderer.render(virtualCamera.transform(4.0 / 3.0), visible, parameters, 160, 120);
            renderer.setUnmapped(false);
            const RenderedFrame frame = renderer.render(physicalCamera.transform(4.0 / 3.0), visible, parameters, 160, 120);
            scores.push_back(scoreVisitorFrame(conventional, drawn, frame, redirected.sourceTriangle, parameters.fogGrey));
            if (const char* dump = std::getenv("FOLDVR_DUMP_VISITOR_FRAMES"); dump && k < 4) {
                writePng(std::string(dump) + "/pose" + std::to_string(k) + "_conventional.png", conventional.colour);
                writePng(std::string(dump) + "/pose" + std::to_string(k) + "_drawn.png", drawn.colour);
                writePng(std::string(dump) + "/pose" + std::to_string(k) + "_redirected.png", frame.colour);
            }
        }
        return scores;
    }
};
std::unique_ptr<GlContext> VisitorViewTest::context_;

}  // namespace

TEST_F(VisitorViewTest, TheIdentityFoldingShowsTheConventionalFrame) {
    const NavMesh m = corridorMesh();
    const Folding identity = Folding::of(m, [](glm::dvec2 p) { return p; });
    RenderParameters parameters;
    parameters.geodesicRadius = 40.0;  // nothing cut: the drawn frame is the conventional one
    // The paper's depth gives the frame to the pixel. Occlusion along M orders faces by another (equal) distance, so
    // where two faces meet (a wall's corner) a tie may go the other way: a few edge pixels, no face lost or added.
    for (const bool occlusion : {false, true}) {
        parameters.occlusionAlongMesh = occlusion;
        for (const VisitorFrameScore& s : walk(m, identity.map, parameters)) {
            EXPECT_EQ(s.holes, 0.0);
            EXPECT_EQ(s.ghosts, 0.0);
            EXPECT_EQ(s.cutOff, 0.0);
            EXPECT_NEAR(s.ssim, 1.0, occlusion ? 1e-3 : 1e-6);
        }
    }
}

TEST_F(VisitorViewTest, AGuardedRenderHasTheFrameInsideItsBand) {
    // The visitor metrics find the faces just beyond the conventional frame's edge in a render with a guard band:
    // inside the band it must be the frame itself, pixel for pixel (up to rasterisation ties at edges).
    const Scene scene = corridorScene();
    const SceneGpu gpu(scene);
    const SceneRenderer renderer;
    PerspectiveCamera camera;
    camera.eye = {3.0, 1.6, 0.75};
    camera.yawDegrees = -75.0;  // along the corridor, the side room's door in view
    const int width = 160, height = 120, guard = visitorGuardPixels(height);
    const RenderedFrame plain = renderer.render(gpu, camera.transform(double(width) / height), width, height);
    const PerspectiveCamera wide = withGuardBand(camera, height, guard);
    EXPECT_GT(wide.fovYDegrees, camera.fovYDegrees);
    const RenderedFrame guarded =
        renderer.render(gpu, wide.transform(double(width + 2 * guard) / (height + 2 * guard)), width + 2 * guard, height + 2 * guard);
    const RenderedView inner = withoutGuard(guarded, guard);
    ASSERT_EQ(inner.depth.width, width);
    size_t differing = 0;
    for (size_t i = 0; i < plain.depth.pixels.size(); ++i) {
        const float a = plain.depth.pixels[i], b = inner.depth.pixels[i];
        const bool colourDiffers = std::abs(int(plain.colour.pixels[4 * i]) - int(inner.colour.pixels[4 * i])) > 2;
        differing += std::abs(a - b) > 1e-3f * std::max(a, b) || colourDiffers;
    }
    EXPECT_LT(double(differing) / double(plain.depth.pixels.size()), 0.005);
    // And the band shows more of the scene than the frame: the corridor's walls go on beyond its edges.
    size_t bandShown = 0;
    for (int y = 0; y < height + 2 * guard; ++y)
        for (int x = 0; x < guard; ++x) bandShown += guarded.depth.at(x, y) > 0.0f;
    EXPECT_GT(bandShown, size_t(guard * height / 2));
}

TEST_F(VisitorViewTest, ARigidFoldingShowsTheSameFacesFromTheMovedCamera) {
    const NavMesh m = corridorMesh();
    const double c = std::cos(0.8), s = std::sin(0.8);
    const Folding rigid = Folding::of(m, [=](glm::dvec2 p) { return glm::dvec2(c * p.x - s * p.y + 3.0, s * p.x + c * p.y - 1.0); });
    for (const VisitorFrameScore& score : walk(m, rigid.map, RenderParameters{})) {
        EXPECT_LT(score.holes, 1e-3);
        EXPECT_LT(score.ghosts, 1e-3);
        EXPECT_GT(score.ssim, 0.9);
    }
}

TEST_F(VisitorViewTest, ACorridorBentIntoAnArcWithWallsAndASideRoomHasNoHoles) {
    const NavMesh m = corridorMesh();
    const Folding bent = Folding::of(m, bend);
    const std::vector<VisitorFrameScore> scores = walk(m, bent.map, RenderParameters{});
    double worstHoles = 0.0, worstGhosts = 0.0;
    for (const VisitorFrameScore& s : scores) worstHoles = std::max(worstHoles, s.holes), worstGhosts = std::max(worstGhosts, s.ghosts);
    std::printf("bent corridor: worst holes %.4f %%, worst ghosts %.4f %% over %zu poses\n", 100 * worstHoles, 100 * worstGhosts, scores.size());
    for (size_t k = 0; k < scores.size(); ++k) {
        EXPECT_LT(scores[k].holes, 1e-3) << "pose " << k;
        EXPECT_LT(scores[k].ghosts, 1e-2) << "pose " << k;
    }
}

TEST_F(VisitorViewTest, FacesBeyondTheFogAreNotDrawnAndFacesBesideMFadeByTheirDistanceOffIt) {
    // The identity folding, looking down the straight corridor from x = 0.4: along M a surface at x lies x - 0.4
    // away, so with R = 10 m (fog from 7.3 to 9.3 m) nothing beyond x = 9.7 may be drawn, though home quads reach
    // x = 10.4 and the conventional frame sees the end wall at 16.1.
    const NavMesh m = corridorMesh();
    const Folding identity = Folding::of(m, [](glm::dvec2 p) { return p; });
    RenderParameters parameters;
    parameters.geodesicRadius = 10.0;
    parameters.refinement = false;
    const Scene scene = corridorScene();
    const RedirectedScene redirected = redirectedCorridor(scene, m, identity.map, parameters);
    const SceneGpu gpu(scene);
    RedirectedRenderer renderer(gpu, redirected);
    const glm::dvec2 at(0.4, 0.75);
    const int quad = m.locate(at);
    const FogBand band = fogBand(m.quadMesh(), parameters.geodesicRadius, parameters.fogDistance);
    ASSERT_NEAR(band.end, 10.0 - std::sqrt(0.5), 1e-9);
    renderer.setFog(fogCornerDistances(m.quadMesh(), geodesicVertexDistances(m.quadMesh(), quad, at, 20.0), float(band.end)), band,
                    float(parameters.fogGrey));
    PerspectiveCamera camera;
    camera.eye = {at.x, 1.6, at.y};
    camera.yawDegrees = -90.0;  // along +x
    const std::vector<int> visible = quadsWithinGeodesicRadius(m.quadMesh(), quad, at, parameters.geodesicRadius);
    const RenderedFrame frame = renderer.render(camera.transform(4.0 / 3.0), visible, parameters, 160, 120);
    float deepest = 0.0f;
    for (float d : frame.depth.pixels) deepest = std::max(deepest, d);
    EXPECT_LT(deepest, float(band.end) + 0.3f) << "a face all fog was drawn";
    EXPECT_GT(deepest, float(band.start));  // the faded part is drawn
    // The side room's far wall (z = 4.5, 3 m off M) fades by its distance off M: for a user at x = 1 its home
    // quads (x from 6 to 10) lie 5-9 m along M, plus 3 m off it: 8-12 m, all in the fog band or beyond. Along M
    // alone its nearest part (5 m) would be clear. Seen through the door from x = 8.
    const glm::dvec2 user(1.0, 0.75), door(8.0, 0.75);
    const int userQuad = m.locate(user);
    renderer.setFog(fogCornerDistances(m.quadMesh(), geodesicVertexDistances(m.quadMesh(), userQuad, user, 20.0), float(band.end)), band,
                    float(parameters.fogGrey));
    camera.eye = {door.x, 1.6, door.y};
    camera.yawDegrees = 180.0;  // along +z, through the door
    const RenderedFrame room = renderer.render(camera.transform(4.0 / 3.0), quadsWithinGeodesicRadius(m.quadMesh(), userQuad, user, 10.0),
                                               parameters, 160, 120);
    size_t clear = 0, drawn = 0;
    for (size_t i = 0; i < room.faceIds.size(); ++i) {
        if (room.faceIds[i] == 0) continue;
        ++drawn;
        const std::uint8_t* p = &room.colour.pixels[4 * i];
        clear += p[0] == 230 && p[1] == 128 && p[2] == 26;  // the orange wall's own colour, unfaded
    }
    EXPECT_GT(drawn, 0u);
    EXPECT_EQ(clear, 0u) << "the far wall of the side room was not faded by its distance off M";
}

namespace {

// The home quad of the redirected triangle behind face id `id` (1 + its index).
int homeQuadOfFace(const RedirectedScene& redirected, std::uint32_t id) {
    const std::uint32_t vertex = 3 * (id - 1);
    for (const RedirectedBatch& b : redirected.batches)
        if (vertex >= b.firstVertex && vertex < b.firstVertex + b.vertexCount) return b.homeQuad;
    return -1;
}

// The corridor folded in half at x = 8: the far half comes back over the near one, narrowed to 0.8 of its width
// about the centreline, so its walls stand 0.17 m inside the near half's. Far along M (8-16 m), near in P.
glm::dvec2 foldInHalf(glm::dvec2 p) {
    if (p.x <= 8.0) return p;
    return {16.0 - p.x, 0.75 + 0.8 * (p.y - 0.75)};
}

}  // namespace

TEST_F(VisitorViewTest, OcclusionAlongMKeepsAnotherFoldBehindTheVisitorsSurroundings) {
    // From x = 2 looking along +x, the near half of the corridor fills the view but for the far end. The far half,
    // folded back 0.17 m in front of the near half's walls, covers them in P; along M it is 6-14 m away, so with
    // occlusion along M it stays behind. Without it (the paper's frame) it is what the visitor sees. Counted where
    // the unfolded corridor shows the near half (the rest shows the far half either way), beyond its first metre
    // past the crease, which is as far along M as the near half's last one.
    const NavMesh m = corridorMesh();
    RenderParameters parameters;
    parameters.geodesicRadius = 40.0;
    parameters.fogDistance = 0.0;
    parameters.refinement = false;
    const Scene scene = corridorScene();
    const SceneGpu gpu(scene);
    const glm::dvec2 at(2.0, 0.75);
    const int quad = m.locate(at);
    PerspectiveCamera camera;
    camera.eye = {at.x, 1.6, at.y};
    camera.yawDegrees = -90.0;  // along +x
    const auto render = [&](const BezierMap& map, RedirectedScene& redirected) {
        redirected = redirectedCorridor(scene, m, map, parameters);
        RedirectedRenderer renderer(gpu, redirected);
        renderer.setOcclusionSlack(float(medianQuadDiagonal(m.quadMesh())));
        renderer.setFog(fogCornerDistances(m.quadMesh(), geodesicVertexDistances(m.quadMesh(), quad, at, 40.0), 40.0f), FogBand{},
                        float(parameters.fogGrey));
        return renderer.render(camera.transform(4.0 / 3.0), {}, parameters, 160, 120);
    };
    const auto homeX = [&](const RedirectedScene& r, std::uint32_t id) { return m.quadMesh().centroid(homeQuadOfFace(r, id)).x; };
    RedirectedScene unfoldedScene, foldedScene;
    const RenderedFrame unfolded = render(Folding::of(m, [](glm::dvec2 p) { return p; }).map, unfoldedScene);
    const Folding folded = Folding::of(m, foldInHalf);
    const auto farHalfShare = [&](bool occlusion) {
        parameters.occlusionAlongMesh = occlusion;
        const RenderedFrame frame = render(folded.map, foldedScene);
        size_t nearHalf = 0, farHalf = 0;
        for (size_t i = 0; i < frame.faceIds.size(); ++i) {
            if (unfolded.faceIds[i] == 0 || homeX(unfoldedScene, unfolded.faceIds[i]) > 8.0) continue;
            ++nearHalf;
            farHalf += frame.faceIds[i] != 0 && homeX(foldedScene, frame.faceIds[i]) > 9.0;
        }
        EXPECT_GT(nearHalf, 160u * 120u / 2);
        return double(farHalf) / double(nearHalf);
    };
    const double paper = farHalfShare(false), alongM = farHalfShare(true);
    std::printf("corridor folded in half: the far half covers %.2f %% of the near half with depth in P, %.2f %% with occlusion along M\n",
                100 * paper, 100 * alongM);
    EXPECT_GT(paper, 0.2) << "the folded-back half does not cover the near one: the test shows nothing";
    EXPECT_LT(alongM, 0.005);
}

TEST_F(VisitorViewTest, ShownFacesOnlyDrawsWhatTheConventionalFrameShowsAndNothingElse) {
    // The identity folding. With the conventional camera at the physical one, the gate removes nothing: the frame is
    // the ungated one (occlusion along M off, so that both passes order faces alike). With the conventional camera
    // turned 90 degrees, only the scene triangles it sees may be drawn.
    const NavMesh m = corridorMesh();
    const Folding identity = Folding::of(m, [](glm::dvec2 p) { return p; });
    RenderParameters parameters;
    parameters.geodesicRadius = 40.0;
    parameters.refinement = false;
    parameters.occlusionAlongMesh = false;
    const Scene scene = corridorScene();
    const RedirectedScene redirected = redirectedCorridor(scene, m, identity.map, parameters);
    const SceneGpu gpu(scene);
    RedirectedRenderer renderer(gpu, redirected);
    PerspectiveCamera ahead, back;
    ahead.eye = back.eye = {4.0, 1.6, 0.75};
    ahead.yawDegrees = -90.0;  // along +x
    back.yawDegrees = 0.0;     // toward the near wall
    const ViewTransform view = ahead.transform(4.0 / 3.0);
    parameters.shownFacesOnly = true;
    renderer.setConventionalCamera(std::nullopt);
    const RenderedFrame ungated = renderer.render(view, {}, parameters, 160, 120);
    renderer.setConventionalCamera(view);
    const RenderedFrame same = renderer.render(view, {}, parameters, 160, 120);
    EXPECT_EQ(same.faceIds, ungated.faceIds);
    EXPECT_EQ(same.colour.pixels, ungated.colour.pixels);

    renderer.setUnmapped(true);
    const RenderedFrame seenBack = renderer.render(back.transform(4.0 / 3.0), {}, parameters, 160, 120);
    renderer.setUnmapped(false);
    std::set<std::uint32_t> shown;
    for (const std::uint32_t id : seenBack.faceIds)
        if (id != 0) shown.insert(redirected.sourceTriangle[id - 1]);
    renderer.setConventionalCamera(back.transform(4.0 / 3.0));
    const RenderedFrame gated = renderer.render(view, {}, parameters, 160, 120);
    size_t drawn = 0, unseen = 0, unseenUngated = 0;
    for (size_t i = 0; i < gated.faceIds.size(); ++i) {
        if (const std::uint32_t id = gated.faceIds[i]; id != 0) ++drawn, unseen += !shown.count(redirected.sourceTriangle[id - 1]);
        if (const std::uint32_t id = ungated.faceIds[i]; id != 0) unseenUngated += !shown.count(redirected.sourceTriangle[id - 1]);
    }
    EXPECT_GT(drawn, 160u * 120u / 20);  // the near wall, floor and ceiling, seen both ways
    EXPECT_EQ(unseen, 0u);
    EXPECT_GT(unseenUngated, 160u * 120u / 20) << "looking ahead shows mostly faces not seen looking back: the test shows nothing";
}
