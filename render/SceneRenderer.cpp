#include "render/SceneRenderer.h"

#include <cmath>

namespace momask::render {
namespace {
constexpr float kGridStep = 50.0f;    // cm between grid lines
constexpr int kGridHalfLines = 20;    // lines on each side of the centre
}  // namespace

SceneRenderer::SceneRenderer() : lines_("lines.vert", "lines.frag", "lines.geom") {}

void SceneRenderer::addGrid(const glm::vec3& centre) {
    // The grid follows the camera target in whole steps so that it seems infinite.
    const float cx = std::round(centre.x / kGridStep) * kGridStep, cz = std::round(centre.z / kGridStep) * kGridStep;
    const float extent = kGridStep * kGridHalfLines;
    for (int i = -kGridHalfLines; i <= kGridHalfLines; ++i) {
        const float o = i * kGridStep;
        const bool major = (static_cast<int>(std::round((cx + o) / kGridStep)) % 4) == 0;
        const bool majorZ = (static_cast<int>(std::round((cz + o) / kGridStep)) % 4) == 0;
        const glm::vec4 minor(0.32f, 0.34f, 0.38f, 1.0f), majorColor(0.45f, 0.47f, 0.52f, 1.0f);
        batch_.add({cx + o, 0, cz - extent}, {cx + o, 0, cz + extent}, major ? majorColor : minor);
        batch_.add({cx - extent, 0, cz + o}, {cx + extent, 0, cz + o}, majorZ ? majorColor : minor);
    }
}

void SceneRenderer::render(Framebuffer& target, const OrbitCamera& camera, const SceneContent& content) {
    target.bind();
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glClearColor(0.16f, 0.17f, 0.20f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const float aspect = static_cast<float>(target.width()) / static_cast<float>(target.height());
    const glm::mat4 viewProjection = camera.projection(aspect) * camera.view();
    auto useLines = [&] {
        lines_.use();
        lines_.set("viewProjection", viewProjection);
        lines_.set("viewportSize", glm::vec2(target.width(), target.height()));
    };
    useLines();
    batch_.clear();
    addGrid(camera.target);
    lines_.set("lineWidth", 1.0f);
    batch_.draw();

    shadows_.draw(viewProjection, content.shadows);
    if (character_ && !content.characterSkinning.empty()) character_->draw(viewProjection, camera.eye(), content.characterSkinning);
    useLines();

    batch_.clear();
    for (size_t i = 1; i < content.trail.size(); ++i)
        batch_.add(content.trail[i - 1] + glm::vec3(0, 0.5f, 0), content.trail[i] + glm::vec3(0, 0.5f, 0), {0.3f, 0.75f, 0.95f, 0.9f});
    for (const glm::vec3& c : content.contactMarks) {
        const glm::vec3 p(c.x, 0.6f, c.z);
        batch_.add(p - glm::vec3(6, 0, 0), p + glm::vec3(6, 0, 0), {0.35f, 0.95f, 0.45f, 1.0f});
        batch_.add(p - glm::vec3(0, 0, 6), p + glm::vec3(0, 0, 6), {0.35f, 0.95f, 0.45f, 1.0f});
    }
    lines_.set("lineWidth", 2.0f);
    batch_.draw();

    drawFigures(content, false);
    glDisable(GL_DEPTH_TEST);
    drawFigures(content, true);
    glEnable(GL_DEPTH_TEST);
    Framebuffer::unbind();
}

void SceneRenderer::drawFigures(const SceneContent& content, bool onTop) {
    batch_.clear();
    for (const StickPose& figure : content.figures) {
        if (figure.onTop != onTop) continue;
        for (size_t j = 0; j < figure.positions.size(); ++j)
            if (figure.parents[j] >= 0) batch_.add(figure.positions[figure.parents[j]], figure.positions[j], figure.color);
    }
    lines_.set("lineWidth", onTop ? 3.0f : 4.0f);
    batch_.draw();
}

void SceneRenderer::setCharacter(const character::SkinnedMesh& mesh) { character_ = std::make_unique<SkinnedMeshRenderer>(mesh); }

}  // namespace momask::render
