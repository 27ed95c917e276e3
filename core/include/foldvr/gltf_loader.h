#pragma once
// glTF 2.0 import (.gltf and .glb) through tinygltf.
#include <string>

#include "foldvr/scene.h"

namespace foldvr {

class Context;

struct GltfLoadOptions {
    bool loadImages = true;           // false: materials keep their texture index but no pixels are decoded
    size_t maxTriangles = 50'000'000; // a documented limit against hostile files (declared counts)
};

// Loads every triangle primitive (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN; indexed or not) of the default scene
// (or of all root nodes when none is set) with node transforms flattened to world space. Normals are computed
// when absent. Unsupported primitive modes (points, lines) are skipped with a warning through `context`; a missing
// or undecodable texture warns and falls back to the base colour. A missing, corrupt or inconsistent file throws
// InputError naming the file and the reason.
Scene loadGltf(const std::string& path, Context& context, const GltfLoadOptions& options = {});

}  // namespace foldvr
