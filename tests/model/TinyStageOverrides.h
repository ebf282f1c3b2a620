#pragma once
// `--config` overrides that make the training stages (TrainingStage.h) tiny: 2 steps of 4 clips,
// a 32-wide tokenizer and a 1-layer transformer with a 1-layer text encoder, for the synthetic
// trainer dataset (TrainerTestData.h).
#include <nlohmann/json.hpp>

namespace momask::test {

inline nlohmann::json tinyStageTraining() {
    return {{"steps", 2},     {"batch_size", 4},     {"min_frames", 64}, {"warmup_steps", 1},
            {"log_every", 1}, {"validate_every", 2}, {"validation_batches", 1}};
}

inline nlohmann::json tinyTokenizerStage() {
    return {{"training", tinyStageTraining()},
            {"tokenizer", {{"width", 32}, {"codeDim", 16}, {"codebookSize", 32}, {"attentionHeads", 2}, {"maxFrames", 64}}},
            {"text_tokenizer", {{"vocab_size", 60}}}};
}

inline nlohmann::json tinyTransformerStage() {
    return {{"training", tinyStageTraining()},
            {"transformer", {{"model_dim", 32}, {"layers", 1}, {"heads", 2}, {"feed_forward_dim", 64}, {"token_embedding_dim", 16}}},
            {"text_encoder", {{"t5", {{"d_model", 24}, {"d_kv", 8}, {"num_heads", 3}, {"d_ff", 48}, {"num_layers", 1}}}}}};
}

}  // namespace momask::test
