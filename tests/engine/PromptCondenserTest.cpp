// Prompts cut down to what they say about the body, through WordNet 3.0 (wordnet-base): the kept
// text and the left-out parts checked phrase by phrase.
#include "engine/lexicon/PromptCondenser.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace momask::lexicon {
namespace {

class PromptCondenserTest : public testing::Test {
protected:
    void SetUp() override {
        if (!WordNet::instance()) GTEST_SKIP() << "WordNet's data is not installed (Debian wordnet-base)";
    }
    Condensing condense(const std::string& prompt) const { return PromptCondenser(*WordNet::instance()).condense(prompt); }
};

TEST_F(PromptCondenserTest, APromptWithNothingToLeaveOutComesOutAsWritten) {
    const Condensing c = condense("a person walks forward, then turns left");
    EXPECT_EQ(c.text, "a person walks forward, then turns left");
    EXPECT_TRUE(c.dropped.empty());
}

TEST_F(PromptCondenserTest, ClothesPlacesAndBackstoryAreLeftOut) {
    const Condensing c = condense(
        "A tired delivery worker in a red cap and a damp hooded jacket walks along a narrow brick alley in the "
        "drizzle, then turns sharply to his left around the corner, clearly wishing his shift was already over.");
    EXPECT_EQ(c.text, "A tired delivery worker walks, then turns sharply to his left.");
    const std::vector<std::string> dropped = {"in a red cap and a damp hooded jacket", "along a narrow brick alley",
                                              "in the drizzle", "around the corner",
                                              "clearly wishing his shift was already over"};
    EXPECT_EQ(c.dropped, dropped);
}

TEST_F(PromptCondenserTest, PhrasesThatNameAHandOrASideStay) {
    const Condensing c = condense("An old man waves goodbye with his right hand to a departing train.");
    EXPECT_EQ(c.text, "An old man waves goodbye with his right hand.");
    EXPECT_EQ(c.dropped, std::vector<std::string>{"to a departing train"});
    EXPECT_EQ(condense("She raises both of her arms above her head.").text, "She raises both of her arms above her head.");
}

TEST_F(PromptCondenserTest, VerbsReachTheMotionLemmasThroughWordNet) {
    // "totters" is a hyponym of walk, "lopes" of run: neither is in the lemma list itself.
    ASSERT_EQ(PromptCondenser::motionVerbLemmas().count("totter") + PromptCondenser::motionVerbLemmas().count("lope"), 0u);
    EXPECT_EQ(condense("Humming to himself, a man totters ahead.").text, "A man totters ahead.");
    EXPECT_EQ(condense("Humming to himself, a man lopes along the beach.").text, "A man lopes.");
    const Condensing c = condense("Grinning at the crowd, she swivels on her heel.");
    EXPECT_EQ(c.text, "She swivels.");
    EXPECT_EQ(c.dropped, (std::vector<std::string>{"Grinning at the crowd", "on her heel"}));
}

TEST_F(PromptCondenserTest, SidesThatAreNotSidesDoNotKeepAClause) {
    // "the right moment" and "left the kettle on" name no side of the body.
    const Condensing c = condense("A baker waits for the right moment, worried she left the kettle on. She bows.");
    EXPECT_EQ(c.text, "A baker waits. She bows.");
    EXPECT_EQ(c.dropped, (std::vector<std::string>{"for the right moment", "worried she left the kettle on"}));
}

TEST_F(PromptCondenserTest, LeftAsThePastOfLeaveAndTurnsOutAreNotMotion) {
    const Condensing c = condense("It turns out the bus has already left, so she walks ahead in her hiking boots.");
    EXPECT_EQ(c.text, "She walks ahead.");
    EXPECT_EQ(c.dropped, (std::vector<std::string>{"It turns out the bus has already left", "in her hiking boots"}));
}

TEST_F(PromptCondenserTest, ASubjectLeftOutWithItsClauseBecomesAPerson) {
    const Condensing c = condense("An elderly gentleman in a tweed jacket, carrying nothing, walks down a leafy park path.");
    EXPECT_EQ(c.text, "A person walks.");
}

TEST_F(PromptCondenserTest, ConjunctionsBeforeAVerbAndParticlesStay) {
    EXPECT_EQ(condense("An old woman stands near the aisle and lifts her left hand.").text,
              "An old woman stands and lifts her left hand.");
    EXPECT_EQ(condense("The guard turns around and steps back.").text, "The guard turns around and steps back.");
}

TEST_F(PromptCondenserTest, SimilesAndNounReadingsAreNotMotion) {
    // "as if surrendering" is a simile; "the waves" are the sea's.
    EXPECT_EQ(condense("On the beach, the waves crash while a girl raises her hands as if surrendering.").text,
              "A girl raises her hands.");
}

TEST_F(PromptCondenserTest, APromptWithoutMotionWordsComesOutUnchanged) {
    const std::string prompt = "A lovely sunny day in the park.";
    const Condensing c = condense(prompt);
    EXPECT_EQ(c.text, prompt);
    EXPECT_TRUE(c.dropped.empty());
    EXPECT_EQ(condense("").text, "");
    EXPECT_EQ(condense(",,, -- !!").text, ",,, -- !!");
}

}  // namespace
}  // namespace momask::lexicon
