#include "foldvr/render/shader_program.h"

#include <epoxy/gl.h>

#include <optional>
#include <sstream>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "embedded_shaders.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

const char* embedded(const std::string& file) {
    const char* source = embeddedShader(file.c_str());
    if (!source) throw Error("shader " + file + " is not embedded in this build (is it in shaders/?)");
    return source;
}

// GLSL has no #include: a line `#include "name"` is replaced by the embedded shaders/name (one level; included
// files include nothing). This is how redirect.vert shares redirect_map.glsl with the engines that include it.
std::string expandIncludes(const std::string& file) {
    std::istringstream in(embedded(file));
    std::string out, line;
    const std::string directive = "#include \"";
    while (std::getline(in, line)) {
        if (line.rfind(directive, 0) == 0) {
            const size_t end = line.find('"', directive.size());
            if (end == std::string::npos) throw Error("shaders/" + file + ": malformed #include line: " + line);
            out += embedded(line.substr(directive.size(), end - directive.size()));
        } else {
            out += line;
        }
        out += '\n';
    }
    return out;
}

// GL's log of a failed compile or link (shaders and programs report through their own pair of getters), or
// nothing when `status` is true.
template <class GetStatus, class GetLog>
std::optional<std::string> failureLog(unsigned object, GLenum status, GetStatus getStatus, GetLog getLog) {
    GLint ok = 0;
    getStatus(object, status, &ok);
    if (ok) return std::nullopt;
    char log[4096] = {};
    getLog(object, sizeof log, nullptr, log);
    return std::string(log);
}

unsigned compile(GLenum type, const std::string& file) {
    const std::string text = expandIncludes(file);
    const char* source = text.c_str();
    const unsigned shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    if (const auto log = failureLog(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog)) {
        glDeleteShader(shader);
        throw Error("shaders/" + file + ": compile failed: " + *log);
    }
    return shader;
}

void link(unsigned program, const std::string& files) {
    glLinkProgram(program);
    if (const auto log = failureLog(program, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog))
        throw Error("shaders/" + files + ": link failed: " + *log);
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& vertexFile, const std::string& fragmentFile) {
    const unsigned vs = compile(GL_VERTEX_SHADER, vertexFile);
    unsigned fs = 0;
    try {
        fs = compile(GL_FRAGMENT_SHADER, fragmentFile);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    program_ = gl::Program(glCreateProgram());
    glAttachShader(program_.get(), vs);
    glAttachShader(program_.get(), fs);
    glDeleteShader(vs);  // flagged only: freed with the program, so a failed link below leaks nothing
    glDeleteShader(fs);
    link(program_.get(), vertexFile + " + " + fragmentFile);
}

ShaderProgram::ShaderProgram(const std::string& computeFile) {
    const unsigned cs = compile(GL_COMPUTE_SHADER, computeFile);
    program_ = gl::Program(glCreateProgram());
    glAttachShader(program_.get(), cs);
    glDeleteShader(cs);
    link(program_.get(), computeFile);
}

int ShaderProgram::uniform(const char* name) const { return glGetUniformLocation(program_.get(), name); }
void ShaderProgram::set(const char* name, const glm::mat4& v) const { glProgramUniformMatrix4fv(id(), uniform(name), 1, GL_FALSE, glm::value_ptr(v)); }
void ShaderProgram::set(const char* name, const glm::vec4& v) const { glProgramUniform4fv(id(), uniform(name), 1, glm::value_ptr(v)); }
void ShaderProgram::set(const char* name, float v) const { glProgramUniform1f(id(), uniform(name), v); }
void ShaderProgram::set(const char* name, int v) const { glProgramUniform1i(id(), uniform(name), v); }

}  // namespace foldvr
