#pragma once
// A model directory, the unit users share (ARCHITECTURE.md):
//   config.json             {"format": 1, "skeleton": {...}, "fps": 30, "features": {...},
//                            "tokenizer": {...}, "transformer": {...}, "text_encoder": {...}, "refiner": {...}}
//                            one section per part, each written by that part's trainer
//   stats.safetensors       feature mean/std (FeatureStats)
//   tokenizer.model         sentencepiece model of the captions
//   caption_words.txt       the words of those captions with their counts (CaptionVocabulary.h; optional:
//                           without it prompts are read as written, not reworded)
//   tokenizer.safetensors   MotionTokenizer weights + codebook
//   text_encoder.safetensors, transformer.safetensors, refiner.safetensors (optional)
//   evaluator.safetensors   the motion-text evaluator (its own directory: stats, tokenizer.model, this)
//   MODEL.md                data, licence, commands, time, metrics
// Sections are plain JSON so that this file needs no part's types; each part parses its own
// section with its Config::fromJson. Every write is atomic (temp file + rename) and keeps the
// other sections, so trainers can finish one part at a time.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/motion/Skeleton.h"

namespace momask::model {

enum class ModelPart { Stats, TextTokenizer, MotionTokenizer, TextEncoder, Transformer, Refiner, Evaluator, CaptionWords };

class ModelDirectory {
public:
    static constexpr int kFormat = 1;

    explicit ModelDirectory(std::filesystem::path dir);

    const std::filesystem::path& path() const { return dir_; }
    std::filesystem::path configFile() const { return dir_ / "config.json"; }
    std::filesystem::path file(ModelPart part) const;
    bool has(ModelPart part) const;
    // Throws momask::Error naming the directory, the missing file and the command that makes it.
    void require(ModelPart part) const;

    // The whole config.json ({} when there is none yet). Errors name the file and what is wrong.
    nlohmann::json config() const;
    // config()[name]; throws momask::Error naming the file and section when absent.
    nlohmann::json section(const std::string& name) const;
    bool hasSection(const std::string& name) const;
    // Sets one section and rewrites config.json atomically; creates the directory if needed.
    void setSection(const std::string& name, const nlohmann::json& value) const;

    // The skeleton and frame rate the model was trained on (sections "skeleton" and "fps").
    motion::Skeleton skeleton() const;
    float fps() const;
    void setSkeleton(const motion::Skeleton& skeleton, float fps) const;

private:
    std::filesystem::path dir_;
};

// The skeleton as JSON: [{"name", "parent", "offset": [x, y, z], "rotation_order", "end_site"?}, ...].
nlohmann::json skeletonToJson(const motion::Skeleton& skeleton);
motion::Skeleton skeletonFromJson(const nlohmann::json& json, const std::string& where);


}  // namespace momask::model
