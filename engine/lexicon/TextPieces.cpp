#include "engine/lexicon/TextPieces.h"

#include <cctype>

namespace momask::lexicon {

namespace {

bool letter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }

}  // namespace

std::vector<TextPiece> textPieces(const std::string& text) {
    std::vector<TextPiece> pieces;
    size_t i = 0;
    while (i < text.size()) {
        size_t end = i;
        const bool word = letter(text[i]);
        if (word) {
            while (end < text.size() && (letter(text[end]) || (text[end] == '\'' && end + 1 < text.size() && letter(text[end + 1]))))
                ++end;
        } else {
            while (end < text.size() && !letter(text[end])) ++end;
        }
        pieces.push_back({text.substr(i, end - i), word});
        i = end;
    }
    return pieces;
}

std::string lowerCase(std::string word) {
    for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return word;
}

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool sideWord(const std::string& word) { return word == "left" || word == "right"; }

std::vector<std::string> lowerCaseWords(const std::string& text) {
    std::vector<std::string> words;
    for (TextPiece& piece : textPieces(text))
        if (piece.word) words.push_back(lowerCase(std::move(piece.text)));
    return words;
}

}  // namespace momask::lexicon
