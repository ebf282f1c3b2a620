#include "engine/train/TokenCrops.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <thread>

#include "engine/train/BatchShard.h"
#include "engine/data/CaptionDrafter.h"
#include "engine/data/IrrelevantDetail.h"
#include "engine/data/StableHash.h"
#include "engine/util/Error.h"

namespace momask::train {

namespace {

constexpr uint64_t kPlanStream = 0xC80F5ull, kBatchStream = 0xBA7C4ull;
constexpr int kEncodeBatch = 64;

// One draw of a batch group: the crop and the random choices of its caption, which is written out
// only for the draws of the batch asked for.
struct Draw {
    int64_t crop = 0;
    uint64_t caption = 0;                  // index (mod the crop's caption count)
    bool detail = false;                   // with an irrelevant-detail sentence
    uint64_t detailSeed = 0, placeSeed = 0;
};

struct Planned {
    int clip = 0;
    int64_t start = 0, length = 0;
};

int64_t below(data::SplitMix64& random, int64_t n) { return static_cast<int64_t>(random.next() % static_cast<uint64_t>(n)); }

}  // namespace

TokenCrops::TokenCrops(const FeatureClips& clips, const features::FeatureStats& stats, const features::FeatureCodec& codec,
                       model::MotionTokenizer& tokenizer, const TokenCropOptions& options, const std::string& split)
    : options_(options) {
    const auto began = std::chrono::steady_clock::now();
    const model::TokenizerConfig& t = tokenizer->config();
    const int unit = t.frameMultiple();
    const int64_t minFrames = std::min((options.minFrames + unit - 1) / unit * unit, t.maxFrames);
    if (options.cropsPerClip < 1) throw Error("token crops: cropsPerClip must be >= 1");
    if (options.expressiveCaptions + options.coreCaptions < 1) throw Error("token crops: no caption per crop asked for");

    // Where each crop lies; which clips get drafted captions.
    std::vector<Planned> plan;
    for (size_t i = 0; i < clips.clips.size(); ++i) {
        const FeatureClip& c = clips.clips[i];
        const int64_t frames = c.rows.size(0);
        const int64_t whole = std::min<int64_t>(frames, t.maxFrames) / unit * unit;
        if (whole < minFrames) {
            ++dropped_;
            continue;
        }
        const bool draft = c.labels && !c.humanCaptions;
        data::SplitMix64 random(data::mix64(options.seed ^ kPlanStream) ^ data::mix64(i + 1));
        for (int k = 0; k < (draft ? options.cropsPerClip : 1); ++k) {
            const int64_t length = k == 0 ? whole : (minFrames / unit + below(random, whole / unit - minFrames / unit + 1)) * unit;
            plan.push_back({static_cast<int>(i), below(random, frames - length + 1), length});
        }
    }
    if (plan.empty())
        throw Error(split + ": no clip has >= " + std::to_string(minFrames) + " frames (" + std::to_string(clips.clips.size()) +
                    " clips)");

    // Captions: drafted from each crop's own motion (decoded from its rows), on `threads` threads.
    crops_.resize(plan.size());
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto work = [&] {
        for (size_t j = next++; j < plan.size(); j = next++) {
            const Planned& p = plan[j];
            const FeatureClip& c = clips.clips[static_cast<size_t>(p.clip)];
            Crop& crop = crops_[j];
            crop.latentLength = p.length / t.downFactor();
            crop.content = c.labels ? c.labels->content : "";
            crop.drafted = c.labels && !c.humanCaptions;
            if (!crop.drafted) {
                crop.captions = c.captions;
                continue;
            }
            try {
                const motion::Motion m = decodeNormalisedRows(c.rows.narrow(0, p.start, p.length), stats, codec);
                crop.captions = data::draftCaptions(m, *c.labels, options.expressiveCaptions,
                                                    data::mix64(options.seed ^ (j * 0x9E3779B97F4A7C15ull)), options.coreCaptions);
            } catch (const std::exception& e) {
                std::lock_guard<std::mutex> lock(failureMutex);
                if (!failure) failure = std::make_exception_ptr(Error("clip " + c.id + ": crop captions: " + e.what()));
                next = plan.size();
            }
        }
    };
    std::vector<std::thread> threads;
    for (int w = 1; w < std::max(options.threads, 1); ++w) threads.emplace_back(work);
    work();
    for (std::thread& th : threads) th.join();
    if (failure) std::rethrow_exception(failure);

    // Tokens: crops of similar length encoded together, in batches of kEncodeBatch.
    const model::TokenLayout layout = t.layout();
    tokens_ = torch::full({static_cast<int64_t>(plan.size()), layout.totalSlots()}, -1, torch::kInt64);
    std::vector<size_t> byLength(plan.size());
    std::iota(byLength.begin(), byLength.end(), 0);
    std::stable_sort(byLength.begin(), byLength.end(), [&](size_t a, size_t b) { return plan[a].length < plan[b].length; });
    torch::NoGradGuard noGrad;
    tokenizer->eval();
    const int64_t dim = clips.layout.dim();
    for (size_t from = 0; from < byLength.size(); from += kEncodeBatch) {
        const size_t to = std::min(byLength.size(), from + kEncodeBatch);
        const int64_t longest = plan[byLength[to - 1]].length;
        torch::Tensor features = torch::zeros({static_cast<int64_t>(to - from), longest, dim}, torch::kFloat32);
        torch::Tensor lengths = torch::empty({static_cast<int64_t>(to - from)}, torch::kInt64);
        for (size_t r = from; r < to; ++r) {
            const Planned& p = plan[byLength[r]];
            const int64_t row = static_cast<int64_t>(r - from);
            features[row].narrow(0, 0, p.length).copy_(clips.clips[static_cast<size_t>(p.clip)].rows.narrow(0, p.start, p.length));
            lengths[row] = p.length;
        }
        const torch::Tensor flat = model::flattenTokens(tokenizer->encode(features, lengths), layout);
        std::vector<int64_t> rows;
        for (size_t r = from; r < to; ++r) rows.push_back(static_cast<int64_t>(byLength[r]));
        tokens_.index_copy_(0, torch::tensor(rows, torch::kInt64), flat.to(torch::kInt64));
    }

    // Sampling weights, balanced by content.
    std::map<std::string, int64_t> counts;
    for (const Crop& c : crops_) ++counts[c.content];
    cumulative_.reserve(crops_.size());
    double total = 0.0;
    for (const Crop& c : crops_) {
        total += std::pow(static_cast<double>(counts[c.content]), -options.balancePower);
        cumulative_.push_back(total);
    }
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
}

TokenBatch TokenCrops::batch(int64_t index, int batchSize) const {
    if (index < 0 || batchSize <= 0) throw Error("token crops: batch index must be >= 0 and batch size > 0");
    const int64_t k = std::max(options_.lengthBuckets, 1);
    const int64_t group = index / k;
    data::SplitMix64 random(data::mix64(options_.seed ^ kBatchStream) ^ data::mix64(static_cast<uint64_t>(group) + 1));
    std::vector<Draw> draws;
    for (int64_t b = 0; b < k * batchSize; ++b) {
        const double u = random.uniform() * cumulative_.back();
        const size_t i = std::min(crops_.size() - 1, static_cast<size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), u) -
                                                                         cumulative_.begin()));
        Draw d{static_cast<int64_t>(i), random.next()};
        d.detail = crops_[i].drafted && random.uniform() < options_.detailShare;
        if (d.detail) {
            d.placeSeed = random.next();
            d.detailSeed = random.next();
        }
        draws.push_back(d);
    }
    int64_t run = 0;
    if (k > 1) {
        std::stable_sort(draws.begin(), draws.end(),
                         [&](const Draw& a, const Draw& b) { return crops_[a.crop].latentLength < crops_[b.crop].latentLength; });
        std::vector<int64_t> order(static_cast<size_t>(k));
        std::iota(order.begin(), order.end(), 0);
        for (int64_t j = k - 1; j > 0; --j) std::swap(order[static_cast<size_t>(j)], order[static_cast<size_t>(below(random, j + 1))]);
        run = order[static_cast<size_t>(index % k)];
    }

    TokenBatch out;
    out.latentLengths = torch::empty({batchSize}, torch::kInt64);
    std::vector<int64_t> chosen;
    for (int b = 0; b < batchSize; ++b) {
        const Draw& d = draws[static_cast<size_t>(run * batchSize + b)];
        const Crop& crop = crops_[static_cast<size_t>(d.crop)];
        const std::string& caption = crop.captions[static_cast<size_t>(d.caption % crop.captions.size())];
        chosen.push_back(d.crop);
        out.latentLengths[b] = crop.latentLength;
        out.captions.push_back(d.detail ? data::withDetail(caption, data::irrelevantDetail(d.detailSeed), d.placeSeed) : caption);
    }
    out.tokens = tokens_.index_select(0, torch::tensor(chosen, torch::kInt64));
    return out;
}

std::vector<std::string> TokenCrops::captions() const {
    std::vector<std::string> all;
    for (const Crop& c : crops_) all.insert(all.end(), c.captions.begin(), c.captions.end());
    return all;
}

std::map<std::string, double> TokenCrops::contentShares() const {
    std::map<std::string, double> shares;
    double previous = 0.0;
    for (size_t i = 0; i < crops_.size(); ++i) {
        shares[crops_[i].content] += cumulative_[i] - previous;
        previous = cumulative_[i];
    }
    for (auto& s : shares) s.second /= cumulative_.back();
    return shares;
}

TokenBatch shardOf(const TokenBatch& batch, int64_t first, int64_t count) {
    TokenBatch shard;
    shard.captions = shardRows(batch.captions, first, count, "token crops");
    shard.tokens = batch.tokens.narrow(0, first, count);
    shard.latentLengths = batch.latentLengths.narrow(0, first, count);
    return shard;
}

}  // namespace momask::train
