#include "engine/model/TextTokenizer.h"

#include <gtest/gtest.h>

#include "TestData.h"
#include "TextTestCorpus.h"
#include "engine/util/Error.h"

namespace momask::model {
namespace {

class TextTokenizerTest : public testing::Test {
protected:
    void SetUp() override { modelFile = test::trainTestTokenizer(test::scratchDir()); }
    std::filesystem::path modelFile;
};

TEST_F(TextTokenizerTest, BatchIsPaddedToTheLongestWithEosAndMask) {
    const TextTokenizer tokenizer = TextTokenizer::load(modelFile);
    EXPECT_EQ(tokenizer.maxLength(), 120);
    const std::vector<std::string> texts = {"a person walks forward slowly.", "someone spins.",
                                            "the dancer jumps to the right, then kicks backward quickly."};
    const TextTokens tokens = tokenizer.encode(texts);
    ASSERT_EQ(tokens.ids.dim(), 2);
    ASSERT_EQ(tokens.ids.scalar_type(), torch::kInt64);
    ASSERT_EQ(tokens.attentionMask.scalar_type(), torch::kBool);
    int64_t longest = 0;
    for (size_t b = 0; b < texts.size(); ++b) {
        const std::vector<int32_t> expected = tokenizer.encodeOne(texts[b]);
        EXPECT_EQ(expected.back(), 1);   // EOS
        const int64_t n = static_cast<int64_t>(expected.size());
        longest = std::max(longest, n);
        const int64_t row = static_cast<int64_t>(b);
        for (int64_t i = 0; i < n; ++i) EXPECT_EQ(tokens.ids[row][i].item<int64_t>(), expected[static_cast<size_t>(i)]);
        EXPECT_EQ(tokens.attentionMask[row].sum().item<int64_t>(), n);
        EXPECT_TRUE(tokens.attentionMask[row].slice(0, 0, n).all().item<bool>());
        EXPECT_TRUE((tokens.ids[row].slice(0, n) == 0).all().item<bool>());   // PAD
        EXPECT_EQ(tokenizer.decode(expected), texts[b]);
    }
    EXPECT_EQ(tokens.ids.size(0), 3);
    EXPECT_EQ(tokens.ids.size(1), longest);
}

TEST_F(TextTokenizerTest, MaxLengthPaddingGivesAFixedWidth) {
    const TextTokenizer tokenizer = TextTokenizer::load(modelFile, 120, TextPadding::MaxLength);
    const TextTokens tokens = tokenizer.encode({"a woman waves."});
    EXPECT_EQ(tokens.ids.sizes(), (std::vector<int64_t>{1, 120}));
    EXPECT_EQ(tokens.attentionMask.sum().item<int64_t>(), static_cast<int64_t>(tokenizer.encodeOne("a woman waves.").size()));
}

TEST_F(TextTokenizerTest, LongTextIsTruncatedBeforeTheEos) {
    const TextTokenizer tokenizer = TextTokenizer::load(modelFile, 8);
    const std::string text = "a person walks forward slowly, then runs backward quickly and jumps in a circle.";
    const std::vector<int32_t> full = tokenizer.sentencePiece().encode(text);
    ASSERT_GT(full.size(), 8u);
    const std::vector<int32_t> ids = tokenizer.encodeOne(text);
    ASSERT_EQ(ids.size(), 8u);
    EXPECT_EQ(std::vector<int32_t>(ids.begin(), ids.end() - 1), std::vector<int32_t>(full.begin(), full.begin() + 7));
    EXPECT_EQ(ids.back(), tokenizer.sentencePiece().eosId());
    EXPECT_EQ(tokenizer.encode({text, "a man turns."}).ids.size(1), 8);
}

TEST_F(TextTokenizerTest, EmptyTextIsJustEos) {
    const TextTokenizer tokenizer = TextTokenizer::load(modelFile);
    EXPECT_EQ(tokenizer.encodeOne(""), std::vector<int32_t>{1});
    EXPECT_THROW(tokenizer.encode({}), Error);
}

TEST(TextTokenizer, TrainingNormalisesWhitespaceAndSkipsEmptyCaptions) {
    const std::filesystem::path dir = test::scratchDir();
    std::vector<std::string> captions = test::generatedCaptions();
    captions.push_back("   ");
    captions.push_back("a\tperson\n\nwalks   forward.");
    TextTokenizer::train(captions, 90, dir / "t.model");
    const TextTokenizer tokenizer = TextTokenizer::load(dir / "t.model");
    EXPECT_LE(tokenizer.sentencePiece().vocabSize(), 90);
    EXPECT_EQ(tokenizer.decode(tokenizer.encodeOne("the man kicks to the left.")), "the man kicks to the left.");
    // No piece was learnt for tabs or newlines.
    for (int32_t id = 0; id < tokenizer.sentencePiece().vocabSize(); ++id) {
        const std::string piece = tokenizer.sentencePiece().idToPiece(id);
        EXPECT_EQ(piece.find_first_of("\t\n"), std::string::npos) << piece;
    }
    EXPECT_THROW(TextTokenizer::train({"", "  \n"}, 90, dir / "none.model"), Error);
}

TEST(TextTokenizer, PaddingNamesRoundTrip) {
    for (TextPadding p : {TextPadding::Longest, TextPadding::MaxLength})
        EXPECT_EQ(textPaddingFromName(textPaddingName(p), "x"), p);
    EXPECT_THROW(textPaddingFromName("both", "config.json"), Error);
}

}  // namespace
}  // namespace momask::model
