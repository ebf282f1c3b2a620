#pragma once
// A text cut into words and what lies between them, so that words can be replaced and the text put
// back together unchanged elsewhere. A word is a run of ASCII letters, with inner apostrophes
// ("don't", "person's"); "grey-haired" is two words. Everything else (spaces, digits, punctuation,
// UTF-8 bytes) is kept as separator pieces.
#include <string>
#include <vector>

namespace momask::lexicon {

struct TextPiece {
    std::string text;
    bool word = false;
};

std::vector<TextPiece> textPieces(const std::string& text);
// The words of `text`, lower case.
std::vector<std::string> lowerCaseWords(const std::string& text);
std::string lowerCase(std::string word);
bool endsWith(const std::string& s, const std::string& tail);
// "left" or "right": the words that say what a prompt asks for most precisely.
bool sideWord(const std::string& word);

}  // namespace momask::lexicon
