#include "render/SkinnedMeshRenderer.h"

#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

namespace momask::render {

SkinnedMeshRenderer::SkinnedMeshRenderer(const character::SkinnedMesh& mesh)
    : shader_("skinned.vert", "skinned.frag"), joints_(mesh.jointCount()) {
    mesh.validate();
    std::vector<Vertex> vertices(mesh.positions.size());
    for (size_t v = 0; v < vertices.size(); ++v)
        vertices[v] = {mesh.positions[v], mesh.normals[v], mesh.colors.empty() ? glm::vec3(0.7f) : mesh.colors[v], mesh.joints[v],
                       mesh.weights[v]};
    indexCount_ = static_cast<GLsizei>(mesh.indices.size());

    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glGenBuffers(1, &ebo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)), vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(uint32_t)), mesh.indices.data(),
                 GL_STATIC_DRAW);
    auto floats = [](GLuint location, GLint size, size_t offset) {
        glEnableVertexAttribArray(location);
        glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offset));
    };
    floats(0, 3, offsetof(Vertex, position));
    floats(1, 3, offsetof(Vertex, normal));
    floats(2, 3, offsetof(Vertex, color));
    glEnableVertexAttribArray(3);
    glVertexAttribIPointer(3, 4, GL_UNSIGNED_SHORT, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, joints)));
    floats(4, 4, offsetof(Vertex, weights));
    glBindVertexArray(0);

    glGenBuffers(1, &skinBuffer_);
    glBindBuffer(GL_TEXTURE_BUFFER, skinBuffer_);
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(joints_ * sizeof(glm::mat4)), nullptr, GL_STREAM_DRAW);
    glGenTextures(1, &skinTexture_);
    glBindTexture(GL_TEXTURE_BUFFER, skinTexture_);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, skinBuffer_);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

SkinnedMeshRenderer::~SkinnedMeshRenderer() {
    glDeleteTextures(1, &skinTexture_);
    glDeleteBuffers(1, &skinBuffer_);
    glDeleteBuffers(1, &ebo_);
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
}

void SkinnedMeshRenderer::draw(const glm::mat4& viewProjection, const glm::vec3& eye, const std::vector<glm::mat4>& skinning) {
    if (static_cast<int>(skinning.size()) != joints_ || joints_ == 0) return;
    glBindBuffer(GL_TEXTURE_BUFFER, skinBuffer_);
    glBufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(skinning.size() * sizeof(glm::mat4)), skinning.data());
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    shader_.use();
    shader_.set("viewProjection", viewProjection);
    shader_.set("eye", eye);
    shader_.set("skinning", 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, skinTexture_);
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
}

}  // namespace momask::render
