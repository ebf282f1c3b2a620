#pragma once
// A user-brought Hugging Face T5 v1.1 checkpoint directory (e.g. google/t5-v1_1-base):
//   config.json        HF T5Config (see T5Config::fromHfConfig)
//   model.safetensors  F32, F16 or BF16; encoder tensors "encoder.block.{i}.layer.0.SelfAttention.{q,k,v,o}.weight",
//                      "encoder.block.0.layer.0.SelfAttention.relative_attention_bias.weight",
//                      "encoder.block.{i}.layer.{0,1}.layer_norm.weight",
//                      "encoder.block.{i}.layer.1.DenseReluDense.{wi_0,wi_1,wo}.weight",
//                      "encoder.final_layer_norm.weight" and the embedding as "shared.weight" or
//                      "encoder.embed_tokens.weight"; decoder and lm_head tensors are ignored
//   spiece.model       the sentencepiece tokenizer (its pieces must fit the embedding)
// A single model.safetensors only (a sharded checkpoint must be merged first).
#include <filesystem>

#include "engine/model/SentencePiece.h"
#include "engine/model/T5Config.h"
#include "engine/model/T5Encoder.h"

namespace momask::model {

struct T5HfCheckpoint {
    T5Config config;
    T5Encoder encoder;        // weights loaded (float32), eval mode
    SentencePiece tokenizer;  // spiece.model
};

// Throws momask::Error naming the missing file, the missing tensor or the tensor with the
// wrong shape (as "encoder.block.3.layer.1.DenseReluDense.wo.weight").
T5HfCheckpoint loadT5HfCheckpoint(const std::filesystem::path& dir);

}  // namespace momask::model
