#include "foldvr/core/scene/scene.h"

#include <glm/geometric.hpp>

namespace foldvr {

void Bounds3::add(const glm::vec3& p) {
    if (empty) {
        lo = hi = p;
        empty = false;
        return;
    }
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
}

SceneStatistics Scene::statistics() const {
    SceneStatistics s;
    s.triangles = triangleCount();
    s.vertices = vertices.size();
    s.materials = materials.size();
    s.images = images.size();
    size_t textured = 0;
    for (const DrawRange& r : ranges) {
        if (r.material < 0 || !r.hasUv) continue;
        int image = materials[r.material].baseColorTexture;
        if (image >= 0 && !images[image].rgba.empty()) textured += r.indexCount / 3;
    }
    s.texturedFraction = s.triangles ? double(textured) / double(s.triangles) : 0.0;
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const glm::dvec3 a = vertices[indices[t]].position, b = vertices[indices[t + 1]].position,
                         c = vertices[indices[t + 2]].position;
        s.surfaceArea += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    // Bounds of referenced vertices only: unused vertices of a buffer are not part of the scene.
    for (std::uint32_t i : indices) s.bounds.add(vertices[i].position);
    return s;
}

void computeNormals(Scene& scene, std::uint32_t firstIndex, std::uint32_t indexCount) {
    // Area weighting falls out of the unnormalised cross product.
    for (std::uint32_t i = firstIndex; i < firstIndex + indexCount; ++i) scene.vertices[scene.indices[i]].normal = glm::vec3(0.0f);
    for (std::uint32_t t = firstIndex; t + 2 < firstIndex + indexCount; t += 3) {
        SceneVertex& a = scene.vertices[scene.indices[t]];
        SceneVertex& b = scene.vertices[scene.indices[t + 1]];
        SceneVertex& c = scene.vertices[scene.indices[t + 2]];
        const glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
        a.normal += n;
        b.normal += n;
        c.normal += n;
    }
    for (std::uint32_t i = firstIndex; i < firstIndex + indexCount; ++i) {
        glm::vec3& n = scene.vertices[scene.indices[i]].normal;
        const float len = glm::length(n);
        n = len > 0.0f ? n / len : glm::vec3(0.0f, 1.0f, 0.0f);
    }
}

}  // namespace foldvr
