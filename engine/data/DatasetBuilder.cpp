#include "engine/data/DatasetBuilder.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "engine/data/BandaiLabels.h"
#include "engine/data/CaptionDrafter.h"
#include "engine/data/ClipMirror.h"
#include "engine/data/DatasetCache.h"
#include "engine/util/AtomicFile.h"
#include "engine/data/PlainLayout.h"
#include "engine/data/StableHash.h"
#include "engine/motion/Bvh.h"
#include "engine/motion/Resample.h"
#include "engine/util/Error.h"
#include "engine/util/StagedFolder.h"

namespace momask::data {

namespace fs = std::filesystem;

namespace {

struct TakeResult {
    std::vector<Clip> clips;                 // originals, each followed by its mirror
    std::optional<SkippedFile> skipped;
    std::exception_ptr failure;              // a bug, not a user error: rethrown by build
};

std::string stemOf(const std::string& relative) {
    const size_t dot = relative.rfind('.');
    return dot == std::string::npos || dot < relative.rfind('/') + 1 ? relative : relative.substr(0, dot);
}

std::vector<Clip> loadTake(const TakeSource& take, const BandaiLabels* bandai, const DatasetBuildOptions& options) {
    std::optional<ClipLabels> labels;
    if (!take.labelFile.empty()) labels = bandai ? bandai->read(take.labelFile) : readPlainLabels(take.labelFile);
    std::vector<std::string> humanCaptions;
    if (!take.captionFile.empty()) humanCaptions = readCaptionFile(take.captionFile);
    if (humanCaptions.empty() && !labels) {
        const std::string stem = take.bvh.stem().string();
        throw errorAt(take.bvh.string(), 0,
                      "no captions: " + (take.captionFile.empty() ? stem + ".txt is missing" : stem + ".txt has no caption lines") +
                          " and there are no labels (" + stem + ".json) to draft captions from");
    }

    motion::Motion motion = motion::readBvh(take.bvh);
    if (std::abs(motion.fps() - kDatasetFps) > 1e-3f) motion = motion::resample(motion, kDatasetFps);
    if (motion.frameCount() < 2)
        throw errorAt(take.bvh.string(), 0, "has " + std::to_string(motion.frameCount()) + " frame(s); a clip needs at least 2");

    std::vector<FrameRange> segments{{0, motion.frameCount()}};
    if (options.segment && humanCaptions.empty())
        segments = segmentTake(motion, options.segmentation, mix64(options.seed ^ fnv1a64("segment/" + take.relative)));

    const std::string stem = stemOf(take.relative);
    std::vector<Clip> clips;
    for (const FrameRange& range : segments) {
        Clip clip;
        clip.id = segments.size() == 1 ? stem : stem + "#" + std::to_string(range.first) + "#" + std::to_string(range.end);
        clip.source = take.relative;
        clip.dataset = take.dataset;
        clip.scenario = scenarioName(take.dataset, labels);
        clip.motion = segments.size() == 1 ? std::move(motion) : motion.slice(range.first, range.count());
        clip.labels = labels;
        clip.firstFrame = range.first;
        clip.endFrame = range.end;
        if (!humanCaptions.empty()) {
            for (const std::string& text : humanCaptions) clip.captions.push_back({text, true});
        } else {
            const uint64_t seed = mix64(options.seed ^ fnv1a64("caption/" + clip.id));
            for (std::string& text : draftCaptions(clip.motion, *labels, options.draftedCaptions, seed))
                clip.captions.push_back({std::move(text), false});
        }
        clips.push_back(std::move(clip));
        if (options.mirror) clips.push_back(mirrorClip(clips.back()));
    }
    return clips;
}

// Empty when `skeleton` has the joint names and parents of `reference`, else what differs.
std::string hierarchyDifference(const motion::Skeleton& skeleton, const motion::Skeleton& reference) {
    if (skeleton.jointCount() != reference.jointCount())
        return std::to_string(skeleton.jointCount()) + " joints instead of " + std::to_string(reference.jointCount());
    for (int j = 0; j < skeleton.jointCount(); ++j)
        if (skeleton.joint(j).name != reference.joint(j).name || skeleton.parent(j) != reference.parent(j))
            return "joint " + std::to_string(j) + " is \"" + skeleton.joint(j).name + "\" (parent " +
                   std::to_string(skeleton.parent(j)) + ") instead of \"" + reference.joint(j).name + "\" (parent " +
                   std::to_string(reference.parent(j)) + ")";
    return {};
}

// Runs loadTake over every take on `workers` threads; progress is reported on this thread.
std::vector<TakeResult> loadTakes(const std::vector<TakeSource>& takes, const std::map<fs::path, BandaiLabels>& bandai,
                                  const DatasetBuildOptions& options, const DatasetBuilder::Progress& progress) {
    const int total = static_cast<int>(takes.size());
    std::vector<TakeResult> results(takes.size());
    std::atomic<size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex mutex;
    std::condition_variable changed;
    int done = 0;

    const auto work = [&] {
        while (!stop) {
            const size_t i = next++;
            if (i >= takes.size()) return;
            const TakeSource& take = takes[i];
            try {
                const auto labels = bandai.find(take.bandaiCfg);
                results[i].clips = loadTake(take, labels == bandai.end() ? nullptr : &labels->second, options);
            } catch (const Error& e) {
                results[i].skipped = SkippedFile{take.relative, e.what()};
            } catch (...) {
                results[i].failure = std::current_exception();
            }
            std::lock_guard<std::mutex> lock(mutex);
            ++done;
            changed.notify_one();
        }
    };
    std::vector<std::thread> threads;
    for (int w = 0; w < std::clamp(options.workers, 1, std::max(total, 1)); ++w) threads.emplace_back(work);
    try {
        for (int reported = 0; reported < total;) {
            std::unique_lock<std::mutex> lock(mutex);
            changed.wait(lock, [&] { return done > reported; });
            reported = done;
            lock.unlock();
            if (progress) progress(reported, total);
        }
    } catch (...) {
        stop = true;
        for (std::thread& thread : threads) thread.join();
        throw;
    }
    for (std::thread& thread : threads) thread.join();
    return results;
}

}  // namespace

DatasetBuilder::DatasetBuilder(DatasetBuildOptions options) : options_(std::move(options)) {}

uint64_t DatasetBuilder::fingerprint(const DatasetScan& scan) const {
    const auto add = [](uint64_t hash, const auto& value) { return fnv1a64(&value, sizeof(value), hash); };
    const SegmentOptions& s = options_.segmentation;
    uint64_t hash = add(kFnvOffsetBasis, kDatasetCacheVersion);
    for (const float value : {s.minSeconds, s.maxSeconds, s.smoothingSigmaSeconds, s.cutProbabilityScale}) hash = add(hash, value);
    for (const double value : {options_.split.testFraction, options_.split.valFraction}) hash = add(hash, value);
    hash = add(hash, options_.mirror);
    hash = add(hash, options_.segment);
    hash = add(hash, options_.draftedCaptions);
    hash = add(hash, options_.seed);
    for (const InputFile& input : scan.inputs) {
        hash = fnv1a64(input.relative, hash);
        hash = add(hash, input.size);
        hash = add(hash, input.modified);
    }
    return hash;
}

LoadedDataset DatasetBuilder::build(const Progress& progress) const { return build(scanDataset(options_.root), progress); }

LoadedDataset DatasetBuilder::build(const DatasetScan& scan, const Progress& progress) const {
    std::map<fs::path, BandaiLabels> bandai;
    for (const TakeSource& take : scan.takes)
        if (take.layout == Layout::BandaiNamco && !bandai.count(take.bandaiCfg))
            bandai.emplace(take.bandaiCfg, BandaiLabels::load(take.bandaiCfg));

    std::vector<TakeResult> results = loadTakes(scan.takes, bandai, options_, progress);

    LoadedDataset out;
    Dataset& dataset = out.dataset;
    dataset.skipped = scan.skipped;
    std::optional<motion::Skeleton> reference;   // of the first take kept
    std::string referenceSource;
    for (size_t i = 0; i < results.size(); ++i) {
        TakeResult& result = results[i];
        if (result.failure) std::rethrow_exception(result.failure);
        if (result.skipped) {
            dataset.skipped.push_back(*result.skipped);
            continue;
        }
        if (reference) {
            const std::string difference = hierarchyDifference(result.clips.front().motion.skeleton(), *reference);
            if (!difference.empty()) {
                dataset.skipped.push_back({scan.takes[i].relative, "skeleton differs from " + referenceSource + ": " + difference});
                continue;
            }
        }
        if (!reference) {
            reference = result.clips.front().motion.skeleton();
            referenceSource = scan.takes[i].relative;
        }
        ++dataset.takes;
        for (Clip& clip : result.clips) dataset.clips.push_back(std::move(clip));
    }
    std::sort(dataset.skipped.begin(), dataset.skipped.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
    assignSplits(dataset.clips, options_.split);
    out.summary = summarize(dataset);

    if (!options_.cacheDir.empty()) {
        if (dataset.clips.empty()) {
            std::string reasons;
            for (size_t i = 0; i < dataset.skipped.size() && i < 3; ++i)
                reasons += (i ? "; " : ": ") + dataset.skipped[i].path + ": " + dataset.skipped[i].reason;
            if (dataset.skipped.size() > 3) reasons += "; " + std::to_string(dataset.skipped.size() - 3) + " more";
            throw Error(options_.root.string() + ": no clip to write to " + options_.cacheDir.string() + " (" +
                        std::to_string(scan.takes.size()) + " takes found, " + std::to_string(dataset.skipped.size()) +
                        " files skipped)" + reasons);
        }
        const uint64_t print = fingerprint(scan);
        nlohmann::json summary = toJson(out.summary);
        summary["cache_version"] = kDatasetCacheVersion;
        summary["fingerprint"] = print;
        const std::string text = summary.dump(2) + "\n";
        // A new cache folder appears with both files or not at all; an existing one gets each file replaced atomically.
        std::optional<StagedFolder> staged;
        if (!fs::exists(options_.cacheDir)) staged.emplace(options_.cacheDir);
        const fs::path folder = staged ? staged->path() : options_.cacheDir;
        writeDatasetCache(dataset, print, folder / cacheFile().filename());
        writeFileAtomically(folder / summaryFile().filename(), text);
        if (staged) staged->commit();
    }
    return out;
}

LoadedDataset DatasetBuilder::load(const Progress& progress) const {
    const DatasetScan scan = scanDataset(options_.root);
    std::string note;
    if (options_.cacheDir.empty()) {
        note = "no cache folder set";
    } else if (!fs::exists(cacheFile())) {
        note = "no cache yet";
    } else {
        try {
            const DatasetCacheHeader header = readDatasetCacheHeader(cacheFile());
            if (header.version != kDatasetCacheVersion) {
                note = "cache version " + std::to_string(header.version) + " is not this build's version " +
                       std::to_string(kDatasetCacheVersion);
            } else if (header.fingerprint != fingerprint(scan)) {
                note = "the source files or build options changed since the cache was written";
            } else {
                LoadedDataset out;
                out.dataset = readDatasetCache(cacheFile());
                out.summary = summarize(out.dataset);
                out.origin = DatasetOrigin::Cache;
                return out;
            }
        } catch (const Error& e) {
            note = std::string("unreadable cache rebuilt (") + e.what() + ")";
        }
    }
    LoadedDataset out = build(scan, progress);
    out.note = note;
    return out;
}

}  // namespace momask::data
