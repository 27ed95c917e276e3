#include <epoxy/gl.h>

#include <cstring>

#include "foldvr/render/scene_renderer.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

RenderTarget::RenderTarget(int width, int height) : width_(width), height_(height) {
    FOLDVR_CHECK(width > 0 && height > 0 && width <= 16384 && height <= 16384, "render target size out of range");
    unsigned name = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &name);
    colour_ = gl::Texture(name);
    glTextureStorage2D(name, 1, GL_RGBA8, width, height);
    glCreateTextures(GL_TEXTURE_2D, 1, &name);
    depth_ = gl::Texture(name);
    glTextureStorage2D(name, 1, GL_R32F, width, height);
    glCreateTextures(GL_TEXTURE_2D, 1, &name);
    faceIds_ = gl::Texture(name);
    glTextureStorage2D(name, 1, GL_R32UI, width, height);
    glCreateRenderbuffers(1, &name);
    depthStencil_ = gl::Renderbuffer(name);
    glNamedRenderbufferStorage(name, GL_DEPTH_COMPONENT32F, width, height);

    glCreateFramebuffers(1, &name);
    fbo_ = gl::Framebuffer(name);
    glNamedFramebufferTexture(name, GL_COLOR_ATTACHMENT0, colour_.get(), 0);
    glNamedFramebufferTexture(name, GL_COLOR_ATTACHMENT1, depth_.get(), 0);
    glNamedFramebufferTexture(name, GL_COLOR_ATTACHMENT2, faceIds_.get(), 0);
    glNamedFramebufferRenderbuffer(name, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthStencil_.get());
    const GLenum buffers[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    glNamedFramebufferDrawBuffers(name, 3, buffers);
    const GLenum status = glCheckNamedFramebufferStatus(name, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) throw Error("offscreen framebuffer incomplete (status " + std::to_string(status) + ")");
}

void RenderTarget::clear() const {
    const float zero[4] = {0, 0, 0, 0};
    const float one = 1.0f;
    glClearNamedFramebufferfv(fbo_.get(), GL_COLOR, 0, zero);
    glClearNamedFramebufferfv(fbo_.get(), GL_COLOR, 1, zero);
    const GLuint noFace[4] = {0, 0, 0, 0};
    glClearNamedFramebufferuiv(fbo_.get(), GL_COLOR, 2, noFace);
    glClearNamedFramebufferfv(fbo_.get(), GL_DEPTH, 0, &one);
}

RenderedFrame RenderTarget::read() const {
    RenderedFrame frame{ImageRGBA8(width_, height_), ImageFloat(width_, height_)};
    std::vector<std::uint8_t> colour(size_t(width_) * height_ * 4);
    std::vector<float> depth(size_t(width_) * height_);
    std::vector<std::uint32_t> faceIds(size_t(width_) * height_);
    GLint packAlignment = 4;
    glGetIntegerv(GL_PACK_ALIGNMENT, &packAlignment);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(colour_.get(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(colour.size()), colour.data());
    glGetTextureImage(depth_.get(), 0, GL_RED, GL_FLOAT, GLsizei(depth.size() * sizeof(float)), depth.data());
    glGetTextureImage(faceIds_.get(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, GLsizei(faceIds.size() * sizeof(std::uint32_t)), faceIds.data());
    frame.faceIds.resize(faceIds.size());
    glPixelStorei(GL_PACK_ALIGNMENT, packAlignment);
    // GL's rows run bottom to top; ours top to bottom.
    for (int y = 0; y < height_; ++y) {
        const int src = height_ - 1 - y;
        std::memcpy(frame.colour.at(0, y), &colour[size_t(src) * width_ * 4], size_t(width_) * 4);
        std::memcpy(&frame.depth.at(0, y), &depth[size_t(src) * width_], size_t(width_) * sizeof(float));
        std::memcpy(&frame.faceIds[size_t(y) * width_], &faceIds[size_t(src) * width_], size_t(width_) * sizeof(std::uint32_t));
    }
    return frame;
}

}  // namespace foldvr
