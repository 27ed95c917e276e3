#pragma once
// Saves the GL state a pass changes and puts it back when the pass ends (GL hygiene: no state leaks between
// passes). Used by every pass of the renderer.
#include <epoxy/gl.h>

namespace foldvr {

class GlStateGuard {
public:
    GlStateGuard() {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer_);
        glGetIntegerv(GL_VIEWPORT, viewport_);
        glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao_);
        glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
        glActiveTexture(GL_TEXTURE0);
        glGetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &texture_);
        glActiveTexture(GLenum(activeTexture_));
        depthTest_ = glIsEnabled(GL_DEPTH_TEST);
        cullFace_ = glIsEnabled(GL_CULL_FACE);
        blend_ = glIsEnabled(GL_BLEND);
        glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask_);
        glGetIntegerv(GL_DEPTH_FUNC, &depthFunc_);
        glGetIntegerv(GL_PACK_ALIGNMENT, &packAlignment_);
    }
    ~GlStateGuard() {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(framebuffer_));
        glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
        glUseProgram(GLuint(program_));
        glBindVertexArray(GLuint(vao_));
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D_ARRAY, GLuint(texture_));
        glActiveTexture(GLenum(activeTexture_));
        depthTest_ ? glEnable(GL_DEPTH_TEST) : glDisable(GL_DEPTH_TEST);
        cullFace_ ? glEnable(GL_CULL_FACE) : glDisable(GL_CULL_FACE);
        blend_ ? glEnable(GL_BLEND) : glDisable(GL_BLEND);
        glDepthMask(depthMask_);
        glDepthFunc(GLenum(depthFunc_));
        glPixelStorei(GL_PACK_ALIGNMENT, packAlignment_);
    }

private:
    GLint framebuffer_ = 0, viewport_[4] = {}, program_ = 0, vao_ = 0, depthFunc_ = GL_LESS;
    GLint activeTexture_ = GL_TEXTURE0, texture_ = 0, packAlignment_ = 4;
    GLboolean depthTest_ = GL_FALSE, cullFace_ = GL_FALSE, blend_ = GL_FALSE, depthMask_ = GL_TRUE;
};

}  // namespace foldvr
