// Prompt checks: verdicts on scripted motions whose facts are known, and the check file's errors.
#include "engine/eval/PromptCheck.h"

#include <gtest/gtest.h>

#include "ScriptedMotion.h"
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

}  // namespace

TEST(PromptCheck, AWalkWithALeftTurnObeysTurnLeftAndNotTurnRight) {
    MotionScript s;
    s.seconds = 4.5f;
    s.walks = {{0.0f, 4.5f, 120.0f}};
    s.turns = {{2.5f, 3.5f, 90.0f}};
    const data::MotionFacts facts = factsOf(s);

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
