#pragma once
// Binds a draw range's material for shaders/scene.frag (base colour, texture on unit 0, alpha mask): one place for
// every pass that draws the scene's surfaces (conventional and redirected), so they shade alike.
#include "foldvr/render/scene_gpu.h"
#include "foldvr/render/shader_program.h"

namespace foldvr {

void bindSceneMaterial(const ShaderProgram& program, const SceneGpu& gpu, int rangeIndex);

}  // namespace foldvr
