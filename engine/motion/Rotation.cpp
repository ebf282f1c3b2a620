#include "engine/motion/Rotation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/gtx/euler_angles.hpp>

namespace momask::motion {
namespace {

glm::vec3 axisOf(char letter) {
    switch (letter) {
        case 'X': case 'x': return {1, 0, 0};
        case 'Y': case 'y': return {0, 1, 0};
        case 'Z': case 'z': return {0, 0, 1};
        default: throw std::invalid_argument(std::string("rotation axis must be X, Y or Z, got '") + letter + "'");
    }
}

int axisIndex(char letter) {
    const glm::vec3 a = axisOf(letter);
    return a.x != 0 ? 0 : (a.y != 0 ? 1 : 2);
}

void checkOrder(const std::string& order) {
    if (order.size() != 3) throw std::invalid_argument("rotation order must have three letters, got '" + order + "'");
    const int a = axisIndex(order[0]), b = axisIndex(order[1]), c = axisIndex(order[2]);
    if (a == b || b == c || a == c) throw std::invalid_argument("rotation order must use X, Y and Z once each, got '" + order + "'");
}

}  // namespace

glm::quat quatFromEulerDegrees(const std::string& order, const glm::vec3& anglesInOrder) {
    checkOrder(order);
    glm::quat q(1, 0, 0, 0);
    for (int i = 0; i < 3; ++i) q = q * glm::angleAxis(glm::radians(anglesInOrder[i]), axisOf(order[i]));
    return glm::normalize(q);
}

glm::vec3 eulerDegreesFromQuat(const std::string& order, const glm::quat& q) {
    checkOrder(order);
    // R = R_a(t0) R_b(t1) R_c(t2) with axes i=a, j=b, k=c. Tait-Bryan extraction in double, with the
    // middle angle from atan2 rather than asin: asin of a near-±1 float entry loses precision close
    // to gimbal lock (the Bandai hips sit at X ≈ -90°). sign = +1 when (i, j, k) is cyclic.
    const glm::dquat dq = glm::normalize(glm::dquat(q.w, q.x, q.y, q.z));
    const glm::dmat3 m = glm::mat3_cast(dq);
    auto R = [&](int row, int col) { return m[col][row]; };
    const int i = axisIndex(order[0]), j = axisIndex(order[1]), k = axisIndex(order[2]);
    const double sign = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
    const double cosMiddle = std::hypot(R(i, i), R(i, j));
    const double t1 = std::atan2(sign * R(i, k), cosMiddle);
    double t0, t2;
    if (cosMiddle > 1e-9) {
        t0 = std::atan2(-sign * R(j, k), R(k, k));
        t2 = std::atan2(-sign * R(i, j), R(i, i));
    } else {  // gimbal lock: fold the whole remaining rotation into t0
        t2 = 0.0;
        t0 = std::atan2(sign * R(k, j), R(j, j));
    }
    return glm::vec3(static_cast<float>(glm::degrees(t0)), static_cast<float>(glm::degrees(t1)),
                     static_cast<float>(glm::degrees(t2)));
}

Rotation6D rotation6DFromQuat(const glm::quat& q) {
    const glm::mat3 m = glm::mat3_cast(q);
    return Rotation6D{{m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2]}};
}

glm::quat quatFromRotation6D(const float* s) {
    glm::vec3 a(s[0], s[1], s[2]), b(s[3], s[4], s[5]);
    const float la = glm::length(a);
    const glm::vec3 x = la > 1e-8f ? a / la : glm::vec3(1, 0, 0);
    glm::vec3 z = glm::cross(x, b);
    const float lz = glm::length(z);
    z = lz > 1e-8f ? z / lz : glm::normalize(glm::cross(x, std::abs(x.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1)));
    const glm::vec3 y = glm::cross(z, x);
    return glm::normalize(glm::quat_cast(glm::mat3(x, y, z)));
}

glm::quat quatBetween(const glm::vec3& from, const glm::vec3& to) {
    const glm::vec3 a = glm::normalize(from), b = glm::normalize(to);
    const float d = glm::dot(a, b);
    if (d < -0.999999f) {  // opposite: any axis perpendicular to a
        glm::vec3 axis = glm::cross(glm::vec3(0, 1, 0), a);
        if (glm::length(axis) < 1e-6f) axis = glm::cross(glm::vec3(1, 0, 0), a);
        return glm::angleAxis(glm::pi<float>(), glm::normalize(axis));
    }
    const glm::vec3 c = glm::cross(a, b);
    return glm::normalize(glm::quat(1.0f + d, c.x, c.y, c.z));
}

glm::quat quatBetweenFrames(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d) {
    auto frame = [](const glm::vec3& p, const glm::vec3& q) {
        const glm::vec3 x = glm::normalize(p - q), s = p + q;
        const glm::vec3 y = glm::normalize(s - glm::dot(s, x) * x);
        return glm::mat3(x, y, glm::cross(x, y));
    };
    return glm::normalize(glm::quat_cast(frame(c, d) * glm::transpose(frame(a, b))));
}

glm::quat quatAboutY(float angle) { return glm::angleAxis(angle, glm::vec3(0, 1, 0)); }

float headingAngle(const glm::quat& q) {
    const glm::vec3 f = q * glm::vec3(0, 0, 1);
    return std::atan2(f.x, f.z);
}

}  // namespace momask::motion
