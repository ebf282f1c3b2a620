#include "TextTestCorpus.h"

#include "engine/model/TextTokenizer.h"

namespace momask::test {

std::vector<std::string> generatedCaptions() {
    const std::vector<std::string> subjects = {"a person", "the man", "a woman", "someone", "the dancer"};
    // Several forms of each verb: sentencepiece's unigram seeds are substrings shared by
    // distinct words, so a word seen in one form only would stay in characters.
    const std::vector<std::string> verbs = {"walk", "jump", "turn", "kick", "step", "lean", "look", "roll"};
    const std::vector<std::string> forms = {"s", "ing", "ed"};
    const std::vector<std::string> directions = {"forward", "backward", "to the left", "to the right", "in a circle"};
    const std::vector<std::string> manners = {"slowly", "quickly", "happily", "carefully"};
    // Every letter and the usual punctuation, so that test sentences never meet an unknown character.
    std::vector<std::string> captions = {"the quick brown fox jumps over the lazy dog.", "someone waves, then spins twice!",
                                         "a man runs, crouches and kicks."};
    for (const std::string& s : subjects)
        for (const std::string& v : verbs)
            for (const std::string& d : directions)
                for (size_t f = 0; f < forms.size(); ++f)
                    captions.push_back(s + " " + v + forms[f] + " " + d + " " + manners[(f + captions.size()) % manners.size()] + ".");
    return captions;
}

std::filesystem::path trainTestTokenizer(const std::filesystem::path& dir, int vocabSize, const std::string& name) {
    const std::filesystem::path path = dir / name;
    model::TextTokenizer::train(generatedCaptions(), vocabSize, path);
    return path;
}

}  // namespace momask::test
