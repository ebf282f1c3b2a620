#include "engine/data/Split.h"

#include <map>

#include "engine/data/StableHash.h"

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

}  // namespace momask::data
