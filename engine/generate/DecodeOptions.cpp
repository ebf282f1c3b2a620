#include "engine/generate/DecodeOptions.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/util/Error.h"

namespace momask::generate {

void DecodeOptions::validate() const {
    if (steps < 1) throw Error("decode option 'steps': must be >= 1, got " + std::to_string(steps));
    if (!std::isfinite(guidanceScale)) throw Error("decode option 'guidance_scale': must be finite");
    if (!(temperature > 0.0) || !std::isfinite(temperature)) {
        throw Error("decode option 'temperature': must be > 0, got " + std::to_string(temperature));
    }
    if (!(choiceTemperature >= 0.0) || !std::isfinite(choiceTemperature)) {
        throw Error("decode option 'choice_temperature': must be >= 0, got " + std::to_string(choiceTemperature));
    }
    if (scales < 0) throw Error("decode option 'scales': must be >= 0, got " + std::to_string(scales));
    if (!(topKRatio >= 0.0 && topKRatio < 1.0)) {
        throw Error("decode option 'top_k_ratio': must be in [0, 1), got " + std::to_string(topKRatio));
    }
}

int64_t topKCodes(double topKRatio, int64_t codebookSize) {
    return std::clamp<int64_t>(static_cast<int64_t>(std::ceil((1.0 - topKRatio) * static_cast<double>(codebookSize))), 1,
                               codebookSize);
}

}  // namespace momask::generate
