#include "gl_program.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace isph::render {
namespace {

GLuint compile(GLenum type, std::initializer_list<const char*> parts, const char* what) {
    const GLuint s = glCreateShader(type);
    const std::vector<const char*> sources(parts);
    glShaderSource(s, static_cast<GLsizei>(sources.size()), sources.data(), nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        glDeleteShader(s);
        throw std::runtime_error(std::string("GL ") + what + " shader compile failed: " + log);
    }
    return s;
}

}  // namespace

unsigned int link_program(std::initializer_list<const char*> vertex_parts,
                          std::initializer_list<const char*> fragment_parts,
                          std::initializer_list<std::pair<unsigned int, const char*>> attributes,
                          const char* what) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex_parts, what);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_parts, what);
    const GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    for (const auto& [location, name] : attributes) glBindAttribLocation(p, location, name);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        glDeleteProgram(p);
        throw std::runtime_error(std::string("GL ") + what + " program link failed: " + log);
    }
    return p;
}

}  // namespace isph::render
