#pragma once
// A linked GLSL program built from shaders embedded from shaders/ (by file name).
#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "foldvr/render/gl_handles.h"

namespace foldvr {

class ShaderProgram {
public:
    // Compiles and links; a compile or link failure throws foldvr::Error with the shader's file name and GL's log.
    ShaderProgram(const std::string& vertexFile, const std::string& fragmentFile);
    // A compute program from one file (the same errors).
    explicit ShaderProgram(const std::string& computeFile);
    unsigned id() const { return program_.get(); }
    int uniform(const char* name) const;  // -1 when the uniform is absent or optimised away
    void set(const char* name, const glm::mat4& value) const;
    void set(const char* name, const glm::vec4& value) const;
    void set(const char* name, float value) const;
    void set(const char* name, int value) const;

private:
    gl::Program program_;
};

}  // namespace foldvr
