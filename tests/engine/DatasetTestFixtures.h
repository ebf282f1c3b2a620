#pragma once
// Small dataset folders written by code for the data tests: plain-layout takes (BVH + captions and/or
// labels) and fake Bandai Namco datasets (cfg/ label files + data/*.bvh + data/*.json), all from
// synthetic motions (SyntheticMotion.h) on the Bandai-like 21-joint character at 30 fps.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/data/Dataset.h"
#include "engine/motion/Motion.h"

namespace momask::test {

// `frames` of walking (or waving when `wave`) on the Bandai-like character.
motion::Motion fixtureMotion(int frames, float fps = 30.0f, bool wave = false);

// Writes folder/name.bvh, folder/name.txt (one caption per line) when `captions` is set, and
// folder/name.json with {"content", "style"} strings when `labelsJson` is set (written verbatim).
void writePlainTake(const std::filesystem::path& folder, const std::string& name, const motion::Motion& motion,
                    const std::optional<std::vector<std::string>>& captions,
                    const std::optional<std::string>& labelsJson = std::nullopt);

struct BandaiTake {
    int content = 0;   // index into the contents list
    int style = 0;     // index into the styles list
    int take = 1;      // the _NNN suffix
    int frames = 90;
};

// Writes folder/cfg/{content,style}_label.txt (last line without newline) and, per take,
// folder/data/<dataset>_<content>_<style>_<NNN>.{bvh,json}; `dataset` is folder's file name.
// Returns the stems written.
std::vector<std::string> writeBandaiDataset(const std::filesystem::path& folder, const std::vector<std::string>& contents,
                                            const std::vector<std::string>& styles, const std::vector<BandaiTake>& takes);

void writeText(const std::filesystem::path& file, const std::string& text);

// Every field of every clip equal (motions exactly), and the same skipped files and take count.
void expectSameDataset(const data::Dataset& a, const data::Dataset& b);

}  // namespace momask::test
