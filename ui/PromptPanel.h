#pragma once
// The prompt panel: what to generate (text, duration, seed, steps, guidance, variants) and the
// Generate / Cancel button. It only edits settings and reports the button; StudioApp starts the job.
#include <string>

#include "engine/generate/GenerationRequest.h"

namespace momask::ui {

struct PromptSettings {
    std::string prompt = "a person walks forward, stops, and waves with the right hand";
    float seconds = 4.0f;      // duration of every variant
    int seed = 1;              // random seed of the decoding (all variants come from one batch)
    int steps = 16;            // decoding steps L
    float guidance = 4.0f;     // classifier-free guidance scale s (1 = off)
    int variants = 1;          // motions decoded together for the same prompt

    // The request the Generate button sends (validated by the generator, not here).
    generate::GenerationRequest request() const;
};

class PromptPanel {
public:
    enum class Action { None, Generate, Cancel };

    PromptSettings& settings() { return settings_; }
    // Draws into the current ImGui window. busy: a generation is loading or running (the button
    // reads Cancel); maxSeconds: the model's longest clip (0 while unknown).
    Action draw(bool busy, double maxSeconds);

private:
    PromptSettings settings_;
    char text_[2048] = {};
    bool textSynced_ = false;   // text_ holds settings_.prompt
};

}  // namespace momask::ui
