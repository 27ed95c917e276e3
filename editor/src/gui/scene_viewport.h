#pragma once
// The 3D viewport's drawing (docs/editor.md "Performance"): the scene is rendered into an offscreen target only when
// the view changed, and the window shows that texture behind its panels; while the camera moves, at half resolution,
// stretched over the viewport and with each cluster's small-detail triangles left out (SceneGpu::kCoarseArea):
// llvmpipe's cost grows with the pixels and the triangles; the scene renderer already culls clusters outside the
// view. Instead of the textured scene the viewport may show a baked layer (LayersPanel).
#include <memory>

#include "foldvr/core/scene/camera.h"
#include "foldvr/render/scene_renderer.h"

namespace foldvr::gui {

class SceneViewport {
public:
    // Renders `view` at width x height (divided by kMovingDivisor when `moving`) unless the last render was of the
    // same view, size and scene at full resolution. While moving, the coarse detail level, and the coarser one for
    // the rest of the move once a frame (`lastFrameSeconds`, the window's) took longer than kTargetFrameSeconds.
    void render(const SceneRenderer& renderer, const SceneGpu& scene, const ViewTransform& view, int width, int height,
                bool moving, double lastFrameSeconds);
    unsigned texture() const { return shown_; }  // GL texture of the last render, row 0 at the bottom
    static constexpr int kMovingDivisor = 2;
    static constexpr double kTargetFrameSeconds = 1.0 / 30.0;  // 30 fps while the camera moves (docs/editor.md)

private:
    std::unique_ptr<RenderTarget> reduced_, full_;
    ViewTransform cachedView_;
    const SceneGpu* cachedScene_ = nullptr;
    bool cachedValid_ = false, coarser_ = false;
    unsigned shown_ = 0;
};

}  // namespace foldvr::gui
