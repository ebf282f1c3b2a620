#pragma once
// How well a trained motion tokenizer reconstructs whole clips it has not trained on (e.g. the
// test split), for every prefix of its scales: the coarsest scale alone, the two coarsest, ...,
// all of them. Leaving the finer scales out (-1 tokens, MotionTokenizer.h) is how a multi-scale
// code trades tokens for error, which is the paper's Fig. 3 argument.
//
// Each clip is cut to its longest prefix that is a whole number of the tokenizer's frame units and
// at most maxFrames (clips shorter than one unit are skipped), encoded, decoded from the prefix of
// scales, de-normalised and decoded by FeatureCodec (canonical placement), and compared with the
// same decode of its own rows by forward kinematics:
//   mpjpeCm          mean world joint-position error (root drift included), centimetres
//   bodyMpjpeCm      the same with both roots moved to the origin at every frame (pose only)
// Both are means over clips of the per-clip mean over frames and joints.
// Gait: of the clips whose own decode steps (MotionFacts::stepping: alternating landings, a walking
// cadence, feet that do not skate), how many still step when decoded from all scales, and the
// median over those clips of the foot skate and of the root's mean ground speed, truth beside
// reconstruction; and the same with the reconstruction's feet planted where its own contact dims
// say (FootPlanter, as generation does). A tokenizer that loses the steps caps every generated walk,
// whatever the text. The stepping counts are given for every prefix of scales too: a coarse scale
// that keeps the steps is one the transformer can plan them in.
#include <vector>

#include "engine/features/FeatureCodec.h"
#include "engine/features/FeatureStats.h"
#include "engine/model/MotionTokenizer.h"
#include "engine/train/FeatureClips.h"

namespace momask::train {

struct ScalePrefixError {
    int scales = 0;                // the coarsest `scales` scales decoded
    double tokensPerSecond = 0.0;  // tokens of those scales per second of motion at the dataset fps
    double mpjpeCm = 0.0;
    double bodyMpjpeCm = 0.0;
    int stillStepping = 0;         // of the GaitKept::steppingClips, those whose decode from these scales steps
    int steppingPlanted = 0;       // ... with its feet planted
};

struct GaitKept {
    int steppingClips = 0;                 // clips whose own decode steps
    int stillStepping = 0;                 // of those, the ones whose reconstruction steps too
    int steppingPlanted = 0;               // ... with its feet planted
    double truthFootSkateCmPerSecond = 0;  // medians over the stepping clips (MotionFacts::footSkateCmPerSecond)
    double reconstructionFootSkateCmPerSecond = 0;
    double plantedFootSkateCmPerSecond = 0;
    double truthSpeedMetersPerSecond = 0;  // medians of MotionFacts::meanSpeedMetersPerSecond
    double reconstructionSpeedMetersPerSecond = 0;
};

struct ReconstructionReport {
    int clips = 0;                 // clips evaluated
    int skippedClips = 0;          // shorter than one frame unit
    double seconds = 0.0;          // motion evaluated, seconds
    std::vector<ScalePrefixError> prefixes;   // 1 .. scale count
    GaitKept gait;                 // all scales decoded
};

// Runs `tokenizer` in eval mode, without gradients, one clip at a time on its device.
ReconstructionReport evaluateReconstruction(model::MotionTokenizer& tokenizer, const FeatureClips& clips,
                                            const features::FeatureStats& stats, const features::FeatureCodec& codec);

}  // namespace momask::train
