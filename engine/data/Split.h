#pragma once
// Deterministic train/val/test split that holds out whole scenarios (paper: test 10 %, val 5 %,
// held-out scenarios).
//
// Scenario: "<dataset>/<content>/<style>" for a labelled clip (e.g. "dataset-2/walk/elderly"), the
// dataset name alone for an unlabelled one (plain layout: the BVH's parent folder). Every clip of a
// scenario, every segment of a take and every mirrored copy share one split.
//
// Rule, per scenario, from its name only:
//   u = unitInterval(mix64(fnv1a64(scenario)))        (StableHash.h; the same on every platform)
//   u <  testFraction                 -> test
//   u <  testFraction + valFraction   -> val
//   otherwise                         -> train
// so a scenario's split never changes when files or other scenarios are added, and the expected
// share of held-out clips is 10 % / 5 % (the realised share varies with scenario sizes: a dataset
// of few, large scenarios lands further from it).
// Coverage: content labels must all be seen in training, so only content x style combinations are
// held out. Within a content group ("<dataset>/<content>"; all unlabelled clips form one group), if
// the rule holds out every scenario, the one with the largest u trains instead. This is the only
// way a scenario's split can depend on others: adding a scenario to such a group can send that
// one back to the held-out split it hashes to.
// Mirrored clips (Clip::mirrored) take the split of their scenario's originals.
#include <string>
#include <vector>

#include "engine/data/Clip.h"

namespace momask::data {

struct SplitRule {
    double testFraction = 0.10;
    double valFraction = 0.05;
};

// The scenario of a clip from `dataset` with optional labels (see above).
std::string scenarioName(const std::string& dataset, const std::optional<ClipLabels>& labels);
// u in [0, 1) for a scenario name.
double scenarioHash(const std::string& scenario);
// The per-scenario rule, before the coverage correction.
Split scenarioSplit(const std::string& scenario, const SplitRule& rule = {});
// Sets Clip::split of every clip from its scenario (Clip::scenario), dataset and labels.
void assignSplits(std::vector<Clip>& clips, const SplitRule& rule = {});

// For a user's few takes (fine-tuning), where whole scenarios would put them all in one split:
// every take (Clip::source) is its own unit. Of the takes with a clip of at least minFrames frames
// (others could not be measured), the max(1, round(valFraction * takes)) with the smallest
// scenarioHash(source) validate, the others train (none is test; one always trains); segments and
// mirrored copies go with their take. Throws momask::Error for fewer than 2 takes, none long enough
// to validate on, or valFraction outside (0, 1).
void splitByTake(std::vector<Clip>& clips, double valFraction, int minFrames = 0);

}  // namespace momask::data
