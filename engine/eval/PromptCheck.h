#pragma once
// Does a generated motion do what its prompt says? A prompt check pairs a prompt with the facts a
// motion obeying it must show, each measured by data::analyseMotion (MotionFacts.h) and compared
// with a plain rule below, so a verdict can be traced to one number.
//
// A check file is a JSON array of {"prompt": TEXT, "seconds": S, "category": NAME (optional), "expect": {...}}
// ("category" groups checks in the summary, e.g. "walk", "turn left"), with any of these expectations:
//   "moves"          true    the motion walks or runs as a person would judge it: MotionFacts::stepping, i.e.
//                            locomotes (root path >= 40 cm, moving >= 0.4 s) AND >= 3 alternating steps AND a
//                            contact cadence in [60, 240] steps/min AND foot skate (median ankle speed while in
//                            contact, the worse foot) <= max(25 cm/s, 0.3 x mean speed); a stepless glide fails
//                    false   stands in place: not MotionFacts::locomotes (any root travel fails, steps or not)
//   "gait"           "walk" | "run"
//                    run:  MotionFacts::running = stepping AND mean speed >= 1.8 m/s AND contact cadence >= 120
//                          steps/min AND both feet off the floor in >= 5 % of the moving frames (flight)
//                    walk: stepping AND not running (a brisk 2 m/s walk without flight is a walk)
//   "min_cadence", "max_cadence"   MotionFacts::contactCadenceStepsPerMinute (landings) within the bound, steps
//                    per minute (a walk ~90-130, a jog or run ~140-200)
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
// (The numbers are MotionFactsConfig's defaults, the centimetres for a Bandai-sized body, scaled by
// MotionFacts::bodyScale; "moves" and "gait" use the config the facts were measured with.)
// Unknown keys and values are errors naming the file and the entry ("FILE: entry N: field 'KEY': ...").
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/data/MotionFacts.h"

namespace momask::eval {

enum class Side { None, Left, Right, Both };

enum class Gait { Walk, Run };

struct PromptExpectation {
    std::optional<bool> moves;
    std::optional<Gait> gait;
    std::optional<float> minCadence, maxCadence;   // steps per minute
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
    std::string category;   // empty when the entry has none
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

// `config` must be the one the facts were measured with (its stepping thresholds are quoted in the verdicts).
CheckVerdict checkMotion(const data::MotionFacts& facts, const PromptExpectation& expect,
                         const data::MotionFactsConfig& config = {});

// Obeyed motions per category, in order of first appearance ("(none)" for checks without one).
struct CategoryTally {
    std::string category;
    int prompts = 0;
    int motions = 0;
    int obeyed = 0;              // motions that obey
    int promptsFullyObeyed = 0;  // prompts whose every motion obeys
};
class CategoryTallies {
public:
    void add(const std::string& category, int motions, int obeyed);
    const std::vector<CategoryTally>& tallies() const { return tallies_; }
    std::string table() const;   // a Markdown table: category | prompts | motions obey | % | prompts fully obeyed
private:
    std::vector<CategoryTally> tallies_;
};

// "left", "right", "both", "none".
std::string sideName(Side side);
// "walk", "run".
std::string gaitName(Gait gait);

}  // namespace momask::eval
