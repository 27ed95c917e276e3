// A baked layer drawn and colourised from a view (layer_image.h).
#include "services/layer_image.h"

#include "foldvr/core/project/baked_map.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/project/baked_map.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/render/layer_renderer.h"
#include "foldvr/runtime/errors.h"

namespace foldvr::services {
namespace {

// The 99th percentile of the non-zero values (1 when there are none).
float percentile99OfNonZero(const std::vector<float>& values) {
    std::vector<float> nonZero;
    for (float v : values)
        if (v != 0.0f) nonZero.push_back(v);
    if (nonZero.empty()) return 1.0f;
    const size_t k = std::min(nonZero.size() - 1, size_t(0.99 * double(nonZero.size() - 1) + 0.5));
    std::nth_element(nonZero.begin(), nonZero.begin() + std::ptrdiff_t(k), nonZero.end());
    return nonZero[k];
}

}  // namespace

LayerView::LayerView(const Project& project, const Scene& scene, const std::string& layerName,
                     std::optional<std::pair<float, float>> range, Context& context) {
    const BakedMap baked = loadBakedMap(project, scene, context, Freshness::StaleAllowed);
    stale_ = baked.stale;
    const FeatureMapFile& file = baked.file;
    const Atlas& atlas = baked.atlas;
    const std::string path = DerivedResults(project).pathOf("feature_map.bin");
    const std::vector<float>& layer = layerName == "f" ? file.map.f : file.map.g;
    if (layer.size() != atlas.texelTriangle.size())
        throw InputError(path, "feature map layer " + layerName + " has the wrong size: run foldvr bake PROJECT again");
    if (range) std::tie(lo_, hi_) = *range;
    else if (layerName == "f") hi_ = std::max(percentile99OfNonZero(layer), 1e-6f);
    renderer_ = std::make_unique<LayerRenderer>(scene, atlas, layer, LayerFilter::Linear);
}

LayerView::~LayerView() = default;

LayerImage LayerView::render(const ViewTransform& view, int width, int height) const {
    LayerImage out;
    out.lo = lo_;
    out.hi = hi_;
    out.stale = stale_;
    const LayerFrame frame = renderer_->render(view, width, height);
    out.image = colourise(frame.value, lo_, hi_);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            if (frame.coverage.at(x, y) < 0.5f) {
                std::uint8_t* p = out.image.at(x, y);
                p[0] = p[1] = p[2] = 48;
            }
    return out;
}

LayerImage renderLayerImage(const Project& project, const Scene& scene, const std::string& layerName,
                            std::optional<std::pair<float, float>> range, const ViewTransform& view, int width,
                            int height, Context& context) {
    return LayerView(project, scene, layerName, range, context).render(view, width, height);
}

}  // namespace foldvr::services
