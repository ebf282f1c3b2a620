#pragma once
// Draws the viewport scene into a Framebuffer: a ground grid, blob shadows, trails and contact
// marks, the skinned character (GPU skinning) and stick figures.
// All coordinates are world centimetres, Y up.
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "engine/character/SkinnedMesh.h"
#include "render/Framebuffer.h"
#include "render/GroundShadows.h"
#include "render/LineBatch.h"
#include "render/OrbitCamera.h"
#include "render/ShaderProgram.h"
#include "render/SkinnedMeshRenderer.h"

namespace momask::render {

// A pose to draw as bones between each joint and its parent.
struct StickPose {
    std::vector<glm::vec3> positions;   // [J] world cm
    std::vector<int> parents;           // [J], -1 for the root
    glm::vec4 color{0.95f, 0.62f, 0.25f, 1.0f};
    bool onTop = false;   // drawn over everything (a stick figure overlaid on the character)
};

struct SceneContent {
    std::vector<StickPose> figures;
    std::vector<glm::vec3> trail;          // root path on the ground, drawn as a polyline
    std::vector<glm::vec3> contactMarks;   // feet in contact this frame
    std::vector<glm::mat4> characterSkinning;   // [J] S[j] for the character of setCharacter; empty: none drawn
    std::vector<BlobShadow> shadows;
};

class SceneRenderer {
public:
    SceneRenderer();   // needs a current GL 3.3 context

    void render(Framebuffer& target, const OrbitCamera& camera, const SceneContent& content);
    // Uploads the character drawn with SceneContent::characterSkinning (throws momask::Error for an
    // invalid mesh and keeps the previous one).
    void setCharacter(const character::SkinnedMesh& mesh);

private:
    void addGrid(const glm::vec3& centre);
    void drawFigures(const SceneContent& content, bool onTop);
    ShaderProgram lines_;
    LineBatch batch_;
    GroundShadows shadows_;
    std::unique_ptr<SkinnedMeshRenderer> character_;
};

}  // namespace momask::render
