#include "foldvr/render/gl_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <vector>

#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

class EglHeadlessContext : public GlContext {
public:
    EglHeadlessContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
    ~EglHeadlessContext() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
    void makeCurrent() override {
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) throw Error("eglMakeCurrent failed");
    }

private:
    EGLDisplay display_;
    EGLContext context_;
};

EGLDisplay openDisplay(std::string& tried) {
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
        tried += " surfaceless(failed)";
    }
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_device")) {
        EGLDeviceEXT devices[8];
        EGLint count = 0;
        if (eglQueryDevicesEXT(8, devices, &count)) {
            for (EGLint i = 0; i < count; ++i) {
                EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
            }
        }
        tried += " device(failed)";
    }
    return EGL_NO_DISPLAY;
}

}  // namespace

std::string GlContext::describeCurrent() {
    auto str = [](GLenum e) {
        const auto* s = reinterpret_cast<const char*>(glGetString(e));
        return std::string(s ? s : "?");
    };
    return str(GL_VENDOR) + " / " + str(GL_RENDERER) + " / " + str(GL_VERSION);
}

void GlContext::requireGl45() {
    if (epoxy_gl_version() < 45) throw Error("OpenGL 4.5 core is required, the context offers " + describeCurrent());
}

std::unique_ptr<GlContext> createHeadlessContext() {
    std::string tried;
    EGLDisplay display = openDisplay(tried);
    if (display == EGL_NO_DISPLAY) throw Error("no headless EGL display (tried:" + tried + "); install Mesa's libegl-mesa0 and libgl1-mesa-dri");
    if (!eglBindAPI(EGL_OPENGL_API)) throw Error("EGL cannot bind the desktop OpenGL API");
    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!eglChooseConfig(display, configAttributes, &config, 1, &configs) || configs < 1) {
        eglTerminate(display);
        throw Error("EGL offers no OpenGL configuration");
    }
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (context == EGL_NO_CONTEXT) {
        eglTerminate(display);
        throw Error("EGL could not create an OpenGL 4.5 core context");
    }
    auto result = std::make_unique<EglHeadlessContext>(display, context);
    result->makeCurrent();
    GlContext::requireGl45();
    return result;
}

}  // namespace foldvr
