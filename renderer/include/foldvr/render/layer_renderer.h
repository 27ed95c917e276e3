#pragma once
// Draws the scene coloured by one baked feature-map layer (f or g, one float per atlas texel): every triangle
// corner carries its atlas (u, v, page), the layer lives in one GL_R32F 2D texture array (a layer per page), and
// the sampled value is written raw into an R32F target that is read back. Every call sets the GL state it needs
// and restores it.
#include <cstdint>
#include <vector>

#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/camera.h"
#include "foldvr/core/scene/image.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/render/gl_handles.h"
#include "foldvr/render/shader_program.h"

namespace foldvr {

// A rendered layer view, row 0 at the top.
struct LayerFrame {
    ImageFloat value;     // the layer's value at each pixel, 0 where nothing was drawn
    ImageFloat coverage;  // 1 where a triangle was drawn, 0 elsewhere
};

enum class LayerFilter { Nearest, Linear };

class LayerRenderer {
public:
    // Requires a current GL 4.5 context; compiles shaders/layer.{vert,frag}. `layer` has one float per atlas
    // texel (atlas.pageCount * atlas.pageSize^2), e.g. FeatureMap::f or ::g; the atlas must be the scene's.
    // Nothing refers to the arguments afterwards.
    LayerRenderer(const Scene& scene, const Atlas& atlas, const std::vector<float>& layer,
                  LayerFilter filter = LayerFilter::Linear);

    // Renders `view` into an offscreen target of width x height and reads it back.
    LayerFrame render(const ViewTransform& view, int width, int height) const;

private:
    ShaderProgram program_;
    gl::Buffer vertices_;
    gl::VertexArray vao_;
    gl::Texture layer_;
    std::int32_t vertexCount_ = 0;
};

}  // namespace foldvr
