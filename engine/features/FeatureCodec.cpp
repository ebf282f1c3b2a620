#include "engine/features/FeatureCodec.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

#include "engine/motion/ForwardKinematics.h"
#include "engine/motion/Rotation.h"
#include "engine/util/Error.h"

namespace momask::features {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kSmoothingSigma = 5.0f;   // frames
constexpr int kSmoothingRadius = 20;      // int(4 sigma + 0.5), scipy's default truncation

// The first joint whose name (or the part after a "namespace:" prefix) is one of `names`.
int findJoint(const motion::Skeleton& skeleton, const char* role, std::initializer_list<const char*> names) {
    for (const char* name : names) {
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            const std::string& full = skeleton.joint(j).name;
            const size_t colon = full.rfind(':');
            if (full == name || (colon != std::string::npos && full.compare(colon + 1, std::string::npos, name) == 0)) return j;
        }
    }
    std::string tried;
    for (const char* name : names) tried += (tried.empty() ? "" : ", ") + std::string(name);
    throw Error(std::string("feature codec: the skeleton has no ") + role + " joint (looked for " + tried + ")");
}

double wrapAngle(double a) {
    a = std::remainder(a, 2.0 * kPi);   // [-pi, pi]
    return a <= -kPi ? a + 2.0 * kPi : a;
}

// scipy.ndimage.gaussian_filter1d(x, sigma=5, mode="nearest") on each of x and z.
std::vector<glm::vec2> smoothOverTime(const std::vector<glm::vec2>& x) {
    std::array<float, 2 * kSmoothingRadius + 1> w{};
    float sum = 0.0f;
    for (int k = -kSmoothingRadius; k <= kSmoothingRadius; ++k) {
        w[k + kSmoothingRadius] = std::exp(-0.5f * k * k / (kSmoothingSigma * kSmoothingSigma));
        sum += w[k + kSmoothingRadius];
    }
    const int T = static_cast<int>(x.size());
    std::vector<glm::vec2> out(x.size(), glm::vec2(0.0f));
    for (int t = 0; t < T; ++t)
        for (int k = -kSmoothingRadius; k <= kSmoothingRadius; ++k)
            out[t] += (w[k + kSmoothingRadius] / sum) * x[std::clamp(t + k, 0, T - 1)];
    return out;
}

void checkSameSkeleton(const motion::Skeleton& expected, const motion::Skeleton& actual) {
    if (actual.jointCount() != expected.jointCount())
        throw Error("feature codec: the motion has " + std::to_string(actual.jointCount()) + " joints, the codec's skeleton " +
                    std::to_string(expected.jointCount()));
    for (int j = 0; j < expected.jointCount(); ++j)
        if (actual.joint(j).name != expected.joint(j).name || actual.parent(j) != expected.parent(j))
            throw Error("feature codec: the motion's joint " + std::to_string(j) + " is '" + actual.joint(j).name +
                        "', the codec expects '" + expected.joint(j).name + "' with the same parent");
}

}  // namespace

FeatureCodec::FeatureCodec(motion::Skeleton skeleton) : skeleton_(std::move(skeleton)) {
    facingJoints_ = {
        findJoint(skeleton_, "left shoulder", {"Shoulder_L", "UpperArm_L", "LeftShoulder", "LeftArm", "LeftCollar", "L_clavicle"}),
        findJoint(skeleton_, "right shoulder", {"Shoulder_R", "UpperArm_R", "RightShoulder", "RightArm", "RightCollar", "R_clavicle"}),
        findJoint(skeleton_, "left hip", {"UpperLeg_L", "LeftUpLeg", "LeftHip", "L_legUpper0001"}),
        findJoint(skeleton_, "right hip", {"UpperLeg_R", "RightUpLeg", "RightHip", "R_legUpper0001"}),
    };
    feet_.joints = {
        findJoint(skeleton_, "left ankle", {"Foot_L", "LeftFoot", "LeftAnkle", "L_foot0001"}),
        findJoint(skeleton_, "left toe", {"Toes_L", "LeftToeBase", "LeftToe", "L_foot0002"}),
        findJoint(skeleton_, "right ankle", {"Foot_R", "RightFoot", "RightAnkle", "R_foot0001"}),
        findJoint(skeleton_, "right toe", {"Toes_R", "RightToeBase", "RightToe", "R_foot0002"}),
    };
    feet_.heightThreshold = {kAnkleContactHeight, kToeContactHeight, kAnkleContactHeight, kToeContactHeight};
    feet_.speedThreshold = kContactSpeed;
}

FeatureRows FeatureCodec::encode(const motion::Motion& motion, FeatureAnchor* anchor) const {
    checkSameSkeleton(skeleton_, motion.skeleton());
    const int T = motion.frameCount(), J = skeleton_.jointCount();
    if (T < 2) throw Error("feature codec: a motion needs at least 2 frames, got " + std::to_string(T));
    const FeatureLayout lay = layout();

    std::vector<motion::GlobalPose> poses(T);
    for (int t = 0; t < T; ++t) poses[t] = motion::forwardKinematics(motion, t);

    // Floor: mean of the lowest 10 % of the foot joints' heights.
    std::vector<float> footHeights;
    footHeights.reserve(4 * static_cast<size_t>(T));
    for (const auto& pose : poses)
        for (int f : feet_.joints) footHeights.push_back(pose.positions[f].y);
    const size_t lowest = std::max<size_t>(1, footHeights.size() / 10);
    std::nth_element(footHeights.begin(), footHeights.begin() + static_cast<std::ptrdiff_t>(lowest - 1), footHeights.end());
    std::sort(footHeights.begin(), footHeights.begin() + static_cast<std::ptrdiff_t>(lowest));
    double floorSum = 0.0;
    for (size_t i = 0; i < lowest; ++i) floorSum += footHeights[i];
    const float floor = static_cast<float>(floorSum / static_cast<double>(lowest));

    // Facing: fwd = normalise(across) x Y, smoothed over time.
    std::vector<glm::vec2> fwd(T);   // (x, z)
    for (int t = 0; t < T; ++t) {
        const auto& p = poses[t].positions;
        glm::vec3 across = (p[facingJoints_[0]] - p[facingJoints_[1]]) + (p[facingJoints_[2]] - p[facingJoints_[3]]);
        const float len = glm::length(across);
        if (len > 1e-8f) across /= len;
        fwd[t] = glm::vec2(-across.z, across.x);
    }
    fwd = smoothOverTime(fwd);
    std::vector<double> facing(T);
    std::vector<glm::quat> heading(T);   // H[t]
    for (int t = 0; t < T; ++t) {
        facing[t] = std::atan2(static_cast<double>(fwd[t].x), static_cast<double>(fwd[t].y));
        heading[t] = motion::quatAboutY(static_cast<float>(-facing[t]));
    }

    if (anchor) {
        const glm::vec3& r0 = poses[0].positions[0];
        *anchor = FeatureAnchor{r0.x, r0.z, static_cast<float>(facing[0]), floor};
    }

    // Root-XZ-relative positions in the heading frame, all frames (the velocities need t+1).
    std::vector<glm::vec3> local(static_cast<size_t>(T) * J);
    for (int t = 0; t < T; ++t) {
        const glm::vec3& root = poses[t].positions[0];
        for (int j = 0; j < J; ++j)
            local[static_cast<size_t>(t) * J + j] = heading[t] * (poses[t].positions[j] - glm::vec3(root.x, floor, root.z));
    }

    const float speedLimit = feet_.speedThreshold * 30.0f / motion.fps();
    FeatureRows rows{lay, T, std::vector<float>(static_cast<size_t>(T) * lay.dim(), 0.0f)};
    for (int t = 0; t < T; ++t) {
        float* r = rows.row(t);
        const int v = std::min(t, T - 2);   // the frame whose t -> t+1 step the velocities use
        r[0] = static_cast<float>(wrapAngle(facing[v] - facing[v + 1]));
        const glm::vec3 step = heading[v] * (poses[v + 1].positions[0] - poses[v].positions[0]);
        r[1] = step.x;
        r[2] = step.z;
        r[3] = poses[t].positions[0].y - floor;
        for (int j = 0; j < J; ++j) {
            const motion::Rotation6D six = motion::rotation6DFromQuat(heading[t] * poses[t].orientations[j]);
            std::copy(six.v, six.v + 6, r + lay.rotationOffset() + 6 * j);
            const glm::vec3& l = local[static_cast<size_t>(t) * J + j];
            const glm::vec3 dl = local[static_cast<size_t>(v + 1) * J + j] - local[static_cast<size_t>(v) * J + j];
            for (int c = 0; c < 3; ++c) {
                r[lay.positionOffset() + 3 * j + c] = l[c];
                r[lay.velocityOffset() + 3 * j + c] = dl[c];
            }
        }
        for (int i = 0; i < 4; ++i) {
            const int f = feet_.joints[i];
            const float speed = glm::length(poses[v + 1].positions[f] - poses[v].positions[f]);
            const float height = poses[t].positions[f].y - floor;
            r[lay.contactOffset() + i] = (speed < speedLimit && height < feet_.heightThreshold[i]) ? 1.0f : 0.0f;
        }
    }
    return rows;
}

motion::Motion FeatureCodec::decode(const FeatureRows& rows, float fps, const FeatureAnchor* anchor) const {
    const int J = skeleton_.jointCount();
    const FeatureLayout lay = layout();
    if (rows.layout.joints != J)
        throw Error("feature codec: rows are for " + std::to_string(rows.layout.joints) + " joints, the codec's skeleton has " +
                    std::to_string(J));
    if (rows.frames < 1 || rows.values.size() != static_cast<size_t>(rows.frames) * lay.dim())
        throw Error("feature codec: " + std::to_string(rows.values.size()) + " values do not make " + std::to_string(rows.frames) +
                    " rows of " + std::to_string(lay.dim()) + " dims");

    const FeatureAnchor place = anchor ? *anchor : FeatureAnchor{};
    motion::Motion out(skeleton_, rows.frames, fps);
    double facing = place.heading;   // accumulated in double: long clips sum thousands of steps
    double rootX = place.rootX, rootZ = place.rootZ;
    std::vector<glm::quat> global(J);
    for (int t = 0; t < rows.frames; ++t) {
        const float* r = rows.row(t);
        const glm::quat toWorld = motion::quatAboutY(static_cast<float>(facing));   // H[t]^-1
        out.rootPosition(t) = glm::vec3(static_cast<float>(rootX), r[3] + place.floorHeight, static_cast<float>(rootZ));
        for (int j = 0; j < J; ++j) {
            global[j] = toWorld * motion::quatFromRotation6D(r + lay.rotationOffset() + 6 * j);
            const int p = skeleton_.parent(j);
            out.localRotation(t, j) = glm::normalize(p < 0 ? global[j] : glm::inverse(global[p]) * global[j]);
        }
        const glm::vec3 step = toWorld * glm::vec3(r[1], 0.0f, r[2]);
        rootX += step.x;
        rootZ += step.z;
        facing -= r[0];
    }
    return out;
}

}  // namespace momask::features
