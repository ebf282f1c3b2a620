#pragma once
// Tiny tokenizer configurations and synthetic feature batches for the tokenizer tests.
#include <torch/torch.h>

#include "engine/model/TokenizerConfig.h"

namespace momask::model::test {

// Tiny models run fastest on one thread (and two OpenMP threads on a busy machine can be 40x
// slower); restores the previous thread count on exit.
class SingleThreaded {
public:
    SingleThreaded() : previous_(torch::get_num_threads()) { torch::set_num_threads(1); }
    ~SingleThreaded() { torch::set_num_threads(previous_); }
    SingleThreaded(const SingleThreaded&) = delete;
    SingleThreaded& operator=(const SingleThreaded&) = delete;

private:
    int previous_;
};

// Width 32, code dim 16, K 32, scales {4, 2, 1}, 2 joints (D = 32), up to 64 frames.
inline TokenizerConfig tinyTokenizerConfig() {
    TokenizerConfig c = TokenizerConfig::cpuDefault(2);
    c.width = 32;
    c.codeDim = 16;
    c.codebookSize = 32;
    c.attentionHeads = 2;
    c.maxFrames = 64;
    c.scales = {4, 2, 1};
    return c;
}

// Smooth synthetic "feature rows" [B, T, D]: per-dim sinusoids with random frequency, phase and
// amplitude (unit-ish variance, like normalised features); rows t >= lengths[b] are zero.
inline torch::Tensor smoothFeatures(int64_t batch, int64_t frames, int64_t dims, const torch::Tensor& lengths,
                                    uint64_t seed = 7) {
    auto gen = at::detail::createCPUGenerator(seed);
    const auto t = torch::arange(frames, torch::kFloat).view({1, frames, 1});
    const auto freq = torch::rand({1, 1, dims}, gen) * 0.3 + 0.02;
    const auto phase = torch::rand({batch, 1, dims}, gen) * 6.283;
    const auto amp = torch::rand({1, 1, dims}, gen) + 0.5;
    const auto x = amp * torch::sin(freq * t + phase);
    const auto valid = (torch::arange(frames).view({1, frames}) < lengths.view({batch, 1})).unsqueeze(2);
    return x * valid.to(torch::kFloat);
}

}  // namespace momask::model::test
