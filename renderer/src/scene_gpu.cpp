#include "foldvr/render/scene_gpu.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstddef>

namespace foldvr {

SceneGpu::SceneGpu(const Scene& scene) : scene_(scene) {
    unsigned name = 0;
    glCreateBuffers(1, &name);
    vertices_ = gl::Buffer(name);
    glNamedBufferStorage(name, GLsizeiptr(std::max<size_t>(1, scene.vertices.size() * sizeof(SceneVertex))),
                         scene.vertices.empty() ? nullptr : scene.vertices.data(), 0);
    glCreateBuffers(1, &name);
    indices_ = gl::Buffer(name);
    glNamedBufferStorage(name, GLsizeiptr(std::max<size_t>(1, scene.indices.size() * sizeof(std::uint32_t))),
                         scene.indices.empty() ? nullptr : scene.indices.data(), 0);

    glCreateVertexArrays(1, &name);
    vao_ = gl::VertexArray(name);
    glVertexArrayVertexBuffer(name, 0, vertices_.get(), 0, sizeof(SceneVertex));
    glVertexArrayElementBuffer(name, indices_.get());
    const GLuint offsets[3] = {offsetof(SceneVertex, position), offsetof(SceneVertex, normal), offsetof(SceneVertex, uv)};
    const GLint sizes[3] = {3, 3, 2};
    for (GLuint a = 0; a < 3; ++a) {
        glEnableVertexArrayAttrib(name, a);
        glVertexArrayAttribFormat(name, a, sizes[a], GL_FLOAT, GL_FALSE, offsets[a]);
        glVertexArrayAttribBinding(name, a, 0);
    }

    for (const SceneImage& image : scene.images) {
        gl::Texture texture;
        if (!image.rgba.empty()) {
            glCreateTextures(GL_TEXTURE_2D, 1, &name);
            texture = gl::Texture(name);
            int levels = 1;
            for (int s = std::max(image.width, image.height); s > 1; s /= 2) ++levels;
            glTextureStorage2D(name, levels, GL_RGBA8, image.width, image.height);
            // Rows are tightly packed RGBA8; say so, whatever the caller left in GL_UNPACK_ALIGNMENT.
            GLint alignment = 4;
            glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTextureSubImage2D(name, 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
            glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
            glGenerateTextureMipmap(name);
            glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
            glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_REPEAT);
            glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_REPEAT);
        }
        textures_.push_back(std::move(texture));
    }
}

}  // namespace foldvr
