#pragma once
// One training example: a motion (model skeleton, 30 fps) with its captions, labels and split.
// A clip is a whole take or one segment of a long take (see Segmentation.h), or the mirrored copy
// of such a clip (see ClipMirror.h).
#include <optional>
#include <string>
#include <vector>

#include "engine/data/CaptionDrafter.h"
#include "engine/motion/Motion.h"

namespace momask::data {

// Every clip of the dataset is sampled at this rate; takes at other rates are resampled.
constexpr float kDatasetFps = 30.0f;

struct Caption {
    std::string text;
    bool human = false;   // written by a person (a caption file); false: drafted from labels + motion
};

enum class Split : unsigned char { Train = 0, Val = 1, Test = 2 };
constexpr int kSplitCount = 3;
// "train", "val", "test".
const char* splitName(Split split);

struct Clip {
    std::string id;         // unique: `source` without extension, + "#first#end" when segmented, + "#mirror" when mirrored
    std::string source;     // the take's BVH, relative to the dataset root, '/' separators
    std::string dataset;    // Bandai: "dataset-1"; plain layout: the BVH's parent folder name
    std::string scenario;   // the unit of the train/val/test split (see Split.h)
    motion::Motion motion;  // model skeleton, kDatasetFps
    std::vector<Caption> captions;
    std::optional<ClipLabels> labels;   // content/style, without the "dataset-N_" prefix
    int firstFrame = 0;     // [firstFrame, endFrame): where the clip lies in its take, frames at kDatasetFps
    int endFrame = 0;
    bool mirrored = false;  // left-right mirrored copy of the clip with id minus "#mirror"
    Split split = Split::Train;
};

}  // namespace momask::data
