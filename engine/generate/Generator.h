#pragma once
// Text to motion with a loaded model (ARCHITECTURE "The way data flows"):
//   prompts -> PromptReworder (words the captions lacked -> their nearest WordNet neighbour the
//   captions had, when the model has caption_words.txt) -> TextEncoder (once per distinct prompt) -> MaskedDecoder (L steps, CFG; one batch of
//   prompts x samplesPerPrompt) -> MotionTokenizer::decode -> de-normalise (FeatureStats) ->
//   FeatureCodec::decode (canonical placement: root starts at XZ = 0 facing +Z, floor at y = 0)
//   -> optional root refiner (spec §4.4: re-extract features from the decoded motion, normalise,
//   replace the root XZ velocity dims 1-2 with the refiner's prediction, de-normalise, decode again)
//   -> optional foot planting: each foot held where the tokenizer's decoded contact dims (> 0.5) say it
//   is down, by two-bone IK on the legs (FootPlanter). The tokenizer reconstructs the body to ~4 cm but
//   smears the stance: on the val split's stepping clips the median foot skate goes from 4 to 25 cm/s
//   and only half still step; planted from their own contact dims, 69 of 72 step
//   (`momask eval tokenizer`, docs/RESULTS.md).
//
// Runs on the calling thread (the app's worker); holds no global state. Progress: onStep gets an
// immutable GenerationProgress after every decoding step (per-scale fixed fractions and tokens of
// every motion of the batch, in GenerationResult::motions order). Cancellation: `cancel` is read
// before every step and between stages; a cancelled call returns status Cancelled and no motions.
// Reproducible: the same request (prompts, seconds, options, seed) gives the same motions.
// One generate() at a time per MotionModel (its modules are shared).
#include <atomic>
#include <memory>

#include "engine/generate/GenerationRequest.h"
#include "engine/generate/MaskedDecoder.h"
#include "engine/model/MotionModel.h"

namespace momask::generate {

class Generator {
public:
    explicit Generator(std::shared_ptr<model::MotionModel> model);

    const model::MotionModel& model() const { return *model_; }

    // Frames for a duration: seconds * fps rounded to the nearest multiple of the model's frame unit,
    // clamped to [frame unit, max frames]. Throws momask::Error unless seconds is finite and > 0.
    int framesFor(double seconds) const;

    // Throws momask::Error for an empty prompt list, an empty prompt or invalid options.
    GenerationResult generate(const GenerationRequest& request, const ProgressCallback& onStep = {},
                              const std::atomic<bool>* cancel = nullptr);
    // The same pipeline with the tokens outside the window kept (encoded from the clip by the
    // motion tokenizer; progress counts them as fixed from the start). Throws momask::Error for a clip
    // on another skeleton or frame rate, a window outside the clip or longer than the model's
    // longest motion, an empty prompt or invalid options.
    GenerationResult inpaint(const InpaintRequest& request, const ProgressCallback& onStep = {},
                             const std::atomic<bool>* cancel = nullptr);

private:
    // Text features for `prompts` (reworded as `options` ask; result.readings), each repeated
    // `samples` times, with latent length n per row; sets result.timings.textEncodingMs.
    DecodeRequest textRequest(const std::vector<std::string>& prompts, int samples, int latentLength,
                              const GenerationOptions& options, GenerationResult& result);
    // Masked decoding of `request`, then motionsFromTokens; sets the result's status, steps and
    // timings. Empty (status Cancelled) when cancelled.
    std::vector<motion::Motion> decodeMotions(const DecodeRequest& request, const GenerationOptions& options, int latentLength,
                                              int frames, GenerationResult& result, const ProgressCallback& onStep,
                                              const std::atomic<bool>* cancel);
    // Decoded tokens [B, S] -> B motions of `frames` frames (canonical placement), refined and with
    // feet planted as `options` ask. Empty when cancelled before the refiner.
    std::vector<motion::Motion> motionsFromTokens(const torch::Tensor& tokens, int latentLength, int frames,
                                                  const GenerationOptions& options,
                                                  GenerationResult& result, const std::atomic<bool>* cancel);

    // The root refiner's trajectory for each motion (features re-extracted, dims 1-2 replaced, decoded again).
    void refineRoots(std::vector<motion::Motion>& motions);

    std::shared_ptr<model::MotionModel> model_;
};

}  // namespace momask::generate
