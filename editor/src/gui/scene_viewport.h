#pragma once
// The 3D viewport's drawing (issue 7, "Performance"): the scene straight into the window while the camera rests,
// and at half resolution into an offscreen target stretched over the viewport while it moves (llvmpipe's cost grows
// with the pixels; the scene renderer already culls clusters outside the view). Or, instead of the textured scene,
// a baked layer on the model (LayersPanel), drawn as the viewport's background.
#include <memory>

#include "foldvr/camera.h"
#include "foldvr/render/scene_renderer.h"

namespace foldvr::gui {

class SceneViewport {
public:
    // Framebuffer pixels: the viewport is [x0, x0 + width) x [y0, y0 + height) of the window, GL's origin bottom left.
    void draw(const SceneRenderer& renderer, const SceneGpu& scene, const ViewTransform& view, int x0, int y0, int width,
              int height, bool moving);
    static constexpr int kMovingDivisor = 2;  // resolution divisor while the camera moves

private:
    std::unique_ptr<RenderTarget> reduced_;
};

}  // namespace foldvr::gui
