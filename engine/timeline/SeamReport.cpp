#include "engine/timeline/SeamReport.h"

#include <algorithm>
#include <cstdio>

#include "engine/motion/ForwardKinematics.h"

namespace momask::timeline {

SeamReport SeamReport::measure(const RenderedTrack& track, int radius) {
    SeamReport r;
    const motion::Motion& m = track.motion;
    const int T = m.frameCount();
    r.seams.resize(track.seams.size());
    for (size_t s = 0; s < track.seams.size(); ++s) r.seams[s].transition = track.seams[s].transition;
    if (T < 2) return r;
    const std::vector<std::vector<glm::vec3>> p = motion::jointPositions(m);
    for (int t = 1; t < T; ++t) {
        float speed = 0.0f;
        int joint = 0;
        for (int j = 0; j < m.jointCount(); ++j)
            if (const float v = glm::length(p[t][j] - p[t - 1][j]); v > speed) speed = v, joint = j;
        const glm::vec3 d = m.rootPosition(t) - m.rootPosition(t - 1);
        const float step = glm::length(glm::vec2(d.x, d.z));
        bool atSeam = false;
        for (size_t s = 0; s < track.seams.size(); ++s) {
            const Seam& seam = track.seams[s];
            if (t < seam.windowFirst - radius || t > seam.windowFirst + seam.windowFrames + radius) continue;
            atSeam = true;
            SeamMeasure& sm = r.seams[s];
            if (speed > sm.maxJointSpeed) sm.maxJointSpeed = speed, sm.worstJoint = joint, sm.worstFrame = t;
            sm.maxRootStep = std::max(sm.maxRootStep, step);
        }
        if (atSeam) {
            r.maxSeamJointSpeed = std::max(r.maxSeamJointSpeed, speed);
            r.maxSeamRootStep = std::max(r.maxSeamRootStep, step);
        } else {
            r.maxInsideJointSpeed = std::max(r.maxInsideJointSpeed, speed);
            r.maxInsideRootStep = std::max(r.maxInsideRootStep, step);
        }
    }
    return r;
}

std::string SeamReport::summary() const {
    std::string s;
    char line[256];
    for (const SeamMeasure& m : seams) {
        std::snprintf(line, sizeof line, "seam %d: max joint speed %.2f cm/frame (joint %d, frame %d), root step %.2f cm/frame\n",
                      m.transition, m.maxJointSpeed, m.worstJoint, m.worstFrame, m.maxRootStep);
        s += line;
    }
    std::snprintf(line, sizeof line,
                  "seams vs inside: joint speed %.2f / %.2f cm/frame (x%.2f), root step %.2f / %.2f cm/frame (x%.2f)",
                  maxSeamJointSpeed, maxInsideJointSpeed, jointSpeedRatio(), maxSeamRootStep, maxInsideRootStep, rootStepRatio());
    return s + line;
}

}  // namespace momask::timeline
