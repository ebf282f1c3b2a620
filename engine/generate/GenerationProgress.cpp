#include "engine/generate/GenerationProgress.h"

namespace momask::generate {

double GenerationProgress::promptFraction(size_t prompt) const {
    size_t fixed = 0;
    size_t valid = 0;
    for (const auto& tokens : prompts.at(prompt).scaleTokens) {
        valid += tokens.size();
        for (int32_t code : tokens) fixed += code >= 0 ? 1 : 0;
    }
    return valid == 0 ? 1.0 : static_cast<double>(fixed) / static_cast<double>(valid);
}

}  // namespace momask::generate
