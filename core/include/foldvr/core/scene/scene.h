#pragma once
// The virtual environment (VE): every triangle of a glTF scene flattened to world space, in metres, Y up.
// One vertex array and one index array for the whole scene, cut into draw ranges that share a material.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace foldvr {

struct SceneVertex {
    glm::vec3 position{0.0f};  // world space, metres
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    glm::vec2 uv{0.0f};  // TEXCOORD_0 (the scene's own, possibly repeating UVs)
};

// Decoded RGBA8 image, rows top to bottom.
struct SceneImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
    std::string name;  // the URI or name it came from, for messages
};

enum class AlphaMode { Opaque, Mask, Blend };

struct SceneMaterial {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};
    int baseColorTexture = -1;  // index into Scene::images, or -1
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
};

// A run of triangles sharing one material: indices [firstIndex, firstIndex + indexCount).
struct DrawRange {
    std::uint32_t firstIndex = 0;
    std::uint32_t indexCount = 0;
    int material = -1;  // index into Scene::materials; -1 = default white material
    bool hasUv = false;
};

struct Bounds3 {
    glm::vec3 lo{0.0f};
    glm::vec3 hi{0.0f};
    bool empty = true;
    void add(const glm::vec3& p);
};

struct SceneStatistics {
    size_t triangles = 0;
    size_t vertices = 0;
    size_t materials = 0;
    size_t images = 0;
    double texturedFraction = 0.0;  // triangles whose material has a loaded texture and which have UVs
    double surfaceArea = 0.0;       // square metres
    Bounds3 bounds;
};

struct Scene {
    std::string sourcePath;
    std::vector<SceneVertex> vertices;
    std::vector<std::uint32_t> indices;  // three per triangle
    std::vector<DrawRange> ranges;
    std::vector<SceneMaterial> materials;
    std::vector<SceneImage> images;

    size_t triangleCount() const { return indices.size() / 3; }
    SceneStatistics statistics() const;
};

// Recomputes area-weighted vertex normals for the triangles of `firstIndex .. firstIndex + count`.
void computeNormals(Scene& scene, std::uint32_t firstIndex, std::uint32_t indexCount);

}  // namespace foldvr
