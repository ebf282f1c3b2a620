#pragma once
// The words of the captions a model's text encoder learnt from, with how often each occurred:
// caption_words.txt in a model directory, written with the caption tokenizer (TrainingStage.h) or by
// `momask train words`. PromptReworder keeps the words a model knows and rewords the others.
//
// File: a "# momask caption words 1" line, then one "WORD COUNT" line per word (lower case,
// TextPieces.h words), most frequent first.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace momask::lexicon {

class CaptionVocabulary {
public:
    static CaptionVocabulary fromCaptions(const std::vector<std::string>& captions);
    // Throws momask::Error naming the file and line for anything but the format above.
    static CaptionVocabulary load(const std::filesystem::path& file);
    void save(const std::filesystem::path& file) const;   // atomically

    // Occurrences of `word` (lower case) in the captions; 0 for a word never seen.
    int64_t count(const std::string& word) const;
    size_t size() const { return counts_.size(); }
    const std::map<std::string, int64_t>& counts() const { return counts_; }

private:
    std::map<std::string, int64_t> counts_;
};

}  // namespace momask::lexicon
