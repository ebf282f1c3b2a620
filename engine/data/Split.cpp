#include "engine/data/Split.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "engine/data/StableHash.h"
#include "engine/util/Error.h"

namespace momask::data {

std::string scenarioName(const std::string& dataset, const std::optional<ClipLabels>& labels) {
    return labels ? dataset + "/" + labels->content + "/" + labels->style : dataset;
}

double scenarioHash(const std::string& scenario) { return unitInterval(mix64(fnv1a64(scenario))); }

Split scenarioSplit(const std::string& scenario, const SplitRule& rule) {
    const double u = scenarioHash(scenario);
    if (u < rule.testFraction) return Split::Test;
    if (u < rule.testFraction + rule.valFraction) return Split::Val;
    return Split::Train;
}

void assignSplits(std::vector<Clip>& clips, const SplitRule& rule) {
    std::map<std::string, Split> splitOf;                        // scenario -> split
    std::map<std::string, std::vector<std::string>> groups;      // content group -> its scenarios
    for (const Clip& clip : clips) {
        if (clip.mirrored || splitOf.count(clip.scenario)) continue;
        splitOf[clip.scenario] = scenarioSplit(clip.scenario, rule);
        groups[clip.labels ? clip.dataset + "/" + clip.labels->content : std::string()].push_back(clip.scenario);
    }
    for (const auto& [group, scenarios] : groups) {
        const std::string* keep = nullptr;
        bool anyTrain = false;
        for (const std::string& scenario : scenarios) {
            anyTrain = anyTrain || splitOf[scenario] == Split::Train;
            if (!keep || scenarioHash(scenario) > scenarioHash(*keep)) keep = &scenario;
        }
        if (!anyTrain) splitOf[*keep] = Split::Train;
    }
    for (Clip& clip : clips) {
        const auto found = splitOf.find(clip.scenario);
        clip.split = found != splitOf.end() ? found->second : scenarioSplit(clip.scenario, rule);
    }
}

void splitByTake(std::vector<Clip>& clips, double valFraction, int minFrames) {
    if (!(valFraction > 0.0 && valFraction < 1.0))
        throw Error("validation share of the takes: " + std::to_string(valFraction) + " is not in (0, 1)");
    std::set<std::string> takes, measurable;
    for (const Clip& clip : clips) {
        takes.insert(clip.source);
        if (clip.motion.frameCount() >= minFrames) measurable.insert(clip.source);
    }
    if (takes.size() < 2)
        throw Error("the dataset has " + std::to_string(takes.size()) + " take(s): at least 2 are needed, one to validate on");
    if (measurable.empty())
        throw Error("no take has a clip of at least " + std::to_string(minFrames) + " frames to validate on");
    std::vector<std::string> held(measurable.begin(), measurable.end());
    std::stable_sort(held.begin(), held.end(),
                     [](const std::string& a, const std::string& b) { return scenarioHash(a) < scenarioHash(b); });
    const size_t count = std::max<size_t>(1, static_cast<size_t>(std::lround(valFraction * static_cast<double>(takes.size()))));
    held.resize(std::min({count, held.size(), takes.size() - 1}));
    for (Clip& clip : clips)
        clip.split = std::find(held.begin(), held.end(), clip.source) != held.end() ? Split::Val : Split::Train;
}

}  // namespace momask::data
