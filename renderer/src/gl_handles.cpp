#include "foldvr/render/gl_handles.h"

#include <epoxy/gl.h>

namespace foldvr::gl {

void deleteBuffer(unsigned name) { glDeleteBuffers(1, &name); }
void deleteTexture(unsigned name) { glDeleteTextures(1, &name); }
void deleteVertexArray(unsigned name) { glDeleteVertexArrays(1, &name); }
void deleteFramebuffer(unsigned name) { glDeleteFramebuffers(1, &name); }
void deleteRenderbuffer(unsigned name) { glDeleteRenderbuffers(1, &name); }
void deleteProgram(unsigned name) { glDeleteProgram(name); }

}  // namespace foldvr::gl
