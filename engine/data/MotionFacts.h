#pragma once
// Measurable facts about a motion, computed by forward kinematics. Used to draft captions that
// claim only what a clip does, and by the evaluation that checks that a generated motion follows
// its prompt, so every fact is a plain number or a thresholded decision with the threshold below.
//
// Conventions: world Y up; a character in the model skeleton faces +Z with its left at +X.
// Positions are in the skeleton's units; the thresholds in centimetres are for a human of the
// Bandai Namco size (thigh + shin = 80 cm) and are scaled by the skeleton's leg length, so a
// skeleton in metres or a child-sized one gets proportional thresholds. Times are seconds from
// the first frame (frame t is at t / fps). Angles are degrees.
//
// Body frame: the character's left axis at a frame is the horizontal direction from the right to
// the left hip joint plus the right-to-left shoulder joint; forward = left x up (horizontal).
// Heading = atan2(forward.x, forward.z): 0 facing +Z, +90 facing +X. A positive heading change
// is a turn to the left, i.e. counterclockwise seen from above.
//
// Joints are found by name (case-insensitive, any "prefix:" dropped), first match wins:
//   hips       Hips, Pelvis, Hip (else the root joint)
//   head       Head;  neck: Neck, Neck1 (else head)
//   shoulder   UpperArm_L, LeftArm, LeftUpperArm, left_shoulder, upperarm_l, L_UpperArm, Shoulder_L, LeftShoulder
//   hand       Hand_L, LeftHand, left_wrist, hand_l, LeftWrist, left_hand, L_Hand, lhand
//   upper leg  UpperLeg_L, LeftUpLeg, LeftUpperLeg, LeftThigh, left_hip, thigh_l, L_UpperLeg, LeftHip, lfemur
//   foot       Foot_L, LeftFoot, left_ankle, foot_l, LeftAnkle, L_Foot, lfoot
// (and the same with R / Right / right / r). A missing joint is a momask::Error naming it.
//
// Waving is measured at the fingertips, so that a wave of the wrist alone counts (the Bandai
// skeleton ends at the wrist): fingertips = wrist + handLengthCm along the hand's axis, which is the
// hand joint's End Site direction, else its first child's offset, else its own offset read in its
// own frame (the forearm continued).
#include <string>

#include "engine/motion/Motion.h"

namespace momask::data {

// Thresholds of the decisions below (centimetres before body scaling, seconds, degrees).
struct MotionFactsConfig {
    float smoothingSeconds = 0.5f;          // centred moving average of the root ground track and the heading
    float movingSpeedCmPerSecond = 25.0f;   // smoothed root ground speed at or above this = moving
    float minLocomotionPathCm = 40.0f;      // locomotes: path length at least this ...
    float minLocomotionSeconds = 0.4f;      // ... and moving for at least this long
    float minDisplacementCm = 30.0f;        // a net displacement shorter than this has no direction
    float edgeWindowSeconds = 0.3f;         // "at the start" / "at the end" windows; heading averaged over them
    float minTurnDegrees = 30.0f;           // |heading change| at least this = a turn
    float raiseLevelCm = -10.0f;            // hand raised: wrist at least this high relative to its shoulder
                                            // joint (about shoulder height; a hanging arm is near -45)
    float aboveShoulderCm = 5.0f;           // hand above the shoulder: wrist this far above the shoulder joint
    float aboveHeadCm = 15.0f;              // hand above the head: wrist this far above the head joint
    float minRaiseSeconds = 0.5f;           // raised intervals shorter than this (arm swings) are ignored ...
    float raiseGapSeconds = 0.2f;           // ... after merging raised intervals separated by less than this
    float handLengthCm = 18.0f;             // wrist to fingertips, along the hand's axis (see below)
    float waveAmplitudeCm = 6.0f;           // a wave reversal needs the fingertips to swing back at least this far
    int minWaveReversals = 3;               // waving = at least this many reversals while raised
    float crouchRatio = 0.8f;               // crouching: hip height / leg length below this ...
    float minCrouchSeconds = 0.3f;          // ... for at least this long
    float footSwingCmPerSecond = 60.0f;     // a foot swings above this ground speed ...
    float footPlantCmPerSecond = 25.0f;     // ... and is planted again below this: one step
    // Stepping (a person's judgement of walking or running, not the root's travel alone):
    float contactHeightCm = 3.0f;           // a foot is in contact while its ankle is at most this above the floor
                                            // (floor = 5th percentile over frames of the lower ankle's height)
    float minFlightSeconds = 0.1f;          // a contact step: a foot lands after at least this long off the floor ...
    float minStepLengthCm = 15.0f;          // ... having moved at least this far (horizontally) since it lifted off
    int minSteps = 3;                       // stepping: at least this many alternating contact steps ...
    float minCadenceStepsPerMinute = 60.0f; // ... at a cadence in [min, max] (human walks ~90-130, runs ~150-200) ...
    float maxCadenceStepsPerMinute = 240.0f;
    float maxFootSkateCmPerSecond = 25.0f;  // ... and foot skate at most this or ...
    float maxFootSkateSpeedRatio = 0.3f;    // ... this share of the mean ground speed, whichever is larger. A glide
                                            // skates at the body's speed (ratio ~1). Bandai takes: walks <= 19 cm/s
                                            // and ratio <= 0.19, runs ratio <= 0.21 (at 30 fps a sprint's 2-3 frame
                                            // stance reads as some skate); the limits leave a quarter above those
    float runSpeedCmPerSecond = 180.0f;     // running: stepping, mean speed at least this ...
    float runCadenceStepsPerMinute = 120.0f;// ... contact cadence at least this ...
    float minRunFlightFraction = 0.05f;     // ... and flightFraction at least this (a brisk walk has no flight; Bandai
                                            // runs at >= 1.8 m/s have >= 0.08)
};

// Eight sectors of a direction relative to the initial facing, 45 degrees wide, centred on
// 0 (Forward), +45 (ForwardLeft), +90 (Left), ... ; None = no measurable displacement.
enum class Direction { None, Forward, ForwardLeft, Left, BackwardLeft, Backward, BackwardRight, Right, ForwardRight };
// "forward", "forward-left", ..., "none".
std::string directionName(Direction direction);
// The sector of `angleDegrees` (0 = forward, +90 = left).
Direction directionFromAngle(float angleDegrees);

struct TimeSpan {
    float start = 0.0f;   // seconds
    float end = 0.0f;     // seconds, >= start
    float seconds() const { return end - start; }
};

struct HandFacts {
    bool raised = false;                 // at shoulder height (raiseLevelCm) in some interval >= minRaiseSeconds
    TimeSpan raise;                      // the longest raised interval (zero when not raised)
    float raisedSeconds = 0.0f;          // total time in raised intervals
    int raiseCount = 0;                  // number of raised intervals
    bool aboveShoulder = false;          // above the shoulder (aboveShoulderCm) for at least minRaiseSeconds in total
    bool aboveHead = false;              // above the head (aboveHeadCm) for at least minRaiseSeconds in total
    float peakAboveShoulderCm = 0.0f;    // max over frames of wrist height minus shoulder height (may be < 0)
    bool waves = false;                  // at least minWaveReversals reversals while raised
    int waveReversals = 0;               // direction reversals of the fingertips' lateral offset, while raised
    float waveAmplitudeCm = 0.0f;        // median swing between successive reversals (0 without reversals)
    TimeSpan wave;                       // first to last reversal (zero when no reversal)
};

struct MotionFacts {
    float durationSeconds = 0.0f;        // frames / fps
    float bodyScale = 1.0f;              // leg length / 80 cm: multiplies every centimetre threshold

    // Root (hips) track on the ground plane, smoothed over smoothingSeconds.
    float netDisplacementCm = 0.0f;      // |end - start|
    float displacementAngleDegrees = 0;  // relative to the initial facing: 0 forward, +90 left, -90 right, 180 back
    Direction displacementDirection = Direction::None;   // None when netDisplacementCm < minDisplacementCm
    Direction startDirection = Direction::None;   // the track over the first second of moving, relative to the
                                                  // initial facing; None without locomotion or when that part
                                                  // is shorter than minDisplacementCm / 2
    float pathLengthCm = 0.0f;           // length of the smoothed track
    float meanSpeedCmPerSecond = 0.0f;   // path length / duration
    float peakSpeedCmPerSecond = 0.0f;   // max smoothed ground speed
    float meanSpeedMetersPerSecond() const { return meanSpeedCmPerSecond / 100.0f; }
    float peakSpeedMetersPerSecond() const { return peakSpeedCmPerSecond / 100.0f; }
    float movingSeconds = 0.0f;          // time with speed >= movingSpeedCmPerSecond
    bool locomotes = false;              // path >= minLocomotionPathCm and movingSeconds >= minLocomotionSeconds
    bool movingAtStart = false;          // mean speed over the first edgeWindowSeconds is a moving speed
    bool movingAtEnd = false;            // the same over the last edgeWindowSeconds
    TimeSpan moving;                     // first to last moving frame (zero when never moving)

    // Facing.
    float initialHeadingDegrees = 0.0f;  // world heading averaged over the first edgeWindowSeconds
    float headingChangeDegrees = 0.0f;   // unwrapped, last window minus first window; + = turned left
    Direction turn = Direction::None;    // Left, Right or None (|change| < minTurnDegrees)
    TimeSpan turning;                    // when the heading passes 10% and 90% of its change (zero without a turn)
    bool turnsWhileMoving = false;       // mean ground speed over `turning` is a moving speed

    HandFacts leftHand, rightHand;

    // Posture.
    float meanForwardLeanDegrees = 0.0f; // tilt of hips->neck from vertical toward the facing, + = forward
    float peakForwardLeanDegrees = 0.0f; // the largest lean, after 0.2 s smoothing (a bow)
    float peakLeanSeconds = 0.0f;        // when it happens
    float meanHipHeightRatio = 0.0f;     // (hip joints height above the lower ankle) / leg length; ~0.95 standing
    float minHipHeightRatio = 0.0f;      // the lowest value, after 0.2 s smoothing
    bool crouches = false;               // ratio below crouchRatio for at least minCrouchSeconds
    TimeSpan crouch;                     // the longest such interval

    // Stepping: a step = one foot going from swinging to planted (ground speeds, thresholds above).
    int stepCount = 0;
    float cadenceStepsPerMinute = 0.0f;  // (steps - 1) / (last step - first step) * 60; 0 with fewer than 3 steps
    // Foot contact: a foot is in contact while its ankle is within contactHeightCm of the floor. The steps above
    // lose the short stances of a sprint; these count landings instead.
    float contactFraction[2] = {0, 0};   // [0] left, [1] right: share of frames in contact
    int contactStepCount = 0;            // landings: a foot enters contact after >= minFlightSeconds off the floor,
                                         // >= minStepLengthCm from where it lifted off (stamping in place is no step)
    int alternatingContactSteps = 0;     // landings (in time order) by the other foot than the landing before; the
                                         // first counts
    float contactCadenceStepsPerMinute = 0.0f;   // (landings - 1) / (last - first landing) * 60; 0 with fewer than 3
    float footSkateCmPerSecond = 0.0f;   // per foot the median over its contact frames of its horizontal speed (the
                                         // slower of the one-frame speeds before and after the frame, so landing and
                                         // lift-off frames do not count), the larger of the two feet; 0 for a foot
                                         // never in contact. A planted foot is near 0; a glide's feet move at the
                                         // body's speed
    float flightFraction = 0.0f;         // share of the moving frames with neither foot in contact
    // Decisions:
    bool stepping = false;               // locomotes, alternatingContactSteps >= minSteps, contact cadence within
                                         // [minCadence, maxCadence] and footSkateCmPerSecond <= footSkateLimitCmPerSecond
    float footSkateLimitCmPerSecond = 0.0f;   // max(maxFootSkateCmPerSecond * bodyScale,
                                              //     maxFootSkateSpeedRatio * meanSpeedCmPerSecond)
    bool running = false;                // stepping, meanSpeedCmPerSecond >= runSpeedCmPerSecond, contact cadence
                                         // >= runCadenceStepsPerMinute and flightFraction >= minRunFlightFraction
};

// Throws momask::Error for a motion with fewer than 2 frames or fps <= 0, or without the joints above.
MotionFacts analyseMotion(const motion::Motion& motion, const MotionFactsConfig& config = {});

}  // namespace momask::data
