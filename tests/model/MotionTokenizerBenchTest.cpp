// Timing of training steps of the default tokenizer (not a correctness test; disabled by default):
//   model_tests --gtest_also_run_disabled_tests --gtest_filter='MotionTokenizerBench.*'
// MOMASK_BENCH_WIDTH / _CODE_DIM / _K override the default's width, code dim and codebook size,
// MOMASK_BENCH_THREADS the thread count (2). Prints wall time and process CPU time per step: on a
// busy machine the single-thread CPU time is the honest number (wall time includes waiting).
#include <gtest/gtest.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>

#include <torch/torch.h>

#include "MotionTokenizerFixtures.h"
#include "engine/model/MotionTokenizer.h"
#include "engine/model/TokenizerLoss.h"

using namespace momask::model;

namespace {

int envInt(const char* name, int fallback) {
    const char* value = std::getenv(name);
    return value ? std::atoi(value) : fallback;
}

}  // namespace

TEST(MotionTokenizerBench, DISABLED_TrainingStepTimeAtBatch32) {
    torch::set_num_threads(envInt("MOMASK_BENCH_THREADS", 2));
    torch::manual_seed(0);
    auto c = TokenizerConfig::cpuDefault(21);
    c.width = envInt("MOMASK_BENCH_WIDTH", c.width);
    c.codeDim = envInt("MOMASK_BENCH_CODE_DIM", c.codeDim);
    c.codebookSize = envInt("MOMASK_BENCH_K", c.codebookSize);
    MotionTokenizer tokenizer(c);
    int64_t params = 0;
    for (const auto& p : tokenizer->parameters()) params += p.numel();
    std::printf("width %d, code dim %d, K %d, scales %zu, %.2f M parameters\n", c.width, c.codeDim, c.codebookSize,
                c.scales.size(), static_cast<double>(params) / 1e6);
    TokenizerLoss loss(c);
    torch::optim::AdamW adam(tokenizer->parameters(), torch::optim::AdamWOptions(3e-4).betas({0.9, 0.99}).weight_decay(0));
    tokenizer->train();
    for (int frames : {64, 96, 128, 160}) {
        const auto lengths = torch::full({32}, frames, torch::kLong);
        const auto batch = test::smoothFeatures(32, frames, c.featureDim, lengths);
        double seconds = 0, cpuSeconds = 0;
        const int steps = 4;
        for (int step = 0; step <= steps; ++step) {
            const auto start = std::chrono::steady_clock::now();
            const std::clock_t cpuStart = std::clock();
            const auto out = tokenizer->forward(batch, lengths);
            const auto terms = loss(out.reconstruction, batch, lengths, out.commitLoss);
            adam.zero_grad();
            terms.total.backward();
            torch::nn::utils::clip_grad_norm_(tokenizer->parameters(), 0.5);
            adam.step();
            if (step == 0) continue;
            seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            cpuSeconds += static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
        }
        std::printf("batch 32 x %3d frames: %.3f s wall, %.3f s CPU per training step (%.0f frames/s wall)\n", frames,
                    seconds / steps, cpuSeconds / steps, 32.0 * frames * steps / seconds);
    }
}
