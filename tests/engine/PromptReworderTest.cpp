// Prompts put into the words a model's captions had, through WordNet 3.0 (wordnet-base): a
// vocabulary made in code, the swaps checked word by word; and caption_words.txt read and written.
#include "engine/lexicon/PromptReworder.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "TestData.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::lexicon {
namespace {

// Captions whose words each occur `times` times.
CaptionVocabulary vocabularyOf(const std::string& words, int times = PromptReworder::kKnownCount) {
    return CaptionVocabulary::fromCaptions(std::vector<std::string>(times, words));
}

class PromptReworderTest : public testing::Test {
protected:
    void SetUp() override {
        if (!WordNet::instance()) GTEST_SKIP() << "WordNet's data is not installed (Debian wordnet-base)";
    }
    PromptReworder reworder(const std::string& words) const { return PromptReworder(vocabularyOf(words), *WordNet::instance()); }
};

TEST_F(PromptReworderTest, APromptInTheCaptionsOwnWordsComesOutUnchanged) {
    const std::string prompt = "A person lifts the right hand, then walks forward.";
    const Rewording r = reworder("a person lifts the right hand then walks forward").reword(prompt);
    EXPECT_EQ(r.text, prompt);
    EXPECT_TRUE(r.swaps.empty());
}

TEST_F(PromptReworderTest, UnknownVerbsBecomeTheirNearestKnownNeighbourInTheSameForm) {
    const PromptReworder words = reworder("a person lifts runs running turns the right hand");
    const Rewording r = words.reword("A student hoists her right hand, sprints, and swivels.");
    EXPECT_EQ(r.text, "A student lifts her right hand, runs, and turns.");
    ASSERT_EQ(r.swaps.size(), 3u);
    EXPECT_EQ(r.swaps[0].from, "hoists");
    EXPECT_EQ(r.swaps[0].to, "lifts");
    EXPECT_EQ(words.reword("sprinting").text, "running");
    EXPECT_EQ(words.reword("Sprints ahead").text, "Runs ahead");   // capital kept
}

TEST_F(PromptReworderTest, AWordWhoseLemmaTheCaptionsHadInAnotherFormTakesThatForm) {
    EXPECT_EQ(reworder("a person runs").reword("a person ran").text, "a person runs");
    EXPECT_EQ(reworder("holds the hand up").reword("held the hand up").text, "holds the hand up");
}

TEST_F(PromptReworderTest, ACollocationIsInflectedOnItsHeadWord) {
    EXPECT_EQ(reworder("the person backs away slowly").reword("the person retreats slowly").text, "the person backs away slowly");
}

TEST_F(PromptReworderTest, WordsWithoutAKnownNeighbourAndFunctionWordsStayAsWritten) {
    const PromptReworder words = reworder("a person walks slow slowly");
    EXPECT_EQ(words.reword("a person walks past sunflowers behind the barn").text, "a person walks past sunflowers behind the barn");
    // A light verb says less than the word: "startled" is not read as "moves".
    EXPECT_EQ(reworder("a person moves").reword("a startled person").text, "a startled person");
    // Only the prompt says a side: "departing" (leave, left) is not read as "left".
    EXPECT_EQ(reworder("a person left").reword("a departing person").text, "a departing person");
}

TEST_F(PromptReworderTest, AWordThatSharesAStemWithAKnownWordStaysForSentencepieceToRead) {
    EXPECT_EQ(reworder("a person bows deeply").reword("a deep bow").text, "a deep bows");   // "bow": its own lemma
    EXPECT_EQ(reworder("a person stands straight").reword("she straightens").text, "she straightens");
}

TEST_F(PromptReworderTest, CaptionWordsSeenTooRarelyCountAsUnknown) {
    std::vector<std::string> captions(PromptReworder::kKnownCount, "lifts");
    captions.insert(captions.end(), PromptReworder::kKnownCount - 1, "hoists");
    const PromptReworder words(CaptionVocabulary::fromCaptions(captions), *WordNet::instance());
    EXPECT_EQ(words.reword("hoists").text, "lifts");
}

TEST(CaptionVocabulary, CountsWordsInLowerCaseAndRoundTripsThroughItsFile) {
    const CaptionVocabulary v = CaptionVocabulary::fromCaptions({"A person waves.", "The person's grey-haired twin waves twice."});
    EXPECT_EQ(v.count("person"), 1);
    EXPECT_EQ(v.count("person's"), 1);
    EXPECT_EQ(v.count("waves"), 2);
    EXPECT_EQ(v.count("grey"), 1);
    EXPECT_EQ(v.count("a"), 1);
    EXPECT_EQ(v.count("A"), 0);
    const auto file = test::scratchDir() / "caption_words.txt";
    v.save(file);
    const CaptionVocabulary back = CaptionVocabulary::load(file);
    EXPECT_EQ(back.counts(), v.counts());
}

TEST(CaptionVocabulary, AMalformedFileIsAnErrorNamingItsLine) {
    const auto file = test::scratchDir() / "caption_words.txt";
    writeFileAtomically(file, "# momask caption words 1\nwaves 3\nlifts -2\n");
    try {
        CaptionVocabulary::load(file);
        FAIL() << "a negative count was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("caption_words.txt:3"), std::string::npos) << e.what();
    }
    writeFileAtomically(file, "waves 3\n");
    EXPECT_THROW(CaptionVocabulary::load(file), Error);
    writeFileAtomically(file, "# momask caption words 1\nWaves 3\n");
    EXPECT_THROW(CaptionVocabulary::load(file), Error);
    writeFileAtomically(file, "# momask caption words 1\nwaves 3\nwaves 4\n");
    EXPECT_THROW(CaptionVocabulary::load(file), Error);
}

}  // namespace
}  // namespace momask::lexicon
