#pragma once
// Princeton WordNet 3.0 (Debian's wordnet-base data through wordnet-dev's libwordnet), for the
// questions PromptReworder asks: what are the base forms (lemmas) of a word in a part of speech,
// and which lemmas are near one. The C library keeps global state and static
// buffers, so every call here holds one process-wide lock.
//
// Neighbours of a lemma: the lemmas of the synsets its senses reach, each at a distance
//   sense rank (0 for its most frequent sense, WordNet's order) + ring
// where ring 0 is the sense's own synset (synonyms: "hoist" -> "lift") and ring r + 1 the synsets
// one relation away from ring r: hypernyms ("sprint" -> "run"), similar adjectives ("speedy" ->
// "fast"), the verb group, and the adjective an adverb pertains to ("briskly" -> "brisk").
// Lemmas are lower case, with spaces between the words of a collocation ("back away").
#include <string>
#include <vector>

namespace momask::lexicon {

enum class PartOfSpeech { Noun, Verb, Adjective, Adverb };

class WordNet {
public:
    // The database: $WNSEARCHDIR, else the library's compiled-in path (Debian: /usr/share/wordnet).
    // Opened once; nullptr when it cannot be opened (the package is not installed).
    static const WordNet* instance();

    // The lemmas `word` (lower case) can be an inflection of in `pos`, itself first when it is one
    // ("waves" -> {"wave"}, "went" -> {"go"}, "hoist" -> {"hoist"}); empty for a word WordNet lacks.
    std::vector<std::string> baseForms(const std::string& word, PartOfSpeech pos) const;

    // How often `lemma` was tagged in `pos` in WordNet's sense-tagged corpus (its senses' counts
    // summed); 0 for a lemma WordNet lacks or never saw tagged.
    int taggedCount(const std::string& lemma, PartOfSpeech pos) const;

    struct Neighbour {
        std::string lemma;
        PartOfSpeech pos;   // an adverb's pertainym is an adjective
        int distance;       // sense rank + ring
    };
    // The neighbours of `lemma` in `pos` up to `maxDistance`, nearest first (then in WordNet's
    // order), each once, without `lemma` itself. Empty when WordNet lacks the lemma.
    std::vector<Neighbour> neighbours(const std::string& lemma, PartOfSpeech pos, int maxDistance) const;

private:
    WordNet() = default;
};

}  // namespace momask::lexicon
