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
// Definitions (P = world joint positions, G = world joint orientations, both from FK):
//   facing    across[t] = (P[Lshoulder] - P[Rshoulder]) + (P[Lhip] - P[Rhip]), L2-normalised (the
//             reference divides by the L1 norm; a deliberate deviation), fwd = across x (0,1,0),
//             Gaussian-smoothed over time (sigma 5 frames, mode "nearest", truncated at 4 sigma,
//             i.e. scipy gaussian_filter1d), then normalised. facing[t] = atan2(fwd.x, fwd.z):
//             0 = facing +Z, positive towards +X. Because of the smoothing the heading frame is
//             a smoothed facing, not the per-frame one; encode and decode agree on it exactly.
//   heading   H[t] = rotation about +Y by -facing[t] (takes the facing to +Z). "Heading frame of t"
//             means rotated by H[t].
//   dim 0     angle about +Y of H[t+1] * H[t]^-1 = -(facing[t+1] - facing[t]), wrapped to (-pi, pi]
//             (the reference's sign: negative when the character turns towards its left, +X).
//   dims 1-2  H[t] * (P[t+1, root] - P[t, root]), x and z.
//   rotations R6D(H[t] * G[t, j]) (Rotation.h's column-major 6D).
//   positions L[t, j] = H[t] * (P[t, j] - (P[t, root].x, floor, P[t, root].z)); the root's entry
//             is (0, height, 0).
//   floor     mean of the lowest 10 % (at least one) of all heights of the four foot joints over
//             the clip (spec §1.3 step 2).
//   contacts  c[t, f] = 1 when |P[t+1, f] - P[t, f]| < speedThreshold * 30 / fps (the last frame
//             uses P[T-1] - P[T-2]) and P[t, f].y - floor < heightThreshold[f].
//
// Foot-contact thresholds: centimetres, for the Bandai Namco skeleton at 30 fps, measured on its
// walking clips (kAnkleContactHeight etc. below give the numbers and why).
//
// Deviations from the reference code, on purpose: no dropped first/last frame; the root
// velocity of row t is un-rotated with the heading of row t on decode (no HumanML3D off-by-one);
// the placement that canonicalisation removes (first-frame root XZ, facing and floor height)
// is returned as a FeatureAnchor so that decode can put the motion back exactly.
//
// Decode uses dims 0..4+6J only (root block and rotations, as spec §1.4): heading by summing
// dim 0, root XZ by summing dims 1-2 un-rotated with the heading of their row, root height from
// dim 3, local rotations from the 6D global orientations, joint positions by FK with the codec's
// skeleton offsets. Positions, velocities and contacts are redundant outputs for the models.
#include <array>
#include <vector>

#include "engine/motion/Motion.h"

namespace momask::features {

struct FeatureLayout {
    // Bumped whenever the meaning of any dim changes (stored with stats and models).
    static constexpr int kVersion = 1;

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
    float heading = 0.0f;               // radians about +Y, (smoothed) facing at frame 0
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

// Foot-contact thresholds for a centimetre skeleton, measured on the Bandai Namco walks (30 fps;
// 73 walk clips of both datasets, all styles, 35,622 samples per joint kind, heights above the
// floor estimate above):
//   * a still foot (< 1 cm/frame) has its ankle (Foot_*) at 6-10 cm (98 %; 79 % in 7-8 cm) and
//     its toe joint (Toes_*) at 0-2 cm (99.4 %);
//   * a moving foot (> 3 cm/frame) has its ankle at 7-25 cm and its toe at 0-13 cm: 20 % of
//     moving toe samples are below 3 cm (heel strike, toe-off, the low point of the swing), so
//     height alone cannot tell stance from swing; the swing peaks above 10 cm/frame;
//   * speeds: 29 % (ankle) and 39 % (toe) of all samples are below 0.25 cm/frame (planted), the
//     rest spread evenly up to the swing peak.
// Heights sit just above the stance band; the speed limit, 90 cm/s, is the HumanML3D one
// (0.002 m^2/frame^2 at 20 fps) and keeps the rolling heel-strike and push-off frames in contact.
// Resulting contact ratios (ankle or toe of a foot, both feet): normal walks 0.59 (per clip
// 0.56-0.60), active 0.54, elderly 0.66, exhausted 0.60, feminine 0.58, youthful 0.57, dataset-1
// walks 0.62, runs 0.27-0.36, standing with raised hands 1.00. A tighter speed limit of
// 1.5 cm/frame would give only 0.51 on normal walks: a still-foot criterion, not a stance one.
inline constexpr float kAnkleContactHeight = 10.0f;   // cm above the floor, Foot_L / Foot_R
inline constexpr float kToeContactHeight = 3.0f;      // cm above the floor, Toes_L / Toes_R
inline constexpr float kContactSpeed = 3.0f;          // cm per frame at 30 fps (90 cm/s)

struct FootJoints {
    std::array<int, 4> joints{};   // [left heel/ankle, left toe, right heel/ankle, right toe]
    std::array<float, 4> heightThreshold{};   // cm above the floor
    float speedThreshold = 0.0f;              // cm per frame at 30 fps (scaled by 30 / fps)
};

class FeatureCodec {
public:
    // `skeleton` is the model skeleton; the foot joints and facing joints are found by name
    // (Bandai: Shoulder_L/R or UpperArm_L/R, UpperLeg_L/R, Foot_L/R, Toes_L/R; CMU and Mixamo
    // style: LeftShoulder/LeftArm/LeftCollar, LeftUpLeg/LeftHip, LeftFoot/LeftAnkle,
    // LeftToeBase/LeftToe and the Right* partners, with an optional "prefix:" namespace).
    // Throws momask::Error naming the joint it could not find.
    explicit FeatureCodec(motion::Skeleton skeleton);

    const motion::Skeleton& skeleton() const { return skeleton_; }
    FeatureLayout layout() const { return {skeleton_.jointCount()}; }
    const FootJoints& feet() const { return feet_; }
    // [left shoulder, right shoulder, left hip, right hip]
    const std::array<int, 4>& facingJoints() const { return facingJoints_; }

    // Needs at least 2 frames; the motion must use this codec's skeleton (same names, parents).
    // If `anchor` is given it receives the placement that canonicalisation removed.
    FeatureRows encode(const motion::Motion& motion, FeatureAnchor* anchor = nullptr) const;
    // Inverse of encode. With no anchor: canonical placement (root starts at XZ = 0, facing +Z,
    // floor at y = 0). fps is the motion's frame rate. Rows must have this codec's layout.
    motion::Motion decode(const FeatureRows& rows, float fps, const FeatureAnchor* anchor = nullptr) const;

private:
    motion::Skeleton skeleton_;
    FootJoints feet_;
    std::array<int, 4> facingJoints_{};   // left shoulder, right shoulder, left hip, right hip
};

}  // namespace momask::features
