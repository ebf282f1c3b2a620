#pragma once
// A tiny randomly initialised model directory on the Bandai-like test character (21 joints,
// D = 260): tokenizer width 32, K 32, scales {4, 2, 1} (16-frame unit), at most 64 frames;
// transformer d 32, 1 layer; T5 d 24, 1 layer; refiner width 16. Written in well under a second.
#include <filesystem>

#include "engine/SyntheticMotion.h"
#include "engine/generate/RandomModel.h"

namespace momask::test {

inline generate::RandomModelParts tinyModelParts() {
    generate::RandomModelParts parts = generate::RandomModelParts::defaults(21);
    parts.tokenizer.width = 32;
    parts.tokenizer.codeDim = 16;
    parts.tokenizer.codebookSize = 32;
    parts.tokenizer.attentionHeads = 2;
    parts.tokenizer.maxFrames = 64;
    parts.tokenizer.scales = {4, 2, 1};
    parts.transformer.tokenEmbeddingDim = 16;
    parts.transformer.modelDim = 32;
    parts.transformer.layers = 1;
    parts.transformer.heads = 2;
    parts.transformer.feedForwardDim = 64;
    parts.transformer.maxPositions = 128;
    parts.textEncoder.dModel = 24;
    parts.textEncoder.dKv = 8;
    parts.textEncoder.numHeads = 3;
    parts.textEncoder.dFf = 48;
    parts.textEncoder.numLayers = 1;
    parts.refiner->width = 16;
    parts.refiner->dilations = {3, 1};
    parts.textVocabulary = 80;
    return parts;
}

// Writes the tiny model into `dir` and returns `dir`.
inline std::filesystem::path writeTinyModel(const std::filesystem::path& dir, uint64_t seed = 7) {
    generate::writeRandomModel(dir, bandaiLikeCharacter().skeleton, 30.0f, tinyModelParts(), seed);
    return dir;
}

}  // namespace momask::test
