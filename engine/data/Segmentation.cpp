#include "engine/data/Segmentation.h"

#include <algorithm>
#include <cmath>

#include "engine/data/StableHash.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/util/Error.h"

namespace momask::data {

std::vector<float> keyJointSpeed(const motion::Motion& motion) {
    const int frames = motion.frameCount();
    if (frames == 0) return {};
    if (frames == 1) return {0.0f};
    const motion::Skeleton& skeleton = motion.skeleton();
    std::vector<int> keyJoints{0};
    for (int j = 1; j < skeleton.jointCount(); ++j)
        if (skeleton.children(j).empty()) keyJoints.push_back(j);

    const auto positions = motion::jointPositions(motion);
    std::vector<float> speed(frames);
    for (int t = 0; t + 1 < frames; ++t) {
        float sum = 0.0f;
        for (int j : keyJoints) sum += glm::length(positions[t + 1][j] - positions[t][j]);
        speed[t] = sum / static_cast<float>(keyJoints.size()) * motion.fps();
    }
    speed[frames - 1] = speed[frames - 2];
    return speed;
}

std::vector<float> gaussianSmooth(const std::vector<float>& values, float sigmaFrames) {
    if (!(sigmaFrames > 0.0f) || values.empty()) return values;
    const int radius = static_cast<int>(std::ceil(3.0f * sigmaFrames));
    std::vector<float> kernel(2 * radius + 1);
    float total = 0.0f;
    for (int k = -radius; k <= radius; ++k) {
        kernel[k + radius] = std::exp(-0.5f * static_cast<float>(k * k) / (sigmaFrames * sigmaFrames));
        total += kernel[k + radius];
    }
    const int n = static_cast<int>(values.size());
    std::vector<float> out(n);
    for (int t = 0; t < n; ++t) {
        float sum = 0.0f;
        for (int k = -radius; k <= radius; ++k) sum += kernel[k + radius] * values[std::clamp(t + k, 0, n - 1)];
        out[t] = sum / total;
    }
    return out;
}

std::vector<Trough> findTroughs(const std::vector<float>& s) {
    std::vector<Trough> troughs;
    const int n = static_cast<int>(s.size());
    for (int t = 1; t + 1 < n; ++t) {
        if (!(s[t] < s[t - 1])) continue;
        int last = t;   // end of the flat run starting at t
        while (last + 1 < n && s[last + 1] == s[t]) ++last;
        if (last + 1 < n && s[last + 1] > s[t]) troughs.push_back({(t + last) / 2, s[t], 0.0f});
        t = last;
    }
    if (troughs.empty()) return troughs;
    const auto [lo, hi] = std::minmax_element(troughs.begin(), troughs.end(),
                                              [](const Trough& a, const Trough& b) { return a.speed < b.speed; });
    const float vMin = lo->speed, vMax = hi->speed;
    for (Trough& trough : troughs)
        trough.rho = vMax - vMin > 1e-6f * std::max(1.0f, std::abs(vMax)) ? (vMax - trough.speed) / (vMax - vMin) : 1.0f;
    return troughs;
}

namespace {

int secondsToFrames(float seconds, float fps) { return static_cast<int>(std::lround(seconds * fps)); }

}  // namespace

std::vector<int> chooseCuts(const std::vector<float>& smoothedSpeed, float fps, const SegmentOptions& options,
                            uint64_t seed) {
    const int minFrames = secondsToFrames(options.minSeconds, fps);
    const int maxFrames = secondsToFrames(options.maxSeconds, fps);
    if (minFrames < 1 || 2 * minFrames > maxFrames)
        throw Error("segmentation: need 0 < minSeconds and 2 * minSeconds <= maxSeconds (got " +
                    std::to_string(options.minSeconds) + " s and " + std::to_string(options.maxSeconds) + " s)");
    const int frames = static_cast<int>(smoothedSpeed.size());
    std::vector<int> cuts;
    if (frames <= maxFrames) return cuts;

    const std::vector<Trough> troughs = findTroughs(smoothedSpeed);
    SplitMix64 random(seed);
    size_t next = 0;   // first trough not yet behind the current segment start
    int start = 0;
    while (frames - start > 2 * minFrames - 1) {
        const int windowFirst = start + minFrames;
        const int windowLast = std::min(start + maxFrames, frames - minFrames);
        while (next < troughs.size() && troughs[next].frame < windowFirst) ++next;
        int chosen = -1, best = -1;
        for (size_t i = next; i < troughs.size() && troughs[i].frame <= windowLast; ++i) {
            if (random.uniform() < options.cutProbabilityScale * troughs[i].rho) {
                chosen = troughs[i].frame;
                break;
            }
            if (best < 0 || troughs[i].rho > troughs[best].rho) best = static_cast<int>(i);
        }
        if (chosen < 0) {
            if (frames - start <= maxFrames) break;
            if (best >= 0) {
                // The scan stopped at no acceptance, so it saw every candidate in the window.
                chosen = troughs[best].frame;
            } else {
                chosen = windowFirst;
                for (int t = windowFirst + 1; t <= windowLast; ++t)
                    if (smoothedSpeed[t] < smoothedSpeed[chosen]) chosen = t;
            }
        }
        cuts.push_back(chosen);
        start = chosen;
    }
    return cuts;
}

std::vector<FrameRange> segmentTake(const motion::Motion& motion, const SegmentOptions& options, uint64_t seed) {
    if (motion.frameCount() <= secondsToFrames(options.maxSeconds, motion.fps())) return {{0, motion.frameCount()}};
    const std::vector<float> speed =
        gaussianSmooth(keyJointSpeed(motion), options.smoothingSigmaSeconds * motion.fps());
    std::vector<FrameRange> segments;
    int first = 0;
    for (int cut : chooseCuts(speed, motion.fps(), options, seed)) {
        segments.push_back({first, cut});
        first = cut;
    }
    segments.push_back({first, motion.frameCount()});
    return segments;
}

}  // namespace momask::data
