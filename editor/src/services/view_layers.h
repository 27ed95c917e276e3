#pragma once
// The per-view layers of one viewpoint as images, as the paper's Fig. 2: colour, depth, geometric detail, salience,
// edges, lines and corners, and the combined f_v. `foldvr bake --dump-views` writes them and the editor's View
// layers window shows them, from the same code.
#include <array>
#include <string>
#include <vector>

#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/scene/image.h"

namespace foldvr::services {

struct NamedImage {
    std::string name;  // "colour", "depth", "detail", "salience", "edges", "lines_corners", "combined"
    ImageRGBA8 image;
};

// The six cube faces of viewpoint `index` (OpenGL's order, +X -X +Y -Y +Z -Z), each as the seven images above.
// g is the atlas's g rendered in the view (not the sparse texel splat the bake sees); the combined layer is f_v
// per pixel, colourised from 0 to its maximum. Needs a current GL context (the source's).
std::array<std::vector<NamedImage>, 6> viewLayerImages(FeatureBaker& baker, ViewSource& source, const Scene& scene,
                                                       const BakeParameters& parameters, size_t index);

extern const char* const kCubeFaceNames[6];  // "px", "nx", "py", "ny", "pz", "nz"

}  // namespace foldvr::services
