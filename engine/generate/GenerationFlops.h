#pragma once
// Floating-point operations of one generate() call, counted analytically from the model configs
// (a multiply-add is 2 FLOPs; matmuls and convolutions only: norms, activations, softmax and
// sampling are left out). Used by `momask bench generate` to put latencies beside the compute
// floor of the machine (FLOPs / measured matmul rate).
//
// What is counted, as the code runs it:
//   text encoding   T5 encoder over `prompts` captions of `textTokens` (padded) tokens: q, k, v, o
//                   projections, scores and weighted values, gated feed-forward, per layer.
//   transformer     once per call for the 2B guided text rows (MaskedDecoder always builds both
//                   branches): cond_emb, and per cross-attention layer the text keys/values; then
//                   per step, over the S slots a motion of `frames` frames occupies (the transformer
//                   runs only those: S = layout.validTotal(frames / downFactor)) for 2B rows (guided) or B rows
//                   (guidance scale 1): token projection, per layer self-attention (+ cross-
//                   attention to the text, or in_context attention over text + slots) and the
//                   feed-forward, and the output head.
//   decoding        the motion tokenizer's decoder for B motions of `frames` frames: in/out
//                   convolutions, ResBlocks, up-sampling convolutions and attention blocks.
//   refinement      the root refiner's convolutions over B motions of `frames` frames (0 without).
#include "engine/model/RootRefinerConfig.h"
#include "engine/model/T5Config.h"
#include "engine/model/TokenizerConfig.h"
#include "engine/model/TransformerConfig.h"

namespace momask::generate {

struct GenerationFlops {
    double textEncoding = 0.0, transformer = 0.0, decoding = 0.0, refinement = 0.0;
    double total() const { return textEncoding + transformer + decoding + refinement; }
};

struct GenerationShape {
    int prompts = 1;      // distinct captions through the text encoder
    int motions = 1;      // B, motions decoded together
    int textTokens = 1;   // padded caption length (EOS included)
    int frames = 1;       // frames of every motion
    int steps = 16;       // decoding steps L
    bool guided = true;   // guidance scale != 1: both branches at every step
};

// `refiner` may be null (no refinement).
GenerationFlops generationFlops(const model::T5Config& textEncoder, const model::TransformerConfig& transformer,
                                const model::TokenizerConfig& tokenizer, const model::RootRefinerConfig* refiner,
                                const GenerationShape& shape);

}  // namespace momask::generate
