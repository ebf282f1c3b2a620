#pragma once
// A linked GLSL program built from embedded shader files (see shaders/): vertex, fragment and an
// optional geometry stage. Needs a current GL context.
#include <string>

#include <glm/glm.hpp>

#include "render/Gl.h"

namespace momask::render {

class ShaderProgram {
public:
    // Throws momask::Error with the GLSL log when compiling or linking fails.
    ShaderProgram(const std::string& vertexFile, const std::string& fragmentFile, const std::string& geometryFile = "");
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    void use() const { glUseProgram(program_); }
    void set(const char* name, const glm::mat4& value) const;
    void set(const char* name, const glm::vec2& value) const;
    void set(const char* name, const glm::vec3& value) const;
    void set(const char* name, const glm::vec4& value) const;
    void set(const char* name, float value) const;
    void set(const char* name, int value) const;

private:
    GLuint program_ = 0;
};

}  // namespace momask::render
