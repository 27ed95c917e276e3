// The 3D viewport's drawing (scene_viewport.h).
#include "gui/scene_viewport.h"

#include <epoxy/gl.h>

#include <algorithm>

namespace foldvr::gui {

void SceneViewport::draw(const SceneRenderer& renderer, const SceneGpu& scene, const ViewTransform& view, int x0, int y0,
                         int width, int height, bool moving) {
    if (!moving) {
        glViewport(x0, y0, width, height);
        renderer.draw(scene, view);
        return;
    }
    const int w = std::max(1, width / kMovingDivisor), h = std::max(1, height / kMovingDivisor);
    if (!reduced_ || reduced_->width() != w || reduced_->height() != h) reduced_ = std::make_unique<RenderTarget>(w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, reduced_->framebuffer());
    glViewport(0, 0, w, h);
    reduced_->clear();
    renderer.draw(scene, view);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glNamedFramebufferReadBuffer(reduced_->framebuffer(), GL_COLOR_ATTACHMENT0);  // the colour, not the linear depth
    glBlitNamedFramebuffer(reduced_->framebuffer(), 0, 0, 0, w, h, x0, y0, x0 + width, y0 + height, GL_COLOR_BUFFER_BIT,
                           GL_LINEAR);
}

}  // namespace foldvr::gui
