// Prompt checks: verdicts on scripted motions whose facts are known, and the check file's errors.
#include "engine/eval/PromptCheck.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "ScriptedMotion.h"
#include "SteppingMotion.h"
#include "SyntheticMotion.h"
#include "TestData.h"
#include "engine/util/Error.h"

using namespace momask;
using test::MotionScript;

namespace {

data::MotionFacts factsOf(const MotionScript& script) {
    return data::analyseMotion(test::scriptedMotion(test::bandaiLikeCharacter(), script));
}

eval::PromptExpectation expectationOf(const std::string& expectJson) {
    return eval::parsePromptChecks(R"([{"prompt": "p", "seconds": 4, "expect": )" + expectJson + "}]", "checks.json")
        .front()
        .expect;
}

std::string errorOf(const std::string& json) {
    return test::errorOf([&] { eval::parsePromptChecks(json, "checks.json"); });
}

data::MotionFacts factsOf(const test::Gait& gait) {
    return data::analyseMotion(test::steppingMotion(test::bandaiLikeCharacter(), gait));
}

}  // namespace

TEST(PromptCheck, AWalkWithALeftTurnObeysTurnLeftAndNotTurnRight) {
    test::Gait walk;
    walk.seconds = 4.5f;
    walk.speed = 120.0f;
    walk.turnStart = 2.5f;
    walk.turnEnd = 3.5f;
    walk.turnDegrees = 90.0f;
    const data::MotionFacts facts = factsOf(walk);

    const eval::CheckVerdict left =
        eval::checkMotion(facts, expectationOf(R"({"moves": true, "turn": "left", "min_speed_mps": 1.0, "max_speed_mps": 1.5})"));
    ASSERT_EQ(left.criteria.size(), 4u);
    EXPECT_TRUE(left.pass()) << left.criteria[1].measured << " " << left.criteria[2].measured;
    EXPECT_EQ(left.criteria[1].name, "turn");
    EXPECT_NE(left.criteria[1].measured.find("left"), std::string::npos);

    const eval::CheckVerdict right = eval::checkMotion(facts, expectationOf(R"({"turn": "right"})"));
    EXPECT_FALSE(right.pass());
    const eval::CheckVerdict fast = eval::checkMotion(facts, expectationOf(R"({"min_speed_mps": 2.0})"));
    EXPECT_FALSE(fast.pass()) << "1.2 m/s is not 2 m/s";
    EXPECT_FALSE(eval::checkMotion(facts, expectationOf(R"({"moves": false})")).pass());
}

TEST(PromptCheck, DirectionAcceptsTheNeighbouringDiagonals) {
    MotionScript s;
    s.seconds = 3.0f;
    s.walks = {{0.0f, 3.0f, 100.0f, 180.0f}};   // straight back
    const data::MotionFacts back = factsOf(s);
    EXPECT_TRUE(eval::checkMotion(back, expectationOf(R"({"direction": "backward"})")).pass());
    EXPECT_FALSE(eval::checkMotion(back, expectationOf(R"({"direction": "forward"})")).pass());
    EXPECT_FALSE(eval::checkMotion(back, expectationOf(R"({"direction": "left"})")).pass());

    s.walks = {{0.0f, 3.0f, 100.0f, 45.0f}};   // forward-left counts as forward and as left
    const data::MotionFacts diagonal = factsOf(s);
    EXPECT_TRUE(eval::checkMotion(diagonal, expectationOf(R"({"direction": "forward"})")).pass());
    EXPECT_TRUE(eval::checkMotion(diagonal, expectationOf(R"({"direction": "left"})")).pass());
    EXPECT_FALSE(eval::checkMotion(diagonal, expectationOf(R"({"direction": "right"})")).pass());
}

TEST(PromptCheck, TheWavingHandMustBeTheNamedOne) {
    MotionScript s;
    s.seconds = 3.5f;
    s.raises = {{1, 1.0f, 2.5f, 2.0f}};   // right arm up, waving at 2 Hz
    const data::MotionFacts facts = factsOf(s);
    EXPECT_TRUE(eval::checkMotion(facts, expectationOf(R"({"waves": "right", "hand_up": "right", "moves": false})")).pass());
    EXPECT_FALSE(eval::checkMotion(facts, expectationOf(R"({"waves": "left"})")).pass());
    EXPECT_FALSE(eval::checkMotion(facts, expectationOf(R"({"waves": "both"})")).pass());
    EXPECT_FALSE(eval::checkMotion(facts, expectationOf(R"({"hand_up": "none"})")).pass());

    s.raises.push_back({0, 1.0f, 2.5f});   // and the left arm up, still
    const data::MotionFacts both = factsOf(s);
    EXPECT_TRUE(eval::checkMotion(both, expectationOf(R"({"hand_up": "both", "waves": "right"})")).pass());
    EXPECT_FALSE(eval::checkMotion(both, expectationOf(R"({"hand_up": "right"})")).pass()) << "the left is up too";
}

TEST(PromptCheck, ABowIsMeasuredByThePeakLean) {
    MotionScript s;
    s.seconds = 3.0f;
    s.bows = {{0.5f, 2.5f, 60.0f}};   // the spine bends 60 deg; hips to neck leans about 40
    const data::MotionFacts facts = factsOf(s);
    EXPECT_TRUE(eval::checkMotion(facts, expectationOf(R"({"min_bow_deg": 30})")).pass());
    EXPECT_FALSE(eval::checkMotion(facts, expectationOf(R"({"min_bow_deg": 70})")).pass());
}

TEST(PromptCheck, ErrorsNameTheFileTheEntryAndTheField) {
    const std::string ok = R"({"prompt": "a walk", "seconds": 4, "expect": {"moves": true}})";
    EXPECT_EQ(eval::parsePromptChecks("[" + ok + "]", "checks.json").size(), 1u);
    EXPECT_NE(errorOf("[" + ok + R"(, {"prompt": "x", "seconds": 4, "expect": {"turn": "up"}}])").find("checks.json: entry 2: expect: field 'turn'"),
              std::string::npos);
    EXPECT_NE(errorOf(R"([{"prompt": "x", "seconds": 4, "expect": {"speed": 1}}])").find("field 'speed': unknown field"),
              std::string::npos);
    EXPECT_NE(errorOf(R"([{"prompt": "x", "seconds": -1, "expect": {}}])").find("entry 1: field 'seconds'"), std::string::npos);
    EXPECT_NE(errorOf(R"([{"prompt": "x", "expect": {}}])").find("field 'seconds': missing"), std::string::npos);
    EXPECT_NE(errorOf("[]").find("checks.json: expected a non-empty JSON array"), std::string::npos);
    EXPECT_NE(errorOf("[{").find("checks.json: not valid JSON"), std::string::npos);
}

TEST(PromptCheck, AGlideIsNoWalkAndNoStandingStill) {
    MotionScript s;   // 1.2 m/s of root travel with the legs still
    s.seconds = 5.0f;
    s.walks = {{0.0f, 5.0f, 120.0f, 0.0f, false}};
    const data::MotionFacts glide = factsOf(s);
    const eval::CheckVerdict walk = eval::checkMotion(glide, expectationOf(R"({"moves": true, "direction": "forward"})"));
    ASSERT_EQ(walk.criteria.size(), 2u);
    EXPECT_FALSE(walk.criteria[0].pass);
    EXPECT_TRUE(walk.criteria[1].pass);
    const std::string& measured = walk.criteria[0].measured;
    EXPECT_EQ(measured.rfind("no (", 0), 0u) << measured;
    EXPECT_NE(measured.find("0 alternating steps < 3"), std::string::npos) << measured;
    EXPECT_NE(measured.find("foot skate 120 cm/s > 36"), std::string::npos) << measured;
    EXPECT_FALSE(eval::checkMotion(glide, expectationOf(R"({"moves": false})")).pass()) << "a glide is no standing still";
    EXPECT_FALSE(eval::checkMotion(glide, expectationOf(R"({"gait": "walk"})")).pass());

    test::Gait skating;   // steps whose stance feet slide at half the body's speed
    skating.slip = 0.5f;
    const eval::CheckVerdict skate = eval::checkMotion(factsOf(skating), expectationOf(R"({"moves": true})"));
    EXPECT_FALSE(skate.pass());
    EXPECT_NE(skate.criteria[0].measured.find("foot skate 55 cm/s > 33"), std::string::npos) << skate.criteria[0].measured;
    EXPECT_EQ(skate.criteria[0].measured.find("alternating steps <"), std::string::npos) << skate.criteria[0].measured;

    const eval::CheckVerdict planted = eval::checkMotion(factsOf(test::Gait{}), expectationOf(R"({"moves": true})"));
    EXPECT_TRUE(planted.pass()) << planted.criteria[0].measured;
    EXPECT_EQ(planted.criteria[0].expected, "yes");
}

TEST(PromptCheck, GaitTellsARunFromAWalk) {
    test::Gait run;
    run.speed = 280.0f;
    run.cycleSeconds = 0.7f;
    run.stanceFraction = 0.35f;
    run.liftCm = 20.0f;
    const data::MotionFacts running = factsOf(run);
    EXPECT_TRUE(eval::checkMotion(running, expectationOf(R"({"moves": true, "gait": "run", "min_cadence": 150})")).pass());
    const eval::CheckVerdict notWalk = eval::checkMotion(running, expectationOf(R"({"gait": "walk"})"));
    EXPECT_FALSE(notWalk.pass());
    EXPECT_EQ(notWalk.criteria[0].measured.rfind("run (2.7", 0), 0u) << notWalk.criteria[0].measured;

    const data::MotionFacts walking = factsOf(test::Gait{});
    EXPECT_TRUE(eval::checkMotion(walking, expectationOf(R"({"gait": "walk", "max_cadence": 130})")).pass());
    const eval::CheckVerdict slow = eval::checkMotion(walking, expectationOf(R"({"gait": "run"})"));
    EXPECT_FALSE(slow.pass());
    EXPECT_NE(slow.criteria[0].measured.find("1.09 m/s < 1.80"), std::string::npos) << slow.criteria[0].measured;
    const eval::CheckVerdict cadence = eval::checkMotion(walking, expectationOf(R"({"min_cadence": 140})"));
    EXPECT_FALSE(cadence.pass());
    EXPECT_EQ(cadence.criteria[0].measured, "120 steps/min");
    EXPECT_FALSE(eval::checkMotion(walking, expectationOf(R"({"max_cadence": 100})")).pass());

    MotionScript still;   // standing: neither gait
    still.seconds = 3.0f;
    const data::MotionFacts standing = factsOf(still);
    const eval::CheckVerdict none = eval::checkMotion(standing, expectationOf(R"({"gait": "walk"})"));
    EXPECT_FALSE(none.pass());
    EXPECT_EQ(none.criteria[0].measured.rfind("no stepping", 0), 0u) << none.criteria[0].measured;
    EXPECT_TRUE(eval::checkMotion(standing, expectationOf(R"({"moves": false})")).pass());
}

TEST(PromptCheck, CategoriesAndTheNewKeysParse) {
    const auto checks = eval::parsePromptChecks(
        R"([{"prompt": "a", "seconds": 4, "category": "jog/run", "expect": {"gait": "run", "min_cadence": 130, "max_cadence": 200}},
            {"prompt": "b", "seconds": 4, "expect": {"gait": "walk"}}])",
        "checks.json");
    ASSERT_EQ(checks.size(), 2u);
    EXPECT_EQ(checks[0].category, "jog/run");
    EXPECT_EQ(checks[0].expect.gait, eval::Gait::Run);
    EXPECT_EQ(checks[0].expect.minCadence, 130.0f);
    EXPECT_EQ(checks[0].expect.maxCadence, 200.0f);
    EXPECT_EQ(checks[1].category, "");
    EXPECT_EQ(checks[1].expect.gait, eval::Gait::Walk);
    EXPECT_FALSE(checks[1].expect.minCadence);

    EXPECT_NE(errorOf(R"([{"prompt": "x", "seconds": 4, "expect": {"gait": "skip"}}])").find("entry 1: expect: field 'gait': expected walk or run"),
              std::string::npos);
    EXPECT_NE(errorOf(R"([{"prompt": "x", "seconds": 4, "expect": {"gait": true}}])").find("field 'gait': wrong type"), std::string::npos);
    EXPECT_NE(errorOf(R"([{"prompt": "x", "seconds": 4, "expect": {"min_cadence": "fast"}}])").find("field 'min_cadence': wrong type"),
              std::string::npos);
    EXPECT_NE(errorOf(R"([{"prompt": "x", "seconds": 4, "expect": {"min_cadence": 150, "max_cadence": 120}}])")
                  .find("field 'max_cadence': below min_cadence"),
              std::string::npos);
    EXPECT_NE(errorOf(R"([{"prompt": "x", "seconds": 4, "expect": {"min_speed_mps": 2, "max_speed_mps": 1}}])")
                  .find("field 'max_speed_mps': below min_speed_mps"),
              std::string::npos);
    EXPECT_NE(errorOf(R"([{"prompt": "x", "seconds": 4, "category": "", "expect": {}}])").find("entry 1: field 'category': empty"),
              std::string::npos);
    EXPECT_NE(errorOf(R"([{"prompt": "x", "seconds": 4, "category": 3, "expect": {}}])").find("field 'category': wrong type"),
              std::string::npos);
    EXPECT_NE(errorOf(R"([{"prompt": "x", "seconds": 4, "categories": "walk", "expect": {}}])").find("field 'categories': unknown field"),
              std::string::npos);
}

TEST(PromptCheck, CategoryTalliesSumPerCategoryInOrderOfAppearance) {
    eval::CategoryTallies t;
    t.add("walk", 3, 3);
    t.add("wave left", 3, 1);
    t.add("walk", 3, 2);
    t.add("", 3, 0);
    ASSERT_EQ(t.tallies().size(), 3u);
    EXPECT_EQ(t.tallies()[0].category, "walk");
    EXPECT_EQ(t.tallies()[0].prompts, 2);
    EXPECT_EQ(t.tallies()[0].motions, 6);
    EXPECT_EQ(t.tallies()[0].obeyed, 5);
    EXPECT_EQ(t.tallies()[0].promptsFullyObeyed, 1);
    EXPECT_EQ(t.tallies()[2].category, "(none)");
    const std::string table = t.table();
    EXPECT_NE(table.find("| walk | 2 | 5/6 | 83 | 1/2 |"), std::string::npos) << table;
    EXPECT_NE(table.find("| wave left | 1 | 1/3 | 33 | 0/1 |"), std::string::npos) << table;
    EXPECT_NE(table.find("| **all** | 4 | 6/12 | 50 | 1/4 |"), std::string::npos) << table;
}

namespace {

// The prompt with the words left and right swapped (whole words, any case of the first letter).
std::string mirrored(const std::string& text) {
    static const std::regex word(R"(\b([Ll]eft|[Rr]ight)\b)");
    std::string out;
    auto begin = std::sregex_iterator(text.begin(), text.end(), word);
    size_t last = 0;
    for (auto it = begin; it != std::sregex_iterator(); ++it) {
        out += text.substr(last, it->position() - last);
        const std::string w = it->str();
        out += w == "left" ? "right" : w == "right" ? "left" : w == "Left" ? "Right" : "Left";
        last = it->position() + it->length();
    }
    return out + text.substr(last);
}

std::optional<eval::Side> mirroredSide(std::optional<eval::Side> s) {
    if (s == eval::Side::Left) return eval::Side::Right;
    if (s == eval::Side::Right) return eval::Side::Left;
    return s;
}

std::optional<data::Direction> mirroredDirection(std::optional<data::Direction> d) {
    if (d == data::Direction::Left) return data::Direction::Right;
    if (d == data::Direction::Right) return data::Direction::Left;
    return d;
}

int wordCount(const std::string& text) {
    std::istringstream in(text);
    int n = 0;
    for (std::string w; in >> w;) ++n;
    return n;
}

}  // namespace

// The shipped check list: at least 80 prompts over the categories the model must follow, the first 20
// as they were, every left/right prompt with its mirrored twin (same words, expectations mirrored).
TEST(PromptCheck, TheShippedCheckListHasMirroredTwinsForEverySidedPrompt) {
    const auto checks = eval::readPromptChecks(test::assetsDir() / "prompts" / "prompt-checks.json");
    ASSERT_GE(checks.size(), 80u);
    EXPECT_EQ(checks[0].prompt, "someone strolls straight ahead, relaxed");
    EXPECT_EQ(checks[19].prompt, "without moving the feet, someone raises the left hand above the shoulder and holds it there");

    std::map<std::string, const eval::PromptCheck*> byPrompt;
    std::map<std::string, int> perCategory;
    int longPrompts = 0;
    for (const eval::PromptCheck& c : checks) {
        EXPECT_TRUE(byPrompt.emplace(c.prompt, &c).second) << "twice: " << c.prompt;
        EXPECT_FALSE(c.category.empty()) << c.prompt;
        EXPECT_GE(c.seconds, 3.0f) << c.prompt;
        EXPECT_LE(c.seconds, 10.0f) << c.prompt;
        ++perCategory[c.category];
        longPrompts += wordCount(c.prompt) >= 30;
        EXPECT_LE(wordCount(c.prompt), 60) << c.prompt;
    }
    EXPECT_GE(longPrompts, 30);
    for (const char* category : {"walk", "jog/run", "turn left", "turn right", "back up", "raise left", "raise right", "raise both",
                                 "wave left", "wave right", "wave both", "bow", "stand idle", "two-part"})
        EXPECT_GE(perCategory[category], 2) << category;

    int twins = 0;
    for (const eval::PromptCheck& c : checks) {
        const std::string other = mirrored(c.prompt);
        if (other == c.prompt) continue;
        const auto it = byPrompt.find(other);
        ASSERT_NE(it, byPrompt.end()) << "no mirrored twin of \"" << c.prompt << "\": want \"" << other << "\"";
        const eval::PromptCheck& t = *it->second;
        ++twins;
        EXPECT_EQ(t.seconds, c.seconds) << c.prompt;
        EXPECT_EQ(t.category, mirrored(c.category)) << c.prompt;
        EXPECT_EQ(t.expect.moves, c.expect.moves) << c.prompt;
        EXPECT_EQ(t.expect.gait, c.expect.gait) << c.prompt;
        EXPECT_EQ(t.expect.minCadence, c.expect.minCadence) << c.prompt;
        EXPECT_EQ(t.expect.maxCadence, c.expect.maxCadence) << c.prompt;
        EXPECT_EQ(t.expect.minSpeedMetersPerSecond, c.expect.minSpeedMetersPerSecond) << c.prompt;
        EXPECT_EQ(t.expect.maxSpeedMetersPerSecond, c.expect.maxSpeedMetersPerSecond) << c.prompt;
        EXPECT_EQ(t.expect.minBowDegrees, c.expect.minBowDegrees) << c.prompt;
        EXPECT_EQ(t.expect.direction, mirroredDirection(c.expect.direction)) << c.prompt;
        EXPECT_EQ(t.expect.turn, mirroredDirection(c.expect.turn)) << c.prompt;
        EXPECT_EQ(t.expect.handUp, mirroredSide(c.expect.handUp)) << c.prompt;
        EXPECT_EQ(t.expect.waves, mirroredSide(c.expect.waves)) << c.prompt;
    }
    EXPECT_GE(twins, 30);
}

// The held-out list (written fresh on 2026-12-17, never tuned on): it parses, and for every sided
// expectation as many prompts ask for the left as for the right (twins in other words).
TEST(PromptCheck, TheHeldOutListAsksForLeftAsOftenAsRight) {
    const auto checks = eval::readPromptChecks(test::assetsDir() / "prompts" / "held-out-2026-12-17.json");
    ASSERT_EQ(checks.size(), 48u);
    int turns = 0, hands = 0, waves = 0, sided = 0;
    for (const eval::PromptCheck& c : checks) {
        const auto side = [](auto value, auto left, auto right) { return value == left ? 1 : value == right ? -1 : 0; };
        turns += side(c.expect.turn, data::Direction::Left, data::Direction::Right);
        hands += side(c.expect.handUp, eval::Side::Left, eval::Side::Right);
        waves += side(c.expect.waves, eval::Side::Left, eval::Side::Right);
        sided += c.expect.turn == data::Direction::Left || c.expect.handUp == eval::Side::Left || c.expect.waves == eval::Side::Left;
    }
    EXPECT_EQ(turns, 0);
    EXPECT_EQ(hands, 0);
    EXPECT_EQ(waves, 0);
    EXPECT_GE(sided, 10);
}
