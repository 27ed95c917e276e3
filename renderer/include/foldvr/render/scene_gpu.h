#pragma once
// A Scene uploaded to the GPU: one vertex buffer, one index buffer, one texture per image.
#include <vector>

#include "foldvr/render/gl_handles.h"
#include "foldvr/scene.h"

namespace foldvr {

class SceneGpu {
public:
    explicit SceneGpu(const Scene& scene);  // requires a current GL 4.5 context
    const Scene& scene() const { return scene_; }
    unsigned vertexArray() const { return vao_.get(); }
    unsigned texture(int image) const { return image >= 0 && image < int(textures_.size()) ? textures_[image].get() : 0; }

private:
    const Scene& scene_;
    gl::Buffer vertices_, indices_;
    gl::VertexArray vao_;
    std::vector<gl::Texture> textures_;
};

}  // namespace foldvr
