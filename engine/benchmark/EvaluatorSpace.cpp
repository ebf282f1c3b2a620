#include "engine/benchmark/EvaluatorSpace.h"

#include <algorithm>

#include "engine/model/ModelDirectory.h"
#include "engine/util/Error.h"

namespace momask::benchmark {

namespace {

constexpr int64_t kChunk = 128;

torch::Tensor statsRow(const std::vector<float>& values) {
    return torch::tensor(values, torch::kFloat32);
}

}  // namespace

EvaluatorSpace EvaluatorSpace::load(const std::filesystem::path& dir) {
    const model::ModelDirectory directory(dir);
    directory.require(model::ModelPart::Stats);
    features::FeatureStats stats = features::FeatureStats::load(directory.file(model::ModelPart::Stats));
    features::FeatureCodec codec(directory.skeleton());
    if (stats.layout().dim() != codec.layout().dim())
        throw Error(directory.file(model::ModelPart::Stats).string() + ": " + std::to_string(stats.layout().dim()) +
                    " dims, the skeleton of " + directory.configFile().string() + " gives " + std::to_string(codec.layout().dim()));
    return EvaluatorSpace(model::MotionTextEvaluator(model::MotionTextEvaluatorImpl::load(dir)), std::move(stats), std::move(codec));
}

EvaluatorSpace::EvaluatorSpace(model::MotionTextEvaluator evaluator, features::FeatureStats stats, features::FeatureCodec codec)
    : evaluator_(std::move(evaluator)), stats_(std::move(stats)), codec_(std::move(codec)) {
    evaluator_->eval();
}

torch::Tensor EvaluatorSpace::rowsOf(const motion::Motion& motion) const {
    features::FeatureRows rows = codec_.encode(motion);
    stats_.normalise(rows);
    return torch::from_blob(rows.values.data(), {rows.frames, rows.layout.dim()}, torch::kFloat32).clone();
}

torch::Tensor EvaluatorSpace::fromStats(const torch::Tensor& rows, const features::FeatureStats& from) const {
    const torch::Tensor raw = rows * statsRow(from.stddev()) + statsRow(from.mean());
    return (raw - statsRow(stats_.mean())) / statsRow(stats_.stddev());
}

torch::Tensor EvaluatorSpace::toStats(const torch::Tensor& rows, const features::FeatureStats& to) const {
    const torch::Tensor raw = rows * statsRow(stats_.stddev()) + statsRow(stats_.mean());
    return (raw - statsRow(to.mean())) / statsRow(to.stddev());
}

Embeddings EvaluatorSpace::embedMotions(const MotionSet& motions) {
    torch::NoGradGuard noGrad;
    std::vector<torch::Tensor> h0, mean;
    const int64_t count = motions.features.size(0);
    for (int64_t start = 0; start < count; start += kChunk) {
        const int64_t n = std::min(kChunk, count - start);
        const torch::Tensor lengths = motions.lengths.narrow(0, start, n);
        const int64_t frames = lengths.max().item<int64_t>();
        const model::LatentDistribution d =
            evaluator_->encodeMotion(motions.features.narrow(0, start, n).narrow(1, 0, frames), lengths);
        h0.push_back(d.h0);
        mean.push_back(d.mean);
    }
    return {torch::cat(h0), torch::cat(mean)};
}

Embeddings EvaluatorSpace::embedTexts(const std::vector<std::string>& captions) {
    torch::NoGradGuard noGrad;
    std::vector<torch::Tensor> h0, mean;
    for (size_t start = 0; start < captions.size(); start += kChunk) {
        const size_t end = std::min(captions.size(), start + static_cast<size_t>(kChunk));
        const model::LatentDistribution d =
            evaluator_->encodeText(std::vector<std::string>(captions.begin() + start, captions.begin() + end));
        h0.push_back(d.h0);
        mean.push_back(d.mean);
    }
    return {torch::cat(h0), torch::cat(mean)};
}

MotionSet padMotions(const std::vector<torch::Tensor>& rows) {
    if (rows.empty()) throw Error("padMotions: no motion");
    int64_t frames = 0;
    for (const torch::Tensor& r : rows) frames = std::max(frames, r.size(0));
    MotionSet set{torch::zeros({static_cast<int64_t>(rows.size()), frames, rows.front().size(1)}),
                  torch::empty({static_cast<int64_t>(rows.size())}, torch::kInt64)};
    for (size_t i = 0; i < rows.size(); ++i) {
        set.features[static_cast<int64_t>(i)].narrow(0, 0, rows[i].size(0)).copy_(rows[i]);
        set.lengths[static_cast<int64_t>(i)] = rows[i].size(0);
    }
    return set;
}

}  // namespace momask::benchmark
