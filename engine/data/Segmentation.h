#pragma once
// Cutting long takes into clips at motionless moments (SnapMoGen paper, §3 "Segmentation").
//
//  1. Key-joint speed (keyJointSpeed): per frame, the mean over the root (hips) and every
//     end-effector joint (joints with no children: head, hands, toes) of |p[t+1] - p[t]| * fps,
//     world positions from forward kinematics, in skeleton units per second (cm/s for our data).
//     The last frame repeats the previous value.
//  2. Gaussian smoothing (gaussianSmooth), sigma = SegmentOptions::smoothingSigmaSeconds
//     (0.2 s = 6 frames at 30 fps), kernel truncated at 3 sigma, edges replicated.
//  3. Troughs (findTroughs): strict local minima of the smoothed speed, excluding the first and
//     last frame; a flat-bottomed trough counts once, at the middle of its flat run.
//  4. rho: the paper normalises the trough values within the sequence to rho in [0, 1] and
//     prioritises motionless moments, so the slowest trough gets rho = 1 and the fastest rho = 0:
//         rho_i = (v_max - v_i) / (v_max - v_min)      (rho_i = 1 when all troughs are equally slow)
//     Trough i becomes a cut with probability cutProbabilityScale * rho_i (paper: 0.5 rho_i).
//  5. Duration limits (chooseCuts), min = 4 s, max = 12 s, applied one segment at a time from the
//     start of the take: a trough is a candidate for the segment starting at `start` when the cut
//     leaves both this segment and the rest of the take at least min long and this segment at most
//     max long. Candidates are drawn in time order (one uniform draw each, seeded); the first
//     accepted one is the cut. When none is accepted and the rest of the take is still longer
//     than max, the candidate with the highest rho is forced (the earliest of equals); with no
//     candidate at all, the slowest frame in the allowed window is forced. When none is accepted
//     and the rest fits in max, the rest is the last segment.
//     Only takes longer than max are segmented; every segment then lasts between min and max.
// The same (speed, options, seed) always gives the same cuts.
#include <cstdint>
#include <vector>

#include "engine/motion/Motion.h"

namespace momask::data {

struct SegmentOptions {
    float minSeconds = 4.0f;
    float maxSeconds = 12.0f;
    float smoothingSigmaSeconds = 0.2f;
    float cutProbabilityScale = 0.5f;
};

struct FrameRange {
    int first = 0;   // [first, end), frames
    int end = 0;
    int count() const { return end - first; }
    bool operator==(const FrameRange& other) const { return first == other.first && end == other.end; }
};

struct Trough {
    int frame = 0;
    float speed = 0.0f;   // smoothed speed at `frame`
    float rho = 0.0f;     // in [0, 1]; 1 = the slowest trough of the sequence
};

// [T] speeds, skeleton units per second. Empty for an empty motion, {0} for one frame.
std::vector<float> keyJointSpeed(const motion::Motion& motion);
// Same length as `values`; sigmaFrames <= 0 returns `values` unchanged.
std::vector<float> gaussianSmooth(const std::vector<float>& values, float sigmaFrames);
// In time order, with rho filled in.
std::vector<Trough> findTroughs(const std::vector<float>& smoothedSpeed);
// Cut frames in increasing order (each cut starts a new segment); empty when the sequence is not
// longer than maxSeconds. `smoothedSpeed` has one value per frame at `fps`.
std::vector<int> chooseCuts(const std::vector<float>& smoothedSpeed, float fps, const SegmentOptions& options,
                            uint64_t seed);
// The whole pipeline on a take: the segments covering [0, frameCount) in order.
std::vector<FrameRange> segmentTake(const motion::Motion& motion, const SegmentOptions& options, uint64_t seed);

}  // namespace momask::data
