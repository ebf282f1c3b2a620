#pragma once
// Drafts SnapMoGen-style captions (30-60 words: expressive, temporal, naming body parts) for a clip
// from its categorical labels plus what the motion measurably does (MotionFacts).
//
// Every claim in a caption derives from a measured fact: the content label only chooses wording
// for things the motion does (e.g. "waves" vs "raises"), and a label the motion contradicts is
// dropped (wave-right-hand without a measured right-hand raise says nothing about the right hand).
// The style label adds manner words (elderly -> "an elderly person ... slightly hunched").
#include <cstdint>
#include <string>
#include <vector>

#include "engine/motion/Motion.h"

namespace momask::data {

// Bandai Namco labels without the "dataset-N_" prefix, e.g. content "walk-turn-left",
// "wave-right-hand", "bow", "dance-long"; style "elderly", "tired", "chimpira" (thug), "giant".
// Unknown labels are allowed (they get neutral wording).
struct ClipLabels {
    std::string content;
    std::string style;
};

// `variants` differently worded captions (sentence structure, synonyms, clause order), each of
// 30-60 words (none for variants <= 0), then `coreVariants` short ones that say only the events
// ("A person jogs forward, then veers off to the right."; no sentences about posture, steps or
// duration); the same (motion, labels, variants, seed, coreVariants) always gives the same
// captions, and a motion whose facts mirror left-right exactly gets the mirrorCaption of them.
// `motion` is in the model skeleton (root Hips, centimetres, Y up, faces +Z, left = +X): distances
// and speeds are read as centimetres. Its facts come from analyseMotion (MotionFacts.h), which
// throws momask::Error for a motion without the joints it needs.
//
// What is said, and from which fact: travelling (speed words from the mean speed while moving,
// direction relative to the initial facing, distance when it goes straight), a pause before setting
// off and a stop before the end, turns (side, rough angle, when, while walking or in place), each
// raised hand (level, when, waving with count and speed, holding, lowering), a bow (a forward lean
// of 25 degrees or more while not travelling), a crouch, posture, steps, duration. Contents the
// facts cannot check (punch, kick, slash, guide, call, respond, dance) are said as labelled,
// without timing; hand oscillations during them are "swings", not waves.
std::vector<std::string> draftCaptions(const motion::Motion& motion, const ClipLabels& labels, int variants,
                                       uint64_t seed, int coreVariants = 0);

}  // namespace momask::data
