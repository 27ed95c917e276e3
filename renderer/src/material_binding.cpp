#include "material_binding.h"

#include <epoxy/gl.h>

namespace foldvr {

void bindSceneMaterial(const ShaderProgram& program, const SceneGpu& gpu, int rangeIndex) {
    const Scene& scene = gpu.scene();
    const DrawRange& range = scene.ranges[size_t(rangeIndex)];
    const SceneMaterial fallback;
    const SceneMaterial& m = range.material >= 0 ? scene.materials[size_t(range.material)] : fallback;
    const unsigned texture = range.hasUv ? gpu.texture(m.baseColorTexture) : 0;
    program.set("uBaseColorFactor", m.baseColorFactor);
    program.set("uHasTexture", texture ? 1 : 0);
    program.set("uAlphaMask", m.alphaMode == AlphaMode::Mask ? 1 : 0);
    program.set("uAlphaCutoff", m.alphaCutoff);
    glBindTextureUnit(0, texture);
}

}  // namespace foldvr
