#pragma once
// Everything `foldvr walk`, `foldvr play` and `foldvr render --redirected` need, loaded once: the scene, M and M',
// the Bezier map, the redirected scene with its feature buffer, and the GL objects to draw the conventional and the
// redirected frames; from a project's derived results or from a package (the player), by the same code.
#include <array>
#include <map>
#include <memory>
#include <string>

#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/metrics/visitor_metrics.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/parameters.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/redirection/redirection_inputs.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/render/gl_context.h"
#include "foldvr/render/redirected_renderer.h"
#include "foldvr/render/scene_renderer.h"
#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/rigid_view.h"

namespace foldvr::services {

// What a session draws with: the project's settings, or those a package carries.
struct SessionSettings {
    std::string source;  // the project or package file, for messages
    RenderParameters render;
    WalkParameters walk;
    double eyeHeight = kDefaultEyeHeight;
    std::array<glm::dvec2, 4> space{};  // P's corners
};

class RedirectionSession {
public:
    // Where the session draws: on an offscreen context of its own (the commands), on the one current on this
    // thread (the editor's window), which must stay current whenever the session is used, or on one that
    // attachToCurrentContext() names later (the editor loads a session on a worker thread, without GL).
    enum class Gl { OwnHeadless, Current, Later };
    // Whether the redirected scene (the mapped scene's tessellation, homes and global step: seconds on a large scene)
    // is built at once, or later by buildRedirectedScene and setRedirectedScene: the rigid view draws the scene as it
    // is and needs none of it, so the editor's preview shows its first frame first and builds the rest behind it.
    enum class Mapped { Now, Later };
    // Throws InputError when the bake or the folding is missing or stale (naming the command to run).
    RedirectionSession(const std::string& projectPath, Context& context, Gl gl = Gl::OwnHeadless, Mapped mapped = Mapped::Now);
    // From a package alone, with the scene it was baked on (geometry and textures): throws InputError naming the
    // scene when its fingerprint differs from the one the package was exported with.
    RedirectionSession(const std::string& packagePath, const std::string& scenePath, Context& context);

    // From a project's Step 3 inputs already loaded, moved in, with the redirected scene left for later (what the
    // first constructor does with Mapped::Later; `foldvr bench preview` times the parts).
    RedirectionSession(SessionSettings settings, RedirectionInputs&& inputs, Gl gl = Gl::OwnHeadless);

    // From a folding in memory (evaluate scores each method's): copies of the scene and M, M' and its masses, and
    // the redirected scene already built from them. Draws on its own offscreen context.
    RedirectionSession(SessionSettings settings, const Scene& scene, const NavMesh& navmesh, std::vector<glm::dvec2> foldedVertices,
                       const std::vector<glm::dvec2>& foldedMidpoints, RedirectedScene redirected);

    // With Gl::Later: creates the GL objects on the context current on the calling thread (once).
    void attachToCurrentContext();

    // Mapped::Later: whether setRedirectedScene has run. Without it the session draws the conventional and the
    // rigid frames only; the mapped frame, the drawn frames and the visitor scores throw InternalError.
    bool hasRedirectedScene() const { return !pendingMapped_; }
    // Mapped::Later: the redirected scene from the inputs kept for it. Reads only what the rigid and conventional
    // frames read too, so it may run on a worker thread while the session draws those.
    RedirectedScene buildRedirectedScene(Context& context) const;
    // Takes the scene buildRedirectedScene built and makes its GL objects (on the session's GL thread, after attach).
    void setRedirectedScene(RedirectedScene redirected);

    const SessionSettings& settings() const { return settings_; }
    // Which faces a pixel shows in the next frames (RenderParameters::occlusionAlongMesh, shownFacesOnly,
    // homesPerFrame): evaluate scores the paper's rendering (all off) on the same session.
    void setVisibility(bool occlusionAlongMesh, bool shownFacesOnly, bool homesPerFrame) {
        settings_.render.occlusionAlongMesh = occlusionAlongMesh;
        settings_.render.shownFacesOnly = shownFacesOnly;
        settings_.render.homesPerFrame = homesPerFrame;
    }
    // The rigid view in the next frames (RenderParameters::rigidView): evaluate scores both renderings.
    void setRigidView(bool on) { settings_.render.rigidView = on; }
    // Where the visitor looks in the virtual scene for a physical head yaw at this virtual position, having walked
    // `walking`: with the rigid view, RigidView::viewYawDegrees; else the physical yaw pulled back through the map
    // (virtualYawDegrees).
    double viewYawDegrees(int quad, glm::dvec2 virtualPosition, double physicalYawDegrees, const WalkingDirection& walking) const;
    const NavMesh& navmesh() const { return *navmesh_; }
    const BezierMap& map() const { return *map_; }
    double eyeY() const { return navmesh_->floorHeight() + settings_.eyeHeight; }

    // The original scene from a virtual camera; `guard` pixels more on every side at the same focal length
    // (visitor_metrics.h's guard band).
    RenderedFrame conventional(glm::dvec2 virtualPosition, double yawDegrees, int width, int height, int guard = 0) const;
    // What the visitor sees at the physical head pose. With the rigid view: the whole scene unmapped from the
    // virtual position, looking along viewYawDegrees. Else the mapped scene from the physical head pose; the faces drawn are those within the geodesic radius of the
    // user's virtual position along M (and, with RenderParameters::shownFacesOnly, those the conventional frame
    // from the virtual pose shows). refinement on or off. With refinement, the frame starts with its top-view
    // feature pass: TB around the virtual position (featureBufferAround, within the geodesic radius plus
    // kFeatureWindowMargin), uploaded for the vertex program.
    RenderedFrame redirected(glm::dvec2 physicalPosition, double yawDegrees, int quad, glm::dvec2 virtualPosition,
                             double virtualYawDegrees, const WalkingDirection& walking, bool refinement, int width, int height) const;

    // The conventional frame as the draw radius and fog leave it: the faces the redirected frame at this pose
    // draws, unmapped, from a virtual eye at `eye` (the user's virtual position, or beside it), with the fog.
    RenderedFrame drawnConventional(glm::dvec2 virtualPosition, double yawDegrees, int quad, glm::dvec2 eye, int width, int height,
                                    int guard = 0) const;
    // What the visitor sees at one frame of a walk (visitor_metrics.h), with the session's refinement setting;
    // `keep` receives the three renders when given (figures), and the conventional and drawn ones with the guard
    // band they were scored with.
    struct VisitorFrames {
        RenderedFrame conventional, drawn, redirected;
        RenderedFrame guardedConventional, guardedDrawn;
        int guard = 0;
    };
    VisitorFrameScore scoreVisitor(const WalkFrame& frame, int width, int height, VisitorFrames* keep = nullptr) const;
    // SSIM of `drawn` (drawnConventional at this frame's pose) against the same drawn 5 cm beside it.
    double headMotionSsim(const WalkFrame& frame, const RenderedFrame& drawn) const;

    // What the last frame cost and drew (for `foldvr bench render`).
    struct FrameStatistics {
        size_t triangles = 0;              // submitted to GL
        double featurePassSeconds = 0.0;   // redirected with refinement: the per-frame TB (CPU) and its upload
        int featureTexels = 0;             // TB texels of that frame
    };
    const FrameStatistics& lastFrame() const { return lastFrame_; }

    // Renders that depend on the pose and the render settings but not on the folding: the conventional frame and
    // the drawn one (the faces the redirected frame draws, unmapped, with the fog). evaluate scores every folding on
    // the same frames, and its sessions (one per folding, of the same scene, M and settings) share them.
    struct SharedFrames {
        std::map<std::string, RenderedFrame> frames;
        // The redirected scene structure the drawn frames of homes chosen per frame are of: a session of another
        // one drops them (foldings are scored one after another, and those of one structure in a row share them).
        // The drawn frames of fixed homes are every folding's.
        std::string drawnStructure;
    };
    void shareFrames(std::shared_ptr<SharedFrames> shared) { shared_ = std::move(shared); }
    const Scene& scene() const { return scene_; }
    const RedirectedScene& redirectedScene() const {
        requireRedirectedScene();
        return redirected_;
    }
    // The redirected scene moved out, for a caller that draws it on elsewhere (evaluate's figures) once the
    // session is done: the session is gone with it.
    static RedirectedScene releaseRedirectedScene(std::unique_ptr<RedirectionSession> session);
    // Metres beyond the geodesic radius that the per-frame TB covers: the walls and props standing beside the
    // quads drawn (their vertices outside TB keep the global step).
    static constexpr double kFeatureWindowMargin = 2.0;
    // Top views: M with the user's virtual position, and P with M' and the physical position, side by side.
    ImageRGBA8 topViews(glm::dvec2 virtualPosition, glm::dvec2 physicalPosition, int height) const;

private:
    void startRendering(Gl gl);
    void startMappedRendering();  // the redirected scene's renderer, once the scene and the GL objects are in place
    void requireRedirectedScene() const;  // InternalError while Mapped::Later waits for setRedirectedScene
    void takeInputs(RedirectionInputs&& inputs);  // the scene, M, M' and the map (the bake's parts are not kept)
    // The quads drawn around the user this frame (within the geodesic radius), with the renderer's fog set for it.
    std::vector<int> prepareDrawnFaces(int quad, glm::dvec2 virtualPosition) const;
    // The parameters and fog the drawn faces follow: the settings', or with the rigid view every face, no fog, the
    // depth test in the scene (nothing is mapped, so nothing can show through).
    RenderParameters drawnParameters() const;
    const FogBand& drawnFogBand() const;  // the GL context and renderers, once scene_ and redirected_ are in place

    SessionSettings settings_;
    Scene scene_;
    std::unique_ptr<NavMesh> navmesh_;
    std::vector<glm::dvec2> foldedVertices_;  // M'
    std::unique_ptr<BezierMap> map_;
    RedirectedScene redirected_;
    // Mapped::Later until setRedirectedScene: what buildRedirectedScene needs that the session does not keep.
    struct PendingMapped {
        Atlas atlas;
        FeatureMap featureMap;
        RenderParameters render;
    };
    std::unique_ptr<PendingMapped> pendingMapped_;
    std::unique_ptr<GlContext> gl_;
    std::unique_ptr<SceneGpu> gpu_;
    std::unique_ptr<SceneRenderer> sceneRenderer_;
    std::unique_ptr<RedirectedRenderer> redirectedRenderer_;
    mutable FeatureBuffer frameFeatureBuffer_;  // the per-frame TB, storage reused
    mutable FrameStatistics lastFrame_;
    std::shared_ptr<SharedFrames> shared_;  // null: nothing shared
    mutable std::string structureKey_;      // of redirected_, what its shared drawn frames are keyed by (once)
    // A drawn frame of fixed homes, shared between foldings: face ids as 1 + scene triangle, and back as 1 + this
    // scene's first copy of that triangle (firstCopyOf_, per scene triangle, 0 for none; made once).
    RenderedFrame withSceneTriangleIds(RenderedFrame frame) const;
    RenderedFrame withOwnCopyIds(RenderedFrame frame) const;
    mutable std::vector<std::uint32_t> firstCopyOf_;
    RenderedFrame renderConventional(glm::dvec2 virtualPosition, double yawDegrees, int width, int height, int guard) const;
    RenderedFrame renderDrawnConventional(glm::dvec2 virtualPosition, double yawDegrees, int quad, glm::dvec2 eye, int width,
                                          int height, int guard = 0) const;
    // The shared frame under `key`, rendered by `render` the first time.
    template <class Render> RenderedFrame sharedFrame(const std::string& key, Render render) const;
    FogBand fogBand_;  // of the session's mesh and parameters (a median over the quads: once, not per frame)
    std::unique_ptr<RigidView> rigidView_;
    std::vector<int> allQuads_;  // 0 .. quads - 1: the rigid view draws every quad's faces
};

// The visitor figures of a walk (median / 90th percentile / worst, and the head-motion SSIM), `frames` scored
// with the session's settings.
VisitorSummary scoreVisitorWalk(const RedirectionSession& session, const std::vector<WalkFrame>& frames, int width, int height);

// Two or more images of equal height side by side.
ImageRGBA8 sideBySide(const std::vector<const ImageRGBA8*>& images);

}  // namespace foldvr::services
