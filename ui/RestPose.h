#pragma once
// What the viewport shows before any motion: a character standing in its bind pose (for the default
// mannequin the upright A-pose of character/StandingPose.h), as a one-frame motion on the
// character's own skeleton, so the stick figure and the character agree. Still, not animated: with
// nothing moving the app draws no frames (StudioApp::animating).
#include "engine/character/SkinnedMesh.h"
#include "engine/motion/Motion.h"

namespace momask::ui {

// One frame at 30 fps: the mesh's joints (names, parents, rest offsets in cm) rotated as at bind time.
motion::Motion restPose(const character::SkinnedMesh& mesh);

}  // namespace momask::ui
