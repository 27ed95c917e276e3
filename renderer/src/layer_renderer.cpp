#include "foldvr/render/layer_renderer.h"

#include "gl_state_guard.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>

#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

// Saves the state a pass changes and puts it back when the pass ends (the pattern of scene_renderer.cpp).

struct LayerVertex {
    glm::vec3 position;
    glm::vec3 atlas;  // u, v, page
};

}  // namespace

LayerRenderer::LayerRenderer(const Scene& scene, const Atlas& atlas, const std::vector<float>& layer, LayerFilter filter)
    : program_("layer.vert", "layer.frag") {
    const size_t corners = scene.indices.size() - scene.indices.size() % 3;
    FOLDVR_CHECK(atlas.cornerUv.size() == corners, "atlas does not belong to this scene");
    const size_t texels = size_t(atlas.pageCount) * size_t(atlas.pageSize) * size_t(atlas.pageSize);
    FOLDVR_CHECK(layer.size() == texels, "layer size does not match the atlas");

    std::vector<LayerVertex> vertices(corners);
    for (size_t i = 0; i < corners; ++i) {
        const std::uint32_t index = scene.indices[i];
        FOLDVR_CHECK(index < scene.vertices.size(), "scene index out of range");
        vertices[i] = {scene.vertices[index].position, atlas.cornerUv[i]};
    }
    vertexCount_ = std::int32_t(corners);

    unsigned name = 0;
    glCreateBuffers(1, &name);
    vertices_ = gl::Buffer(name);
    glNamedBufferStorage(name, GLsizeiptr(std::max<size_t>(1, vertices.size() * sizeof(LayerVertex))),
                         vertices.empty() ? nullptr : vertices.data(), 0);
    glCreateVertexArrays(1, &name);
    vao_ = gl::VertexArray(name);
    glVertexArrayVertexBuffer(name, 0, vertices_.get(), 0, sizeof(LayerVertex));
    const GLuint offsets[2] = {offsetof(LayerVertex, position), offsetof(LayerVertex, atlas)};
    for (GLuint a = 0; a < 2; ++a) {
        glEnableVertexArrayAttrib(name, a);
        glVertexArrayAttribFormat(name, a, 3, GL_FLOAT, GL_FALSE, offsets[a]);
        glVertexArrayAttribBinding(name, a, 0);
    }

    // One array layer per page; rows y = 0, 1, ... upload in order, which is the atlas's texel mapping.
    const int side = std::max(1, atlas.pageSize), pages = std::max(1, atlas.pageCount);
    GLint maxLayers = 0, maxSize = 0;
    glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    if (pages > maxLayers || side > maxSize)
        throw Error("feature map of " + std::to_string(pages) + " pages of " + std::to_string(side) +
                    " texels exceeds this GPU's texture limits");
    glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &name);
    layer_ = gl::Texture(name);
    glTextureStorage3D(name, 1, GL_R32F, side, side, pages);
    if (texels > 0) {
        GLint alignment = 4;
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTextureSubImage3D(name, 0, 0, 0, 0, side, side, pages, GL_RED, GL_FLOAT, layer.data());
        glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
    } else {
        const float zero = 0.0f;
        glClearTexImage(name, 0, GL_RED, GL_FLOAT, &zero);
    }
    const GLint glFilter = filter == LayerFilter::Nearest ? GL_NEAREST : GL_LINEAR;
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, glFilter);
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, glFilter);
    glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

LayerFrame LayerRenderer::render(const ViewTransform& view, int width, int height) const {
    FOLDVR_CHECK(width > 0 && height > 0 && width <= 16384 && height <= 16384, "layer target size out of range");
    GlStateGuard guard;

    // A small framebuffer of our own: value (R32F), coverage (R8), depth.
    unsigned name = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &name);
    const gl::Texture value(name);
    glTextureStorage2D(name, 1, GL_R32F, width, height);
    glCreateTextures(GL_TEXTURE_2D, 1, &name);
    const gl::Texture coverage(name);
    glTextureStorage2D(name, 1, GL_R8, width, height);
    glCreateRenderbuffers(1, &name);
    const gl::Renderbuffer depth(name);
    glNamedRenderbufferStorage(name, GL_DEPTH_COMPONENT32F, width, height);
    glCreateFramebuffers(1, &name);
    const gl::Framebuffer fbo(name);
    glNamedFramebufferTexture(name, GL_COLOR_ATTACHMENT0, value.get(), 0);
    glNamedFramebufferTexture(name, GL_COLOR_ATTACHMENT1, coverage.get(), 0);
    glNamedFramebufferRenderbuffer(name, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.get());
    const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glNamedFramebufferDrawBuffers(name, 2, buffers);
    const GLenum status = glCheckNamedFramebufferStatus(name, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw Error("layer framebuffer incomplete (status " + std::to_string(status) + ")");
    const float zero[4] = {0, 0, 0, 0};
    const float one = 1.0f;
    glClearNamedFramebufferfv(name, GL_COLOR, 0, zero);
    glClearNamedFramebufferfv(name, GL_COLOR, 1, zero);
    glClearNamedFramebufferfv(name, GL_DEPTH, 0, &one);

    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, name);
    glViewport(0, 0, width, height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);  // both faces, as SceneRenderer
    glDisable(GL_BLEND);
    glUseProgram(program_.id());
    program_.set("uView", glm::mat4(view.view));
    program_.set("uProjection", glm::mat4(view.projection));
    glBindVertexArray(vao_.get());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_ARRAY, layer_.get());
    if (vertexCount_ > 0) glDrawArrays(GL_TRIANGLES, 0, vertexCount_);

    LayerFrame frame{ImageFloat(width, height), ImageFloat(width, height)};
    std::vector<float> values(size_t(width) * height), covered(size_t(width) * height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(value.get(), 0, GL_RED, GL_FLOAT, GLsizei(values.size() * sizeof(float)), values.data());
    glGetTextureImage(coverage.get(), 0, GL_RED, GL_FLOAT, GLsizei(covered.size() * sizeof(float)), covered.data());
    // GL's rows run bottom to top; ours top to bottom.
    for (int y = 0; y < height; ++y) {
        const size_t src = size_t(height - 1 - y) * width;
        std::memcpy(&frame.value.at(0, y), &values[src], size_t(width) * sizeof(float));
        std::memcpy(&frame.coverage.at(0, y), &covered[src], size_t(width) * sizeof(float));
    }
    return frame;
}

}  // namespace foldvr
