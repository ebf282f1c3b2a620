#include "render/GroundShadows.h"

#include <cstddef>

namespace momask::render {
namespace {
constexpr float kLift = 0.2f;   // cm above the floor, under the trail and the contact marks
}

GroundShadows::GroundShadows() : shader_("shadow.vert", "shadow.frag") {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, local)));
    glBindVertexArray(0);
}

GroundShadows::~GroundShadows() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
}

void GroundShadows::draw(const glm::mat4& viewProjection, const std::vector<BlobShadow>& shadows) {
    if (shadows.empty()) return;
    std::vector<Vertex> vertices;
    for (const BlobShadow& s : shadows) {
        const glm::vec3 c(s.centre.x, kLift, s.centre.z);
        const Vertex a{c + glm::vec3(-s.radius, 0, -s.radius), {-1, -1}}, b{c + glm::vec3(s.radius, 0, -s.radius), {1, -1}},
            d{c + glm::vec3(s.radius, 0, s.radius), {1, 1}}, e{c + glm::vec3(-s.radius, 0, s.radius), {-1, 1}};
        vertices.insert(vertices.end(), {a, b, d, a, d, e});
    }
    shader_.use();
    shader_.set("viewProjection", viewProjection);
    glDepthMask(GL_FALSE);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)), vertices.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
}

}  // namespace momask::render
