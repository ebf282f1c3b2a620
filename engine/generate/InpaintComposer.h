#pragma once
// Puts a regenerated window back into its clip so that every frame outside the window is the
// original, exactly:
//   1. placement: the decoded segment (canonical placement: root at XZ = 0 facing +Z) is turned
//      about +Y and moved so that its frame just before the window (the window's first frame when
//      the window starts the clip) has the clip's root position and heading there;
//   2. end match: the root offset (cm) and heading difference (rad) left at the frame just after
//      the window (the window's last frame when no decoded frame follows it) are spread linearly
//      over the window, so the root path meets the clip where it resumes;
//   3. seams: over `fadeFrames` frames at each inner edge of the window the pose crossfades (slerp
//      of every local rotation, lerp of the root) from the original into the regenerated motion and
//      back, hiding the tokenizer's reconstruction error at the boundary.
// Limits: step 2 turns the heading without bending the path, so a large mismatch (the new prompt
// turns the body where the clip did not) shows as a slow drift of the facing over the window.
#include "engine/generate/InpaintWindow.h"
#include "engine/motion/Motion.h"

namespace momask::generate {

// decodedSegment: segment.frames frames on the clip's skeleton and fps; frame t is clip frame
// segment.start + t. Throws momask::Error when the skeletons or lengths disagree.
motion::Motion composeInpainted(const motion::Motion& clip, const motion::Motion& decodedSegment, const InpaintSegment& segment,
                                int fadeFrames = 4);

}  // namespace momask::generate
