#pragma once
// Changing a motion's frame rate.
#include "engine/motion/Motion.h"

namespace momask::motion {

// Resamples `motion` to `targetFps` frames per second, keeping its duration (frames / fps seconds):
// output frame i lies at time i / targetFps and samples the source at source frame s = i * fps / targetFps,
// slerping local rotations (shortest path) and lerping the root position between frames floor(s) and
// floor(s) + 1 (clamped to the last frame). Output has max(1, round(frames * targetFps / fps)) frames
// (0 for an empty motion). Throws momask::Error when targetFps is not positive and finite.
Motion resample(const Motion& motion, float targetFps);

}  // namespace momask::motion
