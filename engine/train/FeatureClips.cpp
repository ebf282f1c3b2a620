#include "engine/train/FeatureClips.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "engine/data/Clip.h"
#include "engine/util/Error.h"

namespace momask::train {

namespace {

// Raw feature rows of dataset.clips[indices[i]], in the order of `indices`.
std::vector<features::FeatureRows> encodeAll(const data::Dataset& dataset, const std::vector<size_t>& indices,
                                             const features::FeatureCodec& codec, int workers) {
    std::vector<features::FeatureRows> rows(indices.size());
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    const auto work = [&] {
        for (size_t i = next++; i < indices.size(); i = next++) {
            const data::Clip& clip = dataset.clips[indices[i]];
            try {
                rows[i] = codec.encode(clip.motion);
            } catch (const Error& e) {
                const std::lock_guard<std::mutex> lock(failureMutex);
                if (!failure) failure = std::make_exception_ptr(Error("clip " + clip.id + ": " + e.what()));
                next = indices.size();
            }
        }
    };
    std::vector<std::thread> threads;
    for (int w = 1; w < std::max(workers, 1); ++w) threads.emplace_back(work);
    work();
    for (std::thread& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);
    return rows;
}

std::vector<size_t> captioned(const data::Dataset& dataset, data::Split split, int& withoutCaptions) {
    std::vector<size_t> kept;
    withoutCaptions = 0;
    for (size_t i : dataset.indicesOf(split)) {
        if (dataset.clips[i].captions.empty())
            ++withoutCaptions;
        else
            kept.push_back(i);
    }
    return kept;
}

FeatureClips normalised(const data::Dataset& dataset, const std::vector<size_t>& indices,
                        std::vector<features::FeatureRows>& rows, const features::FeatureStats& stats, int withoutCaptions) {
    FeatureClips out;
    out.layout = stats.layout();
    out.withoutCaptions = withoutCaptions;
    out.clips.reserve(indices.size());
    for (size_t i = 0; i < indices.size(); ++i) {
        const data::Clip& clip = dataset.clips[indices[i]];
        features::FeatureRows& r = rows[i];
        stats.normalise(r);
        FeatureClip c;
        c.id = clip.id;
        for (const data::Caption& caption : clip.captions) {
            c.captions.push_back(caption.text);
            c.humanCaptions = c.humanCaptions || caption.human;
        }
        c.labels = clip.labels;
        c.rows = torch::from_blob(r.values.data(), {r.frames, r.layout.dim()}, torch::kFloat32).clone();
        std::vector<float>().swap(r.values);
        out.clips.push_back(std::move(c));
    }
    return out;
}

}  // namespace

int64_t FeatureClips::frames() const {
    int64_t total = 0;
    for (const FeatureClip& c : clips) total += c.rows.size(0);
    return total;
}

TrainingData prepareTrainingData(const data::Dataset& dataset, const features::FeatureCodec& codec,
                                 const features::FeatureStats* stats, int workers) {
    int trainUncaptioned = 0, valUncaptioned = 0;
    const std::vector<size_t> trainIndices = captioned(dataset, data::Split::Train, trainUncaptioned);
    const std::vector<size_t> valIndices = captioned(dataset, data::Split::Val, valUncaptioned);
    if (trainIndices.empty()) throw Error("dataset: no captioned clip in the train split");
    if (valIndices.empty()) throw Error("dataset: no captioned clip in the val split (validation needs one)");
    if (stats && stats->layout().joints != codec.layout().joints)
        throw Error("feature stats are for " + std::to_string(stats->layout().joints) + " joints, the dataset's skeleton has " +
                    std::to_string(codec.layout().joints));

    std::vector<features::FeatureRows> trainRows = encodeAll(dataset, trainIndices, codec, workers);
    std::vector<features::FeatureRows> valRows = encodeAll(dataset, valIndices, codec, workers);
    TrainingData data;
    if (stats) {
        data.stats = *stats;
    } else {
        features::FeatureStats::Accumulator accumulator(codec.layout());
        for (const features::FeatureRows& r : trainRows) accumulator.add(r);
        data.stats = accumulator.finish();
    }
    data.train = normalised(dataset, trainIndices, trainRows, data.stats, trainUncaptioned);
    data.val = normalised(dataset, valIndices, valRows, data.stats, valUncaptioned);
    return data;
}

FeatureClips prepareSplit(const data::Dataset& dataset, data::Split split, const features::FeatureCodec& codec,
                          const features::FeatureStats& stats, int workers) {
    if (stats.layout().joints != codec.layout().joints)
        throw Error("feature stats are for " + std::to_string(stats.layout().joints) + " joints, the dataset's skeleton has " +
                    std::to_string(codec.layout().joints));
    int uncaptioned = 0;
    const std::vector<size_t> indices = captioned(dataset, split, uncaptioned);
    std::vector<features::FeatureRows> rows = encodeAll(dataset, indices, codec, workers);
    return normalised(dataset, indices, rows, stats, uncaptioned);
}

features::FeatureRows denormalisedRows(const torch::Tensor& rows, const features::FeatureStats& stats) {
    const torch::Tensor cpu = rows.to(torch::kCPU, torch::kFloat32).contiguous();
    features::FeatureRows r;
    r.layout = stats.layout();
    r.frames = static_cast<int>(cpu.size(0));
    r.values.assign(cpu.data_ptr<float>(), cpu.data_ptr<float>() + cpu.numel());
    stats.denormalise(r);
    return r;
}

motion::Motion decodeNormalisedRows(const torch::Tensor& rows, const features::FeatureStats& stats,
                                    const features::FeatureCodec& codec) {
    return codec.decode(denormalisedRows(rows, stats), data::kDatasetFps);
}

}  // namespace momask::train
