#include "engine/benchmark/GeneratedSource.h"

#include <map>

#include "engine/util/Error.h"

namespace momask::benchmark {

GeneratedSource::GeneratedSource(std::string name, std::shared_ptr<model::MotionModel> model,
                                 generate::DecodeOptions decoding, const EvaluatorSpace& space)
    : name_(std::move(name)), model_(model), generator_(std::move(model)), decoding_(decoding), space_(space) {}

std::vector<torch::Tensor> GeneratedSource::generateRows(const std::vector<std::string>& captions, const std::vector<int>& frames,
                                                         int perText, uint64_t seed) {
    std::map<int, std::vector<size_t>> byLength;
    for (size_t i = 0; i < captions.size(); ++i) byLength[frames[i]].push_back(i);
    std::vector<torch::Tensor> rows(captions.size() * static_cast<size_t>(perText));
    for (const auto& [length, members] : byLength) {
        generate::GenerationRequest request;
        for (size_t i : members) request.prompts.push_back(captions[i]);
        request.seconds = static_cast<double>(length) / model_->fps();
        request.options.decoding = decoding_;
        request.options.decoding.seed = seed + static_cast<uint64_t>(length);
        request.options.samplesPerPrompt = perText;
        request.options.refine = false;
        request.options.plantFeet = false;
        const generate::GenerationResult result = generator_.generate(request);
        for (const generate::GeneratedMotion& g : result.motions)
            rows[members[static_cast<size_t>(g.prompt)] * static_cast<size_t>(perText) + static_cast<size_t>(g.sample)] =
                space_.rowsOf(g.motion);
    }
    return rows;
}

MotionSet GeneratedSource::motionsFor(const TestBatch& batch, uint64_t seed) {
    std::vector<int> frames;
    for (int64_t i = 0; i < batch.real.lengths.size(0); ++i) frames.push_back(static_cast<int>(batch.real.lengths[i].item<int64_t>()));
    return padMotions(generateRows(batch.captions, frames, 1, seed));
}

MotionSet GeneratedSource::variationsFor(const std::vector<std::string>& captions, const std::vector<int>& frames, int perText,
                                         uint64_t seed) {
    return padMotions(generateRows(captions, frames, perText, seed));
}

}  // namespace momask::benchmark
