#pragma once
// Sentences about things a motion does not depend on (clothing, hair, the place, the light, the
// weather), for training captions: expressive prompts are full of such detail ("a woman in a
// yellow raincoat, on a rainy street, jogs forward"), and a model that has never seen it in training
// reads it as a different motion. Mixed into some captions at training time, it teaches the model
// to read past it. No sentence says anything about speed, direction, body parts in motion or mood
// (mood is a style of motion in our data).
#include <cstdint>
#include <string>
#include <vector>

namespace momask::data {

// One sentence, chosen by `seed` from several thousand combinations, e.g. "The person wears a faded
// denim jacket and white sneakers." or "The scene takes place in an empty parking garage."
std::string irrelevantDetail(uint64_t seed);

// `caption` with `detail` inserted between two of its sentences, or before the first or after the
// last, at a place chosen by `seed` (a caption without a sentence end gets it appended).
std::string withDetail(const std::string& caption, const std::string& detail, uint64_t seed);

}  // namespace momask::data
