#pragma once
// Hyper-parameters of a T5 v1.1 style text encoder, named and serialised exactly as in a
// Hugging Face T5 config.json (so a user's checkpoint config reads as is).
// google/t5-v1_1-base (the paper's text encoder, spec §3.3): d_model 768, d_kv 64, d_ff 2048,
// num_layers 12, num_heads 12, vocab_size 32128, 32 buckets, max distance 128, eps 1e-6.
// Our from-scratch default (small(), trained jointly on 2 CPU cores) is far narrower.
#include <string>

#include <nlohmann/json.hpp>

namespace momask::model {

struct T5Config {
    int vocabSize = 32128;                    // vocab_size: embedding rows (>= the tokenizer's pieces)
    int dModel = 768;                         // d_model: hidden width D
    int dKv = 64;                             // d_kv: width of one attention head
    int dFf = 2048;                           // d_ff: gated feed-forward inner width
    int numLayers = 12;                       // num_layers: encoder blocks
    int numHeads = 12;                        // num_heads
    int relativeAttentionNumBuckets = 32;     // relative_attention_num_buckets
    int relativeAttentionMaxDistance = 128;   // relative_attention_max_distance
    double layerNormEpsilon = 1e-6;           // layer_norm_epsilon (RMSNorm)
    double dropoutRate = 0.1;                 // dropout_rate (training only)
    std::string feedForwardProj = "gated-gelu";   // feed_forward_proj: only "gated-gelu" is supported

    int innerDim() const { return numHeads * dKv; }

    // A small encoder for joint training on a CPU: D 128, 4 heads of 32, FF 256, 3 layers.
    static T5Config small(int vocabSize);

    // Every field above, by its HF name.
    nlohmann::json toJson() const;
    // Strict: every field required, unknown fields rejected; errors name WHERE and the field.
    static T5Config fromJson(const nlohmann::json& json, const std::string& where);
    // A Hugging Face config.json: fields not listed above (decoder, architectures, ...) are
    // ignored; relative_attention_num_buckets/max_distance, layer_norm_epsilon and dropout_rate
    // may be absent (HF defaults); feed_forward_proj absent means the original T5's "relu" (refused).
    static T5Config fromHfConfig(const nlohmann::json& json, const std::string& where);
};

}  // namespace momask::model
