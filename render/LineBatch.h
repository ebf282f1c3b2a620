#pragma once
// Coloured line segments in world space (cm), collected on the CPU each frame and drawn in one call.
#include <vector>

#include <glm/glm.hpp>

#include "render/Gl.h"

namespace momask::render {

class LineBatch {
public:
    LineBatch();
    ~LineBatch();
    LineBatch(const LineBatch&) = delete;
    LineBatch& operator=(const LineBatch&) = delete;

    void clear() { vertices_.clear(); }
    void add(const glm::vec3& a, const glm::vec3& b, const glm::vec4& color);
    // Uploads and draws as GL_LINES with the currently bound line shader.
    void draw();
    bool empty() const { return vertices_.empty(); }

private:
    struct Vertex { glm::vec3 position; glm::vec4 color; };
    std::vector<Vertex> vertices_;
    GLuint vao_ = 0, vbo_ = 0;
};

}  // namespace momask::render
