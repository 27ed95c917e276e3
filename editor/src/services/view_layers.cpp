// The per-view layer images (view_layers.h).
#include "services/view_layers.h"

#include <algorithm>

#include "foldvr/render/layer_renderer.h"

namespace foldvr::services {

const char* const kCubeFaceNames[6] = {"px", "nx", "py", "ny", "pz", "nz"};

std::array<std::vector<NamedImage>, 6> viewLayerImages(FeatureBaker& baker, ViewSource& source, const Scene& scene,
                                                       const BakeParameters& parameters, size_t index) {
    const LayerRenderer detailRenderer(scene, baker.atlas(), baker.detailLayer(), LayerFilter::Linear);
    auto faces = baker.inspect(index, source);
    std::array<std::vector<NamedImage>, 6> out;
    for (int f = 0; f < 6; ++f) {
        FaceInspection& i = faces[size_t(f)];
        i.detail = detailRenderer.render(i.transform, i.view.colour.width, i.view.colour.height).value;
        i.combined = combineViewLayers(i.layers, i.detail, parameters);
        float maxDepth = 0.0f, maxCombined = 0.0f;
        for (float d : i.view.depth.pixels) maxDepth = std::max(maxDepth, d);
        for (float c : i.combined.pixels) maxCombined = std::max(maxCombined, c);
        ImageFloat linesAndCorners = i.layers.lines;
        for (size_t p = 0; p < linesAndCorners.pixels.size(); ++p)
            linesAndCorners.pixels[p] = std::max(0.5f * linesAndCorners.pixels[p], i.layers.corners.pixels[p]);
        out[size_t(f)] = {{"colour", i.view.colour},
                          {"depth", greyscale(i.view.depth, 0.0f, maxDepth)},
                          {"detail", colourise(i.detail, 0.0f, 1.0f)},
                          {"salience", colourise(i.layers.salience, 0.0f, 1.0f)},
                          {"edges", greyscale(i.layers.edges, 0.0f, 1.0f)},
                          {"lines_corners", colourise(linesAndCorners, 0.0f, 1.0f)},
                          {"combined", colourise(i.combined, 0.0f, std::max(maxCombined, 1e-6f))}};
    }
    return out;
}

}  // namespace foldvr::services
