#pragma once
// Draws the viewport scene into a Framebuffer: a ground grid, stick figures and trails.
// All coordinates are world centimetres, Y up.
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "render/Framebuffer.h"
#include "render/LineBatch.h"
#include "render/OrbitCamera.h"
#include "render/ShaderProgram.h"

namespace momask::render {

// A pose to draw as bones between each joint and its parent.
struct StickPose {
    std::vector<glm::vec3> positions;   // [J] world cm
    std::vector<int> parents;           // [J], -1 for the root
    glm::vec4 color{0.95f, 0.62f, 0.25f, 1.0f};
};

struct SceneContent {
    std::vector<StickPose> figures;
    std::vector<glm::vec3> trail;          // root path on the ground, drawn as a polyline
    std::vector<glm::vec3> contactMarks;   // feet in contact this frame
};

class SceneRenderer {
public:
    SceneRenderer();   // needs a current GL 3.3 context

    void render(Framebuffer& target, const OrbitCamera& camera, const SceneContent& content);

private:
    void addGrid(const glm::vec3& centre);
    ShaderProgram lines_;
    LineBatch batch_;
};

}  // namespace momask::render
