#pragma once
// Motion <-> per-frame feature rows (spec §1, generalised to a skeleton with J joints and
// adapted for an exact round trip). For T input frames there are T rows; row t holds:
//
//   dims                 size  content                                         frame / units
//   0                    1     root angular velocity about +Y, t -> t+1         radians per frame
//   1..2                 2     root linear velocity (x, z), t -> t+1            heading frame of t, cm per frame
//   3                    1     root height above the floor                     cm
//   4 .. 4+6J            6J    6D global orientation of every joint             heading frame of t
//   4+6J .. 4+9J         3J    joint positions relative to the root's XZ        heading frame of t, cm
//   4+9J .. 4+12J        3J    joint velocities L[t+1] - L[t]                   each in its own heading frame, cm/frame
//   4+12J .. 8+12J       4     foot contacts of the four foot joints (0 or 1)
//
// The last row's velocities (dims 0..2 and the joint velocities) repeat row T-2's, so T rows
// decode to T frames. "Essential" dims are 0 .. 4+6J (root block + rotations), as in the paper.
// For the model skeleton (21 joints) D = 260 and the essential subset is 130 dims.
//
// Deviations from the reference code, on purpose: no dropped first/last frame; the root
// velocity of row t is un-rotated with the heading of row t on decode (no HumanML3D off-by-one);
// the placement that canonicalisation removes (first-frame root XZ, heading and floor height)
// is returned as a FeatureAnchor so that decode can put the motion back exactly.
#include <array>
#include <vector>

#include "engine/motion/Motion.h"

namespace momask::features {

struct FeatureLayout {
    int joints = 0;
    int dim() const { return 8 + 12 * joints; }
    int essentialDim() const { return 4 + 6 * joints; }
    int rotationOffset() const { return 4; }
    int positionOffset() const { return 4 + 6 * joints; }
    int velocityOffset() const { return 4 + 9 * joints; }
    int contactOffset() const { return 4 + 12 * joints; }
};

// Where the canonical (origin-centred, facing +Z, floor at y=0) motion sat in the source.
struct FeatureAnchor {
    float rootX = 0.0f, rootZ = 0.0f;   // cm, root position at frame 0
    float heading = 0.0f;               // radians about +Y, facing at frame 0
    float floorHeight = 0.0f;           // cm, subtracted from every height
};

// Rows [T][D], row-major in one vector.
struct FeatureRows {
    FeatureLayout layout;
    int frames = 0;
    std::vector<float> values;   // size frames * layout.dim()
    float* row(int t) { return values.data() + static_cast<size_t>(t) * layout.dim(); }
    const float* row(int t) const { return values.data() + static_cast<size_t>(t) * layout.dim(); }
};

struct FootJoints {
    std::array<int, 4> joints{};   // [left heel/ankle, left toe, right heel/ankle, right toe]
    std::array<float, 4> heightThreshold{};   // cm above the floor
    float speedThreshold = 0.0f;              // cm per frame
};

class FeatureCodec {
public:
    // `skeleton` is the model skeleton; the foot joints and facing joints are found by name.
    explicit FeatureCodec(motion::Skeleton skeleton);

    const motion::Skeleton& skeleton() const { return skeleton_; }
    FeatureLayout layout() const { return {skeleton_.jointCount()}; }
    const FootJoints& feet() const { return feet_; }

    // Needs at least 2 frames; the motion must use this codec's skeleton (same names, parents).
    FeatureRows encode(const motion::Motion& motion, FeatureAnchor* anchor = nullptr) const;
    // Inverse of encode. With no anchor: canonical placement. fps is the motion's frame rate.
    motion::Motion decode(const FeatureRows& rows, float fps, const FeatureAnchor* anchor = nullptr) const;

private:
    motion::Skeleton skeleton_;
    FootJoints feet_;
    std::array<int, 4> facingJoints_{};   // left shoulder, right shoulder, left hip, right hip
};

}  // namespace momask::features
