#pragma once
// glTF 2.0 import (.gltf and .glb) through tinygltf.
#include <cstdint>
#include <string>

#include "foldvr/core/scene/scene.h"

namespace foldvr {

class Context;

struct GltfLoadOptions {
    bool loadImages = true;           // false: materials keep their texture index but no pixels are decoded
    size_t maxTriangles = 50'000'000; // a documented limit against hostile files (declared counts)
    // Textures with a longer side are scaled down to it (area filter) with a warning: 4096 is what GL guarantees
    // on every GPU FoldVR targets and keeps an 8k x 8k texture from costing 256 MB on the CPU and the GPU.
    int maxTextureSide = 4096;
    std::uint64_t maxFileBytes = std::uint64_t(4) << 30;  // larger files are refused before reading (docs/robustness.md)
};

// Loads every triangle primitive (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN; indexed or not) of the default scene
// (or of all root nodes when none is set) with node transforms flattened to world space. Normals are computed
// when absent. Unsupported primitive modes (points, lines) are skipped with a warning through `context`; a missing
// or undecodable texture warns and falls back to the base colour. A missing, corrupt or inconsistent file throws
// InputError naming the file and the reason.
Scene loadGltf(const std::string& path, Context& context, const GltfLoadOptions& options = {});
// The same from the file's bytes (.glb or .gltf text, told apart by the magic); external buffers and images are
// resolved relative to `baseDir`; `sourceName` names the file in errors. The fuzzers call this.
Scene parseGltf(const std::string& bytes, const std::string& baseDir, const std::string& sourceName, Context& context,
                const GltfLoadOptions& options = {});

}  // namespace foldvr
