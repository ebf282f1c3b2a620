#pragma once
// Soft round blob shadows on the floor (y = 0) under characters: one quad per shadow, darkest at
// the centre and fading to nothing at `radius` (cm). Drawn without depth writes, after the grid.
#include <vector>

#include <glm/glm.hpp>

#include "render/Gl.h"
#include "render/ShaderProgram.h"

namespace momask::render {

struct BlobShadow {
    glm::vec3 centre;       // world cm; only x and z are used
    float radius = 45.0f;   // cm
};

class GroundShadows {
public:
    GroundShadows();
    ~GroundShadows();
    GroundShadows(const GroundShadows&) = delete;
    GroundShadows& operator=(const GroundShadows&) = delete;

    void draw(const glm::mat4& viewProjection, const std::vector<BlobShadow>& shadows);

private:
    struct Vertex { glm::vec3 position; glm::vec2 local; };
    ShaderProgram shader_;
    GLuint vao_ = 0, vbo_ = 0;
};

}  // namespace momask::render
