#pragma once
// Keeps the parts of a prompt that say what the body does and leaves out the rest (the clothes, the
// place, the weather, the backstory), so the text encoder reads a long expressive prompt the way it
// reads a short one. Our encoder is small and learnt from drafted captions; measured on prompts it
// never saw (docs/RESULTS.md), the shipped model obeys short prompts far more often than the same
// request inside a 40-word sentence of detail.
//
// The prompt is cut into clauses at , ; : . ! ? and dashes, and before "then", "while", "before",
// "after", "as", "until", "when", "but", "once". A clause is kept when it holds a motion word:
//   - a verb whose WordNet lemma, or one of its synonyms or hypernyms (WordNet::neighbours up to
//     distance 1), is a motion verb of motionVerbLemmas() ("ambles" -> amble -> walk,
//     "hoists" -> lift, "pivots" -> turn) and that is not read as a noun (no article or possessive
//     before it: "the waves crash" says nothing about a hand),
//   - a body part ("hand", "arms", "waist"), a direction ("forward", "backwards", "ahead",
//     "sideways", "overhead"), "both", or a side ("left", "right") that is not an adjective of
//     some other noun ("the right moment", "left the kettle on" are not sides).
// "As if ..." / "as though ..." clauses are similes and always dropped. Inside a kept clause, a
// prepositional phrase (a preposition up to the next preposition, punctuation, clause word or motion
// verb) without a motion word is dropped: "walks along a narrow brick alley in the drizzle" ->
// "walks"; "waves with her right hand to the mail carrier" -> "waves with her right hand"; a
// conjunction ending the phrase before a verb stays ("stands near the aisle and lifts" -> "stands and
// lifts"). A preposition used as a particle (at the clause end, or right before a motion word or
// punctuation: "turns around", "steps back") is kept.
// A prompt with nothing to leave out, or with no motion word at all, comes out exactly as written;
// every kept word comes out as written too: nothing is reworded here (PromptReworder does that after).
#include <set>
#include <string>
#include <vector>

#include "engine/lexicon/WordNet.h"

namespace momask::lexicon {

struct Condensing {
    std::string text;                   // what is kept, clauses joined by ", ", ending with "."
    std::vector<std::string> dropped;   // the left-out clauses and phrases, in prompt order
};

class PromptCondenser {
public:
    explicit PromptCondenser(const WordNet& wordNet) : wordNet_(wordNet) {}

    Condensing condense(const std::string& prompt) const;

    // The lemmas a verb must reach to count as motion (walk, run, turn, raise, wave, bow, stand, ...).
    static const std::set<std::string>& motionVerbLemmas();

private:
    struct Token {
        std::string text;
        std::string lower;
        bool word = false;   // else one punctuation mark that ends a clause
    };
    enum class Role { Other, MotionVerb, MotionWord, Preposition, ClauseWord };

    static std::vector<Token> tokens(const std::string& prompt);
    // The role of tokens[i] in its clause [begin, end).
    Role roleOf(const std::vector<Token>& tokens, size_t i, size_t begin) const;
    bool motionVerb(const std::string& word) const;

    const WordNet& wordNet_;
};

}  // namespace momask::lexicon
