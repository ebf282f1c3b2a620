#include "engine/train/ReconstructionEvaluation.h"

#include <algorithm>

#include "engine/data/Clip.h"
#include "engine/data/MotionFacts.h"
#include "engine/features/RoundTrip.h"
#include "engine/timeline/FootPlanter.h"
#include "engine/util/Median.h"

namespace momask::train {

namespace {

motion::Motion rootAtOrigin(motion::Motion m) {
    for (int t = 0; t < m.frameCount(); ++t) m.rootPosition(t) = glm::vec3(0.0f);
    return m;
}

// Per-clip gait facts of the stepping clips, reduced to GaitKept's medians at the end.
struct GaitSamples {
    int stillStepping = 0, steppingPlanted = 0;
    std::vector<double> truthSkate, guessSkate, plantedSkate, truthSpeed, guessSpeed;

    // `t`: the facts of a stepping clip; `g` and `p`: of its reconstruction, raw and planted.
    void add(const data::MotionFacts& t, const data::MotionFacts& g, const data::MotionFacts& p) {
        stillStepping += g.stepping ? 1 : 0;
        steppingPlanted += p.stepping ? 1 : 0;
        truthSkate.push_back(t.footSkateCmPerSecond);
        guessSkate.push_back(g.footSkateCmPerSecond);
        plantedSkate.push_back(p.footSkateCmPerSecond);
        truthSpeed.push_back(t.meanSpeedMetersPerSecond());
        guessSpeed.push_back(g.meanSpeedMetersPerSecond());
    }
    GaitKept summary() const {
        return {static_cast<int>(truthSkate.size()), stillStepping, steppingPlanted, median(truthSkate), median(guessSkate),
                median(plantedSkate), median(truthSpeed), median(guessSpeed)};
    }
};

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
    GaitSamples gait;
    const timeline::FootPlanter planter(codec.skeleton());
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
        const data::MotionFacts truthFacts = data::analyseMotion(truth);
        for (int k = 1; k <= scaleCount; ++k) {
            std::vector<torch::Tensor> prefix = tokens;
            for (int i = k; i < scaleCount; ++i) prefix[static_cast<size_t>(i)] = torch::full_like(tokens[static_cast<size_t>(i)], -1);
            const features::FeatureRows decoded = denormalisedRows(tokenizer->decode(prefix, lengths)[0], stats);
            const motion::Motion guess = codec.decode(decoded, data::kDatasetFps);
            ScalePrefixError& e = report.prefixes[static_cast<size_t>(k - 1)];
            e.mpjpeCm += features::comparePositions(truth, guess).meanCm;
            e.bodyMpjpeCm += features::comparePositions(truthBody, rootAtOrigin(guess)).meanCm;
            if (!truthFacts.stepping) continue;
            // Planted where the reconstruction's own contact dims say its feet are down.
            motion::Motion planted = guess;
            planter.plant(planted, timeline::FootPlanter::contacts(decoded));
            const data::MotionFacts guessFacts = data::analyseMotion(guess), plantedFacts = data::analyseMotion(planted);
            e.stillStepping += guessFacts.stepping ? 1 : 0;
            e.steppingPlanted += plantedFacts.stepping ? 1 : 0;
            if (k == scaleCount) gait.add(truthFacts, guessFacts, plantedFacts);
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
    report.gait = gait.summary();
    return report;
}

}  // namespace momask::train
