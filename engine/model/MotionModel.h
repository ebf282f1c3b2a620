#pragma once
// Every part of a model directory (ModelDirectory.h), loaded together for inference: the
// sentencepiece caption tokenizer and text encoder, the motion tokenizer, the masked transformer,
// the feature statistics and codec, the root refiner when the directory has one, and the prompt
// reworder when it has caption_words.txt and WordNet's data is installed.
//
// Weights are read into CPU float32 modules whatever device and dtype they were trained with, then
// moved to the requested device (CUDA only when torch::cuda::is_available()). Every module is put
// in eval mode. The parts are checked against each other (feature dim, codebook, token layout, text
// width); a missing part is a momask::Error naming the directory, the file and the command that
// makes it (`momask train ...`).
//
// Lengths: frames at fps(); a generated clip has a multiple of frameUnit() frames, at most
// maxFrames() (the motion tokenizer's maxFrames; latent steps = frames / 2^downSampling).
//
// Modules are not thread-safe: run one inference at a time per MotionModel.
#include <filesystem>
#include <memory>
#include <string>

#include <torch/torch.h>

#include "engine/features/FeatureCodec.h"
#include "engine/features/FeatureStats.h"
#include "engine/lexicon/PromptReworder.h"
#include "engine/model/MaskedTransformer.h"
#include "engine/model/ModelDirectory.h"
#include "engine/model/MotionTokenizer.h"
#include "engine/model/RootRefiner.h"
#include "engine/model/TextEncoder.h"
#include "engine/util/AssetPaths.h"

namespace momask::model {

enum class InferenceDevice { Cpu, Cuda };
// "cpu" | "cuda"; throws momask::Error naming `where` otherwise.
InferenceDevice inferenceDeviceFromName(const std::string& name, const std::string& where);

class MotionModel {
public:
    // Throws momask::Error for a missing directory or part, a config that does not parse, parts that
    // do not fit together, or InferenceDevice::Cuda without a usable CUDA device.
    static MotionModel load(const std::filesystem::path& dir, InferenceDevice device = InferenceDevice::Cpu);

    const ModelDirectory& directory() const { return directory_; }
    torch::Device device() const { return device_; }
    const motion::Skeleton& skeleton() const { return codec_.skeleton(); }
    float fps() const { return fps_; }
    int maxFrames() const { return tokenizer_->config().maxFrames; }
    int frameUnit() const { return tokenizer_->config().frameMultiple(); }

    const features::FeatureCodec& codec() const { return codec_; }
    const features::FeatureStats& stats() const { return stats_; }
    TextEncoder& textEncoder() { return textEncoder_; }
    MotionTokenizer& tokenizer() { return tokenizer_; }
    MaskedTransformer& transformer() { return transformer_; }
    bool hasRefiner() const { return !refiner_.is_empty(); }
    RootRefiner& refiner() { return refiner_; }   // empty (nullptr) without refiner.safetensors
    // The model's caption words with WordNet; nullptr without caption_words.txt or WordNet's data.
    const lexicon::PromptReworder* reworder() const { return reworder_.get(); }

private:
    MotionModel(ModelDirectory directory, float fps, features::FeatureCodec codec);

    ModelDirectory directory_;
    torch::Device device_{torch::kCPU};
    float fps_;
    features::FeatureCodec codec_;
    features::FeatureStats stats_;
    TextEncoder textEncoder_{nullptr};
    MotionTokenizer tokenizer_{nullptr};
    MaskedTransformer transformer_{nullptr};
    RootRefiner refiner_{nullptr};
    std::shared_ptr<const lexicon::PromptReworder> reworder_;
};

// The model directory the product ships, found like every asset (util/AssetPaths.h):
// EXE_DIR/../share/momask/models/default (installed: PREFIX/bin/momask), else the source tree's
// assets/models/default for an executable inside `tree`'s build folder. Throws momask::Error
// naming the places looked in (and --model) when none is a folder.
std::filesystem::path defaultModelDirectory(const std::filesystem::path& executableDir,
                                            const BuildTree& tree = BuildTree::compiledIn());
// The directory of the running executable (/proc/self/exe).
std::filesystem::path executableDirectory();

}  // namespace momask::model
