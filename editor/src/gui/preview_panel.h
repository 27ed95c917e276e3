#pragma once
// The Preview window (docs/editor.md "Preview"): the redirected first-person view beside the conventional one, for the
// saved project's bake and folding (the same RedirectionSession as `foldvr walk`, drawing on the window's context).
// W/S walk, A/D step sideways and the arrow keys (or a drag over the views) turn, in the physical space, while the
// window has the focus (PreviewWalk: the virtual pose follows through M'); or Play walks the covering path. The
// user's positions on M and in P are drawn below the views. Refinement on or off; an overlay shows where the
// redirected frame departs from the conventional one (colour difference), or what the visitor metrics count there
// (holes, ghosts, cut-off: docs/method.md "What the visitor sees"). While walking, the views render at half
// resolution.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "foldvr/core/authoring/background_job.h"
#include "foldvr/core/metrics/visitor_metrics.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/redirection/preview_walk.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/redirection/walkthrough.h"
#include "gui/image_texture.h"

namespace foldvr::services {
class RedirectionSession;
}

namespace foldvr::gui {

class PreviewPanel {
public:
    explicit PreviewPanel(Context& log);
    ~PreviewPanel();

    // `unsaved`: the session reads the saved project, so a start waits for a save.
    void draw(const Project& project, bool unsaved);
    bool active() const { return session_ != nullptr; }
    const PreviewPose* pose() const;  // while a preview runs

    // Frame times of the last full-resolution render (milliseconds), for the window and the notes.
    struct Timing {
        double conventionalMs = 0.0, redirectedMs = 0.0;
        int width = 0, height = 0;
    };
    const Timing& timing() const { return timing_; }

private:
    void start(const Project& project);
    void finishLoading();  // the loading job ended: take its session, or log why it failed
    void finishMapping();  // the mapped scene's job ended: hand its scene to the session, or log why it failed
    void stop();
    bool handleInput();  // true when the pose changed
    void render(bool moving);
    // The holes-and-ghosts overlay is chosen and can be drawn (it scores the redirected scene, built after the start).
    bool visitorOverlay() const;

    Context& log_;
    std::unique_ptr<services::RedirectionSession> session_;
    // Loading (scene, M', the redirected scene: seconds) runs on a worker thread; the GL objects are made here after.
    // Declared after loaded_, so a panel that goes mid-load stops and joins the worker before loaded_ goes.
    std::unique_ptr<services::RedirectionSession> loaded_;  // written by the worker, taken once it finished
    std::unique_ptr<BackgroundJob> loading_;
    // Then the redirected scene for the mapped view, built behind the rigid view's frames (RedirectionSession::Mapped);
    // the job reads session_, so it is declared after it and goes first.
    std::unique_ptr<RedirectedScene> mapped_;  // written by the worker, taken once it finished
    std::unique_ptr<BackgroundJob> mapping_;
    bool projectRigidView_ = true;  // the project's render.rigid_view: the preview shows it once the mapped scene is in
    std::chrono::steady_clock::time_point loadStart_;
    std::unique_ptr<PreviewWalk> walk_;
    std::vector<WalkFrame> path_;  // Play: the covering path's frames
    double playTime_ = 0.0;
    enum class Overlay { None, Difference, Visitor };
    bool playing_ = false, refinement_ = true;
    Overlay overlay_ = Overlay::None;
    VisitorFrameScore visitorScore_;  // of the last frame rendered with Overlay::Visitor
    bool stale_ = true, wasMoving_ = false;
    float viewWidth_ = 320.0f;
    ImageTexture conventional_, redirected_, plan_;
    Timing timing_;
};

}  // namespace foldvr::gui
