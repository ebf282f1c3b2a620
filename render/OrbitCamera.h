#pragma once
// An orbit camera around a target point (world cm, Y up): yaw/pitch in radians, distance in cm.
#include <glm/glm.hpp>

namespace momask::render {

struct OrbitCamera {
    glm::vec3 target{0.0f, 90.0f, 0.0f};
    float yaw = 0.6f;          // about +Y; 0 looks along -Z (from +Z towards the origin)
    float pitch = 0.25f;       // above the horizon
    float distance = 450.0f;   // cm
    float fovY = 0.8f;         // radians

    glm::vec3 eye() const;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;

    void orbit(float dYaw, float dPitch);
    // Moves the target in the view plane by screen-relative amounts (fractions of the view height).
    void pan(float dx, float dy);
    // factor < 1 zooms in.
    void zoom(float factor);
    // Frames a box of points: target at its centre, distance to fit its radius.
    void frame(const glm::vec3& lo, const glm::vec3& hi);
};

}  // namespace momask::render
