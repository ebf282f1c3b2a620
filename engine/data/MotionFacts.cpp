#include "engine/data/MotionFacts.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "engine/motion/ForwardKinematics.h"
#include "engine/util/Error.h"
#include "engine/util/Median.h"

namespace momask::data {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kDegrees = 180.0f / kPi;
constexpr float kReferenceLegCm = 80.0f;

using Track = std::vector<glm::vec3>;   // [T] one joint's world positions
using Frames = std::vector<int>;
struct FrameSpan { int first = 0, last = 0; };   // inclusive

std::string canonicalName(const std::string& name) {
    std::string out = name.substr(name.find(':') == std::string::npos ? 0 : name.find(':') + 1);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

int findJoint(const motion::Skeleton& skeleton, std::initializer_list<const char*> candidates) {
    for (const char* candidate : candidates)
        for (int j = 0; j < skeleton.jointCount(); ++j)
            if (canonicalName(skeleton.joint(j).name) == canonicalName(candidate)) return j;
    return -1;
}

int requireJoint(const motion::Skeleton& skeleton, const char* role, std::initializer_list<const char*> candidates) {
    const int j = findJoint(skeleton, candidates);
    if (j >= 0) return j;
    std::string tried;
    for (const char* c : candidates) tried += (tried.empty() ? "" : ", ") + std::string(c);
    throw Error("analyseMotion: the skeleton has no " + std::string(role) + " joint (tried " + tried + ")");
}

struct BodyJoints {
    int hips = 0, neck = 0, head = 0;
    int shoulder[2]{}, hand[2]{}, upperLeg[2]{}, foot[2]{};   // [0] left, [1] right
    glm::vec3 handAxis[2]{};   // unit direction from the wrist to the fingers, in the hand joint's frame
};

// The hand's own direction: its End Site, else its first child, else the continuation of the forearm
// (its offset from the parent read in its own frame; exact when the wrist is straight).
glm::vec3 handAxis(const motion::Skeleton& s, int hand) {
    const motion::Joint& j = s.joint(hand);
    glm::vec3 axis = j.offset;
    if (j.endSite && glm::length(*j.endSite) > 1e-6f) axis = *j.endSite;
    else if (!s.children(hand).empty()) axis = s.joint(s.children(hand).front()).offset;
    return glm::length(axis) > 1e-6f ? glm::normalize(axis) : glm::vec3(0.0f);
}

BodyJoints resolveJoints(const motion::Skeleton& s) {
    BodyJoints b;
    b.hips = findJoint(s, {"Hips", "Pelvis", "Hip"});
    if (b.hips < 0) b.hips = 0;
    b.head = requireJoint(s, "head", {"Head"});
    b.neck = findJoint(s, {"Neck", "Neck1"});
    if (b.neck < 0) b.neck = b.head;
    b.shoulder[0] = requireJoint(s, "left shoulder", {"UpperArm_L", "LeftArm", "LeftUpperArm", "left_shoulder", "upperarm_l",
                                                      "L_UpperArm", "Shoulder_L", "LeftShoulder"});
    b.shoulder[1] = requireJoint(s, "right shoulder", {"UpperArm_R", "RightArm", "RightUpperArm", "right_shoulder",
                                                       "upperarm_r", "R_UpperArm", "Shoulder_R", "RightShoulder"});
    b.hand[0] = requireJoint(s, "left hand", {"Hand_L", "LeftHand", "left_wrist", "hand_l", "LeftWrist", "left_hand",
                                              "L_Hand", "lhand"});
    b.hand[1] = requireJoint(s, "right hand", {"Hand_R", "RightHand", "right_wrist", "hand_r", "RightWrist",
                                               "right_hand", "R_Hand", "rhand"});
    b.upperLeg[0] = requireJoint(s, "left upper leg", {"UpperLeg_L", "LeftUpLeg", "LeftUpperLeg", "LeftThigh", "left_hip",
                                                       "thigh_l", "L_UpperLeg", "LeftHip", "lfemur"});
    b.upperLeg[1] = requireJoint(s, "right upper leg", {"UpperLeg_R", "RightUpLeg", "RightUpperLeg", "RightThigh",
                                                        "right_hip", "thigh_r", "R_UpperLeg", "RightHip", "rfemur"});
    b.foot[0] = requireJoint(s, "left foot", {"Foot_L", "LeftFoot", "left_ankle", "foot_l", "LeftAnkle", "L_Foot", "lfoot"});
    b.foot[1] = requireJoint(s, "right foot", {"Foot_R", "RightFoot", "right_ankle", "foot_r", "RightAnkle", "R_Foot",
                                               "rfoot"});
    for (int side = 0; side < 2; ++side) b.handAxis[side] = handAxis(s, b.hand[side]);
    return b;
}

// Sum of bone lengths from `top` down to `bottom` (top must be an ancestor of bottom).
float chainLength(const motion::Skeleton& s, int top, int bottom) {
    float length = 0.0f;
    for (int j = bottom; j != top; j = s.parent(j)) {
        if (j < 0) throw Error("analyseMotion: joint '" + s.joint(bottom).name + "' is not below '" + s.joint(top).name + "'");
        length += glm::length(s.joint(j).offset);
    }
    return length;
}

// Centred moving average over `window` frames; near the ends the window shrinks symmetrically
// (the first and last samples are kept), so a straight track keeps its length.
template <typename T>
std::vector<T> movingAverage(const std::vector<T>& x, int window) {
    const int n = static_cast<int>(x.size()), half = std::max(0, window / 2);
    std::vector<T> out(n);
    for (int t = 0; t < n; ++t) {
        const int h = std::min({half, t, n - 1 - t}), a = t - h, b = t + h;
        T sum{};
        for (int i = a; i <= b; ++i) sum += x[i];
        out[t] = sum / static_cast<float>(b - a + 1);
    }
    return out;
}

float meanOf(const std::vector<float>& x, int first, int count) {
    const int a = std::max(0, first), b = std::min(static_cast<int>(x.size()), first + count);
    float sum = 0.0f;
    for (int i = a; i < b; ++i) sum += x[i];
    return b > a ? sum / (b - a) : 0.0f;
}

// Maximal runs of true, runs separated by fewer than `maxGap` false frames merged, runs shorter
// than `minLength` frames dropped.
std::vector<FrameSpan> runs(const std::vector<bool>& on, int maxGap, int minLength) {
    std::vector<FrameSpan> spans;
    for (int t = 0; t < static_cast<int>(on.size()); ++t) {
        if (!on[t]) continue;
        if (!spans.empty() && t - spans.back().last - 1 < maxGap)
            spans.back().last = t;
        else
            spans.push_back({t, t});
    }
    spans.erase(std::remove_if(spans.begin(), spans.end(),
                               [&](const FrameSpan& s) { return s.last - s.first + 1 < minLength; }),
                spans.end());
    return spans;
}

// Reversals of a signal with hysteresis: a reversal is an extreme from which the signal comes
// back by at least `amplitude`. Appends reversal frames and the swing between successive extremes.
void countReversals(const std::vector<float>& x, FrameSpan span, float amplitude, Frames& reversalFrames,
                    std::vector<float>& swings) {
    int direction = 0;   // +1 rising, -1 falling, 0 not yet known
    float lo = x[span.first], hi = x[span.first], extreme = x[span.first], previousExtreme = x[span.first];
    int extremeFrame = span.first;
    for (int t = span.first; t <= span.last; ++t) {
        const float v = x[t];
        if (direction == 0) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            if (v - lo >= amplitude) { direction = +1; previousExtreme = lo; extreme = v; extremeFrame = t; }
            else if (hi - v >= amplitude) { direction = -1; previousExtreme = hi; extreme = v; extremeFrame = t; }
            continue;
        }
        if ((direction > 0 && v > extreme) || (direction < 0 && v < extreme)) {
            extreme = v;
            extremeFrame = t;
        } else if (std::abs(extreme - v) >= amplitude) {
            reversalFrames.push_back(extremeFrame);
            swings.push_back(std::abs(extreme - previousExtreme));
            previousExtreme = extreme;
            extreme = v;
            extremeFrame = t;
            direction = -direction;
        }
    }
}

glm::vec3 horizontal(glm::vec3 v) { return {v.x, 0.0f, v.z}; }

float seconds(int frame, float fps) { return frame / fps; }
TimeSpan timeSpan(FrameSpan s, float fps) { return {seconds(s.first, fps), seconds(s.last, fps)}; }

FrameSpan longest(const std::vector<FrameSpan>& spans) {
    return *std::max_element(spans.begin(), spans.end(), [](const FrameSpan& a, const FrameSpan& b) {
        return a.last - a.first < b.last - b.first;
    });
}

struct Context {
    const MotionFactsConfig& config;
    float fps;
    int frames;
    float scale;                     // body scale
    std::vector<Track> tracks;       // [J][T]
    Track fingertip[2];              // [T] wrist + handLengthCm along the hand's axis, left and right
    std::vector<glm::vec3> left;     // [T] unit horizontal left axis
    std::vector<glm::vec3> forward;  // [T] unit horizontal forward axis
    int framesFor(float secondsValue) const { return std::max(1, static_cast<int>(std::lround(secondsValue * fps))); }
};

// Fills the track facts; returns the smoothed ground speed [T].
std::vector<float> analyseTrajectory(const Context& c, const BodyJoints& b, MotionFacts& f) {
    const MotionFactsConfig& k = c.config;
    Track ground(c.frames);
    for (int t = 0; t < c.frames; ++t) ground[t] = horizontal(c.tracks[b.hips][t]);
    ground = movingAverage(ground, c.framesFor(k.smoothingSeconds));

    std::vector<float> speed(c.frames);
    for (int t = 0; t < c.frames; ++t) {
        const int a = std::max(0, t - 1), z = std::min(c.frames - 1, t + 1);
        speed[t] = glm::length(ground[z] - ground[a]) * c.fps / static_cast<float>(z - a);
    }
    for (int t = 1; t < c.frames; ++t) f.pathLengthCm += glm::length(ground[t] - ground[t - 1]);
    f.meanSpeedCmPerSecond = f.pathLengthCm / f.durationSeconds;
    f.peakSpeedCmPerSecond = *std::max_element(speed.begin(), speed.end());

    const float movingSpeed = k.movingSpeedCmPerSecond * c.scale;
    std::vector<bool> moving(c.frames);
    int movingFrames = 0;
    for (int t = 0; t < c.frames; ++t) movingFrames += (moving[t] = speed[t] >= movingSpeed) ? 1 : 0;
    f.movingSeconds = movingFrames / c.fps;
    f.locomotes = f.pathLengthCm >= k.minLocomotionPathCm * c.scale && f.movingSeconds >= k.minLocomotionSeconds;
    const auto firstMoving = std::find(moving.begin(), moving.end(), true);
    if (firstMoving != moving.end()) {
        const int last = c.frames - 1 - static_cast<int>(std::find(moving.rbegin(), moving.rend(), true) - moving.rbegin());
        f.moving = timeSpan({static_cast<int>(firstMoving - moving.begin()), last}, c.fps);
    }
    const int edge = c.framesFor(k.edgeWindowSeconds);
    f.movingAtStart = meanOf(speed, 0, edge) >= movingSpeed;
    f.movingAtEnd = meanOf(speed, c.frames - edge, edge) >= movingSpeed;

    const glm::vec3 d = ground.back() - ground.front();
    f.netDisplacementCm = glm::length(d);
    glm::vec3 forward0{0.0f};
    for (int t = 0; t < std::min(edge, c.frames); ++t) forward0 += c.forward[t];
    forward0 = glm::normalize(forward0);
    const glm::vec3 left0 = glm::cross(glm::vec3(0, 1, 0), forward0);
    f.displacementAngleDegrees = std::atan2(glm::dot(d, left0), glm::dot(d, forward0)) * kDegrees;
    if (f.netDisplacementCm >= k.minDisplacementCm * c.scale)
        f.displacementDirection = directionFromAngle(f.displacementAngleDegrees);
    auto relativeAngle = [&](const glm::vec3& v) {
        return std::atan2(glm::dot(v, left0), glm::dot(v, forward0)) * kDegrees;
    };
    if (f.locomotes) {
        const int first = static_cast<int>(std::lround(f.moving.start * c.fps));
        const int last = std::min(static_cast<int>(std::lround(f.moving.end * c.fps)), first + c.framesFor(1.0f));
        const glm::vec3 start = ground[last] - ground[first];
        if (glm::length(start) >= 0.5f * k.minDisplacementCm * c.scale) f.startDirection = directionFromAngle(relativeAngle(start));
    }
    return speed;
}

void analyseHeading(const Context& c, MotionFacts& f) {
    const MotionFactsConfig& k = c.config;
    std::vector<float> heading(c.frames);
    for (int t = 0; t < c.frames; ++t) {
        const float h = std::atan2(c.forward[t].x, c.forward[t].z);
        if (t == 0) {
            heading[t] = h;
        } else {
            const float step = std::remainder(h - heading[t - 1], 2.0f * kPi);
            heading[t] = heading[t - 1] + step;
        }
    }
    for (float& h : heading) h *= kDegrees;
    heading = movingAverage(heading, c.framesFor(k.smoothingSeconds));
    const int edge = c.framesFor(k.edgeWindowSeconds);
    const float h0 = meanOf(heading, 0, edge), h1 = meanOf(heading, c.frames - edge, edge);
    f.initialHeadingDegrees = std::remainder(h0, 360.0f);
    f.headingChangeDegrees = h1 - h0;
    if (std::abs(f.headingChangeDegrees) < k.minTurnDegrees) return;
    f.turn = f.headingChangeDegrees > 0 ? Direction::Left : Direction::Right;
    int start = -1, end = c.frames - 1;
    for (int t = 0; t < c.frames; ++t) {
        const float progress = (heading[t] - h0) / f.headingChangeDegrees;
        if (start < 0 && progress >= 0.1f) start = t;
        if (start >= 0 && progress >= 0.9f) { end = t; break; }
    }
    f.turning = timeSpan({std::max(0, start), end}, c.fps);
}

HandFacts analyseHand(const Context& c, const BodyJoints& b, int side) {
    const MotionFactsConfig& k = c.config;
    const Track& hand = c.tracks[b.hand[side]];
    const Track& shoulder = c.tracks[b.shoulder[side]];
    const Track& head = c.tracks[b.head];
    HandFacts h;
    h.peakAboveShoulderCm = -1e30f;
    std::vector<bool> raised(c.frames);
    std::vector<float> lateral(c.frames);
    int aboveShoulderFrames = 0, aboveHeadFrames = 0;
    for (int t = 0; t < c.frames; ++t) {
        const float rise = hand[t].y - shoulder[t].y;
        h.peakAboveShoulderCm = std::max(h.peakAboveShoulderCm, rise);
        raised[t] = rise >= k.raiseLevelCm * c.scale;
        aboveShoulderFrames += rise >= k.aboveShoulderCm * c.scale ? 1 : 0;
        aboveHeadFrames += hand[t].y - head[t].y >= k.aboveHeadCm * c.scale ? 1 : 0;
        lateral[t] = glm::dot(c.fingertip[side][t] - shoulder[t], c.left[t]);
    }
    h.aboveShoulder = aboveShoulderFrames >= c.framesFor(k.minRaiseSeconds);
    h.aboveHead = aboveHeadFrames >= c.framesFor(k.minRaiseSeconds);
    const std::vector<FrameSpan> spans = runs(raised, c.framesFor(k.raiseGapSeconds), c.framesFor(k.minRaiseSeconds));
    if (spans.empty()) return h;
    h.raised = true;
    h.raiseCount = static_cast<int>(spans.size());
    h.raise = timeSpan(longest(spans), c.fps);
    for (const FrameSpan& s : spans) h.raisedSeconds += (s.last - s.first + 1) / c.fps;

    lateral = movingAverage(lateral, c.framesFor(0.1f));
    Frames reversals;
    std::vector<float> swings;
    for (const FrameSpan& s : spans) countReversals(lateral, s, k.waveAmplitudeCm * c.scale, reversals, swings);
    h.waveReversals = static_cast<int>(reversals.size());
    h.waves = h.waveReversals >= k.minWaveReversals;
    h.waveAmplitudeCm = median(swings);
    if (!reversals.empty()) h.wave = timeSpan({reversals.front(), reversals.back()}, c.fps);
    return h;
}

void analysePosture(const Context& c, const BodyJoints& b, float legLength, MotionFacts& f) {
    const MotionFactsConfig& k = c.config;
    std::vector<float> ratio(c.frames), lean(c.frames);
    for (int t = 0; t < c.frames; ++t) {
        const glm::vec3 spine = c.tracks[b.neck][t] - c.tracks[b.hips][t];
        lean[t] = std::atan2(glm::dot(spine, c.forward[t]), spine.y) * kDegrees;
        const float hip = 0.5f * (c.tracks[b.upperLeg[0]][t].y + c.tracks[b.upperLeg[1]][t].y);
        const float ankle = std::min(c.tracks[b.foot[0]][t].y, c.tracks[b.foot[1]][t].y);
        ratio[t] = (hip - ankle) / legLength;
    }
    f.meanForwardLeanDegrees = meanOf(lean, 0, c.frames);
    lean = movingAverage(lean, c.framesFor(0.2f));
    const auto peak = std::max_element(lean.begin(), lean.end());
    f.peakForwardLeanDegrees = *peak;
    f.peakLeanSeconds = seconds(static_cast<int>(peak - lean.begin()), c.fps);
    f.meanHipHeightRatio = meanOf(ratio, 0, c.frames);
    ratio = movingAverage(ratio, c.framesFor(0.2f));
    f.minHipHeightRatio = *std::min_element(ratio.begin(), ratio.end());
    std::vector<bool> low(c.frames);
    for (int t = 0; t < c.frames; ++t) low[t] = ratio[t] < k.crouchRatio;
    const std::vector<FrameSpan> spans = runs(low, 1, c.framesFor(k.minCrouchSeconds));
    if (spans.empty()) return;
    f.crouches = true;
    f.crouch = timeSpan(longest(spans), c.fps);
}

float percentile(std::vector<float> x, float fraction) {
    if (x.empty()) return 0.0f;
    const size_t k = std::min(x.size() - 1, static_cast<size_t>(fraction * static_cast<float>(x.size())));
    std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(k), x.end());
    return x[k];
}

void analyseSteps(const Context& c, const BodyJoints& b, MotionFacts& f) {
    const MotionFactsConfig& k = c.config;
    Frames steps;
    std::vector<float> speed[2];
    for (int side = 0; side < 2; ++side) {
        const Track& foot = c.tracks[b.foot[side]];
        speed[side].resize(c.frames);
        for (int t = 0; t < c.frames; ++t) {
            const int a = std::max(0, t - 1), z = std::min(c.frames - 1, t + 1);
            speed[side][t] = glm::length(horizontal(foot[z] - foot[a])) * c.fps / static_cast<float>(z - a);
        }
        speed[side] = movingAverage(speed[side], c.framesFor(0.1f));
        bool swinging = false;
        for (int t = 0; t < c.frames; ++t) {
            if (!swinging && speed[side][t] > k.footSwingCmPerSecond * c.scale) swinging = true;
            if (swinging && speed[side][t] < k.footPlantCmPerSecond * c.scale) {
                swinging = false;
                steps.push_back(t);
            }
        }
    }
    std::sort(steps.begin(), steps.end());
    f.stepCount = static_cast<int>(steps.size());
    if (f.stepCount >= 3 && steps.back() > steps.front())
        f.cadenceStepsPerMinute = 60.0f * (f.stepCount - 1) * c.fps / static_cast<float>(steps.back() - steps.front());

    // Foot contact, skate and the steps counted by landings.
    std::vector<float> lower(c.frames);
    for (int t = 0; t < c.frames; ++t) lower[t] = std::min(c.tracks[b.foot[0]][t].y, c.tracks[b.foot[1]][t].y);
    const float contactY = percentile(lower, 0.05f) + k.contactHeightCm * c.scale;
    std::vector<bool> contact[2];
    std::vector<std::pair<int, int>> landings;   // (frame, side)
    for (int side = 0; side < 2; ++side) {
        const Track& foot = c.tracks[b.foot[side]];
        contact[side].resize(c.frames);
        std::vector<float> contactSpeeds;
        for (int t = 0; t < c.frames; ++t) {
            if (!(contact[side][t] = foot[t].y <= contactY)) continue;
            // The slower of the one-frame speeds before and after: a landing or lift-off frame is not skate.
            float v = 1e30f;
            if (t > 0) v = std::min(v, glm::length(horizontal(foot[t] - foot[t - 1])));
            if (t + 1 < c.frames) v = std::min(v, glm::length(horizontal(foot[t + 1] - foot[t])));
            contactSpeeds.push_back(v * c.fps);
        }
        f.contactFraction[side] = static_cast<float>(contactSpeeds.size()) / static_cast<float>(c.frames);
        f.footSkateCmPerSecond = std::max(f.footSkateCmPerSecond, median(contactSpeeds));
        int lastContact = -1;   // the last contact frame before the current flight (-1: none yet)
        int liftOff = 0;        // first frame of the current flight
        for (int t = 0; t < c.frames; ++t) {
            if (!contact[side][t]) {
                if (t == 0 || contact[side][t - 1]) liftOff = t;
                continue;
            }
            if (t > 0 && !contact[side][t - 1]) {
                const glm::vec3 from = foot[lastContact >= 0 ? lastContact : 0];
                if (t - liftOff >= c.framesFor(k.minFlightSeconds) &&
                    glm::length(horizontal(foot[t] - from)) >= k.minStepLengthCm * c.scale)
                    landings.emplace_back(t, side);
            }
            lastContact = t;
        }
    }
    std::sort(landings.begin(), landings.end());
    f.contactStepCount = static_cast<int>(landings.size());
    for (size_t i = 0; i < landings.size(); ++i) f.alternatingContactSteps += i == 0 || landings[i].second != landings[i - 1].second;
    if (f.contactStepCount >= 3 && landings.back().first > landings.front().first)
        f.contactCadenceStepsPerMinute = 60.0f * (f.contactStepCount - 1) * c.fps /
                                         static_cast<float>(landings.back().first - landings.front().first);
    int movingFrames = 0, flightFrames = 0;
    const int first = static_cast<int>(std::lround(f.moving.start * c.fps)), last = static_cast<int>(std::lround(f.moving.end * c.fps));
    if (f.movingSeconds > 0.0f)
        for (int t = first; t <= std::min(last, c.frames - 1); ++t) {
            ++movingFrames;
            flightFrames += !contact[0][t] && !contact[1][t];
        }
    f.flightFraction = movingFrames > 0 ? static_cast<float>(flightFrames) / static_cast<float>(movingFrames) : 0.0f;

    f.footSkateLimitCmPerSecond = std::max(k.maxFootSkateCmPerSecond * c.scale, k.maxFootSkateSpeedRatio * f.meanSpeedCmPerSecond);
    f.stepping = f.locomotes && f.alternatingContactSteps >= k.minSteps &&
                 f.contactCadenceStepsPerMinute >= k.minCadenceStepsPerMinute &&
                 f.contactCadenceStepsPerMinute <= k.maxCadenceStepsPerMinute &&
                 f.footSkateCmPerSecond <= f.footSkateLimitCmPerSecond;
    f.running = f.stepping && f.meanSpeedCmPerSecond >= k.runSpeedCmPerSecond * c.scale &&
                f.contactCadenceStepsPerMinute >= k.runCadenceStepsPerMinute && f.flightFraction >= k.minRunFlightFraction;
}

}  // namespace

std::string directionName(Direction direction) {
    switch (direction) {
        case Direction::Forward: return "forward";
        case Direction::ForwardLeft: return "forward-left";
        case Direction::Left: return "left";
        case Direction::BackwardLeft: return "backward-left";
        case Direction::Backward: return "backward";
        case Direction::BackwardRight: return "backward-right";
        case Direction::Right: return "right";
        case Direction::ForwardRight: return "forward-right";
        case Direction::None: break;
    }
    return "none";
}

Direction directionFromAngle(float angleDegrees) {
    static const Direction sectors[8] = {Direction::Forward,  Direction::ForwardLeft,   Direction::Left,
                                         Direction::BackwardLeft, Direction::Backward, Direction::BackwardRight,
                                         Direction::Right,    Direction::ForwardRight};
    const float a = std::remainder(angleDegrees, 360.0f);   // (-180, 180]
    const int sector = static_cast<int>(std::lround(a / 45.0f));
    return sectors[(sector + 8) % 8];
}

MotionFacts analyseMotion(const motion::Motion& motion, const MotionFactsConfig& config) {
    if (motion.frameCount() < 2) throw Error("analyseMotion: the motion needs at least 2 frames, it has " +
                                             std::to_string(motion.frameCount()));
    if (!(motion.fps() > 0.0f)) throw Error("analyseMotion: fps must be positive, got " + std::to_string(motion.fps()));
    const motion::Skeleton& skeleton = motion.skeleton();
    const BodyJoints b = resolveJoints(skeleton);
    const float legLength = 0.5f * (chainLength(skeleton, b.upperLeg[0], b.foot[0]) +
                                    chainLength(skeleton, b.upperLeg[1], b.foot[1]));
    if (!(legLength > 0.0f)) throw Error("analyseMotion: the legs of the skeleton have zero length");

    Context c{config, motion.fps(), motion.frameCount(), legLength / kReferenceLegCm, {}, {}, {}, {}};
    c.tracks.assign(skeleton.jointCount(), Track(c.frames));
    for (Track& tip : c.fingertip) tip.resize(c.frames);
    for (int t = 0; t < c.frames; ++t) {
        const motion::GlobalPose pose = motion::forwardKinematics(motion, t);
        for (int j = 0; j < skeleton.jointCount(); ++j) c.tracks[j][t] = pose.positions[j];
        for (int side = 0; side < 2; ++side)
            c.fingertip[side][t] = pose.positions[b.hand[side]] + pose.orientations[b.hand[side]] * b.handAxis[side] *
                                                                      (config.handLengthCm * c.scale);
    }
    c.left.resize(c.frames);
    c.forward.resize(c.frames);
    for (int t = 0; t < c.frames; ++t) {
        const glm::vec3 across = horizontal(c.tracks[b.upperLeg[0]][t] - c.tracks[b.upperLeg[1]][t] +
                                            c.tracks[b.shoulder[0]][t] - c.tracks[b.shoulder[1]][t]);
        const float length = glm::length(across);
        c.left[t] = length > 1e-6f ? across / length : (t > 0 ? c.left[t - 1] : glm::vec3(1, 0, 0));
        c.forward[t] = glm::cross(c.left[t], glm::vec3(0, 1, 0));
    }

    MotionFacts f;
    f.durationSeconds = motion.durationSeconds();
    f.bodyScale = c.scale;
    const std::vector<float> speed = analyseTrajectory(c, b, f);
    analyseHeading(c, f);
    if (f.turn != Direction::None) {
        const int first = static_cast<int>(std::lround(f.turning.start * c.fps));
        const int last = static_cast<int>(std::lround(f.turning.end * c.fps));
        f.turnsWhileMoving = meanOf(speed, first, last - first + 1) >= config.movingSpeedCmPerSecond * c.scale;
    }
    f.leftHand = analyseHand(c, b, 0);
    f.rightHand = analyseHand(c, b, 1);
    analysePosture(c, b, legLength, f);
    analyseSteps(c, b, f);
    return f;
}

}  // namespace momask::data
