#pragma once
// GLSL sources of shaders/ embedded at build time (shaders/CMakeLists.txt).
namespace foldvr {
// The source of shaders/<name> (e.g. "scene.vert"), or nullptr when no such shader was embedded.
const char* embeddedShader(const char* name);
}  // namespace foldvr
