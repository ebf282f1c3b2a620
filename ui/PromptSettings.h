#pragma once
// The prompt panel's knobs (PromptPanel), which the app also remembers between runs
// (StudioSettings, all but the prompt text): plain values, in a header of their own so that the
// settings file can be read without the generator's headers. request() is defined with the panel
// (ui/PromptPanel.cpp); its callers include engine/generate/GenerationRequest.h.
#include <string>

namespace momask::generate {
struct GenerationRequest;
}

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

}  // namespace momask::ui
