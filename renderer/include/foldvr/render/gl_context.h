#pragma once
// An OpenGL 4.5 core context. Headless contexts use EGL's surfaceless platform (Mesa llvmpipe on machines without a
// GPU), falling back to EGL's device platform (NVIDIA's headless driver). Windowed contexts belong to GLFW; the
// renderer only checks that the current one is good enough.
#include <memory>
#include <string>

namespace foldvr {

class GlContext {
public:
    virtual ~GlContext() = default;
    virtual void makeCurrent() = 0;
    // "vendor / renderer / version" of the current context.
    static std::string describeCurrent();
    // Throws foldvr::Error unless the current context offers OpenGL 4.5 core.
    static void requireGl45();
};

// Creates and makes current an offscreen context; throws foldvr::Error naming what failed (no EGL, no GL 4.5...).
std::unique_ptr<GlContext> createHeadlessContext();

}  // namespace foldvr
