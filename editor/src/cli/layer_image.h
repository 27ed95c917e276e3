#pragma once
// A baked feature-map layer (f or g) drawn on the scene from a view, colourised with viridis: shared by
// `foldvr render --layer` and the editor's layer overlay.
#include <optional>
#include <string>
#include <utility>

#include "foldvr/camera.h"
#include "foldvr/image.h"

namespace foldvr {
class Context;
struct Project;
struct Scene;
}  // namespace foldvr

namespace foldvr::cli {

struct LayerImage {
    ImageRGBA8 image;           // viridis over [lo, hi]; where nothing was drawn, dark grey
    float lo = 0.0f, hi = 1.0f; // the colour range
    bool stale = false;         // the feature map's inputs changed since the bake
};

// `range`: the colour range, or none for the default (0..1 for g, 0..the 99th percentile of non-zero f).
// Throws InputError naming feature_map.bin when it is missing, or made for another scene or atlas.
LayerImage renderLayerImage(const Project& project, const Scene& scene, const std::string& layerName,
                            std::optional<std::pair<float, float>> range, const ViewTransform& view, int width,
                            int height, Context& context);

}  // namespace foldvr::cli
