// Captions of scripted motions whose facts are known: the right words, never the wrong ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "ScriptedMotion.h"
#include "SyntheticMotion.h"
#include "TestData.h"
#include "engine/data/CaptionDrafter.h"
#include "engine/data/CaptionText.h"
#include "engine/data/MotionFacts.h"
#include "engine/motion/Bvh.h"

using namespace momask;
using data::ClipLabels;
using test::MotionScript;

namespace {

constexpr int kVariants = 6;

std::vector<std::string> captionsOf(const MotionScript& script, const ClipLabels& labels, uint64_t seed = 7) {
    return data::draftCaptions(test::scriptedMotion(test::bandaiLikeCharacter(), script), labels, kVariants, seed);
}

MotionScript walkThenTurn(float degrees) {
    MotionScript s;
    s.seconds = 4.5f;
    s.walks = {{0.0f, 4.5f}};
    s.turns = {{2.5f, 3.5f, degrees}};
    return s;
}

MotionScript raiseAndWave(int side) {
    MotionScript s;
    s.seconds = 3.5f;
    s.raises = {{side, 1.0f, 2.5f, 2.0f}};
    return s;
}

MotionScript standStill() {
    MotionScript s;
    s.seconds = 3.0f;
    return s;
}

bool anyContains(const std::vector<std::string>& captions, const std::string& word) {
    for (const std::string& c : captions)
        if (data::containsWord(c, word)) return true;
    return false;
}

// Every caption has 30..60 words and none of `forbidden` (whole words).
void expectWellFormed(const std::vector<std::string>& captions, std::initializer_list<const char*> forbidden = {}) {
    ASSERT_EQ(captions.size(), static_cast<size_t>(kVariants));
    for (const std::string& c : captions) {
        const int words = data::wordCount(c);
        EXPECT_GE(words, 30) << c;
        EXPECT_LE(words, 60) << c;
        EXPECT_EQ(c.find("  "), std::string::npos) << c;
        EXPECT_EQ(c.find(" ,"), std::string::npos) << c;
        EXPECT_EQ(c.find(".."), std::string::npos) << c;
        EXPECT_TRUE(std::isupper(static_cast<unsigned char>(c.front()))) << c;
        EXPECT_EQ(c.back(), '.') << c;
        std::istringstream tokens(c);
        std::string previous;
        for (std::string w; tokens >> w; previous = w) EXPECT_NE(w, previous) << "a doubled word in: " << c;
        for (const char* word : forbidden) EXPECT_FALSE(data::containsWord(c, word)) << "'" << word << "' in: " << c;
    }
}

// The verbs the drafter turns and raises with (several wordings per fact).
bool saysTurn(const std::string& c) {
    for (const char* verb : {"turns", "turn", "spins", "veers", "curves", "bears", "wheels", "drifts"})
        if (data::containsWord(c, verb)) return true;
    return data::containsPhrase(c, "changes direction") || data::containsPhrase(c, "swings around") ||
           data::containsPhrase(c, "heads off");
}

bool saysRaise(const std::string& c) {
    for (const char* verb : {"raises", "lifts"})
        if (data::containsWord(c, verb)) return true;
    return data::containsWord(c, "up") && (data::containsWord(c, "puts") || data::containsWord(c, "brings"));
}

}  // namespace

TEST(CaptionDrafter, WalkThenTurnLeftSaysLeftTurnAndNothingAboutHands) {
    const auto captions = captionsOf(walkThenTurn(90.0f), {"walk-turn-left", "elderly"});
    expectWellFormed(captions, {"right", "raises", "waves", "runs", "backward", "stands"});
    for (const std::string& c : captions) {
        EXPECT_TRUE(data::containsWord(c, "left") || data::containsWord(c, "counterclockwise")) << c;
        EXPECT_TRUE(saysTurn(c)) << c;
        EXPECT_TRUE(data::containsWord(c, "elderly") || data::containsWord(c, "old") || data::containsWord(c, "senior")) << c;
    }
    EXPECT_TRUE(anyContains(captions, "ninety"));
}

TEST(CaptionDrafter, CoreCaptionsSayTheEventsAloneInFewWords) {
    const motion::Motion m = test::scriptedMotion(test::bandaiLikeCharacter(), walkThenTurn(-90.0f));
    const auto captions = data::draftCaptions(m, {"walk-turn-right", "normal"}, 2, 7, 4);
    ASSERT_EQ(captions.size(), 6u);
    for (size_t i = 2; i < captions.size(); ++i) {
        const std::string& c = captions[i];
        EXPECT_LE(data::wordCount(c), 25) << c;
        EXPECT_GE(data::wordCount(c), 4) << c;
        EXPECT_TRUE(saysTurn(c)) << c;
        EXPECT_TRUE(data::containsWord(c, "right") || data::containsWord(c, "clockwise")) << c;
        EXPECT_FALSE(data::containsWord(c, "left")) << c;
        EXPECT_FALSE(data::containsWord(c, "lasts") || data::containsWord(c, "upright")) << "a sentence about the whole clip: " << c;
        EXPECT_TRUE(std::isupper(static_cast<unsigned char>(c.front()))) << c;
        EXPECT_EQ(c.back(), '.') << c;
    }
    // The long ones come first and are unchanged by asking for short ones too.
    EXPECT_EQ(std::vector<std::string>(captions.begin(), captions.begin() + 2),
              data::draftCaptions(m, {"walk-turn-right", "normal"}, 2, 7));
    EXPECT_EQ(std::set<std::string>(captions.begin(), captions.end()).size(), captions.size());
}

TEST(CaptionDrafter, MeasuredTurnWinsOverTheLabel) {
    // Labelled a left turn, but the motion turns right.
    const auto right = captionsOf(walkThenTurn(-90.0f), {"walk-turn-left", "normal"});
    expectWellFormed(right, {"left", "counterclockwise"});
    for (const std::string& c : right) EXPECT_TRUE(data::containsWord(c, "right") || data::containsWord(c, "clockwise")) << c;
    // Labelled a left turn, but it walks straight on: no turn at all.
    MotionScript straight = walkThenTurn(0.0f);
    straight.turns.clear();
    const auto none = captionsOf(straight, {"walk-turn-left", "normal"});
    expectWellFormed(none, {"left", "right", "turns", "turn", "clockwise", "counterclockwise"});
    EXPECT_TRUE(anyContains(none, "five"));   // 120 cm/s for 4.5 s: "about five meters"
}

TEST(CaptionDrafter, RaiseAndWaveNamesTheRightHandOnly) {
    const auto captions = captionsOf(raiseAndWave(1), {"wave-right-hand", "tired"});
    expectWellFormed(captions, {"left", "walks", "turns", "both"});
    for (const std::string& c : captions) {
        EXPECT_TRUE(data::containsPhrase(c, "right hand") || data::containsPhrase(c, "right arm")) << c;
        EXPECT_TRUE(data::containsWord(c, "waves")) << c;
        EXPECT_TRUE(saysRaise(c)) << c;
    }
    EXPECT_TRUE(anyContains(captions, "second"));   // "after about a second"
    EXPECT_TRUE(anyContains(captions, "three"));    // "about three times"
}

TEST(CaptionDrafter, LabelledWaveWithoutMeasuredRaiseSaysNoWave) {
    const auto captions = captionsOf(standStill(), {"wave-right-hand", "normal"});
    expectWellFormed(captions, {"wave", "waves", "raises", "right", "left", "walks", "turns"});
    for (const std::string& c : captions)
        EXPECT_TRUE(data::containsWord(c, "place") || data::containsWord(c, "spot")) << c;
}

TEST(CaptionDrafter, LabelledWalkThatStandsStillSaysNoWalk) {
    expectWellFormed(captionsOf(standStill(), {"walk", "active"}), {"walks", "walk", "strides", "runs", "jogs", "forward"});
}

TEST(CaptionDrafter, RaiseWithoutWaveSaysNoWave) {
    MotionScript s;
    s.seconds = 3.0f;
    s.raises = {{0, 0.5f, 2.5f, 0.0f, 180.0f}, {1, 0.5f, 2.5f, 0.0f, 180.0f}};
    const auto captions = captionsOf(s, {"wave-both-hands", "youthful"});
    expectWellFormed(captions, {"waves", "wave", "left", "right"});
    for (const std::string& c : captions) {
        EXPECT_TRUE(data::containsPhrase(c, "both hands") || data::containsPhrase(c, "both arms")) << c;
        EXPECT_TRUE(data::containsWord(c, "head")) << c;   // straight up: above the head
    }
}

TEST(CaptionDrafter, SpeedWordsFollowTheMeasuredSpeed) {
    MotionScript run;
    run.seconds = 3.0f;
    run.walks = {{0.0f, 3.0f, 380.0f}};
    const auto fast = captionsOf(run, {"walk", "normal"});
    expectWellFormed(fast, {"walks", "strolls", "shuffles", "left", "right"});
    for (const std::string& c : fast)
        EXPECT_TRUE(data::containsWord(c, "runs") || data::containsWord(c, "races") || data::containsWord(c, "running") ||
                    data::containsWord(c, "dashes") || data::containsWord(c, "rushes"))
            << c;
    MotionScript slow;
    slow.seconds = 5.0f;
    slow.walks = {{0.0f, 5.0f, 70.0f}};
    expectWellFormed(captionsOf(slow, {"run", "elderly"}), {"runs", "jogs", "races", "sprints", "briskly"});
}

TEST(CaptionDrafter, SidestepAndBackwardDirections) {
    MotionScript side;
    side.seconds = 3.0f;
    side.walks = {{0.5f, 2.5f, 100.0f, 90.0f, false}};
    const auto left = captionsOf(side, {"walk-left", "normal"});
    expectWellFormed(left, {"right", "forward", "backward", "turns"});
    for (const std::string& c : left) EXPECT_TRUE(data::containsWord(c, "left")) << c;
    EXPECT_TRUE(anyContains(left, "stop") || anyContains(left, "halt"));   // it stops before the end

    MotionScript back;
    back.seconds = 3.0f;
    back.walks = {{0.0f, 3.0f, 80.0f, 180.0f, false}};
    const auto backward = captionsOf(back, {"walk-back", "sad"});
    expectWellFormed(backward, {"left", "right", "forward", "turns"});
    for (const std::string& c : backward)
        EXPECT_TRUE(data::containsWord(c, "backward") || data::containsWord(c, "backwards") || data::containsWord(c, "retreats") ||
                    data::containsPhrase(c, "backs up"))
            << c;
}

TEST(CaptionDrafter, TurningAroundInPlace) {
    MotionScript s;
    s.seconds = 3.5f;
    s.turns = {{1.0f, 2.5f, -180.0f}};
    const auto captions = captionsOf(s, {"walk", "normal"});
    expectWellFormed(captions, {"left", "counterclockwise", "walks"});
    for (const std::string& c : captions) EXPECT_TRUE(data::containsWord(c, "around")) << c;
}

TEST(CaptionDrafter, BowOnlyWhenTheTorsoBends) {
    MotionScript bow;
    bow.seconds = 3.0f;
    bow.bows = {{1.0f, 2.0f, 60.0f}};
    const auto bowing = captionsOf(bow, {"bow", "proud"});
    expectWellFormed(bowing);
    for (const std::string& c : bowing) EXPECT_TRUE(data::containsWord(c, "bows") || data::containsWord(c, "bow")) << c;
    expectWellFormed(captionsOf(standStill(), {"bow", "proud"}), {"bows", "bow", "bends"});
}

TEST(CaptionDrafter, StylesGiveTheirWords) {
    const auto thug = captionsOf(walkThenTurn(90.0f), {"walk-turn-left", "chimpira"});
    for (const std::string& c : thug)
        EXPECT_TRUE(data::containsWord(c, "thug") || data::containsWord(c, "punk") || data::containsWord(c, "delinquent")) << c;
    const auto giant = captionsOf(walkThenTurn(90.0f), {"walk-turn-left", "giant"});
    for (const std::string& c : giant) EXPECT_TRUE(data::containsWord(c, "giant")) << c;
    const auto zombie = captionsOf(standStill(), {"shamble", "zombie"});
    expectWellFormed(zombie);
    EXPECT_TRUE(anyContains(zombie, "zombie"));
}

TEST(CaptionDrafter, EveryStyleAndMotionStaysWithinThirtyToSixtyWords) {
    const std::vector<MotionScript> scripts = {standStill(), walkThenTurn(90.0f), raiseAndWave(0), raiseAndWave(1)};
    for (const char* style : {"normal", "happy", "sad", "angry", "proud", "not-confident", "masculinity", "feminine",
                              "childish", "old", "tired", "active", "musical", "giant", "chimpira", "elderly", "exhausted",
                              "masculine", "youthful", ""}) {
        for (const char* content : {"walk", "dance-long", "punch", "bye"})
            for (const MotionScript& s : scripts) expectWellFormed(captionsOf(s, {content, style}, 11));
    }
}

TEST(CaptionDrafter, VariantsDifferAndAreDeterministic) {
    const ClipLabels labels{"wave-left-hand", "happy"};
    const auto a = captionsOf(raiseAndWave(0), labels, 123);
    const auto b = captionsOf(raiseAndWave(0), labels, 123);
    EXPECT_EQ(a, b);
    EXPECT_EQ(std::set<std::string>(a.begin(), a.end()).size(), a.size());
    const auto c = captionsOf(raiseAndWave(0), labels, 124);
    EXPECT_NE(a, c);
    EXPECT_TRUE(data::draftCaptions(test::scriptedMotion(test::bandaiLikeCharacter(), standStill()), labels, 0, 1).empty());
}

TEST(CaptionDrafter, MirroredMotionGetsTheMirroredCaption) {
    // The left and right scripts are exact mirror images, so their captions mirror word for word.
    const auto left = captionsOf(raiseAndWave(0), {"wave-left-hand", "normal"}, 5);
    const auto right = captionsOf(raiseAndWave(1), {"wave-right-hand", "normal"}, 5);
    for (int v = 0; v < kVariants; ++v) EXPECT_EQ(data::mirrorCaption(left[v]), right[v]);
    const auto leftTurn = captionsOf(walkThenTurn(90.0f), {"walk-turn-left", "normal"}, 5);
    const auto rightTurn = captionsOf(walkThenTurn(-90.0f), {"walk-turn-right", "normal"}, 5);
    for (int v = 0; v < kVariants; ++v) EXPECT_EQ(data::mirrorCaption(leftTurn[v]), rightTurn[v]);
}

TEST(CaptionDrafter, RealClipsNeverClaimWhatTheyDoNotMeasure) {
    MOMASK_REQUIRE_MOCAP(mocap);
    std::vector<std::filesystem::path> files;
    for (const char* dataset : {"dataset-1", "dataset-2"})
        for (const auto& entry : std::filesystem::directory_iterator(mocap / "bandai-namco" / dataset / "data"))
            if (entry.path().extension() == ".bvh") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    int clips = 0;
    for (size_t i = 0; i < files.size(); i += 40, ++clips) {
        const std::string stem = files[i].stem().string();   // dataset-N_content_style_take
        const size_t a = stem.find('_'), b = stem.find('_', a + 1), c = stem.find('_', b + 1);
        const ClipLabels labels{stem.substr(a + 1, b - a - 1), stem.substr(b + 1, c - b - 1)};
        const motion::Motion m = motion::readBvh(files[i]);
        const data::MotionFacts f = data::analyseMotion(m);
        const auto sideOf = [](data::Direction d) {
            const std::string name = data::directionName(d);
            return name.find("left") != std::string::npos ? 0 : name.find("right") != std::string::npos ? 1 : -1;
        };
        const bool side[2] = {f.leftHand.raised || f.turn == data::Direction::Left || sideOf(f.startDirection) == 0 ||
                                  sideOf(f.displacementDirection) == 0,
                              f.rightHand.raised || f.turn == data::Direction::Right || sideOf(f.startDirection) == 1 ||
                                  sideOf(f.displacementDirection) == 1};
        for (const std::string& text : data::draftCaptions(m, labels, 3, i)) {
            SCOPED_TRACE(stem + ": " + text);
            EXPECT_GE(data::wordCount(text), 30);
            EXPECT_LE(data::wordCount(text), 60);
            // Each word needs its fact: "claim implies fact".
            EXPECT_TRUE(side[0] || !(data::containsWord(text, "left") || data::containsWord(text, "counterclockwise")));
            EXPECT_TRUE(side[1] || !(data::containsWord(text, "right") || data::containsWord(text, "clockwise")));
            EXPECT_TRUE(f.leftHand.raised || f.rightHand.raised || !saysRaise(text));
            EXPECT_TRUE(f.leftHand.waves || f.rightHand.waves || !data::containsWord(text, "waves"));
            for (const char* travel : {"walks", "runs", "jogs", "strolls", "sprints", "races"})
                EXPECT_TRUE(f.locomotes || !data::containsWord(text, travel)) << travel;
            EXPECT_TRUE(f.turn != data::Direction::None || !saysTurn(text));
        }
    }
    EXPECT_GE(clips, 70);
}
