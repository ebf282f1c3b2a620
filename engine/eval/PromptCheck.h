#pragma once
// Does a generated motion do what its prompt says? A prompt check pairs a prompt with the facts a
// motion obeying it must show, each measured by data::analyseMotion (MotionFacts.h) and compared
// with a plain rule below, so a verdict can be traced to one number.
//
// A check file is a JSON array of {"prompt": TEXT, "seconds": S, "expect": {...}} with any of:
//   "moves"          true | false             MotionFacts::locomotes
//   "direction"      "forward" | "backward" | "left" | "right"
//                    the net displacement's sector (MotionFacts::displacementDirection) is that one or a
//                    diagonal next to it ("forward" accepts forward-left and forward-right)
//   "turn"           "left" | "right" | "none"  MotionFacts::turn (|heading change| >= 30 deg)
//   "min_speed_mps", "max_speed_mps"   ground path length / duration, metres per second
//   "hand_up"        "left" | "right" | "both" | "none"
//                    which hands are above the shoulder (HandFacts::aboveShoulder); "left" also
//                    requires the right one not to be
//   "waves"          "left" | "right" | "both" | "none"   HandFacts::waves, the same way
//   "min_bow_deg"    MotionFacts::peakForwardLeanDegrees at least this
// Unknown keys and values are errors naming the file and the entry ("FILE: entry N: field 'KEY': ...").
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/data/MotionFacts.h"

namespace momask::eval {

enum class Side { None, Left, Right, Both };

struct PromptExpectation {
    std::optional<bool> moves;
    std::optional<data::Direction> direction;   // Forward, Backward, Left or Right
    std::optional<data::Direction> turn;        // Left, Right or None
    std::optional<float> minSpeedMetersPerSecond, maxSpeedMetersPerSecond;
    std::optional<Side> handUp;
    std::optional<Side> waves;
    std::optional<float> minBowDegrees;
};

struct PromptCheck {
    std::string prompt;
    float seconds = 0.0f;
    PromptExpectation expect;
};

// One rule applied to one motion.
struct CriterionResult {
    std::string name;       // the expectation key, e.g. "turn"
    std::string expected;   // e.g. "left"
    std::string measured;   // e.g. "left (+84 deg)"
    bool pass = false;
};

struct CheckVerdict {
    std::vector<CriterionResult> criteria;   // in the order of the keys above
    bool pass() const;                       // every criterion passes
};

// Throws momask::Error naming `source` and the entry for a malformed check file.
std::vector<PromptCheck> parsePromptChecks(const std::string& jsonText, const std::string& source);
std::vector<PromptCheck> readPromptChecks(const std::filesystem::path& path);

CheckVerdict checkMotion(const data::MotionFacts& facts, const PromptExpectation& expect);

// "left", "right", "both", "none".
std::string sideName(Side side);

}  // namespace momask::eval
