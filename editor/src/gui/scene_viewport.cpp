// The 3D viewport's drawing (scene_viewport.h).
#include "gui/scene_viewport.h"

#include <epoxy/gl.h>

#include <algorithm>

namespace foldvr::gui {

void SceneViewport::render(const SceneRenderer& renderer, const SceneGpu& scene, const ViewTransform& view, int width,
                           int height, bool moving, double lastFrameSeconds) {
    // Once coarser for a move, the rest of that move stays coarser: switching back and forth would flicker.
    coarser_ = moving && (coarser_ || lastFrameSeconds > kTargetFrameSeconds);
    const int divisor = moving ? kMovingDivisor : 1;
    const int w = std::max(1, width / divisor), h = std::max(1, height / divisor);
    std::unique_ptr<RenderTarget>& target = moving ? reduced_ : full_;
    if (!target || target->width() != w || target->height() != h) {
        target = std::make_unique<RenderTarget>(w, h);
        if (!moving) cachedValid_ = false;
    }
    const bool cached = !moving && cachedValid_ && cachedScene_ == &scene && cachedView_.view == view.view &&
                        cachedView_.projection == view.projection;
    if (!cached) {
        // A texture drawn by ImGui rather than a blit to the window: on llvmpipe the blit stalled every few frames.
        glBindFramebuffer(GL_FRAMEBUFFER, target->framebuffer());
        glViewport(0, 0, w, h);
        target->clear();
        renderer.draw(scene, view,
                      !moving ? SceneRenderer::Detail::Full : coarser_ ? SceneRenderer::Detail::Coarser : SceneRenderer::Detail::Coarse);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        cachedValid_ = !moving;
        cachedView_ = view;
        cachedScene_ = &scene;
    }
    shown_ = target->colourTexture();
}

}  // namespace foldvr::gui
