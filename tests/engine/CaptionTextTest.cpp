#include <gtest/gtest.h>

#include "engine/data/CaptionText.h"

using namespace momask::data;

TEST(CaptionText, MirrorSwapsSideWordsKeepingCaseAndPunctuation) {
    EXPECT_EQ(mirrorCaption("A person raises the left hand, then turns right."),
              "A person raises the right hand, then turns left.");
    EXPECT_EQ(mirrorCaption("Left foot first; RIGHT arm up. Right!"), "Right foot first; LEFT arm up. Left!");
    EXPECT_EQ(mirrorCaption("drifting leftward, then Rightwards"), "drifting rightward, then Leftwards");
    EXPECT_EQ(mirrorCaption("the left-hand side, the leftmost step"), "the right-hand side, the rightmost step");
    EXPECT_EQ(mirrorCaption("a lefthanded throw"), "a righthanded throw");
}

TEST(CaptionText, MirrorSwapsClockwiseInEverySpelling) {
    EXPECT_EQ(mirrorCaption("spins clockwise"), "spins counterclockwise");
    EXPECT_EQ(mirrorCaption("spins counterclockwise"), "spins clockwise");
    EXPECT_EQ(mirrorCaption("spins counter-clockwise, then anti-clockwise"), "spins clockwise, then clockwise");
    EXPECT_EQ(mirrorCaption("Anticlockwise turn"), "Clockwise turn");
    EXPECT_EQ(mirrorCaption("a counter-move"), "a counter-move");
}

TEST(CaptionText, MirrorLeavesOtherWordsAlone) {
    const std::string text = "A bright, upright copyright holder leftover cleft Wright; 3 steps (alright).";
    EXPECT_EQ(mirrorCaption(text), text);
    EXPECT_EQ(mirrorCaption(""), "");
    EXPECT_EQ(mirrorCaption(mirrorCaption("left right leftwards")), "left right leftwards");
}

TEST(CaptionText, WordsCountHyphenatedCompoundsOnce) {
    EXPECT_EQ(wordCount("A tired person trudges forward, slow-paced."), 6);
    EXPECT_EQ(wordCount("  "), 0);
    EXPECT_EQ(wordCount("it's about 3 meters - then stops"), 6);
    const auto w = words("left-hand wave");
    ASSERT_EQ(w.size(), 2u);
    EXPECT_EQ(w[0], "left-hand");
}

TEST(CaptionText, ContainsWordAndPhraseOnTokenBoundaries) {
    const std::string text = "She raises her Left-hand high, brightly.";
    EXPECT_TRUE(containsWord(text, "left"));
    EXPECT_TRUE(containsWord(text, "HAND"));
    EXPECT_FALSE(containsWord(text, "right"));   // not inside "brightly"
    EXPECT_TRUE(containsPhrase(text, "left hand"));
    EXPECT_TRUE(containsPhrase(text, "hand high"));
    EXPECT_FALSE(containsPhrase(text, "right hand"));
    EXPECT_FALSE(containsPhrase(text, "high left"));
    EXPECT_FALSE(containsPhrase(text, ""));
}

TEST(CaptionText, SmallHelpers) {
    EXPECT_EQ(capitalise("an elderly person"), "An elderly person");
    EXPECT_EQ(capitalise("\"quoted\""), "\"Quoted\"");
    EXPECT_EQ(joinNonEmpty({"a", "", "b"}, ", "), "a, b");
    EXPECT_EQ(numberWord(3), "three");
    EXPECT_EQ(numberWord(20), "twenty");
    EXPECT_EQ(numberWord(25), "25");
}

TEST(CaptionText, VerbForms) {
    EXPECT_EQ(presentTense("walk"), "walks");
    EXPECT_EQ(presentTense("touch"), "touches");
    EXPECT_EQ(presentTense("go"), "goes");
    EXPECT_EQ(presentTense("carry"), "carries");
    EXPECT_EQ(presentTense("sway"), "sways");
    EXPECT_EQ(presentTense("have"), "has");
    EXPECT_EQ(presentParticiple("walk"), "walking");
    EXPECT_EQ(presentParticiple("wave"), "waving");
    EXPECT_EQ(presentParticiple("lie"), "lying");
    EXPECT_EQ(presentParticiple("jog"), "jogging");
    EXPECT_EQ(presentParticiple("see"), "seeing");
    EXPECT_EQ(presentParticiple("shuffle"), "shuffling");
}
