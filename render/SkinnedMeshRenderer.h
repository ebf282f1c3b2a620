#pragma once
// A character::SkinnedMesh uploaded to the GPU once and drawn with linear-blend skinning in the
// vertex shader (shaders/skinned.vert): per frame only the J skinning matrices S[j] =
// jointWorld[j] * inverseBind[j] (world cm) are uploaded, into a texture buffer. Needs a current
// GL 3.3 context.
#include <vector>

#include <glm/glm.hpp>

#include "engine/character/SkinnedMesh.h"
#include "render/Gl.h"
#include "render/ShaderProgram.h"

namespace momask::render {

class SkinnedMeshRenderer {
public:
    explicit SkinnedMeshRenderer(const character::SkinnedMesh& mesh);   // validates the mesh first
    ~SkinnedMeshRenderer();
    SkinnedMeshRenderer(const SkinnedMeshRenderer&) = delete;
    SkinnedMeshRenderer& operator=(const SkinnedMeshRenderer&) = delete;

    int jointCount() const { return joints_; }
    // skinning: [J] matrices S[j]; a different count is ignored (nothing drawn).
    void draw(const glm::mat4& viewProjection, const glm::vec3& eye, const std::vector<glm::mat4>& skinning);

private:
    struct Vertex {
        glm::vec3 position, normal, color;
        glm::u16vec4 joints;
        glm::vec4 weights;
    };
    ShaderProgram shader_;
    int joints_ = 0;
    GLsizei indexCount_ = 0;
    GLuint vao_ = 0, vbo_ = 0, ebo_ = 0, skinBuffer_ = 0, skinTexture_ = 0;
};

}  // namespace momask::render
