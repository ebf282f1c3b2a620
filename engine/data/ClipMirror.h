#pragma once
// Mirroring augmentation (paper §3, "following HumanML3D"): the left-right mirrored copy of a clip.
//   motion:   motion::mirror (world X negated, left/right joints swapped)
//   captions: mirrorCaption on every caption (left <-> right words); human/drafted flag kept
//   labels:   side words inside hyphenated labels swapped too ("wave-left-hand" -> "wave-right-hand")
//   id:       original id + "#mirror"; mirrored = true; scenario, source, frame range and split kept
#include <string>

#include "engine/data/Clip.h"

namespace momask::data {

Clip mirrorClip(const Clip& clip);
// "walk-turn-left" -> "walk-turn-right"; labels without side words are returned unchanged.
std::string mirrorLabel(const std::string& label);

}  // namespace momask::data
