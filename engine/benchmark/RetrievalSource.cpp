#include "engine/benchmark/RetrievalSource.h"

#include <algorithm>
#include <unordered_map>

#include "engine/benchmark/EmbeddingMetrics.h"
#include "engine/util/Error.h"

namespace momask::benchmark {

RetrievalSource::RetrievalSource(EvaluatorSpace& space, const train::FeatureClips& train) : space_(space), train_(train) {
    std::vector<std::string> captions;
    std::unordered_map<std::string, int> seen;
    for (size_t c = 0; c < train.clips.size(); ++c)
        for (const std::string& caption : train.clips[c].captions)
            if (seen.emplace(caption, static_cast<int>(captions.size())).second) {
                captions.push_back(caption);
                captionClip_.push_back(static_cast<int>(c));
            }
    if (captions.empty()) throw Error("retrieval baseline: the training split has no captions");
    captionDirections_ = unitRows(space_.embedTexts(captions).mean);
}

std::vector<int> RetrievalSource::nearestClips(const std::vector<std::string>& captions) {
    const torch::Tensor query = unitRows(space_.embedTexts(captions).mean);
    const torch::Tensor best = torch::mm(query, captionDirections_.t()).argmax(1);
    std::vector<int> clips;
    for (int64_t i = 0; i < best.size(0); ++i) clips.push_back(captionClip_[static_cast<size_t>(best[i].item<int64_t>())]);
    return clips;
}

MotionSet RetrievalSource::motionsFor(const TestBatch& batch, uint64_t) {
    const std::vector<int> clips = nearestClips(batch.captions);
    std::vector<torch::Tensor> rows;
    for (size_t i = 0; i < clips.size(); ++i) {
        const torch::Tensor& clip = train_.clips[static_cast<size_t>(clips[i])].rows;
        const int64_t frames = std::min(clip.size(0), batch.real.lengths[static_cast<int64_t>(i)].item<int64_t>());
        rows.push_back(clip.narrow(0, 0, frames));
    }
    return padMotions(rows);
}

}  // namespace momask::benchmark
