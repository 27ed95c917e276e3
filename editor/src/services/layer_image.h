#pragma once
// A baked feature-map layer (f or g) drawn on the scene from a view, colourised with viridis: shared by
// `foldvr render --layer` and the editor's layer overlay.
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "foldvr/core/scene/camera.h"
#include "foldvr/core/scene/image.h"

namespace foldvr {
class Context;
class LayerRenderer;
struct Project;
struct Scene;
}  // namespace foldvr

namespace foldvr::services {

struct LayerImage {
    ImageRGBA8 image;           // viridis over [lo, hi]; where nothing was drawn, dark grey
    float lo = 0.0f, hi = 1.0f; // the colour range
    bool stale = false;         // the feature map's inputs changed since the bake
};

// A baked layer ready to draw from any view: the feature map loaded and checked against the scene's atlas once, its
// renderer on the current GL context (the editor draws it on the model while the camera moves).
class LayerView {
public:
    // Throws InputError naming feature_map.bin when it is missing, or made for another scene or atlas.
    LayerView(const Project& project, const Scene& scene, const std::string& layerName,
              std::optional<std::pair<float, float>> range, Context& context);
    ~LayerView();
    LayerImage render(const ViewTransform& view, int width, int height) const;
    float lo() const { return lo_; }
    float hi() const { return hi_; }
    bool stale() const { return stale_; }

private:
    std::unique_ptr<LayerRenderer> renderer_;
    float lo_ = 0.0f, hi_ = 1.0f;
    bool stale_ = false;
};

// `range`: the colour range, or none for the default (0..1 for g, 0..the 99th percentile of non-zero f).
// Throws InputError naming feature_map.bin when it is missing, or made for another scene or atlas.
LayerImage renderLayerImage(const Project& project, const Scene& scene, const std::string& layerName,
                            std::optional<std::pair<float, float>> range, const ViewTransform& view, int width,
                            int height, Context& context);

}  // namespace foldvr::services
