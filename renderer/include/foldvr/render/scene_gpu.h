#pragma once
// A Scene uploaded to the GPU: one vertex buffer, one index buffer, one texture per image.
#include <array>
#include <vector>

#include "foldvr/core/scene/scene.h"
#include "foldvr/render/gl_handles.h"

namespace foldvr {

// A spatial cluster of one draw range's triangles: drawn only when its box meets the view frustum.
struct DrawCluster {
    std::uint32_t firstIndex = 0, indexCount = 0;  // into the GPU index buffer (clustered order)
    // The cluster's triangles are stored largest first; the first coarseIndexCount[l] indices cover
    // SceneGpu::kCoarseAreas[l] of its surface (the editor draws only those while its camera moves).
    std::array<std::uint32_t, 2> coarseIndexCount{0, 0};
    int range = 0;                                 // Scene::ranges entry it came from (material, UVs)
    glm::vec3 lo{0.0f}, hi{0.0f};                  // world-space bounds
};

class SceneGpu {
public:
    // Side of the cubic cells triangles are clustered by (by centroid), metres: small enough that a cube face of a
    // viewpoint skips most of a scene, large enough that an indoor scene has a few hundred draws, not thousands.
    static constexpr float kClusterCell = 4.0f;
    // Fractions of each cluster's surface its coarse draws keep. The rest is small detail (props, ornaments,
    // statues: thousands of triangles a square metre) that costs llvmpipe its triangle setup but covers few pixels;
    // a view drawn while the camera moves can do without it. The first level misses at most a tenth of the surface;
    // the second, for scenes where the first still cannot keep up, keeps the walls and floors one orients by.
    static constexpr std::array<float, 2> kCoarseAreas{0.9f, 0.6f};

    explicit SceneGpu(const Scene& scene);  // requires a current GL 4.5 context
    const Scene& scene() const { return scene_; }
    unsigned vertexArray() const { return vao_.get(); }
    const std::vector<DrawCluster>& clusters() const { return clusters_; }
    unsigned texture(int image) const { return image >= 0 && image < int(textures_.size()) ? textures_[image].get() : 0; }

private:
    const Scene& scene_;
    gl::Buffer vertices_, indices_;
    gl::VertexArray vao_;
    std::vector<gl::Texture> textures_;
    std::vector<DrawCluster> clusters_;
};

}  // namespace foldvr
