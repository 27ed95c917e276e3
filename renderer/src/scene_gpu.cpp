#include "foldvr/render/scene_gpu.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <tuple>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace foldvr {
namespace {

// Reorders each draw range's triangles by the grid cell of their centroid, so that each (range, cell) is one
// contiguous cluster with its bounds. The CPU scene keeps its own order (the atlas refers to it).
std::vector<std::uint32_t> clusterTriangles(const Scene& scene, std::vector<DrawCluster>& clusters) {
    std::vector<std::uint32_t> out;
    out.reserve(scene.indices.size());
    for (size_t r = 0; r < scene.ranges.size(); ++r) {
        const DrawRange& range = scene.ranges[r];
        std::map<std::tuple<int, int, int>, std::vector<std::uint32_t>> cells;  // ordered: deterministic draws
        for (std::uint32_t i = range.firstIndex; i + 2 < range.firstIndex + range.indexCount; i += 3) {
            const glm::vec3 c = (scene.vertices[scene.indices[i]].position + scene.vertices[scene.indices[i + 1]].position +
                                 scene.vertices[scene.indices[i + 2]].position) / 3.0f;
            const auto key = std::make_tuple(int(std::floor(c.x / SceneGpu::kClusterCell)), int(std::floor(c.y / SceneGpu::kClusterCell)),
                                             int(std::floor(c.z / SceneGpu::kClusterCell)));
            auto& list = cells[key];
            list.insert(list.end(), {scene.indices[i], scene.indices[i + 1], scene.indices[i + 2]});
        }
        for (auto& [key, list] : cells) {
            // Largest triangles first (stable, so equal areas keep the scene's order), for the coarse draw.
            const size_t n = list.size() / 3;
            std::vector<float> area(n);
            std::vector<size_t> order(n);
            double total = 0.0;
            for (size_t t = 0; t < n; ++t) {
                const glm::vec3 a = scene.vertices[list[3 * t]].position, b = scene.vertices[list[3 * t + 1]].position,
                                c = scene.vertices[list[3 * t + 2]].position;
                area[t] = 0.5f * glm::length(glm::cross(b - a, c - a));
                total += double(area[t]);
                order[t] = t;
            }
            std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return area[x] > area[y]; });
            std::vector<std::uint32_t> sorted;
            sorted.reserve(list.size());
            std::array<size_t, 2> coarse{0, 0};
            double covered = 0.0;
            for (size_t t : order) {
                sorted.insert(sorted.end(), {list[3 * t], list[3 * t + 1], list[3 * t + 2]});
                // A level takes triangles until it covers its fraction (and at least one).
                for (size_t l = 0; l < coarse.size(); ++l)
                    if (covered < double(SceneGpu::kCoarseAreas[l]) * total || coarse[l] == 0) ++coarse[l];
                covered += double(area[t]);
            }
            list = std::move(sorted);
            DrawCluster cluster;
            cluster.firstIndex = std::uint32_t(out.size());
            cluster.indexCount = std::uint32_t(list.size());
            for (size_t l = 0; l < coarse.size(); ++l) cluster.coarseIndexCount[l] = std::uint32_t(3 * coarse[l]);
            cluster.range = int(r);
            cluster.lo = cluster.hi = scene.vertices[list[0]].position;
            for (std::uint32_t v : list) {
                cluster.lo = glm::min(cluster.lo, scene.vertices[v].position);
                cluster.hi = glm::max(cluster.hi, scene.vertices[v].position);
            }
            out.insert(out.end(), list.begin(), list.end());
            clusters.push_back(cluster);
        }
    }
    return out;
}

}  // namespace

SceneGpu::SceneGpu(const Scene& scene) : scene_(scene) {
    unsigned name = 0;
    glCreateBuffers(1, &name);
    vertices_ = gl::Buffer(name);
    glNamedBufferStorage(name, GLsizeiptr(std::max<size_t>(1, scene.vertices.size() * sizeof(SceneVertex))),
                         scene.vertices.empty() ? nullptr : scene.vertices.data(), 0);
    const std::vector<std::uint32_t> clustered = clusterTriangles(scene, clusters_);
    glCreateBuffers(1, &name);
    indices_ = gl::Buffer(name);
    glNamedBufferStorage(name, GLsizeiptr(std::max<size_t>(1, clustered.size() * sizeof(std::uint32_t))),
                         clustered.empty() ? nullptr : clustered.data(), 0);

    glCreateVertexArrays(1, &name);
    vao_ = gl::VertexArray(name);
    glVertexArrayVertexBuffer(name, 0, vertices_.get(), 0, sizeof(SceneVertex));
    glVertexArrayElementBuffer(name, indices_.get());
    const GLuint offsets[3] = {offsetof(SceneVertex, position), offsetof(SceneVertex, normal), offsetof(SceneVertex, uv)};
    const GLint sizes[3] = {3, 3, 2};
    for (GLuint a = 0; a < 3; ++a) {
        glEnableVertexArrayAttrib(name, a);
        glVertexArrayAttribFormat(name, a, sizes[a], GL_FLOAT, GL_FALSE, offsets[a]);
        glVertexArrayAttribBinding(name, a, 0);
    }

    for (const SceneImage& image : scene.images) {
        gl::Texture texture;
        if (!image.rgba.empty()) {
            glCreateTextures(GL_TEXTURE_2D, 1, &name);
            texture = gl::Texture(name);
            int levels = 1;
            for (int s = std::max(image.width, image.height); s > 1; s /= 2) ++levels;
            glTextureStorage2D(name, levels, GL_RGBA8, image.width, image.height);
            // Rows are tightly packed RGBA8; say so, whatever the caller left in GL_UNPACK_ALIGNMENT.
            GLint alignment = 4;
            glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTextureSubImage2D(name, 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
            glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
            glGenerateTextureMipmap(name);
            glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
            glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_REPEAT);
            glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_REPEAT);
        }
        textures_.push_back(std::move(texture));
    }
}

}  // namespace foldvr
