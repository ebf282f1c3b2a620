#include "engine/model/T5HfCheckpoint.h"

#include <fstream>

#include <gtest/gtest.h>

#include "TestData.h"
#include "TinyHfT5.h"
#include "engine/model/TextTokenizer.h"
#include "engine/util/Error.h"
#include "engine/util/SafeTensors.h"

namespace momask::model {
namespace {

using test::errorOf;

TEST(T5HfCheckpoint, MatchesAnIndependentReferenceForward) {
    const std::filesystem::path dir = test::scratchDir() / "tiny-t5";
    const test::TinyHfT5 tiny = test::TinyHfT5::write(dir);
    T5HfCheckpoint checkpoint = loadT5HfCheckpoint(dir);
    EXPECT_EQ(checkpoint.config.dModel, 16);
    EXPECT_EQ(checkpoint.config.numHeads, 3);
    EXPECT_FALSE(checkpoint.encoder->is_training());

    const TextTokenizer tokenizer(checkpoint.tokenizer);
    const std::vector<std::string> texts = {"a person walks forward slowly.",
                                            "the dancer spins in a circle, then kicks to the left quickly.", "someone"};
    const TextTokens tokens = tokenizer.encode(texts);
    torch::Tensor out;
    {
        torch::InferenceMode inference;
        out = checkpoint.encoder->forward(tokens.ids, tokens.attentionMask);
    }
    const int64_t length = tokens.ids.size(1);
    ASSERT_EQ(out.sizes(), (std::vector<int64_t>{3, length, 16}));
    ASSERT_GT(length, 12);   // long enough to reach log-spaced buckets
    for (int64_t b = 0; b < 3; ++b) {
        std::vector<int64_t> ids;
        std::vector<bool> mask;
        for (int64_t i = 0; i < length; ++i) {
            ids.push_back(tokens.ids[b][i].item<int64_t>());
            mask.push_back(tokens.attentionMask[b][i].item<bool>());
        }
        const std::vector<float> expected = tiny.reference(ids, mask);
        const torch::Tensor row = out[b].contiguous();
        const float* actual = row.data_ptr<float>();
        float worst = 0;
        for (size_t i = 0; i < expected.size(); ++i)
            if (mask[i / 16]) worst = std::max(worst, std::abs(actual[i] - expected[i]));
        EXPECT_LT(worst, 1e-4f) << "sequence " << b;
    }
}

TEST(T5HfCheckpoint, EncoderEmbeddingNameIsAcceptedToo) {
    const std::filesystem::path dir = test::scratchDir() / "t5";
    const test::TinyHfT5 tiny = test::TinyHfT5::write(dir);
    SafeTensorsFile file = readSafeTensors(dir / "model.safetensors");
    file.tensors["encoder.embed_tokens.weight"] = file.tensors.at("shared.weight");
    file.tensors.erase("shared.weight");
    writeSafeTensors(file, dir / "model.safetensors");
    const T5HfCheckpoint checkpoint = loadT5HfCheckpoint(dir);
    EXPECT_TRUE(torch::equal(checkpoint.encoder->embed_tokens->weight.flatten(),
                             torch::tensor(tiny.weights.at("shared.weight"))));
}

TEST(T5HfCheckpoint, ErrorsNameTheMissingFileTensorOrShape) {
    const std::filesystem::path dir = test::scratchDir() / "t5";
    test::TinyHfT5::write(dir);
    const SafeTensorsFile original = readSafeTensors(dir / "model.safetensors");
    const std::string weights = (dir / "model.safetensors").string();

    SafeTensorsFile file = original;
    file.tensors.erase("encoder.block.1.layer.1.DenseReluDense.wo.weight");
    writeSafeTensors(file, dir / "model.safetensors");
    EXPECT_EQ(errorOf([&] { loadT5HfCheckpoint(dir); }),
              weights + ": missing tensor 'encoder.block.1.layer.1.DenseReluDense.wo.weight'");

    file = original;
    file.tensors.erase("shared.weight");
    writeSafeTensors(file, dir / "model.safetensors");
    EXPECT_EQ(errorOf([&] { loadT5HfCheckpoint(dir); }),
              weights + ": missing tensor 'shared.weight' (or 'encoder.embed_tokens.weight')");

    file = original;
    file.tensors["encoder.final_layer_norm.weight"] = RawTensor::fromFloats(std::vector<float>(15, 1.0f), {15});
    writeSafeTensors(file, dir / "model.safetensors");
    EXPECT_EQ(errorOf([&] { loadT5HfCheckpoint(dir); }),
              weights + ": tensor 'encoder.final_layer_norm.weight' has shape [15], expected [16]");

    writeSafeTensors(original, dir / "model.safetensors");
    std::filesystem::remove(dir / "spiece.model");
    const std::string message = errorOf([&] { loadT5HfCheckpoint(dir); });
    EXPECT_EQ(message.rfind((dir / "spiece.model").string() + ": missing", 0), 0u) << message;
}

TEST(T5HfCheckpoint, ConfigErrorsNameTheField) {
    const std::filesystem::path dir = test::scratchDir() / "t5";
    const test::TinyHfT5 tiny = test::TinyHfT5::write(dir);
    const std::string configPath = (dir / "config.json").string();

    nlohmann::json config = tiny.config;
    config.erase("feed_forward_proj");   // the original T5 (ReLU) is not v1.1
    std::ofstream(dir / "config.json") << config.dump();
    EXPECT_EQ(errorOf([&] { loadT5HfCheckpoint(dir); }),
              configPath + ": field 'feed_forward_proj': \"relu\" is not supported (only T5 v1.1's \"gated-gelu\")");

    config = tiny.config;
    config.erase("d_kv");
    std::ofstream(dir / "config.json") << config.dump();
    EXPECT_EQ(errorOf([&] { loadT5HfCheckpoint(dir); }), configPath + ": field 'd_kv': missing");

    config = tiny.config;
    config["vocab_size"] = 20;   // fewer rows than the tokenizer's pieces
    std::ofstream(dir / "config.json") << config.dump();
    const std::string message = errorOf([&] { loadT5HfCheckpoint(dir); });
    EXPECT_NE(message.find("do not fit vocab_size 20"), std::string::npos) << message;

    std::ofstream(dir / "config.json") << "{ not json";
    EXPECT_EQ(errorOf([&] { loadT5HfCheckpoint(dir); }).rfind(configPath + ": not valid JSON", 0), 0u);
}

}  // namespace
}  // namespace momask::model
