#pragma once
// Left/right mirroring of a motion across the world YZ plane (x -> -x), with left/right joints swapped.
//
// Partners are found by name, case-insensitively: "Left"/"Right" anywhere in the name, or a side
// letter L/R as a separate prefix/suffix ("L_Arm", "Arm_L", "Arm.L") or glued to the rest ("LHipJoint",
// "lhand"), accepted only when the swapped name exists. Joints without a partner are centre joints.
//
// Works for any rest-offset convention, in global space: the mirrored joint j takes the mirrored
// global pose of its partner p(j),
//   P'_j = M P_p(j),   G'_j = M G_p(j) M C_j,   M = diag(-1, 1, 1),
// and local rotations are solved back (R'_j = G'_parent^-1 G'_j). C_j is a constant rotation of
// joint j's local frame that relates the partners' frame conventions; it must map every child
// offset (and End Site) o_k onto M o_p(k). It is chosen among the identity and the rotations of 180°
// about the local axes, which covers world-aligned skeletons (CMU: C = I everywhere) and bone-local
// ones built by a mirroring tool (Bandai Namco, measured: 180° about the bone axis X on every limb
// joint, about Z on Hips, about Y on the spine). Where several fit (a joint with a single child
// along an axis, or a leaf), the one that keeps the mirrored local rotations of the joint and its
// partner closest to their own local rotations over the motion wins (ties: the parent's C, then the
// order above), so a knee keeps bending like a knee; the choice is the same for mirror(m), hence
// mirror(mirror(m)) = m. After that, each mirrored orientation is turned by the small rotation that
// puts its children exactly on their targets, absorbing the offsets' tiny asymmetries (Bandai:
// <= 0.04 cm), so FK positions of mirror(m) are the mirrored FK positions of m with partners swapped
// (Bandai clips: within 0.0005 cm). Frames, fps and skeleton are kept.
//
// Throws momask::Error when the skeleton is not mirror-symmetric: a partner with a different
// parent structure, or offsets that no such C maps onto the partner's mirrored offsets (tolerance:
// 1 % of the bone length + 0.05 units), naming the joints and offsets. Limitation: such skeletons
// (e.g. the CMU sample, whose left and right bones differ by up to ~0.3 units ≈ 2 cm) cannot be
// mirrored in place; they would need a symmetrised skeleton first.
#include <vector>

#include "engine/motion/Motion.h"

namespace momask::motion {

// [J] index of each joint's left/right partner (the joint itself for centre joints).
std::vector<int> mirrorPartners(const Skeleton& skeleton);

Motion mirror(const Motion& motion);

}  // namespace momask::motion
