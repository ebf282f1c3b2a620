#pragma once
// How a generated clip was made, so that "regenerate" can run the same request again (or a changed one).
#include <cstdint>
#include <string>

namespace momask::timeline {

struct GenerationSettings {
    std::string prompt;          // the text the clip was generated from
    float seconds = 4.0f;        // requested length, seconds
    std::uint64_t seed = 0;      // random seed of the decoding
    int steps = 10;              // masked-decoding iterations
    float guidance = 4.0f;       // classifier-free guidance scale

    bool operator==(const GenerationSettings& o) const {
        return prompt == o.prompt && seconds == o.seconds && seed == o.seed && steps == o.steps && guidance == o.guidance;
    }
    bool operator!=(const GenerationSettings& o) const { return !(*this == o); }
};

}  // namespace momask::timeline
