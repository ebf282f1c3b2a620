#pragma once
// The one type that carries a motion between rooms: a skeleton, per-frame local joint
// rotations and a root translation track, sampled at `fps` frames per second.
//   localRotation(t, j): rotation of joint j relative to its parent at frame t
//                        (for the root: relative to the world).
//   rootPosition(t):     world position of the root joint at frame t (skeleton units, cm for our data).
// World frame: Y up; for our models the character faces +Z and its left is +X.
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/motion/Skeleton.h"

namespace momask::motion {

class Motion {
public:
    Motion() = default;
    Motion(Skeleton skeleton, int frameCount, float fps);   // identity rotations, root at its offset

    const Skeleton& skeleton() const { return skeleton_; }
    Skeleton& skeleton() { return skeleton_; }
    int frameCount() const { return frames_; }
    int jointCount() const { return skeleton_.jointCount(); }
    float fps() const { return fps_; }
    float durationSeconds() const { return fps_ > 0 ? frames_ / fps_ : 0.0f; }

    const glm::quat& localRotation(int frame, int joint) const { return rotations_[index(frame, joint)]; }
    glm::quat& localRotation(int frame, int joint) { return rotations_[index(frame, joint)]; }
    const glm::vec3& rootPosition(int frame) const { return root_[frame]; }
    glm::vec3& rootPosition(int frame) { return root_[frame]; }

    // Frames [first, first + count) as a new motion.
    Motion slice(int first, int count) const;

private:
    size_t index(int frame, int joint) const { return static_cast<size_t>(frame) * skeleton_.jointCount() + joint; }

    Skeleton skeleton_;
    int frames_ = 0;
    float fps_ = 30.0f;
    std::vector<glm::quat> rotations_;   // [frames * joints], frame-major
    std::vector<glm::vec3> root_;        // [frames]
};

}  // namespace momask::motion
