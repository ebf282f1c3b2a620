#include "engine/train/TransformerTrainer.h"

#include <gtest/gtest.h>

#include "TestData.h"
#include "TextTestCorpus.h"
#include "TrainerTestData.h"
#include "engine/train/TrainingLoop.h"
#include "engine/util/Error.h"

namespace momask::train {
namespace {

using test::tinyTrainerText;
using test::tinyTrainerTransformer;

struct Fixture {
    test::TrainerData t = test::trainerData();
    model::MotionTokenizer tokenizer{test::tinyTrainerTokenizer()};
    model::TextEncoder text{nullptr};
    TrainingOptions options;

    Fixture() {
        options.batchSize = 4;
        options.minFrames = 64;
        options.validationBatches = 1;
        options.threads = 2;
        test::initialiseCodebook(tokenizer, t.data);
        const auto model = test::trainTestTokenizer(test::scratchDir(), 120);
        const model::SentencePiece pieces = model::SentencePiece::load(model);
        text = model::TextEncoder(tinyTrainerText(pieces.vocabSize()), pieces);
    }
};

TEST(TransformerTrainer, OverfitsOneBatchAndTrainsTheTextEncoderJointly) {
    Fixture f;
    TransformerTrainer trainer(tinyTrainerTransformer(f.tokenizer->config(), 32), f.tokenizer, f.text, f.t.data, f.options);
    ASSERT_EQ(trainer.modules().size(), 2u);
    const TokenBatch batch = trainer.tokensOf(trainer.batcher().batch(0, 4));
    EXPECT_EQ(batch.tokens.sizes(), (std::vector<int64_t>{4, 4 + 8 + 16}));
    EXPECT_TRUE(torch::equal(batch.latentLengths, torch::full({4}, 16, torch::kInt64)));
    EXPECT_GT(std::get<0>(torch::_unique(batch.tokens)).numel(), 3);
    const torch::Tensor textBefore = f.text->encoder->embed_tokens->weight.clone();

    const TrainingOptions options = test::overfitOptions(150, 15);   // f.options' batch, clips and threads
    std::vector<TrainingProgress> snapshots;
    TrainingLoop(options, test::quietLoop(test::scratchDir(), [&](const TrainingProgress& p) { snapshots.push_back(p); }))
        .run(trainer);

    ASSERT_EQ(snapshots.size(), 11u);
    const double first = snapshots.front().loss, last = snapshots[9].loss;
    EXPECT_LT(last, first / 3) << "first " << first << " last " << last;
    EXPECT_GT(snapshots[9].metrics.at("accuracy"), 0.6);
    EXPECT_TRUE(snapshots.back().valMetrics.count("accuracy"));
    // Trained on its captions, the model scores worse with the text zeroed.
    const double gap = snapshots.back().valMetrics.at("text_gap");
    EXPECT_NEAR(gap, snapshots.back().valMetrics.at("loss_without_text") - snapshots.back().valLoss, 1e-6);
    EXPECT_FALSE(torch::equal(textBefore, f.text->encoder->embed_tokens->weight));
    EXPECT_FALSE(f.tokenizer->is_training());
}

TEST(TransformerTrainer, ConfigMustMatchTheTokenizerAndTextEncoder) {
    Fixture f;
    model::TransformerConfig wrongText = tinyTrainerTransformer(f.tokenizer->config(), 48);
    try {
        TransformerTrainer(wrongText, f.tokenizer, f.text, f.t.data, f.options);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("field 'text_dim'"), std::string::npos) << e.what();
    }
    model::TransformerConfig wrongCodes = tinyTrainerTransformer(f.tokenizer->config(), 32);
    wrongCodes.codebookSize = 64;
    EXPECT_THROW(TransformerTrainer(wrongCodes, f.tokenizer, f.text, f.t.data, f.options), Error);
    model::TransformerConfig wrongLayout = tinyTrainerTransformer(f.tokenizer->config(), 32);
    wrongLayout.layout = {{2, 1}, 16};
    EXPECT_THROW(TransformerTrainer(wrongLayout, f.tokenizer, f.text, f.t.data, f.options), Error);
}

}  // namespace
}  // namespace momask::train
