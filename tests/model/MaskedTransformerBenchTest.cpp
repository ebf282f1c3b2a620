// Speed of the default transformer on this machine (not part of the normal run):
//   ./build/tests/model_tests --gtest_also_run_disabled_tests --gtest_filter='MaskedTransformerBench*'
// Prints the parameter count, one training step at batch 64 (corruption + forward + backward +
// AdamW), one guided forward over 1 x all slots with the cached text context and with the text path
// recomputed, and a whole 16-step guided decode of one prompt, for both fuse modes.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "TinyTransformer.h"
#include "engine/generate/MaskedDecoder.h"
#include "engine/model/MaskedTransformer.h"
#include "engine/model/SlotMask.h"

using namespace momask;

namespace {

template <typename F>
double millisecondsPerRun(int runs, F&& run) {
    run();  // warm-up
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < runs; ++i) run();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / runs;
}

void benchmark(model::FuseMode mode) {
    torch::set_num_threads(2);
    torch::manual_seed(1);
    model::TransformerConfig config;  // the default model
    config.fuseMode = mode;
    model::MaskedTransformer transformer(config);
    const model::TokenLayout& layout = config.layout;
    const int64_t textLength = 64;  // padded caption tokens; real lengths 20..40

    const int64_t batch = 64;
    torch::Generator generator = at::detail::createCPUGenerator(2);
    const torch::Tensor lengths = torch::randint(32, layout.maxLatent + 1, {batch}, generator, torch::kInt64);
    const torch::Tensor tokens =
        torch::randint(0, config.codebookSize, {batch, layout.totalSlots()}, generator, torch::kInt64);
    std::vector<int64_t> textLengths;
    for (int64_t b = 0; b < batch; ++b) textLengths.push_back(20 + b % 21);
    const auto text = test::randomText(textLengths, textLength, config.textDim, 3);

    std::fprintf(stderr, "[%s] %lld parameters, %d slots\n", model::fuseModeName(mode),
                 static_cast<long long>(model::parameterCount(*transformer)), layout.totalSlots());
    torch::optim::AdamW optimizer(transformer->parameters(), torch::optim::AdamWOptions(2e-4).weight_decay(1e-5));
    transformer->train();
    const double trainMs = millisecondsPerRun(3, [&] {
        optimizer.zero_grad();
        const model::TrainingLoss loss =
            transformer->trainingLoss(tokens, lengths, text.features, text.padding, generator);
        loss.loss.backward();
        optimizer.step();
    });

    std::fprintf(stderr, "  training step, batch %lld: %.0f ms\n", static_cast<long long>(batch), trainMs);
    transformer->eval();
    torch::InferenceMode inference;
    const torch::Tensor one = tokens.narrow(0, 0, 1);
    const torch::Tensor oneFeatures = text.features.narrow(0, 20, 1);  // 40 real text tokens
    const torch::Tensor onePadding = text.padding.narrow(0, 20, 1);
    const model::TextContext guided = transformer->encodeGuidedText(oneFeatures, onePadding);
    const double cachedMs = millisecondsPerRun(20, [&] { transformer->guidedLogits(one, guided, 4.0); });
    const double recomputedMs = millisecondsPerRun(
        20, [&] { transformer->guidedLogits(one, transformer->encodeGuidedText(oneFeatures, onePadding), 4.0); });

    std::fprintf(stderr, "  guided forward 1 x %d: %.1f ms cached text, %.1f ms recomputing the text\n",
                 layout.totalSlots(), cachedMs, recomputedMs);
    generate::DecodeOptions options;  // 16 steps, guidance 4
    generate::MaskedDecoder decoder(transformer, options);
    generate::DecodeRequest request{oneFeatures, onePadding, torch::tensor({layout.maxLatent}, torch::kInt64), {}, {}};
    const double decodeMs = millisecondsPerRun(3, [&] { decoder.decode(request); });
    std::fprintf(stderr, "  decode 1 prompt, %d steps, s = %.0f: %.0f ms\n", options.steps, options.guidanceScale,
                 decodeMs);

}

}  // namespace

TEST(MaskedTransformerBench, DISABLED_CrossAttention) { benchmark(model::FuseMode::CrossAttention); }
TEST(MaskedTransformerBench, DISABLED_InContext) { benchmark(model::FuseMode::InContext); }
