#pragma once
// The Layers window (issue 7): the baked feature layers f (combined feature density) and g (geometric detail) on
// the floor plan, as an overlay of the top view with an opacity, and their colour range. Drawn with the same code as
// `foldvr render --top --layer` (cli/layer_image.h), from the same top-view camera as the top view's background.
#include <functional>
#include <string>

#include "foldvr/camera.h"
#include "foldvr/project.h"
#include "foldvr/render/gl_handles.h"
#include "foldvr/scene.h"

namespace foldvr::gui {

class TopViewPanel;

class LayersPanel {
public:
    explicit LayersPanel(std::function<void(const std::string&)> log) : log_(std::move(log)) {}

    // `top` is the camera of the top view's background (the overlay covers the same rectangle).
    void draw(const Project& project, const Scene& scene, const TopViewCamera& top, TopViewPanel& topView);

    int layer() const { return layer_; }  // 0 floor plan only, 1 f, 2 g

private:
    void build(const Project& project, const Scene& scene, const TopViewCamera& top);

    std::function<void(const std::string&)> log_;
    int layer_ = 0;
    float opacity_ = 0.8f;
    gl::Texture texture_;
    float lo_ = 0.0f, hi_ = 1.0f;
};

}  // namespace foldvr::gui
