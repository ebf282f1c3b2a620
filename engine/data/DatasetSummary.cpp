#include "engine/data/DatasetSummary.h"

#include <set>

#include "engine/data/CaptionText.h"

namespace momask::data {

DatasetSummary summarize(const Dataset& dataset) {
    DatasetSummary s;
    s.takes = dataset.takes;
    s.skipped = dataset.skipped;
    std::set<std::string> contents, scenarios, segmentedSources;
    long long captions = 0, humanCaptions = 0, words = 0;
    for (const Clip& clip : dataset.clips) {
        const double hours = clip.motion.durationSeconds() / 3600.0;
        ++s.clips;
        s.hours += hours;
        SplitSize& split = s.splits[static_cast<size_t>(clip.split)];
        ++split.clips;
        split.hours += hours;
        scenarios.insert(clip.scenario);
        for (const Caption& caption : clip.captions) {
            ++captions;
            humanCaptions += caption.human;
            words += wordCount(caption.text);
        }
        if (clip.mirrored) {
            ++s.mirrored;
            continue;
        }
        ++s.originals;
        s.originalHours += hours;
        if (clip.labels) contents.insert(clip.dataset + "/" + clip.labels->content);
        if (clip.firstFrame > 0) segmentedSources.insert(clip.source);
    }
    s.contents = static_cast<int>(contents.size());
    s.scenarios = static_cast<int>(scenarios.size());
    s.segmentedTakes = static_cast<int>(segmentedSources.size());
    if (s.clips > 0) s.captionsPerClip = static_cast<double>(captions) / s.clips;
    if (captions > 0) {
        s.humanCaptionShare = static_cast<double>(humanCaptions) / captions;
        s.wordsPerCaption = static_cast<double>(words) / captions;
    }
    return s;
}

nlohmann::json toJson(const DatasetSummary& s) {
    nlohmann::json splits = nlohmann::json::object();
    for (int i = 0; i < kSplitCount; ++i)
        splits[splitName(static_cast<Split>(i))] = {{"clips", s.splits[i].clips}, {"hours", s.splits[i].hours}};
    nlohmann::json skipped = nlohmann::json::array();
    for (const SkippedFile& file : s.skipped) skipped.push_back({{"path", file.path}, {"reason", file.reason}});
    return {{"takes", s.takes},
            {"segmented_takes", s.segmentedTakes},
            {"clips", s.clips},
            {"originals", s.originals},
            {"mirrored", s.mirrored},
            {"contents", s.contents},
            {"scenarios", s.scenarios},
            {"hours", s.hours},
            {"original_hours", s.originalHours},
            {"captions_per_clip", s.captionsPerClip},
            {"human_caption_share", s.humanCaptionShare},
            {"words_per_caption", s.wordsPerCaption},
            {"splits", splits},
            {"skipped", skipped}};
}

}  // namespace momask::data
