#include "render/OrbitCamera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace momask::render {

glm::vec3 OrbitCamera::eye() const {
    const glm::vec3 dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    return target + distance * dir;
}

glm::mat4 OrbitCamera::view() const { return glm::lookAt(eye(), target, glm::vec3(0, 1, 0)); }

glm::mat4 OrbitCamera::projection(float aspect) const {
    return glm::perspective(fovY, std::max(aspect, 1e-3f), std::max(1.0f, distance * 0.01f), distance * 20.0f + 5000.0f);
}

void OrbitCamera::orbit(float dYaw, float dPitch) {
    yaw += dYaw;
    pitch = std::clamp(pitch + dPitch, -1.45f, 1.45f);
}

void OrbitCamera::pan(float dx, float dy) {
    const glm::vec3 forward = glm::normalize(target - eye());
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
    const glm::vec3 up = glm::cross(right, forward);
    const float scale = 2.0f * distance * std::tan(fovY * 0.5f);
    target += (-dx * right + dy * up) * scale;
}

void OrbitCamera::zoom(float factor) { distance = std::clamp(distance * factor, 20.0f, 20000.0f); }

void OrbitCamera::frame(const glm::vec3& lo, const glm::vec3& hi) {
    target = 0.5f * (lo + hi);
    const float radius = std::max(50.0f, 0.5f * glm::length(hi - lo));
    distance = radius / std::sin(fovY * 0.5f) * 1.1f;
}

}  // namespace momask::render
