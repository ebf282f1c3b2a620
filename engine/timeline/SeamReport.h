#pragma once
// How visible the seams of a rendered track are (issue 6: "a seam must not be a visible jump").
//
// Joint speed at output frame t (t >= 1) = |P[t, j] - P[t-1, j]| (cm per frame, world joint positions by
// forward kinematics), maximised over all joints; root step = |rootXZ[t] - rootXZ[t-1]| (cm per frame,
// horizontal). A step t is "at a seam" when it lies in [windowFirst - radius, windowFirst + windowFrames
// + radius] of some seam (for a Cut, the step from the last frame of clip i to the first of clip i+1 is
// t = windowFirst); every other step is "inside the clips". Ratios near or below 1 mean the seam moves
// no faster than the clips themselves.
#include <string>
#include <vector>

#include "engine/timeline/RenderedTrack.h"

namespace momask::timeline {

struct SeamMeasure {
    int transition = 0;
    float maxJointSpeed = 0.0f;   // cm/frame, over the seam's steps and all joints
    int worstJoint = -1;
    int worstFrame = -1;
    float maxRootStep = 0.0f;     // cm/frame, horizontal
};

struct SeamReport {
    std::vector<SeamMeasure> seams;
    float maxSeamJointSpeed = 0.0f, maxInsideJointSpeed = 0.0f;   // cm/frame
    float maxSeamRootStep = 0.0f, maxInsideRootStep = 0.0f;       // cm/frame

    float jointSpeedRatio() const { return maxInsideJointSpeed > 0 ? maxSeamJointSpeed / maxInsideJointSpeed : 0.0f; }
    float rootStepRatio() const { return maxInsideRootStep > 0 ? maxSeamRootStep / maxInsideRootStep : 0.0f; }
    // One line per seam plus the totals, for logs and the CLI.
    std::string summary() const;

    static SeamReport measure(const RenderedTrack& track, int radius = 2);
};

}  // namespace momask::timeline
