#pragma once
// Small text utilities for motion captions (English, ASCII).
#include <string>
#include <vector>

namespace momask::data {

// The caption of the left-right mirrored motion: swaps side words (left <-> right,
// leftward(s) <-> rightward(s), lefthand(ed) <-> righthand(ed), counterclockwise/anticlockwise <->
// clockwise) on whole words only ("bright", "leftover" are unchanged), keeping the case pattern of
// each word (lower, Capitalised, UPPER) and all punctuation and spacing.
std::string mirrorCaption(const std::string& caption);

// Words = maximal runs of letters, digits, apostrophes and inner hyphens ("slow-paced" is one word).
std::vector<std::string> words(const std::string& text);
int wordCount(const std::string& text);
// True when `word` occurs in `text` as a whole word, case-insensitively ("left" is not in "bright").
bool containsWord(const std::string& text, const std::string& word);
// True when the word sequence `phrase` (e.g. "left hand") occurs in `text` on word boundaries,
// case-insensitively, ignoring punctuation and spacing between its words.
bool containsPhrase(const std::string& text, const std::string& phrase);

// Upper-cases the first letter (if any).
std::string capitalise(std::string text);
// Joins non-empty parts with `separator`.
std::string joinNonEmpty(const std::vector<std::string>& parts, const std::string& separator);
// English number words for 0..20 ("three"), digits beyond.
std::string numberWord(int n);

}  // namespace momask::data
