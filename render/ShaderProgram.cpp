#include "render/ShaderProgram.h"

#include <glm/gtc/type_ptr.hpp>

#include "engine/util/Error.h"
#include "render/EmbeddedShaders.h"

namespace momask::render {
namespace {

GLuint compile(GLenum type, const std::string& file) {
    const auto& shaders = embeddedShaders();
    const auto it = shaders.find(file);
    if (it == shaders.end()) throw Error("shader '" + file + "' is not embedded (is it in shaders/?)");
    const GLuint shader = glCreateShader(type);
    const char* source = it->second.c_str();
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        glDeleteShader(shader);
        throw Error("shader " + file + ": " + log);
    }
    return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& vertexFile, const std::string& fragmentFile,
                             const std::string& geometryFile) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertexFile);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragmentFile);
    const GLuint gs = geometryFile.empty() ? 0 : compile(GL_GEOMETRY_SHADER, geometryFile);
    program_ = glCreateProgram();
    glAttachShader(program_, vs);
    glAttachShader(program_, fs);
    if (gs) glAttachShader(program_, gs);
    glLinkProgram(program_);
    glDeleteShader(vs);
    glDeleteShader(fs);
    if (gs) glDeleteShader(gs);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetProgramInfoLog(program_, sizeof log, nullptr, log);
        glDeleteProgram(program_);
        throw Error("shader program " + vertexFile + " + " + fragmentFile + ": " + log);
    }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

void ShaderProgram::set(const char* name, const glm::mat4& v) const {
    glUniformMatrix4fv(glGetUniformLocation(program_, name), 1, GL_FALSE, glm::value_ptr(v));
}
void ShaderProgram::set(const char* name, const glm::vec2& v) const { glUniform2fv(glGetUniformLocation(program_, name), 1, glm::value_ptr(v)); }
void ShaderProgram::set(const char* name, const glm::vec3& v) const { glUniform3fv(glGetUniformLocation(program_, name), 1, glm::value_ptr(v)); }
void ShaderProgram::set(const char* name, const glm::vec4& v) const { glUniform4fv(glGetUniformLocation(program_, name), 1, glm::value_ptr(v)); }
void ShaderProgram::set(const char* name, float v) const { glUniform1f(glGetUniformLocation(program_, name), v); }
void ShaderProgram::set(const char* name, int v) const { glUniform1i(glGetUniformLocation(program_, name), v); }

}  // namespace momask::render
