#pragma once
// Puts a prompt into the words a model knows. Our text encoder learnt only the words of its training
// captions (CaptionVocabulary.h; 652 distinct words for the shipped model), so "hoists his right
// hand" or "sprints" reach it as pieces it never saw. Each word the captions had fewer than
// kKnownCount times and that shares no stem with a known one (sentencepiece already reads "deep"
// through "deeply", "straightens" through "straight") is replaced
//   - by its own lemma in a form the captions had ("ran" -> "runs", "held" -> "holds"), else
//   - when its likeliest reading is a verb, adjective or adverb, by the nearest WordNet neighbour
//     (WordNet.h: synonyms, then hypernyms) they had, inflected as the word was: "hoists" ->
//     "lifts", "sprinting" -> "running", "swivels" -> "turns", "retreats" -> "backs away".
// Nouns (the setting, the clothes) and function words are not reworded; light verbs ("move",
// "take") and side words ("left" as the past of "leave") are never chosen; a word with no such
// neighbour stays as written.
// Known words are never touched, so a prompt in the captions' own words comes out unchanged.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/lexicon/CaptionVocabulary.h"
#include "engine/lexicon/WordNet.h"

namespace momask::lexicon {

struct WordSwap {
    std::string from, to;   // as written in the prompt, and what the model reads instead
};

struct Rewording {
    std::string text;                   // the prompt with every swap made
    std::vector<WordSwap> swaps;        // in prompt order
    std::vector<std::string> dropped;   // what PromptCondenser left out before (Generator), in prompt order
};

// "'hoists' -> 'lifts', 'sprints' -> 'runs'" ("" without swaps).
std::string swapList(const std::vector<WordSwap>& swaps);
// What became of a prompt, for a person: "read as \"TEXT\" (left out: 'in a red cap', 'in the rain';
// words the model's captions lacked: 'hoists' -> 'lifts')"; "" when it was read as written.
std::string readingNote(const Rewording& reading);

class PromptReworder {
public:
    static constexpr int64_t kKnownCount = 10;   // rarer caption words were hardly learnt
    static constexpr int kMaxDistance = 1;       // WordNet::Neighbour::distance: synonyms of the first two
                                                 // senses, hypernyms of the first

    PromptReworder(CaptionVocabulary vocabulary, const WordNet& wordNet);

    Rewording reword(const std::string& prompt) const;

private:
    enum class Form { Base, S, Ing, Past };   // "lift", "lifts", "lifting", "lifted" (nouns: Base, S)
    static Form formOf(const std::string& word, const std::string& lemma);
    bool known(const std::string& word) const { return vocabulary_.count(word) >= kKnownCount; }
    // The known word that says `lemma` (pos) in `form`, or "" when the captions have none.
    // (an adverb's adjective neighbour is read as its adverb: "brisk" -> "briskly" when known).
    std::string knownSurface(const std::string& lemma, PartOfSpeech pos, Form form, PartOfSpeech sourcePos) const;
    std::string knownWord(const std::string& lemma, PartOfSpeech pos, Form form) const;
    std::string replacement(const std::string& word) const;   // "" when none
    // A known word and `word` agree but for their last two letters at most, over 4 letters or more.
    bool sharesKnownStem(const std::string& word) const;

    CaptionVocabulary vocabulary_;
    const WordNet& wordNet_;
    // Known words by (lemma, part of speech) and form: ("lift", Verb) -> {S: "lifts", Ing: "lifting"}.
    std::map<std::pair<std::string, PartOfSpeech>, std::map<Form, std::string>> knownForms_;
};

}  // namespace momask::lexicon
