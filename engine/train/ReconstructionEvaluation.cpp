#include "engine/train/ReconstructionEvaluation.h"

#include <algorithm>

#include "engine/data/Clip.h"
#include "engine/features/RoundTrip.h"

namespace momask::train {

namespace {

motion::Motion rootAtOrigin(motion::Motion m) {
    for (int t = 0; t < m.frameCount(); ++t) m.rootPosition(t) = glm::vec3(0.0f);
    return m;
}

}  // namespace

ReconstructionReport evaluateReconstruction(model::MotionTokenizer& tokenizer, const FeatureClips& clips,
                                            const features::FeatureStats& stats, const features::FeatureCodec& codec) {
    torch::NoGradGuard noGrad;
    tokenizer->eval();
    const model::TokenizerConfig& config = tokenizer->config();
    const int unit = config.frameMultiple();
    const int scaleCount = static_cast<int>(config.scales.size());
    const torch::Device device = tokenizer->parameters().front().device();

    ReconstructionReport report;
    report.prefixes.resize(static_cast<size_t>(scaleCount));
    int64_t latentSteps = 0;
    for (const FeatureClip& clip : clips.clips) {
        const int64_t frames = std::min<int64_t>(clip.rows.size(0), config.maxFrames) / unit * unit;
        if (frames == 0) {
            ++report.skippedClips;
            continue;
        }
        const torch::Tensor rows = clip.rows.narrow(0, 0, frames);
        const torch::Tensor input = rows.unsqueeze(0).to(device);
        const torch::Tensor lengths = torch::full({1}, frames, torch::dtype(torch::kLong).device(device));
        const std::vector<torch::Tensor> tokens = tokenizer->encode(input, lengths);
        const motion::Motion truth = decodeNormalisedRows(rows, stats, codec);
        const motion::Motion truthBody = rootAtOrigin(truth);
        for (int k = 1; k <= scaleCount; ++k) {
            std::vector<torch::Tensor> prefix = tokens;
            for (int i = k; i < scaleCount; ++i) prefix[static_cast<size_t>(i)] = torch::full_like(tokens[static_cast<size_t>(i)], -1);
            const torch::Tensor decoded = tokenizer->decode(prefix, lengths)[0];
            const motion::Motion guess = decodeNormalisedRows(decoded, stats, codec);
            ScalePrefixError& e = report.prefixes[static_cast<size_t>(k - 1)];
            e.mpjpeCm += features::comparePositions(truth, guess).meanCm;
            e.bodyMpjpeCm += features::comparePositions(truthBody, rootAtOrigin(guess)).meanCm;
        }
        ++report.clips;
        report.seconds += static_cast<double>(frames) / data::kDatasetFps;
        latentSteps += frames / config.downFactor();
    }
    double tokensPerLatentStep = 0.0;
    for (int k = 1; k <= scaleCount; ++k) {
        ScalePrefixError& e = report.prefixes[static_cast<size_t>(k - 1)];
        e.scales = k;
        tokensPerLatentStep += 1.0 / config.scales[static_cast<size_t>(k - 1)];
        if (report.clips > 0) {
            e.mpjpeCm /= report.clips;
            e.bodyMpjpeCm /= report.clips;
            e.tokensPerSecond = tokensPerLatentStep * static_cast<double>(latentSteps) / report.seconds;
        }
    }
    return report;
}

}  // namespace momask::train
