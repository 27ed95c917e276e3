#pragma once
// Small scenes built in code for the tests: known geometry, known colours, known answers.
#include <glm/geometric.hpp>

#include "foldvr/core/scene/scene.h"

namespace foldvr::test {

// Appends an axis-aligned rectangle given by its centre and two half-axes, as two triangles with a material of
// its own (base colour `colour`, texture `texture` or none); UV (0, 0) at its top-left corner, (1, 1) bottom-right.
inline void addQuad(Scene& scene, glm::vec3 centre, glm::vec3 halfU, glm::vec3 halfV, glm::vec4 colour = glm::vec4(1.0f),
                    int texture = -1) {
    const std::uint32_t base = std::uint32_t(scene.vertices.size());
    const glm::vec2 uv[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    const glm::vec3 corner[4] = {centre - halfU - halfV, centre + halfU - halfV, centre + halfU + halfV, centre - halfU + halfV};
    for (int i = 0; i < 4; ++i) scene.vertices.push_back({corner[i], glm::normalize(glm::cross(halfU, halfV)), uv[i]});
    DrawRange range;
    range.firstIndex = std::uint32_t(scene.indices.size());
    range.indexCount = 6;
    range.material = int(scene.materials.size());
    range.hasUv = true;
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) scene.indices.push_back(base + i);
    scene.ranges.push_back(range);
    SceneMaterial m;
    m.baseColorFactor = colour;
    m.baseColorTexture = texture;
    scene.materials.push_back(m);
}

}  // namespace foldvr::test
