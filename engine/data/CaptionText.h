#pragma once
// Small text utilities for motion captions (English, ASCII).
#include <string>
#include <vector>

namespace momask::data {

// The caption of the left-right mirrored motion: swaps side words (left <-> right,
// leftward(s) <-> rightward(s), leftmost <-> rightmost, lefthand(ed) <-> righthand(ed),
// counterclockwise / counter-clockwise / anticlockwise / anti-clockwise <-> clockwise) on whole
// words only ("bright", "leftover", "copyright" are unchanged; "left-hand" is two words), keeping
// the case pattern of each word (lower, Capitalised, UPPER) and all punctuation and spacing.
// "right" is always a side (captions do not use it for "correct").
std::string mirrorCaption(const std::string& caption);

// Words = maximal runs of letters, digits and apostrophes, joined by inner hyphens
// ("slow-paced" is one word); what a reader would count.
std::vector<std::string> words(const std::string& text);
int wordCount(const std::string& text);
// True when `word` occurs in `text` as a whole token, case-insensitively; hyphens separate tokens
// here, so "left" is in "left-hand" but not in "bright".
bool containsWord(const std::string& text, const std::string& word);
// True when the token sequence `phrase` (e.g. "left hand") occurs in `text`, case-insensitively,
// ignoring punctuation and spacing between its tokens ("left-hand" contains "left hand").
bool containsPhrase(const std::string& text, const std::string& phrase);

// English verb forms from the base form: presentTense("walk") = "walks" ("goes", "carries",
// "touches", "has"), presentParticiple("walk") = "walking" ("waving", "lying", "jogging").
std::string presentTense(const std::string& verb);
std::string presentParticiple(const std::string& verb);

// Upper-cases the first letter (if any).
std::string capitalise(std::string text);
// Joins non-empty parts with `separator`.
std::string joinNonEmpty(const std::vector<std::string>& parts, const std::string& separator);
// English number words for 0..20 ("three"), digits beyond.
std::string numberWord(int n);

}  // namespace momask::data
