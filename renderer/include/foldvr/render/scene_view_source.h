#pragma once
// ViewSource over OpenGL: renders a SceneGpu, reusing one offscreen target while the size stays the same.
#include <memory>

#include "foldvr/core/scene/view_source.h"
#include "foldvr/render/scene_renderer.h"

namespace foldvr {

class SceneViewSource : public ViewSource {
public:
    SceneViewSource(const SceneGpu& scene, const SceneRenderer& renderer) : scene_(scene), renderer_(renderer) {}
    RenderedView render(const ViewTransform& view, int width, int height) override;

private:
    const SceneGpu& scene_;
    const SceneRenderer& renderer_;
    std::unique_ptr<RenderTarget> target_;
};

}  // namespace foldvr
