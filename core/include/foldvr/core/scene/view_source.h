#pragma once
#include <cstdint>
#include <vector>
// What the core stages need from a renderer, without depending on GL: "render this view of the scene".
// renderer/scene_view_source.h implements it with OpenGL; tests may implement it on the CPU.
#include "foldvr/core/scene/camera.h"
#include "foldvr/core/scene/image.h"

namespace foldvr {

// Colour (RGBA8, alpha 0 where nothing was drawn) and linear depth in metres along the view axis (0 where nothing
// was drawn). Row 0 is the top of the image.
struct RenderedView {
    ImageRGBA8 colour;
    ImageFloat depth;
    // Per pixel, 1 + the index of the redirected-scene triangle drawn there (RedirectedScene::vertices / 3), 0 where
    // none was: filled by the redirected renderer, all 0 for the scene renderer. Row 0 at the top, like colour.
    std::vector<std::uint32_t> faceIds;
};

class ViewSource {
public:
    virtual ~ViewSource() = default;
    virtual RenderedView render(const ViewTransform& view, int width, int height) = 0;
};

}  // namespace foldvr
