#pragma once
// Rotation helpers on glm. Quaternions are glm::quat, constructed as glm::quat(w, x, y, z),
// Hamilton product q * r (apply r first, then q); rotating a vector is q * v.
// Angles are radians unless a name says Degrees.
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace momask::motion {

// Euler angles applied in the BVH sense: for order "ZXY" and angles (z, x, y) in that order,
// q = qZ(z) * qX(x) * qY(y) (intrinsic, first letter outermost). `order` is three letters of XYZ.
glm::quat quatFromEulerDegrees(const std::string& order, const glm::vec3& anglesInOrder);
// The inverse of quatFromEulerDegrees: angles in the same order as the letters of `order`.
glm::vec3 eulerDegreesFromQuat(const std::string& order, const glm::quat& q);

// 6D rotation = first two columns of the rotation matrix, column-major:
// [R00, R10, R20, R01, R11, R21] (spec §1.2).
struct Rotation6D { float v[6]; };
Rotation6D rotation6DFromQuat(const glm::quat& q);
// Gram-Schmidt back to a rotation (x = a/|a|, z = normalize(x × b), y = z × x).
glm::quat quatFromRotation6D(const float* sixValues);

// The shortest rotation taking direction `from` to direction `to` (both non-zero).
glm::quat quatBetween(const glm::vec3& from, const glm::vec3& to);
// The rotation taking the frame of two directions (a, b) onto the frame of (c, d): each frame is
// x = (a - b) normalised, y = the rest of a + b normalised, z = x × y. Exact when the two pairs are
// the same rigid shape; otherwise a fit that turns the difference axis exactly.
glm::quat quatBetweenFrames(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d);
// Rotation about +Y by `angle` radians.
glm::quat quatAboutY(float angle);
// Signed angle about +Y of a rotation's heading (its effect on +Z), radians in (-pi, pi].
float headingAngle(const glm::quat& q);

}  // namespace momask::motion
