#pragma once
// What Generator::generate is asked for and what it gives back: plain values that can be handed
// between threads.
#include <string>
#include <vector>

#include "engine/generate/DecodeOptions.h"
#include "engine/lexicon/PromptReworder.h"
#include "engine/motion/Motion.h"

namespace momask::generate {

struct GenerationOptions {
    DecodeOptions decoding;     // steps L (16), guidance scale (4), temperature, top-k ratio, seed (spec §4)
    int samplesPerPrompt = 1;   // motions per prompt, all decoded in the same batch (>= 1)
    bool refine = true;         // apply the model's root refiner when it has one (spec §4.4)
    bool plantFeet = true;      // hold each foot still where the model's own contact dims say it is down
                                // (FootPlanter, two-bone IK on the legs), after the refiner
    bool rewordPrompts = true;  // read each prompt in the words the model's captions had, when the model
                                // has caption_words.txt (PromptReworder.h: "hoists" -> "lifts")
    bool condensePrompts = true;  // first leave out the clauses and phrases that say nothing about the body
                                  // (PromptCondenser.h: "walks along a brick alley in the rain" -> "walks"),
                                  // when WordNet's data is installed

    void validate() const;      // throws momask::Error naming the option
};

struct GenerationRequest {
    std::vector<std::string> prompts;   // B >= 1 non-empty texts, decoded together in one batch
    double seconds = 0.0;               // duration of every motion, > 0; see Generator::framesFor
    GenerationOptions options;
};

// Regenerates a time range of an existing clip with a (new) prompt: temporal inpainting over every
// token scale (InpaintWindow.h), put back so the frames outside the range stay the clip's
// (InpaintComposer.h). Used for "regenerate selection" and for model in-betweening on the timeline.
struct InpaintRequest {
    motion::Motion clip;                 // on the model skeleton (joint names, order) at the model fps
    int firstFrame = 0, lastFrame = 0;   // the window [first, last) of clip frames to regenerate
    std::string prompt;                  // what the window should show
    GenerationOptions options;           // samplesPerPrompt = variants of the window
    int fadeFrames = 4;                  // crossfade at each inner edge of the window
    int keepScales = 0;                  // inside the window too, keep the clip's tokens of the coarsest
                                         // keepScales scales (InpaintWindow.h): 0 regenerates every scale
};

// Wall-clock milliseconds of each stage of one generate() call.
struct GenerationTimings {
    double textEncodingMs = 0.0;   // caption tokenizer + text encoder
    double transformerMs = 0.0;    // masked decoding: text keys/values + every step (both CFG branches)
    double decodingMs = 0.0;       // motion tokenizer decode + de-normalisation + FeatureCodec decode
    double refinementMs = 0.0;     // re-extracting features + root refiner + decoding again, then foot
                                   // planting (0 without either)

    double totalMs() const { return textEncodingMs + transformerMs + decodingMs + refinementMs; }
};

struct GeneratedMotion {
    int prompt = 0;   // index into GenerationRequest::prompts
    int sample = 0;   // 0 .. samplesPerPrompt - 1
    motion::Motion motion;   // on the model skeleton at the model fps, canonical placement
};

struct GenerationResult {
    DecodeStatus status = DecodeStatus::Completed;
    int stepsCompleted = 0;
    int frames = 0;                        // frames of every motion
    bool refined = false;                  // the root refiner was applied
    bool feetPlanted = false;              // the feet were planted (GenerationOptions::plantFeet)
    std::vector<lexicon::Rewording> readings;   // per prompt, what the text encoder read (GenerationOptions::
                                                // condensePrompts, rewordPrompts; the prompt itself when off)
    std::vector<GeneratedMotion> motions;  // prompt-major (p0 s0, p0 s1, ..., p1 s0, ...); empty when cancelled
                                           // (inpainting: the whole clip per variant)
    GenerationTimings timings;
};

}  // namespace momask::generate
