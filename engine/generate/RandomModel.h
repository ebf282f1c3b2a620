#pragma once
// A complete model directory with randomly initialised weights, in the layout `momask train`
// writes (ModelDirectory.h, train/TrainingStage.h): for speed measurements before any training
// has finished (`momask bench generate --random`) and for tests of the inference path.
//
// The caption tokenizer is a sentencepiece model trained on a few built-in motion captions; the
// statistics are mean 0, std 1 (normalised = raw features). The parts' shared sizes are taken from
// each other: the transformer's layout and codebook from the tokenizer, its text width from the
// text encoder, every feature dim from the skeleton.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/model/RootRefinerConfig.h"
#include "engine/model/T5Config.h"
#include "engine/model/TokenizerConfig.h"
#include "engine/model/TransformerConfig.h"
#include "engine/motion/Skeleton.h"

namespace momask::generate {

struct RandomModelParts {
    model::TokenizerConfig tokenizer;                   // featureDim is set from the skeleton
    model::TransformerConfig transformer;               // layout, codebookSize, textDim are set
    model::T5Config textEncoder;                        // vocabSize is set from the caption tokenizer
    std::optional<model::RootRefinerConfig> refiner;    // featureDim is set; none: no refiner.safetensors
    int textVocabulary = 200;                           // at most this many sentencepiece pieces

    // The default sizes of `momask train` for a skeleton of `joints` joints (refiner included).
    static RandomModelParts defaults(int joints);
    // defaults(joints) with each section the object has replaced whole: "tokenizer", "transformer",
    // "text_encoder" (a T5Config), "refiner" (null: no refiner), "text_vocabulary". A section holds
    // every field of its config, as a model directory's config.json does; the sizes the parts share
    // are then set from each other by writeRandomModel, whatever the section says (see above).
    // momask::Error "WHERE: ..." naming the section and field; unknown sections are refused.
    static RandomModelParts fromJson(const nlohmann::json& json, const std::string& where, int joints);
};

// Writes every file of a model directory into `dir` (created; existing parts are overwritten).
// Weights are drawn from torch's global generator after torch::manual_seed(seed).
void writeRandomModel(const std::filesystem::path& dir, const motion::Skeleton& skeleton, float fps,
                      RandomModelParts parts, uint64_t seed = 1);

}  // namespace momask::generate
