#include "engine/generate/GenerationRequest.h"

#include "engine/util/Error.h"

namespace momask::generate {

void GenerationOptions::validate() const {
    decoding.validate();
    if (samplesPerPrompt < 1)
        throw Error("generation option 'samples_per_prompt': must be >= 1, got " + std::to_string(samplesPerPrompt));
}

}  // namespace momask::generate
