#pragma once
// The Layers window (docs/editor.md "Layers"): a baked layer, f (combined feature density) or g (geometric detail),
// over the top view's floor plan with an opacity, and on the model in the 3D viewport; the colour map's legend. Drawn
// with the same code as `foldvr render --top --layer` (services/layer_image.h). The per-view layers of one viewpoint
// are the View layers window's (view_layers_panel.h).
#include <functional>
#include <memory>
#include <string>

#include "foldvr/core/project/project.h"
#include "foldvr/core/scene/camera.h"
#include "foldvr/core/scene/scene.h"
#include "gui/image_texture.h"

namespace foldvr::services {
class LayerView;
}

namespace foldvr::gui {

class TopViewPanel;

class LayersPanel {
public:
    explicit LayersPanel(std::function<void(const std::string&)> log);
    ~LayersPanel();

    // `top` is the camera of the top view's background (the overlay covers the same rectangle).
    void draw(const Project& project, const Scene& scene, const TopViewCamera& top, TopViewPanel& topView);

    int layer() const { return layer_; }  // 0 floor plan only, 1 f, 2 g
    // The 3D viewport shows the layer on the model instead of the textured scene.
    bool drawsModel() const { return view_ && onModel_; }
    // The layer on the model from `view` at width x height (rendered again only when the view or size changed).
    const ImageTexture& model(const ViewTransform& view, int width, int height);
    // The results on disk changed (a bake ended): the next draw loads the layer again.
    void reload() { reload_ = true; }

private:
    void build(const Project& project, const Scene& scene, const TopViewCamera& top);

    std::function<void(const std::string&)> log_;
    int layer_ = 0;
    float opacity_ = 0.8f;
    bool onModel_ = false, reload_ = false;
    std::unique_ptr<services::LayerView> view_;
    ImageTexture overlay_, model_;
    ViewTransform modelView_;
};

}  // namespace foldvr::gui
