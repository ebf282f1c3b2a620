#pragma once
// The in-betweening model's window, stored independently of where the track lies: relative to the
// ground frame (root XZ position and heading) of the track frame just before the window. Edits to
// earlier clips move or turn clips i and i+1 together, and the stored window follows them.
#include <memory>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/motion/Motion.h"

namespace momask::timeline {

// A root position on the floor and a heading about +Y (radians, motion::headingAngle).
struct GroundFrame {
    glm::vec3 origin{0.0f};   // cm; y = 0
    float heading = 0.0f;

    static GroundFrame of(const glm::vec3& rootPosition, const glm::quat& rootRotation);
    glm::vec3 toWorld(const glm::vec3& local) const;
    glm::quat toWorld(const glm::quat& local) const;
    glm::vec3 toLocal(const glm::vec3& world) const;
    glm::quat toLocal(const glm::quat& world) const;
};

// Frames [windowFirst, windowFirst + frames) of `track`, relative to the ground frame of track frame
// windowFirst - 1 (identity when the window starts the track): what Transition::generated holds.
std::shared_ptr<const motion::Motion> captureInbetween(const motion::Motion& track, int windowFirst, int frames);

}  // namespace momask::timeline
