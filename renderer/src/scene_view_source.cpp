#include "foldvr/render/scene_view_source.h"

namespace foldvr {

RenderedView SceneViewSource::render(const ViewTransform& view, int width, int height) {
    if (!target_ || target_->width() != width || target_->height() != height) target_ = std::make_unique<RenderTarget>(width, height);
    return renderer_.render(scene_, view, *target_);
}

}  // namespace foldvr
