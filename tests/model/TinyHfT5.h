#pragma once
// A tiny, randomly initialised T5 v1.1 checkpoint written in the exact Hugging Face layout, and
// an independent reference forward pass in plain loops (double accumulation; no torch, no
// engine code), to check our loader and encoder against.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace momask::test {

struct TinyHfT5 {
    // d_model 16, d_kv 4, 3 heads (inner 12 != d_model), d_ff 24, 2 layers, 16 buckets,
    // max distance 20; vocab_size = the tokenizer's pieces + 8.
    nlohmann::json config;
    std::map<std::string, std::vector<float>> weights;          // HF names, row-major, as stored
    std::map<std::string, std::vector<int64_t>> shapes;

    // Writes config.json (with decoder-side fields a real config has), model.safetensors
    // (embedding as "shared.weight"; one tensor BF16, one F16, the rest F32; plus decoder
    // tensors the loader must ignore) and spiece.model (trained on generated captions).
    static TinyHfT5 write(const std::filesystem::path& dir, uint32_t seed = 7);

    // last_hidden_state of one sequence: ids [L], mask [L] (true = token) -> [L * d_model].
    std::vector<float> reference(const std::vector<int64_t>& ids, const std::vector<bool>& mask) const;
};

}  // namespace momask::test
